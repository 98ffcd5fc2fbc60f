/**
 * Corners of the math core that the mutation run (docs/mutation.md) found untested: inputs at the ends of the
 * float64 range, ties and branches of documented choices, and the length of what an `…Into` function writes.
 * Each expected value is a closed form, an exact rational, or the documented choice written out by hand.
 */
import fc from 'fast-check'
import { describe, expect, it } from 'vitest'
import { axisAngle, precision, vec3 } from '../../src/math'
import { U, axisArb, measured, real } from './helpers'

const MIN = Number.MIN_VALUE // 2⁻¹⁰⁷⁴, the smallest subnormal

describe('axisAngle.fromQuat at the ends of the float64 range', () => {
  it('a quaternion of size 1e100 with zero components: 2·atan2(2, 1) about x', () => {
    // |v| = 2e100 and s = 1e100 are exact, so the angle is 2·atan2(2e100, 1e100) = 2·atan(2); fdlibm's atan2 is
    // within 1 ulp and atan(2) ∈ [1, 2) has ulp 2⁻⁵², doubled (exactly) to 2⁻⁵¹: 2 ulps of the result are 2⁻⁵⁰.
    const r = axisAngle.fromQuat([1e100, 2e100, 0, 0])
    expect(r.axis).toEqual([1, 0, 0])
    expect(Math.abs(r.angle - 2 * Math.atan(2))).toBeLessThanOrEqual(2 ** -50)
  })
  it('a subnormal quaternion keeps its angle and axis, for each axis (3·2⁻¹⁰⁷⁴ and 4·2⁻¹⁰⁷⁴: 2·atan2(4, 3))', () => {
    // The exact power-of-two rescale keeps the ratio 4 : 3, so the angle is 2·atan2(4, 3) within atan2's ulp
    // (2·atan2(4, 3) ≈ 1.85 ∈ [1, 2): ulp 2⁻⁵², one ulp of atan2 doubled, plus the rounding of the reference: 2⁻⁵⁰).
    for (let axis = 0; axis < 3; axis++) {
      const q = [3 * MIN, 0, 0, 0]
      q[1 + axis] = 4 * MIN
      const r = axisAngle.fromQuat(q)
      const e = [0, 0, 0]
      e[axis] = 1
      expect(r.axis).toEqual(e)
      expect(Math.abs(r.angle - 2 * Math.atan2(4, 3))).toBeLessThanOrEqual(2 ** -50)
    }
  })
})

describe('axisAngle.interpolate', () => {
  it('with axes of any length: the same turn as with their unit vectors (in the plane, kφ from A1)', () => {
    // interpolate normalizes each axis as v/hypot(v), bit for bit what vec3.normalize does for these sizes, so the
    // unit axes below are the ones it works with, and the bounds measured for unit axes (basics.test.ts) apply.
    const angleOf = (u: ArrayLike<number>, v: ArrayLike<number>) =>
      Math.atan2(vec3.length(vec3.cross(u, v)), vec3.dot(u, v))
    fc.assert(
      fc.property(axisArb, axisArb, real(0.01, 100), real(0.01, 100), real(0, 1), (d1, d2, l1, l2, k) => {
        const A1 = vec3.scale(d1, l1),
          A2 = vec3.scale(d2, l2)
        const a1 = vec3.normalize(A1),
          a2 = vec3.normalize(A2)
        const phi = angleOf(a1, a2)
        fc.pre(phi > 1e-3 && phi < Math.PI - 1e-3)
        const r = axisAngle.interpolate(A1, 0.2, A2, 1.4, k)
        expect(Math.abs(vec3.dot(r.axis, vec3.cross(a1, a2)))).toBeLessThanOrEqual(
          measured('interpolatePlane'),
        )
        expect(Math.abs(angleOf(r.axis, a1) - k * phi)).toBeLessThanOrEqual(measured('interpolateTurn'))
      }),
    )
  })
  it('parallel axes: the axis stays put, exactly the first axis normalized (not a rotated copy of it)', () => {
    // A direction whose rounded unit vector has length 1 + 2⁻⁵², so that anything done to it on the way shows.
    const A = [1 / 7, 1 / 3, 9]
    const r = axisAngle.interpolate(A, 0.5, vec3.scale(A, 2), 1.5, 0.25)
    expect(r.axis).toEqual(vec3.normalize(A))
    expect(r.angle).toBe(0.75)
  })
  it('opposite axes: B = Â1 × e with e the coordinate axis least aligned with A1 (on a tie, the first of x, y, z)', () => {
    // Halfway (k = ½, φ = π) the axis is B̂ × Â1 = (Â1 × e) × Â1 / |Â1 × e| = (e − (e·Â1) Â1) / |…|.
    // Error: the reference has a dot product (γ₃), a scaled difference (2u) and a normalization (3u); the code a
    // normalization of each axis and of B (3u each), two cross products (γ₂ each, on unit vectors) and
    // cos(fl(π)/2) ≈ 6.1e-17 < u in front of Â1: about 17u in all, 32u with a margin of two.
    const cases: [number[], number][] = [
      [[1, 2, 3], 0],
      [[2, 1, 3], 1],
      [[3, 2, 1], 2],
      [[2, 3, 1], 2],
      [[-1, 1, 2], 0], // |x| = |y|: x
      [[1, 2, -1], 0], // |x| = |z|: x
      [[2, 1, -1], 1], // |y| = |z|: y
    ]
    for (const [A, least] of cases) {
      const a = vec3.normalize(A)
      const e = [0, 0, 0]
      e[least] = 1
      const want = vec3.normalize(vec3.sub(e, vec3.scale(a, vec3.dot(e, a))))
      const r = axisAngle.interpolate(A, 1, vec3.scale(A, -1), 1, 0.5)
      for (let i = 0; i < 3; i++) expect(Math.abs(r.axis[i] - want[i])).toBeLessThanOrEqual(32 * U)
    }
  })
})

