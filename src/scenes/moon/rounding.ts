/**
 * Rounding at the working precision: none (float64), Math.fround (float32) or an emulated k-bit mantissa
 * (precision.roundToBits), after every multiplication and addition, as a machine without fused multiply-add would.
 */
import { precision } from '../../math'
import { pointsInFastRange, transformBits, transformFloat32, transformFloat64 } from './kernels'
import type { PrecisionKind } from './settings'

/** How a loop rounds: 0 not at all (float64), 1 Math.fround (float32), 2 k bits by Veltkamp splitting. */
type RoundingMode = 0 | 1 | 2

export { pointsInFastRange }

export interface Rounding {
  readonly mode: RoundingMode
  readonly bits: number
  /** Veltkamp's splitting constant 2^(52 − bits) + 1 (mode 2). */
  readonly splitter: number
  /** The same rounding as a function (for the code that is not hot). */
  readonly round: (x: number) => number
  /** The relative rounding unit u = 2^−(bits+1): half the gap between 1 and the next number. */
  readonly unit: number
}

export function rounding(kind: PrecisionKind, bits: number): Rounding {
  if (kind === 'float64' || (kind === 'bits' && bits === precision.FLOAT64_BITS)) {
    return { mode: 0, bits: 52, splitter: 1, round: (x) => x, unit: 2 ** -53 }
  }
  if (kind === 'float32') return { mode: 1, bits: 23, splitter: 1, round: Math.fround, unit: 2 ** -24 }
  const round = precision.makeRounder(bits) // RangeError for bits outside 4…52
  return { mode: 2, bits, splitter: 2 ** (52 - bits) + 1, round, unit: 2 ** -(bits + 1) }
}

/**
 * out[i] = M·P[i] for every point (row-major M), rounding after every multiplication and addition:
 * ((m0·x + m1·y) + m2·z), each step rounded, as precision.applyMat3Into (the tests check it bit for bit).
 * Allocation-free; out may be points. The point loop is the kernel of (a) applied once to every point.
 * `pointsChecked`: pointsInFastRange(points) is known to hold (points that never change, checked once), which
 * spares the k-bit loop its test a point.
 */
export function transformPointsInto(
  out: Float64Array,
  m: ArrayLike<number>,
  points: Float64Array,
  r: Rounding,
  pointsChecked = false,
): Float64Array {
  const matrix = _matrix
  for (let i = 0; i < 9; i++) matrix[i] = m[i]
  if (r.mode === 0) transformFloat64(out, matrix, points)
  else if (r.mode === 1) transformFloat32(out, matrix, points)
  else transformBits(out, matrix, points, r.splitter, r.round, pointsChecked)
  return out
}

const _matrix = new Float64Array(9)
