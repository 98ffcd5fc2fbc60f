/** The repair of a drifting rotation matrix (orthonormalization) and the measures of its drift. */
import { mat3 } from '../../math'
import type { RepairBy } from './settings'

const _ortho = new Float64Array(9)

/**
 * The lecture's repair of a rigid transform, in place and allocation-free, in float64 (then stored at the working
 * precision by the caller): row1 := n(row1); row3 := n(row1 × row2); row2 := n(row3 × row1) — row3 × row1, not the
 * slide's row1 × row3, which gives −row2 and det −1 (DIGEST §2, erratum). On columns: the same on Mᵀ.
 * Returns false (m unchanged) when m has a NaN, ±Infinity, a zero or parallel row: there is nothing to repair.
 * TODO: use math core once it has an allocation-free orthonormalizeInto (checked against `orthonormalize` in tests).
 */
export function orthonormalizeInPlace(m: Float64Array, by: RepairBy): boolean {
  const a = _ortho
  if (by === 'rows') a.set(m)
  else for (let i = 0; i < 3; i++) for (let j = 0; j < 3; j++) a[3 * i + j] = m[3 * j + i]
  // e1 = n(row1)
  let n1 = Math.hypot(a[0], a[1], a[2])
  if (!(n1 > 0) || !Number.isFinite(n1)) return false
  const e1x = a[0] / n1,
    e1y = a[1] / n1,
    e1z = a[2] / n1
  // e3 = n(e1 × row2)
  let cx = e1y * a[5] - e1z * a[4],
    cy = e1z * a[3] - e1x * a[5],
    cz = e1x * a[4] - e1y * a[3]
  const n3 = Math.hypot(cx, cy, cz)
  if (!(n3 > 0) || !Number.isFinite(n3)) return false
  const e3x = cx / n3,
    e3y = cy / n3,
    e3z = cz / n3
  // e2 = n(e3 × e1)
  cx = e3y * e1z - e3z * e1y
  cy = e3z * e1x - e3x * e1z
  cz = e3x * e1y - e3y * e1x
  n1 = Math.hypot(cx, cy, cz)
  const e2x = cx / n1,
    e2y = cy / n1,
    e2z = cz / n1
  a[0] = e1x
  a[1] = e1y
  a[2] = e1z
  a[3] = e2x
  a[4] = e2y
  a[5] = e2z
  a[6] = e3x
  a[7] = e3y
  a[8] = e3z
  if (by === 'rows') m.set(a)
  else for (let i = 0; i < 3; i++) for (let j = 0; j < 3; j++) m[3 * i + j] = a[3 * j + i]
  return true
}

/** ‖MᵀM − I‖_F, NaN when M is not finite (mat3.orthonormalityError would throw; a readout must not). */
export function orthonormalityError(m: ArrayLike<number>): number {
  for (let i = 0; i < 9; i++) if (!Number.isFinite(m[i])) return NaN
  return mat3.orthonormalityError(m)
}

export function determinant(m: ArrayLike<number>): number {
  for (let i = 0; i < 9; i++) if (!Number.isFinite(m[i])) return NaN
  return mat3.determinant(m)
}
