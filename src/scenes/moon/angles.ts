/** The angle of each frame and the exact reference rotation, as a machine of the working precision holds it. */
import { DEG, mat3 } from '../../math'
import type { Rounding } from './rounding'

/**
 * The exact angle of frame n in radians, reduced to [0, 2π): (n·step mod 360)·π/180. For an integer step, n·step is
 * exact in float64 up to 2^53, so frame 10⁷ is as exact as frame 1.
 */
export function frameAngle(frame: number, stepDegrees: number): number {
  return ((frame * stepDegrees) % 360) * DEG
}

/** out = Ry(θ) row-major, rounded entry by entry (the matrix a machine of that precision would hold). */
export function rotationYRounded(out: Float64Array, theta: number, r: Rounding): Float64Array {
  mat3.rotationYInto(out, theta)
  for (let i = 0; i < 9; i++) out[i] = r.round(out[i])
  return out
}
