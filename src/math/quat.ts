/**
 * Quaternions `[s, x, y, z]` = s + xi + yj + zk, the lecture's q = [s, v] (Hamilton 1843: i² = j² = k² = ijk = −1,
 * ij = k). Not three.js's or gl-matrix's `[x, y, z, w]`.
 *
 * A unit quaternion q = [cos θ/2, sin θ/2 · v̂] rotates a point p by θ about v̂ as q p q⁻¹ (lecture, "Kwaterniony").
 * q and −q are the same rotation.
 *
 * Errors: value-returning functions check their input and throw a RangeError for NaN, ±Infinity, too-short
 * arrays and, where an inverse or a direction is needed, the zero quaternion. The `…Into` variants (hot loops)
 * are allocation-free and safe when `out` is one of the inputs. Where they divide by |q|² they check it, so a zero or
 * non-finite quaternion is a RangeError there too; otherwise they do not check, and NaN/±Infinity propagate to `out`.
 */
import { assertFinite, assertFiniteNumber, tinyRescale, unitRotationAxis } from './check'
import type { Mat3, Quat, Vec3, Writable } from './types'

/**
 * |q|² must be a positive normal float64 to divide by it: |q| between ~1e-154 and ~1e154.
 * Returns |q|² or throws a RangeError naming the problem.
 */
/**
 * Below this |b̂ − (â·b̂)â| (= sin θ), slerp treats its inputs as parallel. Rounding leaves a few ulps (2.2e-16 each)
 * of noise in that difference, so its direction means nothing below ~16 ulps = 2^-48 ≈ 3.6e-15.
 */
export const SLERP_PARALLEL_EPSILON = 2 ** -48

/**
 * slerp treats |q|² within this of 1 as unit and does not renormalize: 4 ulps of 1 (8.9e-16) is what normalizing in
 * float64 leaves (a normalized quaternion has |q|² = 1 ± ~3 ulps), so renormalizing would change nothing that matters.
 */
export const UNIT_TOLERANCE = 4 * Number.EPSILON

/**
 * The smallest |q|² the functions that divide by it accept: the smallest normal float64, 2⁻¹⁰²². Below it |q|² is
 * subnormal: it has fewer than 53 significant bits (3e-160² = 9e-320 keeps 4), and 1/|q|² overflows to Infinity
 * (toMat3Into([3e-160, 0, 0, 0]) was NaN). From it up, each square that underflows adds at most 2⁻¹⁰⁷⁵ to |q|²,
 * under half an ulp of |q|² per component, so the division keeps its error bound.
 */
export const MIN_NORM_SQUARED = 2 ** -1022

/** Whether |q|² = n is in the range the dividing functions take: [2⁻¹⁰²², Infinity). False for NaN. */
function inRange(n: number): boolean {
  return n >= MIN_NORM_SQUARED && n < Infinity
}

function normSquaredOrThrow(q: ArrayLike<number>, fn: string): number {
  const n = q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]
  if (inRange(n)) return n
  if (n === 0 && q[0] === 0 && q[1] === 0 && q[2] === 0 && q[3] === 0) {
    throw new RangeError(`${fn}: the zero quaternion [0, 0, 0, 0] has no inverse and no direction`)
  }
  if (Number.isNaN(n) || n === Infinity) {
    if ([q[0], q[1], q[2], q[3]].every(Number.isFinite)) {
      throw new RangeError(`${fn}: |q|² overflows float64 (components must be below ~1e154)`)
    }
    throw new RangeError(`${fn}: the quaternion contains NaN or Infinity`)
  }
  throw new RangeError(`${fn}: |q|² underflows float64 (components must be above ~1e-154)`)
}

/** The identity rotation [1, 0, 0, 0]. */
export function identity(): Quat {
  return [1, 0, 0, 0]
}

/**
 * The Hamilton product a·b: [sa, a][sb, b] = [sa·sb − a·b, sa·b + sb·a + a × b] (lecture, "Kwaterniony").
 * Not commutative: for qa = [2, −2, 3, −4], qb = [1, −2, 5, −6], qa·qb = [−41, −4, 9, −20] and qb·qa = [−41, −8, 17, −12].
 * As a rotation, a·b applies b first, then a.
 */
