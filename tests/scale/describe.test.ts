/**
 * #/scale's words for screen readers: the distance and the float32 grid spacing there, 2^(⌊log₂ D⌋ − 23) m
 * (23 mantissa bits): 6.25 cm at 1000 km (2¹⁹ ≤ 10⁶ < 2²⁰, 2⁻⁴ m) and 1 m at 10 000 km (2²³ ≤ 10⁷ < 2²⁴, 2⁰ m), as in
 * the lecture.
 */
import { describe, expect, it } from 'vitest'
import { describe as describeScene } from '../../src/scenes/scale/describe'

describe('#/scale describe', () => {
  it('carries the distance and the grid spacing from the closed form, in both languages', () => {
    const pl = describeScene({ distance: 1e6, localOrigin: false, drift: false }, 'pl').views[0]
    expect(pl).toContain('D = 1000 km')
    expect(pl).toContain(`co ${2 ** (Math.floor(Math.log2(1e6)) - 23) * 100} cm`.replace('.', ','))
    expect(pl).toContain('co 6,25 cm')
    const en = describeScene({ distance: 1e7, localOrigin: false, drift: false }, 'en').views[0]
    expect(en).toContain('D = 10\u202f000 km')
    expect(en).toContain(`${2 ** (Math.floor(Math.log2(1e7)) - 23)} m apart`)
  })

  it('changes with the remedy and the distance', () => {
    const off = describeScene({ distance: 1e6, localOrigin: false, drift: false }, 'en').views[0]
    const on = describeScene({ distance: 1e6, localOrigin: true, drift: false }, 'en').views[0]
    expect(on).not.toBe(off)
    expect(on).toContain('Remedy on')
    const near = describeScene({ distance: 1000, localOrigin: false, drift: false }, 'en').views[0]
    // 2⁹ ≤ 1000 < 2¹⁰: 2⁻¹⁴ m = 61.04 µm, to three significant digits with trailing zeros dropped.
    expect(near).toContain(`${Number((2 ** (9 - 23) * 1e6).toPrecision(3))} µm`)
  })
})
