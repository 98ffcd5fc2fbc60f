/**
 * Repairing a matrix that should be a rotation (lecture, "Ortonormalizacja"): rounding breaks the orthonormality of
 * the rows and columns, and the matrix stops being a rigid transform.
 */
import { assertFinite } from './check'
import type { Mat3 } from './types'

/**
 * Two rows (columns) count as parallel, with no orthonormal repair, when what is left of the second after
 * taking out the first (the cross product, or the Gram–Schmidt residual) is at most 8ε of their lengths'
 * product. Why 8ε: for exactly parallel a and b (b = 3a, say) each component a_i·b_j − a_j·b_i of the cross
 * product is computed with two rounded products and one rounded difference, an error of at most
 * γ₂·2|a_i b_j| ≤ 2.01u·2|a||b|, so |a × b| ≤ √3 · 4.02u |a||b| ≈ 7u|a||b| = 3.5ε|a||b| of pure noise; the
 * unit vector e₁ = a/|a| adds another γ₃ ≈ 3u relative. 8ε = 16u is above that noise with a margin of two,
 * and still 10¹⁴ times below any pair of rows that is really not parallel (sin of the angle ≥ 10⁻¹²…).
 * An exact zero test (n > 0), which the noise gets past, returned rows of ±0.577 as if they were a result.
 */
export const PARALLEL_TOLERANCE = 8 * Number.EPSILON

/** Options of {@link orthonormalize}. */
export interface OrthonormalizeOptions {
  /** Work on the rows (default, as on the slide) or the columns. The two usually give different results. */
  by?: 'rows' | 'columns'
  /**
   * - `'lecture'` (default): r1 := normalize(r1); r3 := normalize(r1 × r2); r2 := normalize(r3 × r1). Right-handed.
   * - `'slide-literal'`: the slide's step 3 as printed, r2 := normalize(r1 × r3) = −r2: det = −1 (the erratum; for
   *   showing it only).
   * - `'gram-schmidt'`: r1 := normalize(r1); r2 := normalize(r2 − (r2·r1) r1); r3 := normalize(r3 − (r3·r1) r1 − (r3·r2) r2)
   *   (modified Gram–Schmidt). Keeps the sign of det; suits a non-uniform scale applied before the rotation
   *   (by: 'columns' for M = R·S).
   */
  method?: 'lecture' | 'slide-literal' | 'gram-schmidt'
  /**
   * The length the rows (columns) get: `'unit'` (default) 1; `'first'` the input's first row (column) length;
   * `'mean'` the mean of the input's three row (column) lengths. The last two keep a uniform scale (lecture).
   */
  scale?: 'unit' | 'first' | 'mean'
}

/**
 * Orthonormalizes m (row-major). The lecture's recipe on rows:
 * 1. first row := normalize(first row);
 * 2. third row := normalize(row1 × row2);
 * 3. second row := normalize(row3 × row1).
 * Erratum: the slide's step 3 says "row1 × row3"; but row1 × row3 = −row2 for a right-handed orthonormal frame,
 * which flips the second row and gives det = −1 (a reflection). row3 × row1 = +row2 keeps det = +1.
 * On columns the same steps give a different matrix in general. RangeError for NaN/±Infinity, too-short input,
 * a zero row (column) or two parallel rows (columns): they have no orthonormal repair.
 */
export function orthonormalize(m: ArrayLike<number>, options: OrthonormalizeOptions = {}): Mat3 {
  const fn = 'orthonormalize'
  assertFinite(m, 9, fn, 'm')
  const by = options.by ?? 'rows'
  const method = options.method ?? 'lecture'
  const scale = options.scale ?? 'unit'
  if (by !== 'rows' && by !== 'columns')
    throw new RangeError(`${fn}: by must be 'rows' or 'columns', not '${String(by)}'`)
  if (method !== 'lecture' && method !== 'slide-literal' && method !== 'gram-schmidt') {
    throw new RangeError(
      `${fn}: method must be 'lecture', 'slide-literal' or 'gram-schmidt', not '${String(method)}'`,
    )
  }
  if (scale !== 'unit' && scale !== 'first' && scale !== 'mean') {
    throw new RangeError(`${fn}: scale must be 'unit', 'first' or 'mean', not '${String(scale)}'`)
  }
  // The three vectors to repair: rows, or columns.
  const v =
    by === 'rows'
      ? [0, 1, 2].map((r) => [m[3 * r], m[3 * r + 1], m[3 * r + 2]])
      : [0, 1, 2].map((c) => [m[c], m[3 + c], m[6 + c]])
  const lengths = v.map((u) => Math.hypot(u[0], u[1], u[2]))
  /** u / |u|; `reference` is the size u would have if the vectors were not parallel (their lengths' product). */
  const unit = (u: number[], what: string, reference = 0): number[] => {
    const n = Math.hypot(u[0], u[1], u[2])
    if (!(n > PARALLEL_TOLERANCE * reference) || !(n > 0))
      throw new RangeError(`${fn}: ${what} is zero (or the ${by} are parallel); nothing to orthonormalize`)
    return [u[0] / n, u[1] / n, u[2] / n]
  }
  const cross = (a: number[], b: number[]): number[] => [
    a[1] * b[2] - a[2] * b[1],
    a[2] * b[0] - a[0] * b[2],
    a[0] * b[1] - a[1] * b[0],
  ]
  const dot = (a: number[], b: number[]): number => a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
  const name = by === 'rows' ? 'row' : 'column'
  const e1 = unit(v[0], `${name} 1`)
  let e2: number[], e3: number[]
  if (method === 'gram-schmidt') {
    const d12 = dot(v[1], e1)
    e2 = unit(
      [v[1][0] - d12 * e1[0], v[1][1] - d12 * e1[1], v[1][2] - d12 * e1[2]],
      `${name} 2 minus its part along ${name} 1`,
      lengths[1],
    )
    let w = v[2]
    const d13 = dot(w, e1)
    w = [w[0] - d13 * e1[0], w[1] - d13 * e1[1], w[2] - d13 * e1[2]]
    const d23 = dot(w, e2)
    w = [w[0] - d23 * e2[0], w[1] - d23 * e2[1], w[2] - d23 * e2[2]]
    e3 = unit(w, `${name} 3 minus its parts along ${name}s 1 and 2`, lengths[2])
  } else {
    e3 = unit(cross(e1, v[1]), `${name} 1 × ${name} 2`, lengths[1])
    // Erratum (see above): row3 × row1, not the slide's row1 × row3.
    e2 = unit(method === 'lecture' ? cross(e3, e1) : cross(e1, e3), `${name} 3 × ${name} 1`)
  }
  const len =
    scale === 'unit' ? 1 : scale === 'first' ? lengths[0] : (lengths[0] + lengths[1] + lengths[2]) / 3
  const out = [e1, e2, e3].map((u) => u.map((x) => len * x))
  return by === 'rows'
    ? [...out[0], ...out[1], ...out[2]]
    : [out[0][0], out[1][0], out[2][0], out[0][1], out[1][1], out[2][1], out[0][2], out[1][2], out[2][2]]
}
