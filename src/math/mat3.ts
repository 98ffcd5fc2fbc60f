/**
 * 3×3 matrices: 9 numbers, row-major (`m[3 * row + col]`), acting on column vectors: p' = M p.
 * (three.js and gl-matrix store column-major: their `elements[3 * col + row]`.)
 *
 * Value-returning functions check their input (RangeError for NaN, ±Infinity or too-short arrays) and
 * return a new `number[]`. The `…Into` variants are for hot loops: allocation-free, safe when `out`
 * is one of the inputs, unchecked (NaN/±Infinity in the input propagate to `out`).
 */
import { assertFinite, assertFiniteNumber } from './check'
import type { Mat3, Vec3, Writable } from './types'

/** The identity matrix I. */
export function identity(): Mat3 {
  return [1, 0, 0, 0, 1, 0, 0, 0, 1]
}

/** The matrix with rows r0, r1, r2. */
export function fromRows(r0: ArrayLike<number>, r1: ArrayLike<number>, r2: ArrayLike<number>): Mat3 {
  assertFinite(r0, 3, 'mat3.fromRows', 'r0')
  assertFinite(r1, 3, 'mat3.fromRows', 'r1')
  assertFinite(r2, 3, 'mat3.fromRows', 'r2')
  return [r0[0], r0[1], r0[2], r1[0], r1[1], r1[2], r2[0], r2[1], r2[2]]
}

/** The matrix with columns c0, c1, c2. */
export function fromColumns(c0: ArrayLike<number>, c1: ArrayLike<number>, c2: ArrayLike<number>): Mat3 {
  assertFinite(c0, 3, 'mat3.fromColumns', 'c0')
  assertFinite(c1, 3, 'mat3.fromColumns', 'c1')
  assertFinite(c2, 3, 'mat3.fromColumns', 'c2')
  return [c0[0], c1[0], c2[0], c0[1], c1[1], c2[1], c0[2], c1[2], c2[2]]
}

/** Row i (0, 1 or 2) of m, as a new Vec3. */
export function row(m: ArrayLike<number>, i: number): Vec3 {
  assertFinite(m, 9, 'mat3.row', 'm')
  if (i !== 0 && i !== 1 && i !== 2) throw new RangeError(`mat3.row: row index ${i} is not 0, 1 or 2`)
  return [m[3 * i], m[3 * i + 1], m[3 * i + 2]]
}

/** Column j (0, 1 or 2) of m, as a new Vec3. */
export function column(m: ArrayLike<number>, j: number): Vec3 {
  assertFinite(m, 9, 'mat3.column', 'm')
  if (j !== 0 && j !== 1 && j !== 2) throw new RangeError(`mat3.column: column index ${j} is not 0, 1 or 2`)
  return [m[j], m[3 + j], m[6 + j]]
}

/** A copy of m as a plain array (checked). */
export function clone(m: ArrayLike<number>): Mat3 {
  assertFinite(m, 9, 'mat3.clone', 'm')
  return Array.from({ length: 9 }, (_, i) => m[i])
}

/** The product a·b (apply b first, then a). 27 multiplications (lecture: compare with 16 for quaternions). */
export function multiply(a: ArrayLike<number>, b: ArrayLike<number>): Mat3 {
  assertFinite(a, 9, 'mat3.multiply', 'a')
  assertFinite(b, 9, 'mat3.multiply', 'b')
  return multiplyInto(new Array<number>(9), a, b)
}

/** Copies of the factors, so that `out` may be one of them (module scratch: allocation-free). */
const _a = new Float64Array(9)
const _b = new Float64Array(9)

/**
 * out = a·b, allocation-free; `out` may be `a` or `b`. Unchecked (NaN/±Infinity propagate). Entry (row, col) is
 * row `row` of a times column `col` of b, summed left to right: (a_r0·b_0c + a_r1·b_1c) + a_r2·b_2c.
 */