export function multiply(a: ArrayLike<number>, b: ArrayLike<number>): Quat {
  assertFinite(a, 4, 'quat.multiply', 'a')
  assertFinite(b, 4, 'quat.multiply', 'b')
  return multiplyInto([0, 0, 0, 0], a, b)
}

/** out = a·b (see {@link multiply}), 16 multiplications, allocation-free; `out` may be `a` or `b`. Unchecked. */
export function multiplyInto<T extends Writable>(out: T, a: ArrayLike<number>, b: ArrayLike<number>): T {
  const as = a[0],
    ax = a[1],
    ay = a[2],
    az = a[3]
  const bs = b[0],
    bx = b[1],
    by = b[2],
    bz = b[3]
  out[0] = as * bs - ax * bx - ay * by - az * bz
  out[1] = as * bx + ax * bs + ay * bz - az * by
  out[2] = as * by - ax * bz + ay * bs + az * bx
  out[3] = as * bz + ax * by - ay * bx + az * bs
  return out
}

/**
 * Composition: q1 first, then q2, is q2·q1, since q2(q1 p q1⁻¹)q2⁻¹ = (q2 q1) p (q2 q1)⁻¹
 * (lecture: compose as quaternions, 16 multiplications, and convert once).
 */
export function compose(q1: ArrayLike<number>, q2: ArrayLike<number>): Quat {
  assertFinite(q1, 4, 'quat.compose', 'q1')
  assertFinite(q2, 4, 'quat.compose', 'q2')
  return multiplyInto([0, 0, 0, 0], q2, q1)
}

/** out = q2·q1 (q1 first, then q2), allocation-free; `out` may be an input. Unchecked. */
export function composeInto<T extends Writable>(out: T, q1: ArrayLike<number>, q2: ArrayLike<number>): T {
  return multiplyInto(out, q2, q1)
}

/**
 * The lecture's 4×4 matrix of left multiplication by a, row-major (16 numbers): productMatrix(a) · b = a·b
 * with b as the column [sb, xb, yb, zb].
 * ```
 * [ sa  -xa  -ya  -za ]
 * [ xa   sa  -za   ya ]
 * [ ya   za   sa  -xa ]
 * [ za  -ya   xa   sa ]
 * ```
 */
export function productMatrix(a: ArrayLike<number>): number[] {
  assertFinite(a, 4, 'quat.productMatrix', 'a')
  const [s, x, y, z] = [a[0], a[1], a[2], a[3]]
  return [s, -x, -y, -z, x, s, -z, y, y, z, s, -x, z, -y, x, s]
}

/** The sum [sa + sb, a + b]. */
export function add(a: ArrayLike<number>, b: ArrayLike<number>): Quat {
  assertFinite(a, 4, 'quat.add', 'a')
  assertFinite(b, 4, 'quat.add', 'b')
  return [a[0] + b[0], a[1] + b[1], a[2] + b[2], a[3] + b[3]]
}

/** The difference [sa − sb, a − b]. */
export function sub(a: ArrayLike<number>, b: ArrayLike<number>): Quat {
  assertFinite(a, 4, 'quat.sub', 'a')
  assertFinite(b, 4, 'quat.sub', 'b')
  return [a[0] - b[0], a[1] - b[1], a[2] - b[2], a[3] - b[3]]
}

/** The scalar multiple λ[s, v] = [λs, λv]. */
export function scale(q: ArrayLike<number>, lambda: number): Quat {
  assertFinite(q, 4, 'quat.scale', 'q')
  assertFiniteNumber(lambda, 'quat.scale', 'lambda')
  return [lambda * q[0], lambda * q[1], lambda * q[2], lambda * q[3]]
}

/** −q: the same rotation as q (the other sign). */
export function negate(q: ArrayLike<number>): Quat {
  assertFinite(q, 4, 'quat.negate', 'q')
  return [-q[0], -q[1], -q[2], -q[3]]
}