describe('axisAngle.toSpherical at the poles', () => {
  it('longitude 0 whatever the signs of the zero x and z (atan2(−0, −0) would be −π)', () => {
    for (const [x, z] of [
      [0, 0],
      [-0, 0],
      [0, -0],
      [-0, -0],
    ]) {
      for (const y of [1, -2]) {
        const s = axisAngle.toSpherical([x, y, z])
        expect(s.longitude).toBe(0)
        expect(s.latitude).toBe((Math.sign(y) * Math.PI) / 2)
      }
    }
  })
})

describe('vec3.normalize of a huge vector with zero components', () => {
  it('[1e300, 0, 0] → [1, 0, 0] (no rescale that would overflow)', () => {
    expect(vec3.normalize([1e300, 0, 0])).toEqual([1, 0, 0])
    expect(vec3.normalize([0, -1e300, 0])).toEqual([0, -1, 0])
  })
})

describe('precision at the edges of its paths', () => {
  it('powers of two are representable at every precision, 2⁹⁶⁰ (where the overflow guard starts) included', () => {
    for (let bits = precision.MIN_BITS; bits <= precision.MAX_BITS; bits++) {
      const round = precision.makeRounder(bits)
      for (const x of [2 ** 960, -(2 ** 960), 2 ** 1000, 2 ** -960]) {
        expect(precision.roundToBits(x, bits)).toBe(x)
        expect(round(x)).toBe(x)
      }
    }
  })
  it('spacing just below a power of two, where log2 rounds up to the next integer: 2^(k−1−bits)', () => {
    // x = 2^k(1 − 2⁻⁵³) lies in [2^(k−1), 2^k), so its gap is 2^(k−1−bits); log2(x) = k − 1.6e-16 rounds to k.
    for (const k of [3, 10, 100, -100, 1000]) {
      const x = 2 ** k * (1 - 2 ** -53)
      expect(x).toBeLessThan(2 ** k)
      for (const bits of [52, 23, 10]) expect(precision.spacing(x, bits)).toBe(2 ** (k - 1 - bits))
    }
  })
  it('roundArrayInto, multiplyMat3Into and applyMat3Into write exactly their entries into a plain array', () => {
    const double = (x: number) => 2 * x
    expect(precision.roundArrayInto([7, 7, 7], [1, -2, 3], double)).toEqual([2, -4, 6])
    // [1 2 3; 4 5 6; 7 8 9]·[9 8 7; 6 5 4; 3 2 1] and ·[1, 2, 3], by hand, exact in float64
    const A = [1, 2, 3, 4, 5, 6, 7, 8, 9],
      B = [9, 8, 7, 6, 5, 4, 3, 2, 1]
    const id = (x: number) => x
    expect(precision.multiplyMat3Into(new Array<number>(9).fill(0), A, B, id)).toEqual([
      30, 24, 18, 84, 69, 54, 138, 114, 90,
    ])
    expect(precision.applyMat3Into([0, 0, 0], A, [1, 2, 3], id)).toEqual([14, 32, 50])
    expect(precision.applyMat3Into([0, 0, 0], A, [1, 2, 3], Math.fround)).toEqual([14, 32, 50])
  })
})
