/**
 * Fixed angles and Euler angles in all 12 orders (lecture, "Reprezentacja z ustalonymi osiami" and "Kąty Eulera").
 *
 * `abc` are the angles about the order's axes, in the order written, in radians. For order `'xyz'`:
 * - `'fixed'` (extrinsic: about the global axes, x first): R = Rz(c)·Ry(b)·Rx(a);
 * - `'euler'` (intrinsic: about the local axes, which turn with the object): R = Rx(a)·Ry(b)·Rz(c).
 * Hence Euler x-y-z with (α, β, γ) is fixed z-y-x with (γ, β, α) (lecture: R″z(γ) R′y(β) Rx(α) = Rx(α) Ry(β) Rz(γ)).
 * three.js's Euler orders are intrinsic: its 'XYZ' is `'euler'` `'xyz'` here.
 *
 * Extraction (`fromMat3`, `fromQuat`) returns one documented branch of the many angle names of an orientation:
 * - the middle angle b in [−π/2, π/2] for Tait–Bryan orders (three different axes), in [0, π] for proper Euler
 *   orders (first axis = last axis); the outer angles a, c in (−π, π];
 * - at gimbal lock (b = ±π/2 Tait–Bryan, b = 0 or π proper: the first and last axes line up and only a ± c is
 *   determined) the last angle c is set to 0 and a carries the rotation, for both kinds. "At the lock" means that
 *   the cosine (Tait–Bryan) or sine (proper) of b is below {@link GIMBAL_LOCK_EPSILON}.
 * Method: b = atan2(row entry, hypot of the other two), not asin/acos, so b keeps full precision near the lock; then
 * one outer angle by atan2 and the other from the matrix with the first one removed (M. Day, "Extracting Euler angles
 * from a rotation matrix", 2012; K. Shoemake, "Euler angle conversion", Graphics Gems IV, 1994), so the angles
 * reproduce the matrix to rounding even right next to the lock, where a and c alone are ill-conditioned.
 *
 * Errors: value-returning functions throw a RangeError for NaN/±Infinity, too-short arrays, an unknown order or kind.
 * The `…Into` variants are allocation-free and unchecked (NaN propagates), but still reject an unknown order/kind.
 */
import { assertFinite, assertFiniteNumber, wrapAtan2 } from './check'
import { toMat3Into as quatToMat3Into } from './quat'
import type { AngleKind, Mat3, Order, Quat, Vec3, Writable } from './types'

/** All 12 orders: the 6 Tait–Bryan orders, then the 6 proper Euler orders. */
export const TAIT_BRYAN_ORDERS: readonly Order[] = ['xyz', 'xzy', 'yxz', 'yzx', 'zxy', 'zyx']
/** The 6 proper Euler orders (first axis = last axis). */
export const PROPER_ORDERS: readonly Order[] = ['xyx', 'xzx', 'yxy', 'yzy', 'zxz', 'zyz']
/** All 12 orders. */
export const ORDERS: readonly Order[] = [...TAIT_BRYAN_ORDERS, ...PROPER_ORDERS]

/**
 * Gimbal-lock tolerance, in radians of the middle angle (equivalently, on cos b resp. sin b). Below it the outer
 * angles' atan2 arguments are entries of size ~1e-14 that rounding (a few ulps ≈ 1e-16 per entry of a rotation
 * matrix) may dominate, so extraction makes the consistent choice c = 0; the matrix then round-trips to ~2e-14.
 * Above it, the angles reproduce the matrix to rounding.
 */
export const GIMBAL_LOCK_EPSILON = 1e-14

/** True for the proper Euler orders (xyx, xzx, yxy, yzy, zxz, zyz), whose lock is at b = 0 and π. */
export function isProper(order: Order): boolean {
  return order[0] === order[2]
}

/** The internal form of (order, kind): R = R_I(A)·R_J(B)·R_K(C), and whether (a, b, c) = (C, B, A). */
interface Sequence {
  i: number
  j: number
  k: number
  reversed: boolean
  /** The index in abc of A, the angle of the first factor R_I (c for fixed angles, a for Euler angles). */
  firstAngle: 0 | 2
  /** The index in abc of C, the angle of the last factor R_K (a for fixed angles, c for Euler angles). */
  lastAngle: 0 | 2
  proper: boolean
  /** +1 if (i, j, third axis) is a cyclic permutation of (x, y, z), else −1. */
  parity: 1 | -1
  /** The axis that is neither i nor j. */
  third: number
}

