/**
 * The moon simulation's settings: the precision, the step, the repair, and the four methods' names.
 * (a), (b), (c) run at the chosen precision; (d) is (b) written the way WebGL code usually is (gl-matrix, float32).
 */

export type PrecisionKind = 'float64' | 'float32' | 'bits'
export type MethodId = 'a' | 'b' | 'c' | 'd'
export const METHODS: readonly MethodId[] = ['a', 'b', 'c', 'd']
/** The methods that carry a matrix from frame to frame (and so have ‖RᵀR − I‖ and det R to show). */
export const MATRIX_METHODS = ['b', 'd'] as const
export type MatrixMethodId = (typeof MATRIX_METHODS)[number]
export type RepairBy = 'rows' | 'columns'

export interface SimulationSettings {
  precision: PrecisionKind
  /** Explicit mantissa bits when precision = 'bits' (4…52; float32 has 23, float64 52). */
  bits: number
  /** The rotation per frame, in degrees (the lecture: 5). */
  stepDegrees: number
  /** Repair every N frames (0 = never): orthonormalize R in (b) and (d), re-project (a)'s points. */
  repairEvery: number
  repairBy: RepairBy
}
