import fc from 'fast-check'
import { halfTenthDigit } from '../bounds'
import { describe, expect, it } from 'vitest'
import { decode, defaults, encode, type QuaternionsState } from '../../src/scenes/quaternions/state'

const roundTrip = (state: QuaternionsState): QuaternionsState => decode(encode(state)).state

describe('the URL codec', () => {
  it('writes nothing for the defaults (the slide’s example) and reads them back', () => {
    expect(encode(defaults()).toString()).toBe('')
    expect(decode(new URLSearchParams())).toEqual({ state: defaults(), invalid: [] })
  })

  it('round-trips every state (quaternions exactly, axes to the URL’s 10 significant digits)', () => {
    // The URL keeps 10 significant digits (formatParamNumber): half a unit of the 10th digit, and the decimal read
    // back is rounded to the nearest double (u relative).
    // The decoder then normalizes v + δ: component i moves by δᵢ − vᵢ(v·δ) + O(δ²), so by ≤ |δᵢ| + |vᵢ|·|δ|₂, plus
    // the normalizations' own 3u relative (the arbitrary's and the decoder's: 6u·|vᵢ|).
    const u = 2 ** -53
    const tenDigits = (x: number): number => halfTenthDigit(x) + u * Math.abs(x)
    const axisBound = (v: number[], i: number): number => {
      const delta = Math.hypot(...v.map(tenDigits))
      return (tenDigits(v[i]) + Math.abs(v[i]) * delta + 6 * u * Math.abs(v[i])) * (1 + delta)
    }
    const component = fc.oneof(
      fc.integer({ min: -100, max: 100 }),
      fc.double({ min: -1e6, max: 1e6, noNaN: true }),
    )
    const q = fc
      .tuple(component, component, component, component)
      .filter((v) => v.some((c) => Math.abs(c) >= 1e-6))
    const unit = fc
      .tuple(
        fc.double({ min: -1, max: 1, noNaN: true }),
        fc.double({ min: -1, max: 1, noNaN: true }),
        fc.double({ min: -1, max: 1, noNaN: true }),
      )
      .filter((v) => Math.hypot(...v) > 0.1)
      .map((v) => v.map((c) => c / Math.hypot(...v)))
    const angle = fc.integer({ min: -360, max: 360 })
    const pointComponent = fc.double({ min: -2, max: 2, noNaN: true }).map((v) => Number(v.toFixed(3)) + 0)
    const state = fc.record({
      part: fc.constantFrom('algebra' as const, 'rotation' as const),
      qa: q.map((v) => v.map((c) => (Math.abs(c) < 1e-6 ? 0 : c))),
      qb: q.map((v) => v.map((c) => (Math.abs(c) < 1e-6 ? 0 : c))),
      lambda: fc.integer({ min: -1000, max: 1000 }),
      axis: unit,
      thetaDegrees: angle,
      point: fc.tuple(pointComponent, pointComponent, pointComponent),
      axis2: unit,
      theta2Degrees: angle,
      showComposition: fc.boolean(),
    })
    fc.assert(
      fc.property(state, (s) => {
        const back = roundTrip(s)
        expect(decode(encode(s)).invalid).toEqual([])
        expect(back.qa).toEqual(s.qa)
        expect(back.qb).toEqual(s.qb)
        expect(back.part).toBe(s.part)
        expect(back.thetaDegrees).toBe(s.thetaDegrees)
        expect(back.showComposition).toBe(s.showComposition)
        for (let i = 0; i < 3; i++) {
          expect(Math.abs(back.axis[i] - s.axis[i])).toBeLessThanOrEqual(axisBound(s.axis, i))
          expect(Math.abs(back.axis2[i] - s.axis2[i])).toBeLessThanOrEqual(axisBound(s.axis2, i))
          expect(back.point[i]).toBe(s.point[i])
        }
      }),
      { numRuns: 500 },
    )
  })

  it.each([
    ['qa', '0,0,0,0'],
    ['qa', 'NaN,1,2,3'],
    ['qb', '1e400,0,0,0'],
    ['qb', '1,2,3'],
    ['qa', '1e-9,0,0,0'],
    ['axis', '0,0,0'],
    ['axis', 'Infinity,0,0'],
    ['thetaDeg', '1e400'],
    ['thetaDeg', '720'],
    ['p', '5,0,0'],
    ['part', '<script>alert(1)</script>'],
    ['compose', 'maybe'],
    ['lambda', 'x'],
  ])('a broken %s=%s gives the default and is reported', (name, value) => {
    const decoded = decode(new URLSearchParams({ [name]: value }))
    expect(decoded.invalid).toContain(name)
    expect(decoded.state).toEqual(defaults())
  })

  it('normalizes an axis given at any length', () => {
    expect(decode(new URLSearchParams({ axis: '0,0,5' })).state.axis).toEqual([0, 0, 1])
  })
})
