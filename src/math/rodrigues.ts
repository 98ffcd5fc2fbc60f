/**
 * R_B(θ): the rotation matrix about an axis (Rodrigues' formula), row-major as in ./mat3.ts, which re-exports both
 * functions. A module of its own so that axisAngle.ts (its `toMat3`) does not carry the rest of mat3.ts into the
 * scenes that use axis–angle pairs but no matrices.
 */
import { unitRotationAxis } from './check'
import type { Mat3, Writable } from './types'

/**
 * R_B(θ): rotation by θ about an arbitrary axis B (normalized here), right-handed. Rodrigues' formula
 * R = cos θ I + sin θ [b]× + (1 − cos θ) b bᵀ (lecture, "Kąt i oś obrotu": R_B; Parent, ch. 2).
 * RangeError for the zero axis, NaN or ±Infinity.
 */
export function rotationAxis(axis: ArrayLike<number>, theta: number): Mat3 {
  const [x, y, z] = unitRotationAxis(axis, theta, 'mat3.rotationAxis')
  return rotationUnitAxisInto(new Array<number>(9), x, y, z, theta)
}

/**
 * out = R_B(θ) for a unit axis (x, y, z) (not normalized here: pass a unit vector), allocation-free.
 * Rodrigues' formula, as {@link rotationAxis}. Unchecked.
 */
export function rotationUnitAxisInto<T extends Writable>(
  out: T,
  x: number,
  y: number,
  z: number,
  theta: number,
): T {
  const c = Math.cos(theta),
    s = Math.sin(theta)
  // 1 − cos θ = 2 sin²(θ/2): no cancellation for small θ (an angle of 1e-8 keeps its digits).
  const h = Math.sin(theta / 2)
  const t = 2 * h * h
  out[0] = c + t * x * x
  out[1] = t * x * y - s * z
  out[2] = t * x * z + s * y
  out[3] = t * x * y + s * z
  out[4] = c + t * y * y
  out[5] = t * y * z - s * x
  out[6] = t * x * z - s * y
  out[7] = t * y * z + s * x
  out[8] = c + t * z * z
  return out
}