/** The 4-D dot product sa·sb + a·b (for unit quaternions, cos of half the angle between them, up to sign). */
export function dot(a: ArrayLike<number>, b: ArrayLike<number>): number {
  assertFinite(a, 4, 'quat.dot', 'a')
  assertFinite(b, 4, 'quat.dot', 'b')
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3]
}

/** The conjugate q* = [s, −v] (lecture). For a unit quaternion, the inverse rotation. */
export function conjugate(q: ArrayLike<number>): Quat {
  assertFinite(q, 4, 'quat.conjugate', 'q')
  return [q[0], -q[1], -q[2], -q[3]]
}

/** The norm |q| = √(s² + ‖v‖²) (lecture); qq* = |q|². Uses Math.hypot, so it neither overflows nor underflows. */
export function norm(q: ArrayLike<number>): number {
  assertFinite(q, 4, 'quat.norm', 'q')
  return Math.hypot(q[0], q[1], q[2], q[3])
}

/** q/|q| (lecture: q' = q/|q|). RangeError for the zero quaternion, NaN and ±Infinity. */
export function normalize(q: ArrayLike<number>): Quat {
  assertFinite(q, 4, 'quat.normalize', 'q')
  const k = tinyRescale(Math.max(Math.abs(q[0]), Math.abs(q[1]), Math.abs(q[2]), Math.abs(q[3])))
  const n = Math.hypot(q[0] * k, q[1] * k, q[2] * k, q[3] * k)
  if (n === 0) throw new RangeError('quat.normalize: the zero quaternion [0, 0, 0, 0] has no direction')
  return [(q[0] * k) / n, (q[1] * k) / n, (q[2] * k) / n, (q[3] * k) / n]
}

/** out = q/|q|, allocation-free; `out` may be `q`. RangeError for zero, NaN/±Infinity and |q| outside ~1e-154…1e154. */
export function normalizeInto<T extends Writable>(out: T, q: ArrayLike<number>): T {
  const n = Math.sqrt(normSquaredOrThrow(q, 'quat.normalizeInto'))
  out[0] = q[0] / n
  out[1] = q[1] / n
  out[2] = q[2] / n
  out[3] = q[3] / n
  return out
}

/** The inverse q⁻¹ = q* / |q|² (lecture); (qa qb)⁻¹ = qb⁻¹ qa⁻¹. RangeError for the zero quaternion (it has none). */
export function inverse(q: ArrayLike<number>): Quat {
  assertFinite(q, 4, 'quat.inverse', 'q')
  const n = normSquaredOrThrow(q, 'quat.inverse')
  return [q[0] / n, -q[1] / n, -q[2] / n, -q[3] / n]
}

/**
 * The rotation by θ about `axis`: [cos θ/2, sin θ/2 · â] (lecture). The axis is normalized here.
 * RangeError for the zero axis, NaN and ±Infinity.
 */
export function fromAxisAngle(axis: ArrayLike<number>, theta: number): Quat {
  const [x, y, z] = unitRotationAxis(axis, theta, 'quat.fromAxisAngle')
  const s = Math.sin(theta / 2)
  return [Math.cos(theta / 2), s * x, s * y, s * z]
}

/** out = {@link fromAxisAngle}(axis, θ), allocation-free. RangeError for the zero axis; NaN/±Infinity give NaN entries. */
export function fromAxisAngleInto<T extends Writable>(out: T, axis: ArrayLike<number>, theta: number): T {
  const x = axis[0],
    y = axis[1],
    z = axis[2]
  const n = Math.sqrt(x * x + y * y + z * z)
  if (n === 0) throw new RangeError('quat.fromAxisAngleInto: the zero vector is not a rotation axis')
  const s = Math.sin(theta / 2) / n
  out[0] = Math.cos(theta / 2)
  out[1] = s * x
  out[2] = s * y
  out[3] = s * z
  return out
}

/**
 * Rotates the point p by q: the vector part of q p q⁻¹ with p = [0, p] (lecture). Works for any non-zero q
 * (it rotates by q/|q|): p' = p + (2/|q|²)(s (v × p) + v × (v × p)), the expanded product (9 + 12 multiplications
 * rather than two quaternion products). RangeError for the zero quaternion, NaN and ±Infinity.
 */
