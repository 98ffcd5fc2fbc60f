/**
 * Axis–angle (lecture, "Kąt i oś obrotu"; Euler's rotation theorem, 1776): any orientation is one rotation by an
 * angle about an axis. Axes are unit vectors in the results; angles are in radians, in [0, π] in the results.
 *
 * Errors: RangeError for NaN/±Infinity, too-short arrays and zero axes.
 */
import { assertFinite, assertFiniteNumber, tinyRescale, unitVector, wrapAtan2 } from './check'
import { fromMat3 as quatFromMat3, fromAxisAngle as quatFromAxisAngle } from './quat'
import { rotationAxis } from './rodrigues'
import type { Mat3, Quat, Vec3 } from './types'

/** The axis reported for the identity rotation (angle 0), where every axis is right: +x. */
export const IDENTITY_AXIS: readonly number[] = [1, 0, 0]

/**
 * The axis and angle of q/|q|, angle in [0, π]: with q sign-normalized to s ≥ 0, angle = 2·atan2(‖v‖, s) and
 * axis = v/‖v‖. atan2 (not 2·acos s) keeps full precision near 0 and near π. For the identity (v = 0) the axis is
 * {@link IDENTITY_AXIS}. At exactly π (s = 0) the axis keeps q's sign (either sign is right).
 * RangeError for the zero quaternion, NaN/±Infinity.
 */
export function fromQuat(q: ArrayLike<number>): { axis: Vec3; angle: number } {
  assertFinite(q, 4, 'axisAngle.fromQuat', 'q')
  const sign = q[0] < 0 ? -1 : 1
  const s = sign * q[0],
    x = sign * q[1],
    y = sign * q[2],
    z = sign * q[3]
  // An exact power-of-two rescale keeps a subnormal vector part from losing its direction.
  const k = tinyRescale(Math.max(Math.abs(s), Math.abs(x), Math.abs(y), Math.abs(z)))
  const v = Math.hypot(x * k, y * k, z * k)
  if (v === 0) {
    if (s === 0)
      throw new RangeError('axisAngle.fromQuat: the zero quaternion [0, 0, 0, 0] is not a rotation')
    return { axis: [...IDENTITY_AXIS], angle: 0 }
  }
  const axis = unitVector(x, y, z, 'axisAngle.fromQuat: no axis')
  return { axis, angle: 2 * Math.atan2(v, s * k) }
}

/** The unit quaternion of the rotation by `angle` about `axis` (normalized here); same as quat.fromAxisAngle. */
export function toQuat(axis: ArrayLike<number>, angle: number): Quat {
  return quatFromAxisAngle(axis, angle)
}

/**
 * The axis and angle of a rotation matrix: via the Shepperd (1978) quaternion, so it is stable for every angle,
 * including 180° turns (where the axis comes from the largest diagonal entry, not from m[2][1] − m[1][2] ≈ 0).
 * The angle is in [0, π]. RangeError for NaN/±Infinity.
 */
export function fromMat3(m: ArrayLike<number>): { axis: Vec3; angle: number } {
  return fromQuat(quatFromMat3(m))
}

/** R_B(angle): the rotation matrix about `axis` (normalized here), Rodrigues' formula; same as mat3.rotationAxis. */
export function toMat3(axis: ArrayLike<number>, angle: number): Mat3 {
  return rotationAxis(axis, angle)
}

/**
 * The lecture's interpolation of axis–angle pairs, k ∈ [0, 1]:
 * B = A1 × A2, φ = ∠(A1, A2), A_k = R_B(kφ) A1, θ_k = (1 − k)θ1 + kθ2.
 * φ is computed as atan2(‖A1 × A2‖, A1·A2) rather than the slide's arccos(A1·A2 / (‖A1‖‖A2‖)): the same angle, but
 * accurate for nearly parallel axes. Axes need not be unit; the result's axis is unit.
 * - Parallel axes (B = 0, φ = 0): the axis stays put (lecture).
 * - Opposite axes (B = 0, φ = π): B is not determined by the formula; this uses the unit vector B = Â1 × e, with e the
 *   coordinate axis least aligned with A1 (on a tie, the first of x, y, z), so A_k turns through a half circle
 *   (documented choice).
 * RangeError for zero axes, NaN/±Infinity.
 */
