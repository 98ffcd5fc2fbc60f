/**
 * The one place where the math core's conventions meet three.js's.
 *
 * Math core: Quat = [s, x, y, z]; Mat3 = 9 numbers, row-major, acting on column vectors.
 * three.js: Quaternion(x, y, z, w); Matrix3/Matrix4 store column-major (their set() takes rows).
 */
import { Quaternion, Vector3 } from 'three'

/** [s, x, y, z] → three.js Quaternion (x, y, z, w). */
export function toThreeQuaternion(q: ArrayLike<number>, target = new Quaternion()): Quaternion {
  return target.set(q[1], q[2], q[3], q[0])
}

/** three.js Quaternion → [s, x, y, z]. */
export function fromThreeQuaternion(q: Quaternion): [number, number, number, number] {
  return [q.w, q.x, q.y, q.z]
}

export function toThreeVector(v: ArrayLike<number>, target = new Vector3()): Vector3 {
  return target.set(v[0], v[1], v[2])
}