const AXIS_INDEX: Record<string, number> = { x: 0, y: 1, z: 2 }
/**
 * SEQUENCES[kind][order], built once and looked up with two property loads (no string building). Plain objects keep
 * V8's fast properties; sequenceOf rejects anything inherited (e.g. 'toString'), which has no `parity`.
 */
const SEQUENCES = { fixed: {}, euler: {} } as Record<AngleKind, Record<Order, Sequence>>
for (const order of ORDERS) {
  for (const kind of ['fixed', 'euler'] as AngleKind[]) {
    const axes = [...order].map((c) => AXIS_INDEX[c])
    // fixed: R = R_k(c) R_j(b) R_i(a), i.e. the Euler sequence k, j, i with the angles reversed.
    if (kind === 'fixed') axes.reverse()
    const [i, j, k] = axes
    SEQUENCES[kind][order] = {
      i,
      j,
      k,
      reversed: kind === 'fixed',
      firstAngle: kind === 'fixed' ? 2 : 0,
      lastAngle: kind === 'fixed' ? 0 : 2,
      proper: i === k,
      parity: (j - i + 3) % 3 === 1 ? 1 : -1,
      third: 3 - i - j,
    }
  }
}

function sequenceOf(order: Order, kind: AngleKind, fn: string): Sequence {
  const byOrder = SEQUENCES[kind] as Record<Order, Sequence> | undefined
  const seq = byOrder?.[order] as Sequence | undefined
  if (seq?.parity === undefined) {
    throw new RangeError(
      `${fn}: unknown order '${String(order)}' or kind '${String(kind)}' (orders: ${ORDERS.join(', ')}; kinds: fixed, euler)`,
    )
  }
  return seq
}

/**
 * The rotation matrix of the angles (row-major, acting on column vectors). For order 'xyz': fixed gives
 * Rz(c)·Ry(b)·Rx(a), Euler gives Rx(a)·Ry(b)·Rz(c) (lecture). Built as the product of the three elementary
 * rotations (each right factor touches two columns only). RangeError for NaN/±Infinity or an unknown order/kind.
 */
export function toMat3(abc: ArrayLike<number>, order: Order, kind: AngleKind): Mat3 {
  assertFinite(abc, 3, 'angles.toMat3', 'abc')
  return toMat3Into(new Array<number>(9), abc, order, kind)
}

/** out = toMat3(abc, order, kind), allocation-free. Unchecked (NaN propagates); RangeError for an unknown order. */
export function toMat3Into<T extends Writable>(
  out: T,
  abc: ArrayLike<number>,
  order: Order,
  kind: AngleKind,
): T {
  const seq = sequenceOf(order, kind, 'angles.toMat3Into')
  const A = abc[seq.firstAngle],
    B = abc[1],
    C = abc[seq.lastAngle]
  // out = R_I(A)
  const ca = Math.cos(A),
    sa = Math.sin(A)
  const ui = (seq.i + 1) % 3,
    wi = (seq.i + 2) % 3
  for (let n = 0; n < 9; n++) out[n] = 0
  out[4 * seq.i] = 1
  out[4 * ui] = ca
  out[4 * wi] = ca
  out[3 * wi + ui] = sa
  out[3 * ui + wi] = -sa
  rightMultiplyElementary(out, seq.j, B)
  rightMultiplyElementary(out, seq.k, C)
  return out
}

/** m := m·R_k(θ), in place: only the columns u = k+1 and w = k+2 change. */
function rightMultiplyElementary(m: Writable, k: number, theta: number): void {
  const c = Math.cos(theta),
    s = Math.sin(theta)
  const u = (k + 1) % 3,
    w = (k + 2) % 3
  for (let r = 0; r < 9; r += 3) {
    const mu = m[r + u],
      mw = m[r + w]
    m[r + u] = mu * c + mw * s
    m[r + w] = mw * c - mu * s
  }
}

/**
 * The unit quaternion [s, x, y, z] of the angles: the product of the three axis quaternions
 * [cos θ/2, sin θ/2 · e_axis] in the same order as the matrices of {@link toMat3} (lecture: compose as quaternions).
 * The result is not sign-normalized (s may be negative). RangeError for NaN/±Infinity or an unknown order/kind.
 */
