/** Degrees and radians (src/math/units.ts): the one place the UI's degrees become the core's radians. */
import fc from 'fast-check'
import { describe, expect, it } from 'vitest'
import { DEG, toDegrees, toRadians } from '../../src/math'
import { U } from './helpers'

describe('degrees and radians', () => {
  it('one degree is π/180, and the lecture’s angles convert to their radians', () => {
    // DEG = fl(fl(π)/180): one rounding of the division (u) on top of fl(π)'s own (u/2 relative to π).
    expect(Math.abs(DEG - Math.PI / 180)).toBeLessThanOrEqual((Math.PI / 180) * U)
    // d·DEG rounds once more (u), so 1.5u relative to fl(π)·d/180 and 2u to the true value; fl(π) itself as the
    // reference is within u/2 of π.
    for (const [degrees, radians] of [
      [180, Math.PI],
      [90, Math.PI / 2],
      [45, Math.PI / 4],
      [-30, -Math.PI / 6],
      [360, 2 * Math.PI],
    ]) {
      expect(Math.abs(toRadians(degrees) - radians)).toBeLessThanOrEqual(2.5 * U * Math.abs(radians))
      // r/DEG: DEG's u plus the division's u, plus the reference's u/2 (d is exact).
      expect(Math.abs(toDegrees(radians) - degrees)).toBeLessThanOrEqual(2.5 * U * Math.abs(degrees))
    }
    expect(Object.is(toRadians(0), 0)).toBe(true)
    expect(Object.is(toDegrees(0), 0)).toBe(true)
  })
  it('toDegrees undoes toRadians, and both keep the sign', () => {
    fc.assert(
      // Relative bounds hold while d·DEG stays a normal number (|d| ≥ 2⁻¹⁰²²/DEG ≈ 1.3e-306).
      fc.property(
        fc.double({ min: -1e6, max: 1e6, noNaN: true }).filter((d) => d === 0 || Math.abs(d) > 1e-300),
        (d) => {
          // x·DEG then /DEG: two roundings, u each, relative.
          expect(Math.abs(toDegrees(toRadians(d)) - d)).toBeLessThanOrEqual(2 * U * Math.abs(d) * (1 + 2 * U))
          expect(Math.sign(toRadians(d))).toBe(Math.sign(d))
        },
      ),
    )
  })
})