export function multiplyInto<T extends Writable>(out: T, a: ArrayLike<number>, b: ArrayLike<number>): T {
  for (let i = 0; i < 9; i++) {
    _a[i] = a[i]
    _b[i] = b[i]
  }
  for (let row = 0; row < 9; row += 3)
    for (let col = 0; col < 3; col++)
      out[row + col] = _a[row] * _b[col] + _a[row + 1] * _b[col + 3] + _a[row + 2] * _b[col + 6]
  return out
}

/** λ m. */
export function multiplyScalar(m: ArrayLike<number>, lambda: number): Mat3 {
  assertFinite(m, 9, 'mat3.multiplyScalar', 'm')
  assertFiniteNumber(lambda, 'mat3.multiplyScalar', 'lambda')
  return Array.from({ length: 9 }, (_, i) => lambda * m[i])
}

/** The transpose mᵀ (for a rotation matrix, its inverse). */
export function transpose(m: ArrayLike<number>): Mat3 {
  assertFinite(m, 9, 'mat3.transpose', 'm')
  return transposeInto(new Array<number>(9), m)
}

/** out = mᵀ, allocation-free; `out` may be `m`. Unchecked. */
export function transposeInto<T extends Writable>(out: T, m: ArrayLike<number>): T {
  const m01 = m[1],
    m02 = m[2],
    m12 = m[5]
  out[0] = m[0]
  out[1] = m[3]
  out[2] = m[6]
  out[3] = m01
  out[4] = m[4]
  out[5] = m[7]
  out[6] = m02
  out[7] = m12
  out[8] = m[8]
  return out
}

/** det m (rule of Sarrus / cofactor expansion along the first row). +1 for a rotation, −1 for a reflection. */
export function determinant(m: ArrayLike<number>): number {
  assertFinite(m, 9, 'mat3.determinant', 'm')
  return (
    m[0] * (m[4] * m[8] - m[5] * m[7]) -
    m[1] * (m[3] * m[8] - m[5] * m[6]) +
    m[2] * (m[3] * m[7] - m[4] * m[6])
  )
}

/** The matrix times a column vector: M v. */
export function apply(m: ArrayLike<number>, v: ArrayLike<number>): Vec3 {
  assertFinite(m, 9, 'mat3.apply', 'm')
  assertFinite(v, 3, 'mat3.apply', 'v')
  return applyInto([0, 0, 0], m, v)
}

/** out = M v, allocation-free; `out` may be `v`. Unchecked. */
export function applyInto<T extends Writable>(out: T, m: ArrayLike<number>, v: ArrayLike<number>): T {
  return applyByStepsInto(out, m, v, 3, 1)
}

/** out = Mᵀ v (for a rotation, the inverse rotation), allocation-free; `out` may be `v`. Unchecked. */
export function applyTransposeInto<T extends Writable>(
  out: T,
  m: ArrayLike<number>,
  v: ArrayLike<number>,
): T {
  return applyByStepsInto(out, m, v, 1, 3)
}

/**
 * out[r] = m[r·rowStep]·x + m[r·rowStep + columnStep]·y + m[r·rowStep + 2·columnStep]·z, summed left to right:
 * M v with steps (3, 1) (m read by rows), Mᵀ v with (1, 3) (m read by columns). `out` may be `v`.
 */
function applyByStepsInto<T extends Writable>(
  out: T,
  m: ArrayLike<number>,
  v: ArrayLike<number>,
  rowStep: number,
  columnStep: number,
): T {
  const x = v[0],
    y = v[1],
    z = v[2]
  // Written out (no loop over r): this is the per-frame path of applyInto and applyTransposeInto.
  const c1 = columnStep,
    c2 = 2 * columnStep
  const r1 = rowStep,
    r2 = 2 * rowStep
  out[0] = m[0] * x + m[c1] * y + m[c2] * z
  out[1] = m[r1] * x + m[r1 + c1] * y + m[r1 + c2] * z
  out[2] = m[r2] * x + m[r2 + c1] * y + m[r2 + c2] * z
  return out
}

