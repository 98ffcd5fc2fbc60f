/**
 * Independent orientations for the gimbal and Euler tests, computed with three.js only (never with the math core
 * or the scenes' code), and a comparison of quaternions up to sign (q and −q are the same orientation).
 */
import { Euler, Quaternion, Vector3 } from 'three'
import { SAME_ORIENTATION_TOL } from '../bounds'

export const DEG = Math.PI / 180
const UNIT: Record<string, Vector3> = {
  x: new Vector3(1, 0, 0),
  y: new Vector3(0, 1, 0),
  z: new Vector3(0, 0, 1),
}

/** The rotation by `degrees` about the axis named 'x', 'y' or 'z', as [s, x, y, z]. */
export function axisQuaternion(axis: string, degrees: number): Quaternion {
  return new Quaternion().setFromAxisAngle(UNIT[axis], degrees * DEG)
}

/**
 * The orientation of angles (a, b, c) in degrees about the order's axes, built from three.js axis rotations:
 * fixed (global axes, applied first to last): q = q3·q2·q1; Euler (local axes): q = q1·q2·q3.
 */
export function threeOrientation(
  anglesDegrees: readonly number[],
  order: string,
  kind: 'fixed' | 'euler',
): Quaternion {
  const q = [0, 1, 2].map((n) => axisQuaternion(order[n], anglesDegrees[n]))
  return kind === 'fixed'
    ? q[2].clone().multiply(q[1]).multiply(q[0])
    : q[0].clone().multiply(q[1]).multiply(q[2])
}

/**
 * For the Tait–Bryan orders, the same through three.js's own Euler class (intrinsic orders): Euler order 'xyz' is
 * three's 'XYZ'; fixed 'xyz' (Rz·Ry·Rx) is three's intrinsic 'ZYX'. three takes its angles by axis, not by position.
 */
export function threeEulerOrientation(
  anglesDegrees: readonly number[],
  order: string,
  kind: 'fixed' | 'euler',
): Quaternion {
  const byAxis: Record<string, number> = {}
  for (let n = 0; n < 3; n++) byAxis[order[n]] = anglesDegrees[n] * DEG
  const threeOrder = (kind === 'fixed' ? [...order].reverse().join('') : order).toUpperCase() as 'XYZ'
  return new Quaternion().setFromEuler(new Euler(byAxis.x, byAxis.y, byAxis.z, threeOrder))
}

/** [s, x, y, z] of a three.js quaternion. */
export function sxyz(q: Quaternion): number[] {
  return [q.w, q.x, q.y, q.z]
}

/** |â − b̂|² and |â + b̂|² of two quaternions, each normalized: the two signs of the same orientation. */
function signedSquaredDistances(a: ArrayLike<number>, b: ArrayLike<number>): { minus: number; plus: number } {
  const na = Math.hypot(a[0], a[1], a[2], a[3])
  const nb = Math.hypot(b[0], b[1], b[2], b[3])
  let minus = 0
  let plus = 0
  for (let i = 0; i < 4; i++) {
    minus += (a[i] / na - b[i] / nb) ** 2
    plus += (a[i] / na + b[i] / nb) ** 2
  }
  return { minus, plus }
}

/**
 * The distance between two orientations: min over the sign of |â − b̂|₂, the quaternions normalized. Unlike 1 − |â·b̂|
 * (which is quadratic in the difference: 1e-12 there lets the orientations differ by 3e-6 rad), it is linear in the
 * error, so a bound in ulps means what it says.
 */
function orientationDistance(a: ArrayLike<number>, b: ArrayLike<number>): number {
  const { minus, plus } = signedSquaredDistances(a, b)
  return Math.sqrt(Math.min(minus, plus))
}

/**
 * Expects the same orientation (up to sign) within `tolerance` in orientationDistance; by default two orientations
 * each built from three angles in degrees (tests/bounds.ts SAME_ORIENTATION_TOL, measured).
 */
export function expectSameOrientation(
  actual: ArrayLike<number>,
  expected: ArrayLike<number>,
  tolerance = SAME_ORIENTATION_TOL,
): void {
  const d = orientationDistance(actual, expected)
  if (!(d <= tolerance))
    throw new Error(
      `orientations differ by ${d} > ${tolerance}: ${Array.from(actual)} vs ${Array.from(expected)}`,
    )
}

/**
 * The angle in degrees between two orientations, 4·atan2(|â − b̂|, |â + b̂|) (accurate at every angle, where
 * 2·acos|â·b̂| loses half the digits near 0); its error: tests/bounds.ts angleBetweenTolDegrees.
 */
export function angleBetweenDegrees(a: ArrayLike<number>, b: ArrayLike<number>): number {
  const { minus, plus } = signedSquaredDistances(a, b)
  return (4 * Math.atan2(Math.sqrt(Math.min(minus, plus)), Math.sqrt(Math.max(minus, plus)))) / DEG
}

export const ALL_ORDERS = [
  'xyz',
  'xzy',
  'yxz',
  'yzx',
  'zxy',
  'zyx',
  'xyx',
  'xzx',
  'yxy',
  'yzy',
  'zxz',
  'zyz',
] as const
export const TAIT_BRYAN = ALL_ORDERS.slice(0, 6)
export const KINDS = ['fixed', 'euler'] as const
