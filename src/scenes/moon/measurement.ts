/** What the readouts show: the radius and shape errors against the exact rotation, ‖RᵀR − I‖ and det R. */
import type { MatrixMethodId, MethodId } from './settings'

/** What the readouts show, relative to r (dimensionless). */
export interface Measurement {
  frame: number
  /** (|C| − |C₀|)/r for the moon's centre C: negative when the orbit shrinks. */
  radius: Record<MethodId, number>
  /** max over the mesh of |P − P_exact|/r, P_exact the exact rotation of the (rounded) initial point. */
  shape: Record<MethodId, number>
  /** ‖RᵀR − I‖_F of the matrix carried from frame to frame. */
  orthonormality: Record<MatrixMethodId, number>
  determinant: Record<MatrixMethodId, number>
}

/** Radius and shape error of `points` against the exact rotation by θ of `initial`, written into out[0], out[1]. */
export function errorsAgainstExact(
  points: ArrayLike<number>,
  initial: ArrayLike<number>,
  theta: number,
  r: number,
  out: Float64Array,
): void {
  const c = Math.cos(theta),
    s = Math.sin(theta)
  let worst = 0
  const n = initial.length
  for (let i = 0; i < n; i += 3) {
    const x0 = initial[i],
      y0 = initial[i + 1],
      z0 = initial[i + 2]
    const dx = points[i] - (c * x0 + s * z0),
      dy = points[i + 1] - y0,
      dz = points[i + 2] - (-s * x0 + c * z0)
    const d = dx * dx + dy * dy + dz * dz
    if (!(d <= worst)) {
      worst = d
      if (d !== d) break // NaN wins, so an overflow is never hidden
    }
  }
  const cx = points[0],
    cy = points[1],
    cz = points[2]
  const c0 = Math.hypot(initial[0], initial[1], initial[2])
  out[0] = (Math.hypot(cx, cy, cz) - c0) / r
  out[1] = Math.sqrt(worst) / r
}