export function toQuat(abc: ArrayLike<number>, order: Order, kind: AngleKind): Quat {
  assertFinite(abc, 3, 'angles.toQuat', 'abc')
  return toQuatInto([0, 0, 0, 0], abc, order, kind)
}

/** out = toQuat(abc, order, kind), allocation-free. Unchecked (NaN propagates); RangeError for an unknown order. */
export function toQuatInto<T extends Writable>(
  out: T,
  abc: ArrayLike<number>,
  order: Order,
  kind: AngleKind,
): T {
  const seq = sequenceOf(order, kind, 'angles.toQuatInto')
  const A = abc[seq.firstAngle] / 2,
    B = abc[1] / 2,
    C = abc[seq.lastAngle] / 2
  const ca = Math.cos(A),
    sa = Math.sin(A),
    cb = Math.cos(B),
    sb = Math.sin(B),
    cc = Math.cos(C),
    sc = Math.sin(C)
  const e = seq.parity
  // The product q_i(A)·q_j(B)·q_k(C) multiplied out once (ij = e·k for the third axis; cf. three.js setFromEuler).
  if (!seq.proper) {
    out[0] = ca * cb * cc - e * sa * sb * sc
    out[1 + seq.i] = sa * cb * cc + e * ca * sb * sc
    out[1 + seq.j] = ca * sb * cc - e * sa * cb * sc
    out[1 + seq.k] = ca * cb * sc + e * sa * sb * cc
  } else {
    out[0] = cb * (ca * cc - sa * sc)
    out[1 + seq.i] = cb * (sa * cc + ca * sc)
    out[1 + seq.j] = sb * (ca * cc + sa * sc)
    out[1 + seq.third] = e * sb * (sa * cc - ca * sc)
  }
  return out
}

/**
 * The angles of a rotation matrix, on the documented branch (see the module docs): b in [−π/2, π/2] (Tait–Bryan)
 * or [0, π] (proper), a and c in (−π, π], and c = 0 at gimbal lock. The input should be a rotation matrix
 * (orthonormal, det +1); for a slightly drifted one the angles are those of a nearby rotation.
 * RangeError for NaN/±Infinity or an unknown order/kind.
 */
export function fromMat3(m: ArrayLike<number>, order: Order, kind: AngleKind): Vec3 {
  assertFinite(m, 9, 'angles.fromMat3', 'm')
  return fromMat3Into([0, 0, 0], m, order, kind)
}

/** out = fromMat3(m, order, kind), allocation-free; `out` may not alias `m`. Unchecked; RangeError for an unknown order. */
export function fromMat3Into<T extends Writable>(
  out: T,
  m: ArrayLike<number>,
  order: Order,
  kind: AngleKind,
): T {
  const seq = sequenceOf(order, kind, 'angles.fromMat3Into')
  const { i, j, k, parity: e, third: t } = seq
  const R = (r: number, c: number): number => m[3 * r + c]
  // The user's c is the internal C for Euler angles and the internal A for fixed angles: zero that one at the lock.
  const zeroFirst = seq.reversed
  let A: number, B: number, C: number
  if (!seq.proper) {
    const cb = Math.hypot(R(i, i), R(i, j))
    B = Math.atan2(e * R(i, k), cb)
    const locked = cb < GIMBAL_LOCK_EPSILON
    if (zeroFirst) {
      A = locked ? 0 : Math.atan2(-e * R(j, k), R(k, k))
      // Row j of R_i(A)ᵀ·R = R_j(B)·R_k(C) is row j of R_k(C): [j][j] = cos C, [j][i] = e·sin C.
      const ca = Math.cos(A),
        sa = Math.sin(A)
      C = Math.atan2(e * (ca * R(j, i) + e * sa * R(k, i)), ca * R(j, j) + e * sa * R(k, j))
    } else {
      C = locked ? 0 : Math.atan2(-e * R(i, j), R(i, i))
      // Column j of R·R_k(C)ᵀ = R_i(A)·R_j(B) is column j of R_i(A): [j][j] = cos A, [k][j] = e·sin A.
      const cc = Math.cos(C),
        sc = Math.sin(C)
      A = Math.atan2(e * (cc * R(k, j) + e * sc * R(k, i)), cc * R(j, j) + e * sc * R(j, i))
    }
  } else {
    const sb = Math.hypot(R(i, j), R(i, t))
    B = Math.atan2(sb, R(i, i))
    const locked = sb < GIMBAL_LOCK_EPSILON
    if (zeroFirst) {
      A = locked ? 0 : Math.atan2(R(j, i), -e * R(t, i))
      // Row j of R_i(A)ᵀ·R = R_j(B)·R_i(C) is row j of R_i(C): [j][j] = cos C, [j][t] = −e·sin C.
      const ca = Math.cos(A),
        sa = Math.sin(A)
      C = Math.atan2(-e * (ca * R(j, t) + e * sa * R(t, t)), ca * R(j, j) + e * sa * R(t, j))
    } else {
      C = locked ? 0 : Math.atan2(R(i, j), e * R(i, t))
      // Column j of R·R_i(C)ᵀ = R_i(A)·R_j(B) is column j of R_i(A): [j][j] = cos A, [t][j] = e·sin A.
      const cc = Math.cos(C),
        sc = Math.sin(C)
      A = Math.atan2(e * (cc * R(t, j) - e * sc * R(t, t)), cc * R(j, j) - e * sc * R(j, t))
    }
  }
  A = wrapAtan2(A)
  C = wrapAtan2(C)
  out[0] = seq.reversed ? C : A
  out[1] = B
  out[2] = seq.reversed ? A : C
  return out
}