export function rotate(q: ArrayLike<number>, p: ArrayLike<number>): Vec3 {
  assertFinite(q, 4, 'quat.rotate', 'q')
  assertFinite(p, 3, 'quat.rotate', 'p')
  return rotateInto([0, 0, 0], q, p)
}

/**
 * out = q p q⁻¹ (see {@link rotate}), allocation-free; `out` may be `p`. RangeError for a zero or non-finite q (the
 * |q|² check costs nothing); a non-finite p gives NaN/±Infinity entries.
 */
export function rotateInto<T extends Writable>(out: T, q: ArrayLike<number>, p: ArrayLike<number>): T {
  return rotateSigned(out, q, p, 1, 'quat.rotateInto')
}

/**
 * q⁻¹ p q: rotates p by −θ, the inverse rotation (lecture: "q⁻¹ p q rotates by −θ").
 * RangeError for the zero quaternion, NaN and ±Infinity.
 */
export function rotateInverse(q: ArrayLike<number>, p: ArrayLike<number>): Vec3 {
  assertFinite(q, 4, 'quat.rotateInverse', 'q')
  assertFinite(p, 3, 'quat.rotateInverse', 'p')
  return rotateSigned([0, 0, 0], q, p, -1, 'quat.rotateInverse')
}

/** out = q⁻¹ p q, allocation-free; `out` may be `p`. RangeError for a zero or non-finite q; a non-finite p propagates. */
export function rotateInverseInto<T extends Writable>(out: T, q: ArrayLike<number>, p: ArrayLike<number>): T {
  return rotateSigned(out, q, p, -1, 'quat.rotateInverseInto')
}

function rotateSigned<T extends Writable>(
  out: T,
  q: ArrayLike<number>,
  p: ArrayLike<number>,
  sign: 1 | -1,
  fn: string,
): T {
  const s = sign * q[0],
    x = q[1],
    y = q[2],
    z = q[3]
  const n = s * s + x * x + y * y + z * z
  if (!inRange(n)) normSquaredOrThrow(q, fn)
  // f = 2/|q|², always divided: skipping it for |q|² within UNIT_TOLERANCE of 1 would let 4 ulps of |q|² − 1 through
  // (about 8ε·|p|), while one division keeps the result within ~28u·|p| worst case (tests/math/accuracy.test.ts).
  const f = 2 / n
  const px = p[0],
    py = p[1],
    pz = p[2]
  // u = v × p, w = v × u
  const ux = y * pz - z * py,
    uy = z * px - x * pz,
    uz = x * py - y * px
  const wx = y * uz - z * uy,
    wy = z * ux - x * uz,
    wz = x * uy - y * ux
  out[0] = px + f * (s * ux + wx)
  out[1] = py + f * (s * uy + wy)
  out[2] = pz + f * (s * uz + wz)
  return out
}

/**
 * The rotation matrix of q/|q| (row-major), the lecture's formula for |q| = 1:
 * ```
 * [ 1-2(y²+z²)   2(xy-sz)     2(xz+sy)   ]
 * [ 2(xy+sz)     1-2(x²+z²)   2(yz-sx)   ]
 * [ 2(xz-sy)     2(yz+sx)     1-2(x²+y²) ]
 * ```
 * with every 2 replaced by 2/|q|² so any non-zero q gives a rotation. RangeError for zero, NaN and ±Infinity.
 */
export function toMat3(q: ArrayLike<number>): Mat3 {
  assertFinite(q, 4, 'quat.toMat3', 'q')
  return toMat3Into(new Array<number>(9), q)
}