/**
 * The orthonormality error ‖MᵀM − I‖_F (Frobenius norm): 0 for a rotation or reflection, and the
 * measure of drift in the lecture's "Akumulacja błędów zaokrągleń" (incremental rotation).
 */
export function orthonormalityError(m: ArrayLike<number>): number {
  assertFinite(m, 9, 'mat3.orthonormalityError', 'm')
  let sum = 0
  for (let i = 0; i < 3; i++) {
    for (let j = 0; j < 3; j++) {
      // (MᵀM)_ij = column i · column j
      const g = m[i] * m[j] + m[3 + i] * m[3 + j] + m[6 + i] * m[6 + j] - (i === j ? 1 : 0)
      sum += g * g
    }
  }
  return Math.sqrt(sum)
}

/**
 * Rx(θ), rotation by θ about the x axis (right-handed: y turns toward z):
 * [1 0 0; 0 cos −sin; 0 sin cos] (lecture, elementary rotations).
 */
export function rotationX(theta: number): Mat3 {
  assertFiniteNumber(theta, 'mat3.rotationX', 'theta')
  return rotationAboutAxisIndexInto(new Array<number>(9), 0, theta)
}

/** Ry(θ), rotation by θ about the y axis (z turns toward x): [cos 0 sin; 0 1 0; −sin 0 cos]. */
export function rotationY(theta: number): Mat3 {
  assertFiniteNumber(theta, 'mat3.rotationY', 'theta')
  return rotationAboutAxisIndexInto(new Array<number>(9), 1, theta)
}

/** Rz(θ), rotation by θ about the z axis (x turns toward y): [cos −sin 0; sin cos 0; 0 0 1]. */
export function rotationZ(theta: number): Mat3 {
  assertFiniteNumber(theta, 'mat3.rotationZ', 'theta')
  return rotationAboutAxisIndexInto(new Array<number>(9), 2, theta)
}

/** out = Rx(θ), allocation-free. Unchecked (a non-finite θ gives NaN entries). */
export function rotationXInto<T extends Writable>(out: T, theta: number): T {
  return rotationAboutAxisIndexInto(out, 0, theta)
}
/** out = Ry(θ), allocation-free. Unchecked (a non-finite θ gives NaN entries). */
export function rotationYInto<T extends Writable>(out: T, theta: number): T {
  return rotationAboutAxisIndexInto(out, 1, theta)
}
/** out = Rz(θ), allocation-free. Unchecked (a non-finite θ gives NaN entries). */
export function rotationZInto<T extends Writable>(out: T, theta: number): T {
  return rotationAboutAxisIndexInto(out, 2, theta)
}

/**
 * out = the elementary rotation by θ about axis `k` (0 = x, 1 = y, 2 = z). With u = k+1, w = k+2 (mod 3):
 * R[u][u] = R[w][w] = cos θ, R[w][u] = sin θ, R[u][w] = −sin θ, R[k][k] = 1.
 * @internal used by angles.ts
 */
export function rotationAboutAxisIndexInto<T extends Writable>(out: T, k: number, theta: number): T {
  const c = Math.cos(theta),
    s = Math.sin(theta)
  const u = (k + 1) % 3,
    w = (k + 2) % 3
  for (let i = 0; i < 9; i++) out[i] = 0
  out[4 * k] = 1
  out[4 * u] = c
  out[4 * w] = c
  out[3 * w + u] = s
  out[3 * u + w] = -s
  return out
}

/**
 * R_B(θ), Rodrigues' formula (`rotationAxis`, checked; `rotationUnitAxisInto`, allocation-free): in ./rodrigues.ts,
 * which axisAngle.ts imports without the rest of this module.
 */
export { rotationAxis, rotationUnitAxisInto } from './rodrigues'
