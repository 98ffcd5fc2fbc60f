/**
 * Independent orientations for the gimbal and Euler tests, computed with three.js only (never with the math core
 * or the scenes' code), and a comparison of quaternions up to sign (q and −q are the same orientation).
 */
import { Euler, Quaternion, Vector3 } from 'three'
import { expect } from 'vitest'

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

/** |q1·q2| = 1 exactly when they are the same orientation (up to sign). */
export function expectSameOrientation(
  actual: ArrayLike<number>,
  expected: ArrayLike<number>,
  tolerance = 1e-12,
): void {
  const n1 = Math.hypot(actual[0], actual[1], actual[2], actual[3])
  const n2 = Math.hypot(expected[0], expected[1], expected[2], expected[3])
  const dot =
    (actual[0] * expected[0] + actual[1] * expected[1] + actual[2] * expected[2] + actual[3] * expected[3]) /
    (n1 * n2)
  expect(
    1 - Math.abs(dot),
    `|q1·q2| = ${Math.abs(dot)} for ${Array.from(actual)} vs ${Array.from(expected)}`,
  ).toBeLessThan(tolerance)
}

/** The angle in degrees between two orientations. */
export function angleBetweenDegrees(a: ArrayLike<number>, b: ArrayLike<number>): number {
  const n1 = Math.hypot(a[0], a[1], a[2], a[3])
  const n2 = Math.hypot(b[0], b[1], b[2], b[3])
  const dot = Math.min(1, Math.abs((a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3]) / (n1 * n2)))
  return (2 * Math.acos(dot)) / DEG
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