/** out = toMat3(q), allocation-free. RangeError for the zero quaternion and for NaN/±Infinity (via the |q|² check). */
export function toMat3Into<T extends Writable>(out: T, q: ArrayLike<number>): T {
  const s = q[0],
    x = q[1],
    y = q[2],
    z = q[3]
  const n = s * s + x * x + y * y + z * z
  // fx = (2/|q|²)·x etc. For q unit to rounding (|q|² within UNIT_TOLERANCE of 1, the hot-loop case) 2/|q|² is 2 and
  // the division and the range check are skipped.
  let fx = x + x,
    fy = y + y,
    fz = z + z
  if (!(Math.abs(n - 1) <= UNIT_TOLERANCE)) {
    if (!inRange(n)) normSquaredOrThrow(q, 'quat.toMat3Into')
    const f = 1 / n
    fx *= f
    fy *= f
    fz *= f
  }
  const xx = x * fx,
    yy = y * fy,
    zz = z * fz
  const xy = x * fy,
    xz = x * fz,
    yz = y * fz
  const sx = s * fx,
    sy = s * fy,
    sz = s * fz
  out[0] = 1 - (yy + zz)
  out[1] = xy - sz
  out[2] = xz + sy
  out[3] = xy + sz
  out[4] = 1 - (xx + zz)
  out[5] = yz - sx
  out[6] = xz - sy
  out[7] = yz + sx
  out[8] = 1 - (xx + yy)
  return out
}

/**
 * The unit quaternion of a rotation matrix, with s ≥ 0 (at exactly 180° s is 0 and the vector part's sign is that of
 * its largest component, the first of x, y, z on a tie, unless rounding left s a hair below 0). Robust for every trace (Shepperd 1978, "Quaternion
 * from rotation matrix"; Shoemake, SIGGRAPH 1987 course notes): under the square root it takes 4s² = 1 + trace when the
 * trace is positive (then |s| > ½), otherwise the largest of 4x², 4y², 4z² (= 1 + 2m_ii − trace ≥ 1), and gets the
 * other three components from sums and differences of off-diagonal pairs, so 180° turns keep full precision. The
 * result is normalized, so a slightly non-orthonormal (drifted) input gives a unit quaternion close to its rotation.
 * RangeError for NaN/±Infinity.
 */
export function fromMat3(m: ArrayLike<number>): Quat {
  assertFinite(m, 9, 'quat.fromMat3', 'm')
  return fromMat3Into([0, 0, 0, 0], m)
}

/** out = fromMat3(m) (Shepperd 1978), allocation-free. Unchecked: NaN/±Infinity give NaN entries. */
export function fromMat3Into<T extends Writable>(out: T, m: ArrayLike<number>): T {
  const m00 = m[0],
    m11 = m[4],
    m22 = m[8]
  const trace = m00 + m11 + m22
  // Each branch computes 4c·(s, x, y, z), with c the chosen component and 4c² = the expression under Shepperd's
  // square root; one normalization then divides by |4c·q| = 4c. (One square root and one division, as in
  // the textbook form, and the result is unit even for a slightly non-orthonormal m.)
  let s: number, x: number, y: number, z: number
  // trace > 0 means 4s² = 1 + trace > 1, so |s| > ½ is large enough to divide by; otherwise the largest diagonal
  // entry names a component with 4c² ≥ 1 (Shoemake's form of Shepperd's choice, as in gl-matrix and three.js).
  if (trace > 0) {
    s = 1 + trace
    x = m[7] - m[5]
    y = m[2] - m[6]
    z = m[3] - m[1]
  } else if (m00 >= m11 && m00 >= m22) {
    x = 1 + m00 - m11 - m22
    s = m[7] - m[5]
    y = m[1] + m[3]
    z = m[2] + m[6]
  } else if (m11 >= m22) {
    y = 1 - m00 + m11 - m22
    s = m[2] - m[6]
    x = m[1] + m[3]
    z = m[5] + m[7]
  } else {
    z = 1 - m00 - m11 + m22
    s = m[3] - m[1]
    x = m[2] + m[6]
    y = m[5] + m[7]
  }
  let k = 1 / Math.sqrt(s * s + x * x + y * y + z * z)
  if (s < 0) k = -k
  out[0] = s * k
  out[1] = x * k
  out[2] = y * k
  out[3] = z * k
  return out
}

