import { describe, expect, it } from 'vitest'
import { mat3 } from '../../src/math'
import { halfTenthDigit, rotationProductEntryErr } from '../bounds'
import { PRESETS, decode, defaults, encode, presetState } from '../../src/scenes/orthonormalization/state'

describe('orthonormalization URL state', () => {
  it('encodes the defaults as nothing and decodes nothing as the defaults', () => {
    expect(encode(defaults()).toString()).toBe('')
    expect(decode(new URLSearchParams())).toEqual({ state: defaults(), invalid: [] })
  })
  it('the default A is the slides’ rotation (10°, 45°, 90°), rounded for the URL; entry (1,1) exactly 0', () => {
    const a = defaults().matrix
    // The URL keeps 10 significant digits (and 12 decimals): each entry within half a unit of its 10th digit
    // (+ 0.5e-12), on top of toMat3's rounding (tests/bounds.ts rotationProductEntryErr(3)). For A = R + Δ with R a
    // rotation, ‖AᵀA − I‖_F ≤ 2‖Δ‖_F + ‖Δ‖²_F and |det A − 1| ≤ √3‖Δ‖_F + 3‖Δ‖²_F + ‖Δ‖³_F.
    const entry = (x: number): number => halfTenthDigit(x) + 0.5e-12 + rotationProductEntryErr(3)
    const d = Math.hypot(...a.map(entry))
    expect(mat3.orthonormalityError(a)).toBeLessThanOrEqual(2 * d + d * d)
    expect(Math.abs(mat3.determinant(a) - 1)).toBeLessThanOrEqual(Math.sqrt(3) * d + 3 * d * d + d ** 3)
    expect(a[0]).toBe(0)
  })
  it('round-trips every preset', () => {
    PRESETS.forEach((_, i) => {
      const state = presetState(i)
      expect(decode(encode(state)).state).toEqual(state)
    })
  })
  it('does not use the shell’s own parameter names (lang, embed, lecture, exercise, seed)', async () => {
    const { SHELL_PARAMS } = await import('../../src/app/route')
    const everything = encode({
      ...presetState(5),
      seed: 7,
      step: 1,
      showRows: false,
      showColumns: false,
      showInput: false,
    })
    for (const name of everything.keys()) expect(SHELL_PARAMS).not.toContain(name)
  })
  it('round-trips an edited state', () => {
    const state = {
      ...defaults(),
      matrix: [1, 2, 3, 4, 5, 6, 7, 8, 9.5],
      noise: 0.125,
      seed: 99,
      step: 1,
      showRows: false,
    }
    expect(decode(encode(state))).toEqual({ state, invalid: [] })
  })
  it('rejects broken parameters one by one and keeps the defaults for them', () => {
    const { state, invalid } = decode(
      new URLSearchParams(
        'm=1,2,3&noise=abc&noiseseed=-1&step=7&method=<script>&source=moon&frames=1e400&bits=3&rows=maybe',
      ),
    )
    expect(invalid.sort()).toEqual(['bits', 'frames', 'm', 'method', 'noise', 'noiseseed', 'rows', 'step'])
    expect(state).toEqual({ ...defaults(), source: 'moon' })
  })
})
