/**
 * Test helpers, written independently of src/math so that they can serve as a reference:
 * the lecture's elementary rotations and a plain matrix product, plus fast-check arbitraries.
 */
import fc from 'fast-check'
import { expect } from 'vitest'

export const DEG = Math.PI / 180
/**
 * Tolerance for the entries of a rotation matrix computed from a quaternion: each is 1 − (a + b) or a ± b of rounded
 * products, up to ~5 ulps of 1 (Number.EPSILON = 2.2e-16) away from the exact value. "About 1e-15".
 */
export const MATRIX_ENTRY_TOL = 6 * Number.EPSILON

/** Largest absolute difference between two equally long arrays. */
export function maxAbsDiff(a: ArrayLike<number>, b: ArrayLike<number>): number {
  expect(a.length).toBe(b.length)
  let d = 0
  for (let i = 0; i < a.length; i++) d = Math.max(d, Math.abs(a[i] - b[i]))
  return d
}

/** Expects every entry of `actual` within `tol` of `expected`. */
export function expectClose(actual: ArrayLike<number>, expected: ArrayLike<number>, tol: number): void {
  const d = maxAbsDiff(actual, expected)
  if (!(d <= tol)) {
    throw new Error(
      `max |Δ| = ${d} > ${tol}\n  actual   ${Array.from(actual)}\n  expected ${Array.from(expected)}`,
    )
  }
}

/** Expects q1 = ±q2 within tol (a quaternion and its negative are one rotation). */
export function expectSameRotation(q1: ArrayLike<number>, q2: ArrayLike<number>, tol: number): void {
  const plus = maxAbsDiff(q1, q2)
  const minus = maxAbsDiff(
    q1,
    Array.from(q2, (x) => -x),
  )
  if (!(Math.min(plus, minus) <= tol)) {
    throw new Error(`q1 ≠ ±q2: ${Math.min(plus, minus)} > ${tol}\n  ${Array.from(q1)}\n  ${Array.from(q2)}`)
  }
}

// The lecture's elementary rotations, row-major, written out by hand.
export function Rx(t: number): number[] {
  const c = Math.cos(t),
    s = Math.sin(t)
  return [1, 0, 0, 0, c, -s, 0, s, c]
}
export function Ry(t: number): number[] {
  const c = Math.cos(t),
    s = Math.sin(t)
  return [c, 0, s, 0, 1, 0, -s, 0, c]
}
export function Rz(t: number): number[] {
  const c = Math.cos(t),
    s = Math.sin(t)
  return [c, -s, 0, s, c, 0, 0, 0, 1]
}
/** The elementary rotation about 'x', 'y' or 'z'. */
export function R(axis: string, t: number): number[] {
  return axis === 'x' ? Rx(t) : axis === 'y' ? Ry(t) : Rz(t)
}
/** Plain triple-loop matrix product of row-major 3×3 matrices (any number of factors, left to right). */
export function mul(...ms: number[][]): number[] {
  return ms.reduce((a, b) => {
    const out = new Array<number>(9).fill(0)
    for (let i = 0; i < 3; i++)
      for (let j = 0; j < 3; j++) for (let k = 0; k < 3; k++) out[3 * i + j] += a[3 * i + k] * b[3 * k + j]
    return out
  })
}
/** Row-major M times column v. */
export function mulVec(m: ArrayLike<number>, v: ArrayLike<number>): number[] {
  return [0, 1, 2].map((i) => m[3 * i] * v[0] + m[3 * i + 1] * v[1] + m[3 * i + 2] * v[2])
}
export function det(m: ArrayLike<number>): number {
  return (
    m[0] * (m[4] * m[8] - m[5] * m[7]) -
    m[1] * (m[3] * m[8] - m[5] * m[6]) +
    m[2] * (m[3] * m[7] - m[4] * m[6])
  )
}
export function transposed(m: ArrayLike<number>): number[] {
  return [m[0], m[3], m[6], m[1], m[4], m[7], m[2], m[5], m[8]]
}
export function norm(v: ArrayLike<number>): number {
  return Math.hypot(...Array.from(v))
}

// fast-check arbitraries
/**
 * A double in [min, max]. fc.double alone spreads its values evenly over the float64 *encodings*, so most of them
 * are tiny; mix in values spread evenly over the interval (4 in 5), keeping fc.double's edge cases (1 in 5).
 */
export function real(min: number, max: number): fc.Arbitrary<number> {
  return fc.oneof(
    {
      weight: 4,
      arbitrary: fc
        .integer({ min: 0, max: 2 ** 30 })
        .map((k) => Math.min(max, min + ((max - min) * k) / 2 ** 30)),
    },
    { weight: 1, arbitrary: fc.double({ min, max, noNaN: true }) },
  )
}
const unitInterval = real(-1, 1)
export const angleArb = real(-Math.PI, Math.PI)
export const vec3Arb = fc.tuple(real(-10, 10), real(-10, 10), real(-10, 10))
/** A direction (unit after normalizing; the raw vector has norm ≥ 0.1). */
export const axisArb = fc
  .tuple(unitInterval, unitInterval, unitInterval)
  .filter((v) => Math.hypot(...v) > 0.1)
  .map((v) => {
    const n = Math.hypot(...v)
    return [v[0] / n, v[1] / n, v[2] / n]
  })
/** A unit quaternion [s, x, y, z], either sign. */
export const unitQuatArb = fc
  .tuple(unitInterval, unitInterval, unitInterval, unitInterval)
  .filter((q) => Math.hypot(...q) > 0.1)
  .map((q) => {
    const n = Math.hypot(...q)
    return q.map((x) => x / n)
  })
/** Any quaternion with entries in [−10, 10] and norm ≥ 0.1. */
export const quatArb = fc
  .tuple(real(-10, 10), real(-10, 10), real(-10, 10), real(-10, 10))
  .filter((q) => Math.hypot(...q) > 0.1)
  .map((q) => [...q])

export const RUNS = { numRuns: 3000 }

/** The difference of two angles, reduced to [−π, π] (so −π and π are 0 apart). */
export function angleDiff(a: number, b: number): number {
  const d = (a - b) % (2 * Math.PI)
  return d > Math.PI ? d - 2 * Math.PI : d < -Math.PI ? d + 2 * Math.PI : d
}
/** Expects angle triples equal modulo 2π within tol. */
export function expectAnglesClose(actual: ArrayLike<number>, expected: ArrayLike<number>, tol: number): void {
  const d = Math.max(...[0, 1, 2].map((i) => Math.abs(angleDiff(actual[i], expected[i]))))
  if (!(d <= tol))
    throw new Error(
      `angles differ by ${d} > ${tol}\n  actual   ${Array.from(actual)}\n  expected ${Array.from(expected)}`,
    )
}