/**
 * Spherical linear interpolation (Shoemake 1985, "Animating rotation with quaternion curves") from a (t = 0)
 * to b (t = 1) at constant angular speed. Inputs need not be unit (their directions are used).
 *
 * `shortest` (default true): if a·b < 0, b is replaced by −b (the same orientation), so the path is the shorter
 * arc, at most 180° of rotation. With `shortest: false` the path may be the long way round (a scene shows this);
 * for opposite a and b (b = −a, within {@link SLERP_PARALLEL_EPSILON}) that path is not unique, and this returns
 * â · (cos πt + i sin πt) (a full turn about a's local x axis), a documented choice. Nearly equal inputs (within
 * the same epsilon) use nlerp, which differs from slerp by O(θ³).
 *
 * Accuracy: written as q(t) = cos(tθ) â + sin(tθ) ĉ with ĉ the unit part of b̂ orthogonal to â and
 * θ = atan2(|b̂ − (â·b̂)â|, â·b̂) (computed as asin or acos where each is well-conditioned), so there is no acos of a
 * number near 1 and no division by a tiny sin θ:
 * nearly equal and nearly opposite inputs keep full precision, and |q(t)| = 1 to rounding.
 * RangeError for the zero quaternion, NaN and ±Infinity.
 */
export function slerp(
  a: ArrayLike<number>,
  b: ArrayLike<number>,
  t: number,
  options: { shortest?: boolean } = {},
): Quat {
  assertInterpolationArguments(a, b, t, 'quat.slerp')
  return slerpInto([0, 0, 0, 0], a, b, t, options.shortest ?? true)
}

/** The checks of slerp and nlerp: a and b finite quaternions (4 entries), t a finite number; messages name `fn`. */
function assertInterpolationArguments(
  a: ArrayLike<number>,
  b: ArrayLike<number>,
  t: number,
  fn: string,
): void {
  assertFinite(a, 4, fn, 'a')
  assertFinite(b, 4, fn, 'b')
  assertFiniteNumber(t, fn, 't')
}

/**
 * out = slerp(a, b, t) (see {@link slerp}), allocation-free; `out` may be `a` or `b`. RangeError for a zero or
 * non-finite a or b (the |q|² checks); a non-finite t gives NaN entries.
 */
export function slerpInto<T extends Writable>(
  out: T,
  a: ArrayLike<number>,
  b: ArrayLike<number>,
  t: number,
  shortest = true,
): T {
  let as = a[0],
    ax = a[1],
    ay = a[2],
    az = a[3]
  let bs = b[0],
    bx = b[1],
    by = b[2],
    bz = b[3]
  const na2 = as * as + ax * ax + ay * ay + az * az
  const nb2 = bs * bs + bx * bx + by * by + bz * bz
  if (!inRange(na2)) normSquaredOrThrow(a, 'quat.slerp')
  if (!inRange(nb2)) normSquaredOrThrow(b, 'quat.slerp')
  // Normalize only inputs that are not unit to rounding (|q|² within UNIT_TOLERANCE of 1): hot loops pass unit
  // quaternions, and this keeps them bit-for-bit and saves two square roots.
  if (Math.abs(na2 - 1) > UNIT_TOLERANCE) {
    const k = 1 / Math.sqrt(na2)
    as *= k
    ax *= k
    ay *= k
    az *= k
  }
  if (Math.abs(nb2 - 1) > UNIT_TOLERANCE) {
    const k = 1 / Math.sqrt(nb2)
    bs *= k
    bx *= k
    by *= k
    bz *= k
  }
  let d = as * bs + ax * bx + ay * by + az * bz
  if (shortest && d < 0) {
    d = -d
    bs = -bs
    bx = -bx
    by = -by
    bz = -bz
  }
  // c = b̂ − d â: the part of b̂ orthogonal to â; |c| = sin θ.
  let cs = bs - d * as,
    cx = bx - d * ax,
    cy = by - d * ay,
    cz = bz - d * az
  if (d < 0) {
    // Only without the sign flip. Then sin(tθ) ~ 1 while |c| = sin θ may be tiny, and c·â = −d(|â|² − 1) ~ 1e-16 from
    // rounding would tilt ĉ by 1e-16/|c|: remove that part once more (Gram–Schmidt twice is enough, Kahan).
    const e = cs * as + cx * ax + cy * ay + cz * az
    cs -= e * as
    cx -= e * ax
    cy -= e * ay
    cz -= e * az
  }
  let cn = Math.sqrt(cs * cs + cx * cx + cy * cy + cz * cz)
  let theta: number
  if (cn < SLERP_PARALLEL_EPSILON) {
    if (d > 0) {
      // b̂ ≈ â (θ below ~4e-15): nlerp, whose path differs from slerp's by O(θ³).
      const ms = (1 - t) * as + t * bs,
        mx = (1 - t) * ax + t * bx,
        my = (1 - t) * ay + t * by,
        mz = (1 - t) * az + t * bz
      const k = 1 / Math.sqrt(ms * ms + mx * mx + my * my + mz * mz)
      out[0] = ms * k
      out[1] = mx * k
      out[2] = my * k
      out[3] = mz * k
      return out
    }
    // b̂ ≈ −â (only reachable with shortest = false): the great circle is not unique; choose ĉ = â·i = [−x, s, z, −y],
    // orthogonal to â, i.e. a full turn about â's local x axis.
    cs = -ax
    cx = as
    cy = az
    cz = -ay
    cn = 1
    theta = Math.PI
  } else {
    // θ = atan2(|c|, d), as asin or acos, whichever is well-conditioned here (both cheaper than atan2): asin while
    // sin θ = |c| ≤ 0.7, acos while |cos θ| = |d| ≤ 0.72 (they overlap; the boundary is at 45°).
    theta = cn <= Math.SQRT1_2 ? (d > 0 ? Math.asin(cn) : Math.PI - Math.asin(cn)) : Math.acos(d)
  }
  const wa = Math.cos(t * theta)
  const wc = Math.sin(t * theta) / cn
  out[0] = wa * as + wc * cs
  out[1] = wa * ax + wc * cx
  out[2] = wa * ay + wc * cy
  out[3] = wa * az + wc * cz
  return out
}