export function interpolate(
  axis1: ArrayLike<number>,
  theta1: number,
  axis2: ArrayLike<number>,
  theta2: number,
  k: number,
): { axis: Vec3; angle: number } {
  const fn = 'axisAngle.interpolate'
  assertFinite(axis1, 3, fn, 'axis1')
  assertFinite(axis2, 3, fn, 'axis2')
  assertFiniteNumber(theta1, fn, 'theta1')
  assertFiniteNumber(theta2, fn, 'theta2')
  assertFiniteNumber(k, fn, 'k')
  const n1 = Math.hypot(axis1[0], axis1[1], axis1[2]),
    n2 = Math.hypot(axis2[0], axis2[1], axis2[2])
  if (n1 === 0 || n2 === 0) throw new RangeError(`${fn}: the zero vector is not a rotation axis`)
  const a = [axis1[0] / n1, axis1[1] / n1, axis1[2] / n1]
  const b = [axis2[0] / n2, axis2[1] / n2, axis2[2] / n2]
  let bx = a[1] * b[2] - a[2] * b[1],
    by = a[2] * b[0] - a[0] * b[2],
    bz = a[0] * b[1] - a[1] * b[0]
  const sinPhi = Math.hypot(bx, by, bz)
  const cosPhi = a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
  const phi = Math.atan2(sinPhi, cosPhi)
  const angle = (1 - k) * theta1 + k * theta2
  if (sinPhi === 0) {
    if (cosPhi > 0) return { axis: a, angle } // parallel: the axis stays put
    // opposite: pick B ⊥ A1 along the coordinate axis least aligned with A1
    const ax = Math.abs(a[0]),
      ay = Math.abs(a[1]),
      az = Math.abs(a[2])
    const e = ax <= ay && ax <= az ? [1, 0, 0] : ay <= az ? [0, 1, 0] : [0, 0, 1]
    bx = a[1] * e[2] - a[2] * e[1]
    by = a[2] * e[0] - a[0] * e[2]
    bz = a[0] * e[1] - a[1] * e[0]
  }
  const bn = Math.hypot(bx, by, bz)
  // A1 ⊥ B̂, so R_B(kφ) A1 = cos(kφ) A1 + sin(kφ) (B̂ × A1) (Rodrigues with the b bᵀ term vanishing).
  const ux = bx / bn,
    uy = by / bn,
    uz = bz / bn
  const c = Math.cos(k * phi),
    s = Math.sin(k * phi)
  const px = uy * a[2] - uz * a[1],
    py = uz * a[0] - ux * a[2],
    pz = ux * a[1] - uy * a[0]
  const axis = [c * a[0] + s * px, c * a[1] + s * py, c * a[2] + s * pz]
  const len = Math.hypot(axis[0], axis[1], axis[2])
  return { axis: [axis[0] / len, axis[1] / len, axis[2] / len], angle }
}

/**
 * The axis direction as two numbers (lecture: "two for the axis direction"), with y up (as in the scenes):
 * - latitude ∈ [−π/2, π/2]: the angle above the xz-plane (+π/2 is +y);
 * - longitude ∈ (−π, π]: the right-handed angle about +y from +x, so +π/2 points to −z
 *   (axis = Ry(longitude) applied to the direction at longitude 0).
 * axis ∝ [cos(lat)·cos(lon), sin(lat), −cos(lat)·sin(lon)]. At the poles (x = z = 0) longitude is 0.
 * The axis need not be unit. RangeError for the zero vector, NaN/±Infinity.
 */
export function toSpherical(axis: ArrayLike<number>): { longitude: number; latitude: number } {
  assertFinite(axis, 3, 'axisAngle.toSpherical', 'axis')
  const [x, y, z] = [axis[0], axis[1], axis[2]]
  const h = Math.hypot(x, z)
  if (h === 0 && y === 0) throw new RangeError('axisAngle.toSpherical: the zero vector has no direction')
  const longitude = h === 0 ? 0 : wrapAtan2(Math.atan2(-z, x))
  return { longitude, latitude: Math.atan2(y, h) }
}

/** The unit axis [cos(lat)·cos(lon), sin(lat), −cos(lat)·sin(lon)]; inverse of {@link toSpherical}. RangeError for NaN/±Infinity. */
export function fromSpherical(longitude: number, latitude: number): Vec3 {
  assertFiniteNumber(longitude, 'axisAngle.fromSpherical', 'longitude')
  assertFiniteNumber(latitude, 'axisAngle.fromSpherical', 'latitude')
  const cl = Math.cos(latitude)
  return [cl * Math.cos(longitude), Math.sin(latitude), -cl * Math.sin(longitude)]
}