/**
 * The angles of the rotation of q/|q|, on the same branch as {@link fromMat3} (via the lecture's matrix of q).
 * q and −q give the same angles. RangeError for the zero quaternion, NaN/±Infinity or an unknown order/kind.
 */
export function fromQuat(q: ArrayLike<number>, order: Order, kind: AngleKind): Vec3 {
  assertFinite(q, 4, 'angles.fromQuat', 'q')
  return fromQuatInto([0, 0, 0], q, order, kind)
}

const scratchMat: Mat3 = new Array<number>(9).fill(0)
/** out = fromQuat(q, order, kind), allocation-free. RangeError for a zero or non-finite q, or an unknown order. */
export function fromQuatInto<T extends Writable>(
  out: T,
  q: ArrayLike<number>,
  order: Order,
  kind: AngleKind,
): T {
  quatToMat3Into(scratchMat, q)
  return fromMat3Into(out, scratchMat, order, kind)
}

/**
 * The naive interpolation of angles, (1 − t)·abc1 + t·abc2, component by component (no wrapping): what the lecture
 * warns against. From (0, 90°, 0) to (90°, 45°, 90°) fixed x-y-z it gives (45°, 67.5°, 45°) at t = ½, which is 17.1°
 * off the true midpoint (90°, 67.5°, 90°). RangeError for NaN/±Infinity.
 */
export function lerp(abc1: ArrayLike<number>, abc2: ArrayLike<number>, t: number): Vec3 {
  assertFinite(abc1, 3, 'angles.lerp', 'abc1')
  assertFinite(abc2, 3, 'angles.lerp', 'abc2')
  assertFiniteNumber(t, 'angles.lerp', 't')
  return [0, 1, 2].map((n) => (1 - t) * abc1[n] + t * abc2[n])
}

/**
 * How close the angles are to gimbal lock (lecture: for x-y-z when β = ±90°; two rotation axes line up and one degree
 * of freedom is lost). `distance` is the distance in radians from the middle angle b to the nearest lock value
 * (π/2 + nπ for Tait–Bryan orders, nπ for proper orders; the same for both kinds), `nearest` is that lock value, and
 * `locked` is `distance < GIMBAL_LOCK_EPSILON`, the same test extraction uses to choose c = 0.
 * RangeError for NaN/±Infinity or an unknown order/kind.
 */
export function gimbalLock(
  abc: ArrayLike<number>,
  order: Order,
  kind: AngleKind,
): { distance: number; nearest: number; locked: boolean } {
  assertFinite(abc, 3, 'angles.gimbalLock', 'abc')
  const seq = sequenceOf(order, kind, 'angles.gimbalLock')
  const b = abc[1]
  const offset = seq.proper ? 0 : Math.PI / 2
  const nearest = offset + Math.PI * Math.round((b - offset) / Math.PI)
  const distance = Math.abs(b - nearest)
  return { distance, nearest, locked: distance < GIMBAL_LOCK_EPSILON }
}