/**
 * Normalized linear interpolation, normalize((1 − t) â + t b̂), for comparison with slerp: the same path, but not at
 * constant speed. `shortest` (default true) flips b as slerp does. RangeError if the blend is the zero quaternion
 * (opposite inputs at t = ½ with shortest: false), for zero inputs, NaN and ±Infinity.
 */
export function nlerp(
  a: ArrayLike<number>,
  b: ArrayLike<number>,
  t: number,
  options: { shortest?: boolean } = {},
): Quat {
  assertInterpolationArguments(a, b, t, 'quat.nlerp')
  const an = normalize(a)
  let bn = normalize(b)
  if ((options.shortest ?? true) && an[0] * bn[0] + an[1] * bn[1] + an[2] * bn[2] + an[3] * bn[3] < 0) {
    bn = [-bn[0], -bn[1], -bn[2], -bn[3]]
  }
  const m = [0, 1, 2, 3].map((i) => (1 - t) * an[i] + t * bn[i])
  if (m.every((v) => v === 0)) {
    throw new RangeError('quat.nlerp: the blend of opposite quaternions is zero here; use slerp')
  }
  return normalize(m)
}

/**
 * The rotation angle in [0, π] that takes orientation a to orientation b (sign-insensitive: q and −q are one
 * orientation). With â, b̂ unit: 4·atan2(min(|â − b̂|, |â + b̂|), max(|â − b̂|, |â + b̂|)), accurate near 0 and near π
 * (no acos). RangeError for zero, NaN and ±Infinity.
 */
export function angleBetween(a: ArrayLike<number>, b: ArrayLike<number>): number {
  assertFinite(a, 4, 'quat.angleBetween', 'a')
  assertFinite(b, 4, 'quat.angleBetween', 'b')
  const an = normalize(a),
    bn = normalize(b)
  let dm = 0,
    dp = 0
  for (let i = 0; i < 4; i++) {
    dm += (an[i] - bn[i]) ** 2
    dp += (an[i] + bn[i]) ** 2
  }
  const lo = Math.sqrt(Math.min(dm, dp)),
    hi = Math.sqrt(Math.max(dm, dp))
  return 4 * Math.atan2(lo, hi)
}
