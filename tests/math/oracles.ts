/**
 * three.js and gl-matrix as independent oracles, with the conventions converted explicitly in one place:
 * - quaternions: ours [s, x, y, z]; theirs [x, y, z, w] (three: new Quaternion(x, y, z, w));
 * - matrices: ours row-major m[3*row + col]; theirs column-major (three Matrix3/Matrix4 .elements, gl-matrix mat3);
 *   three's Matrix3/Matrix4 .set() takes the entries row by row;
 * - Euler angles: three's orders are intrinsic ('XYZ' = Rx·Ry·Rz = our 'euler' 'xyz') and its angles are named by
 *   axis (.x is always the angle about x), ours are in the order written; gl-matrix's quat.fromEuler takes degrees
 *   and an intrinsic order.
 * gl-matrix computes in float64 only after glMatrix.setMatrixArrayType(Array), set here before anything is created.
 */
import * as gl from 'gl-matrix'
import * as THREE from 'three'
import type { Order } from '../../src/math'

gl.glMatrix.setMatrixArrayType(Array)
export { gl, THREE }

export const toThreeQuat = (q: ArrayLike<number>) => new THREE.Quaternion(q[1], q[2], q[3], q[0])
export const fromThreeQuat = (q: THREE.Quaternion) => [q.w, q.x, q.y, q.z]
export const toGlQuat = (q: ArrayLike<number>) => gl.quat.fromValues(q[1], q[2], q[3], q[0])
export const fromGlQuat = (q: ArrayLike<number>) => [q[3], q[0], q[1], q[2]]

export function toThreeMatrix4(m: ArrayLike<number>): THREE.Matrix4 {
  return new THREE.Matrix4().set(m[0], m[1], m[2], 0, m[3], m[4], m[5], 0, m[6], m[7], m[8], 0, 0, 0, 0, 1)
}
export function fromThreeMatrix4(mat: THREE.Matrix4): number[] {
  const e = mat.elements // column-major: e[4*col + row]
  return [e[0], e[4], e[8], e[1], e[5], e[9], e[2], e[6], e[10]]
}
export function toThreeMatrix3(m: ArrayLike<number>): THREE.Matrix3 {
  return new THREE.Matrix3().set(m[0], m[1], m[2], m[3], m[4], m[5], m[6], m[7], m[8])
}
export function fromThreeMatrix3(mat: THREE.Matrix3): number[] {
  const e = mat.elements // column-major: e[3*col + row]
  return [e[0], e[3], e[6], e[1], e[4], e[7], e[2], e[5], e[8]]
}
/** Row-major ↔ gl-matrix column-major (the same index shuffle both ways: a transpose of the storage). */
export function glMat3(m: ArrayLike<number>): number[] {
  return [m[0], m[3], m[6], m[1], m[4], m[7], m[2], m[5], m[8]]
}
export function fromGlMat3(m: ArrayLike<number>): number[] {
  return glMat3(m)
}

/** Our intrinsic (Euler) angles in the written order → three's Euler (angles by axis, order upper-case). */
export function toThreeEuler(abc: ArrayLike<number>, order: Order): THREE.Euler {
  const byAxis: Record<string, number> = {}
  for (let n = 0; n < 3; n++) byAxis[order[n]] = abc[n]
  return new THREE.Euler(byAxis.x, byAxis.y, byAxis.z, order.toUpperCase() as THREE.EulerOrder)
}
export function fromThreeEuler(e: THREE.Euler, order: Order): number[] {
  const byAxis: Record<string, number> = { x: e.x, y: e.y, z: e.z }
  return [...order].map((axis) => byAxis[axis])
}
