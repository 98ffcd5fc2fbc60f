/**
 * Test helpers, written independently of src/math so that they can serve as a reference:
 * the lecture's elementary rotations and a plain matrix product, plus fast-check arbitraries.
 */
import fc from 'fast-check'
import { expect } from 'vitest'

export const DEG = Math.PI / 180

/**
 * Error bounds in Higham's notation (Accuracy and Stability of Numerical Algorithms, 2nd ed., §3.1): u = 2⁻⁵³ is the
 * unit roundoff of float64 (fl(a ∘ b) = (a ∘ b)(1 + δ), |δ| ≤ u; Number.EPSILON = 2u), and γₙ = nu/(1 − nu) bounds
 * the relative error of n such roundings in a row. A sum of n products computed in any order is within
 * γₙ·Σ|aᵢbᵢ| of the exact sum (Higham (3.5)). The bounds below are first order in u; the dropped O(u²) terms are
 * below 1e-30 relative and covered by using γ rather than nu.
 */
export const U = 2 ** -53
export function gamma(n: number): number {
  return (n * U) / (1 - n * U)
}

/**
 * Entrywise error bound of quat.toMat3(q) against the exact rotation matrix of q/|q|, for any non-zero q.
 * Let N = |q|² exactly and n its computed value (4 roundings of non-negative terms: n = N(1 + θ₄), |θ₄| ≤ γ₄).
 * - fx = (2/|q|²)x carries a relative error ρ: when toMat3 divides (|n − 1| > 4ε), fx = fl(2x·fl(1/n)), so
 *   ρ ≤ γ₄ + 2u ≤ γ₆; when it skips the division (|n − 1| ≤ 4ε, f taken as 1), ρ ≤ |n − 1| + γ₅.
 * - xx = fl(x·fx) adds u; yy + zz adds u more (both terms ≥ 0, so relative); it is ≤ 2; then 1 − (yy + zz) adds
 *   u·|entry| ≤ u. Diagonal: 2(ρ + 2u) + u = 2ρ + 5u.
 * - xy − sz: terms relative ρ + u, and |xy| + |sz| ≤ (2/N)(|x||y| + |s||z|) ≤ 1; the difference adds u. Off-diagonal:
 *   ρ + 2u, below the diagonal's.
 * Against a reference that is the exact matrix rounded once, add u/2.
 */
export function toMat3EntryBound(q: ArrayLike<number>, roundedReference = false): number {
  const n = q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]
  const rho = Math.abs(n - 1) <= 4 * Number.EPSILON ? Math.abs(n - 1) + gamma(5) : gamma(6)
  return 2 * rho + 5 * U + (roundedReference ? U / 2 : 0)
}

/**
 * Bound on the 2-norm distance from quat.fromMat3(M) to ±q̂ (the exact unit quaternion of the rotation R), when every
 * entry of M is within e of R's. Shepperd's branch forms r = 4c·q̂ with |r| = 4|c| ≥ 2 (4c² ≥ 1, see fromMat3Into):
 * the diagonal term 1 ± m₀₀ ± m₁₁ ± m₂₂ has 3 entry errors and 3 roundings of partial sums of size ≤ 2, 3, 4 (3e + 9u);
 * each of the three off-diagonal sums or differences has 2 entry errors and one rounding of a value ≤ 2 (2e + 2u).
 * Dividing by |r| ≥ 2 gives |Δq̂| ≤ √((3e + 9u)² + 3(2e + 2u)²)/2; normalizing (Σ of 4 squares γ₄, √, 1/·, ·) adds
 * γ₄/2 + 3u per unit of length, 5u in all.
 */
export function fromMat3Bound(e: number): number {
  return Math.hypot(3 * e + 9 * U, 2 * e + 2 * U, 2 * e + 2 * U, 2 * e + 2 * U) / 2 + 5 * U
}

/**
 * toMat3EntryBound for a formula that never divides by |q|² (three's makeRotationFromQuaternion, gl-matrix's
 * mat3.fromQuat: 2x·x etc. as if |q| = 1): the scale error of fx = 2x against (2/|q|²)x is then |1 − 1/N|, at most
 * |n − 1| + γ₅ (n the computed |q|²), whatever n is; the rest as in toMat3EntryBound (gl-matrix's (1 − yy) − zz
 * rounds twice at sizes ≤ 1 where toMat3 rounds yy + zz (≤ 2) and 1 − (yy + zz): 2ρ + 4u, below 2ρ + 5u).
 */
export function toMat3NoDivideBound(q: ArrayLike<number>): number {
  const n = q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]
  return 2 * (Math.abs(n - 1) + gamma(5)) + 5 * U
}

/**
 * max over entries of (|A||B|)ᵢⱼ = Σₖ|aᵢₖ||bₖⱼ| for row-major 3×3 A and B (or B a 3-vector, as a column): a 3-term dot
 * product computed in any order is within γ₃ of this of the exact entry (Higham (3.5)).
 */
export function absProductMax(a: ArrayLike<number>, b: ArrayLike<number>): number {
  const cols = b.length / 3
  let m = 0
  for (let i = 0; i < 3; i++)
    for (let j = 0; j < cols; j++) {
      let s = 0
      for (let k = 0; k < 3; k++) s += Math.abs(a[3 * i + k]) * Math.abs(b[cols * k + j])
      m = Math.max(m, s)
    }
  return m
}

/**
 * The permanent of |M| (the 6 triple products of the determinant, all taken positive). Any evaluation of det M as
 * sums of signed triple products, in which each product passes through at most k roundings (its 2 multiplications and
 * the additions on its way to the result), is within γₖ·per(|M|) of the exact determinant: the cofactor form
 * a(ei − fh) − … (src/math/mat3.ts, helpers det, gl-matrix) has k = 5, three's a·e·i − a·f·h − … has k = 7.
 */
export function permanentAbs(m: ArrayLike<number>): number {
  const a = Array.from(m, Math.abs)
  return (
    a[0] * (a[4] * a[8] + a[5] * a[7]) +
    a[1] * (a[3] * a[8] + a[5] * a[6]) +
    a[2] * (a[3] * a[7] + a[4] * a[6])
  )
}

/**
 * quat.normalize(q) (rescale, Math.hypot, divide), and unitQuatArb (x/Math.hypot(q)): V8's hypot is within 1 ulp
 * (≤ 2u relative), the division adds u, so each component is within 3u relative of q/|q| (rescaling by a power of 2
 * is exact): 2-norm distance ≤ 3u.
 */
export const NORMALIZE_ERR = 3 * U

/**
 * η = 2⁻¹⁰⁷⁵, half the smallest subnormal, is the absolute error a product that underflows may add (Higham (2.8)). It
 * is not itself a double (Number.MIN_VALUE / 2 rounds to 0), so bounds are written in whole units of
 * Number.MIN_VALUE = 2η: etas(k) is k·η rounded up to a representable multiple of 2η.
 */
export function etas(k: number): number {
  return Math.ceil(k / 2) * Number.MIN_VALUE
}

/**
 * The absolute (underflow) part of quat.rotate's error in each component, for a point with subnormal components,
 * where no relative bound holds. In Higham's model with underflow, fl(a·b) = ab(1 + δ) + η′ with |η′| ≤ η, and a
 * sum or difference whose result is subnormal is exact. rotate computes, for component 0 (the others alike),
 * u = v × p, w = v × u, out₀ = p₀ + f(s·u₀ + w₀) with f = 2/n, n = |q|²:
 * - u₁, u₂: two products each, ≤ 2η′;
 * - w₀ = y·u₂ − z·u₁: (|y| + |z|)·2η′ carried, plus 2η′ of its own products; s·u₀: |s|·2η′ + η′;
 * - so s·u₀ + w₀ carries ≤ (2(|s| + |y| + |z|) + 3)·η, f multiplies it, and the product by f adds η; the final
 *   sum p₀ + … adds none.
 * Bounding |s| + |y| + |z| by Σ|qᵢ|: ≤ (2/n)(2Σ|qᵢ| + 3)·η + η per component (15η for a unit q). The relative
 * part of the error is the measured or derived bound it is added to.
 */
export function rotateUnderflowBound(q: ArrayLike<number>): number {
  const n = q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]
  const sum = Math.abs(q[0]) + Math.abs(q[1]) + Math.abs(q[2]) + Math.abs(q[3])
  return etas((2 / n) * (2 * sum + 3) + 1)
}

/** fl(x·DEG) for an exact number of degrees x, DEG = fl(fl(π)/180): three roundings, within 3u relative of x·π/180. */
export function degErr(radians: number): number {
  return 3 * U * Math.abs(radians)
}

/**
 * quat.rotate(q, p) is within 28.4u·|p| of the exact rotation of p by q/|q| (per component; derived in
 * accuracy.test.ts, "quat.rotate is within 31u·|p|", which adds its reference's 1.4u).
 */
export const ROTATE_ERR = 28.4 * U

/**
 * Entries of a rotation matrix of a unit quaternion move by at most 4|Δq| when q moves by Δq along the sphere: the
 * gradient of 1 − 2(y² + z²) is (0, 0, −4y, −4z), of 2(xy − sz) is (−2z, 2y, 2x, −2s); norms ≤ 4 and 2.
 */
export const MAT3_LIPSCHITZ = 4

/**
 * Where no derivation is practical (acos/atan2 chains, round trips through two or three functions, two libraries'
 * formulas side by side), a test's bound is MARGIN × the maximum measured by
 * `nice -n 10 npx tsx scripts/measure-bounds/math.ts [name]` over N = 10⁷ random and adversarial inputs per name
 * (180° turns, tiny angles, nearly equal and nearly opposite pairs, axis-aligned, equal-magnitude, 2⁻⁶⁰…2⁶⁰ and
 * subnormal components, middle angles at and 1e-9…1e-2 from gimbal lock), in u, after dividing by the scale named
 * beside each (|p|, or the conditioning 1/sin θ of an oracle's formula, so that the bound stays tight where the
 * problem is well-conditioned). Each entry names its measurement and line; re-measure after changing src/math.
 */
const MARGIN = 2
export const MEASURED = {
  // N = 10⁷ each (the seeds of scripts/measure-bounds/math.ts as committed)
  // oracles.test.ts
  oracleRotate: 15.9, // oracle-rotate: |three or gl − ours| / (u·|p|)
  oracleFromMat3: 8, // oracle-fromMat3: ±|three or gl − ours| / u
  oracleSlerp: 4.91, // oracle-slerp: ±|three or gl − ours| · sin θ / u (θ = acos|a·b|)
  oracleAngleThree: 11.7, // oracle-angle: |angleTo − ours| · sin(θ/2) / u (three: 2·acos|a·b|)
  oracleAngleGl: 23.7, // oracle-angle: |getAngle − ours| · sin θ / u (gl: acos(2(a·b)² − 1))
  oracleRotationAxisThree: 16, // oracle-rotationAxis / u
  oracleRotationAxisGl: 20, // oracle-rotationAxis / u
  oracleEulerMat: 2, // oracle-euler three-mat / u
  oracleEulerQuat: 2, // oracle-euler three-quat (±) / u
  oracleEulerGl: 6, // oracle-euler gl-quat (±) / u (its degrees → radians adds a rounding of each angle)
  oracleEulerFrom: 7.16, // oracle-euler-from: |three − ours| · sin(distance to the lock) / u
  // quat.test.ts
  rotateNorm: 11.8, // rotate-props 'norm': |‖qp‖ − ‖p‖| / (u·|p|)
  rotateDot: 14.9, // rotate-props 'dot': |qp·qr − p·r| / (u·|p||r|)
  rotateScale: 15.8, // rotate-props 'scale': |rotate(kq, p) − rotate(q, p)| / (u·|p|), k in [0.01, 100]
  rotateCompose: 14.3, // rotate-props 'compose' / (u·|p|)
  rotateUndo: 16.6, // rotate-inverse 'undo' / (u·|p|)
  toMat3Orthonormal: 18, // toMat3-props 'MtM-I' / u
  toMat3Det: 16, // toMat3-props 'det-1' / u
  toMat3Apply: 9.5, // toMat3-props 'Mp' / (u·|p|)
  axisAngleNorm: 4, // fromAxisAngle-props 'norm-1' / u
  axisFixed: 3, // fromAxisAngle-props 'axis fixed' / u
  rodrigues: 15, // fromAxisAngle-props 'toMat3 vs R_B' / u
  slerpNorm: 6, // slerp-props 'norm-1' / u
  slerpEnd: 6, // slerp-props 't=1 vs ±b' / u
  slerpSpeed: 16, // slerp-props 'speed q1q2', 'speed a q1' / u
  slerpPower: 7, // slerp-props 'a(a⁻¹b)^t' / u
  slerpShortMid: 10, // slerp-props 'short mid' / u
  slerpLongMid: 32, // slerp-props 'long mid' / u
  slerpLongEnd: 31.8, // slerp-props 'long t=1 vs b' / u
  // basics.test.ts
  rotationAxisOrthonormal: 28.2, // orthonormalize 'rotationAxis orthonormalityError'
  axisNorm: 4, // axisAngle-props 'axis norm-1'
  axisAngleQuat: 9.2, // axisAngle-props 'toQuat∘fromQuat angle'
  axisAngleMat: 15, // axisAngle-props 'toMat3∘fromMat3'
  interpolatePlane: 3.5, // interpolate '|axis·B|'
  interpolateTurn: 10, // interpolate 'turned kφ (atan2)'
  interpolateAngle: 2, // interpolate 'angle'
  latitude: 3, // spherical 'latitude'
  longitude: 4, // spherical 'longitude'
  orthonormal: 8.8, // orthonormalize 'orthonormalityError'
  det: 8, // orthonormalize 'det-1' and 'slide-literal det+1'
  idempotent: 4, // orthonormalize 'idempotent'
  // angles.test.ts
  viaQuat: 13, // angles-props 'toMat3 vs quat': |quat.toMat3(toQuat(abc)) − toMat3(abc)| / u
  anglesFromMat3: 7.8, // angles-props 'fromMat3 · sin(dist)': angle error · sin(distance to the lock) / u
  anglesFromQuat: 12.8, // angles-props 'fromQuat · sin(dist)', q and −q
  anyBranch: 6.5, // angles-props 'any: toMat3(fromMat3)' / u, angles in [−10, 10], outside GIMBAL_LOCK_EPSILON
  lockMatrix: 6, // angles-lock 'matrix': |toMat3(fromMat3(M)) − M| / u at the lock and 1e-9 away
  lockB: 3.73, // angles-lock 'b / |b|': |b back − b| / (u·|b|); at b = 0 exactly 0 ('b at 0')
  lockAngles: 8, // angles-lock 'angles 1e-9 away' / u
  lockQuat: 5, // angles-lock 'quat ±': |toQuat(fromQuat(q)) − ±q| / u
  lockQuatAngle: 13, // angles-lock 'quat angleBetween' / u
  lockBQuat: 6.83, // angles-lock 'b via quat / |b|': |fromQuat(q)[1] − b| / (u·|b|), at the lock, 1e-9, 1e-13 away
  // accuracy.test.ts
  angleBetweenKnown: 12, // angleBetween-known: |angleBetween(a, a·[cos ε/2, sin ε/2·ê]) − ε| / u
}
/** MARGIN × MEASURED[k] × u. */
export function measured(k: keyof typeof MEASURED): number {
  return MARGIN * MEASURED[k] * U
}

/** Largest absolute difference between two equally long arrays. */
export function maxAbsDiff(a: ArrayLike<number>, b: ArrayLike<number>): number {
  expect(a.length).toBe(b.length)
  let d = 0
  for (let i = 0; i < a.length; i++) d = Math.max(d, Math.abs(a[i] - b[i]))
  return d
}

/** Expects every entry of `actual` within `tol` of `expected`. */
export function expectClose(actual: ArrayLike<number>, expected: ArrayLike<number>, tol: number): void {
  const d = maxAbsDiff(actual, expected)
  if (!(d <= tol)) {
    throw new Error(
      `max |Δ| = ${d} > ${tol}\n  actual   ${Array.from(actual)}\n  expected ${Array.from(expected)}`,
    )
  }
}

/** Expects q1 = ±q2 within tol (a quaternion and its negative are one rotation). */
export function expectSameRotation(q1: ArrayLike<number>, q2: ArrayLike<number>, tol: number): void {
  const plus = maxAbsDiff(q1, q2)
  const minus = maxAbsDiff(
    q1,
    Array.from(q2, (x) => -x),
  )
  if (!(Math.min(plus, minus) <= tol)) {
    throw new Error(`q1 ≠ ±q2: ${Math.min(plus, minus)} > ${tol}\n  ${Array.from(q1)}\n  ${Array.from(q2)}`)
  }
}

// The lecture's elementary rotations, row-major, written out by hand.
export function Rx(t: number): number[] {
  const c = Math.cos(t),
    s = Math.sin(t)
  return [1, 0, 0, 0, c, -s, 0, s, c]
}
export function Ry(t: number): number[] {
  const c = Math.cos(t),
    s = Math.sin(t)
  return [c, 0, s, 0, 1, 0, -s, 0, c]
}
export function Rz(t: number): number[] {
  const c = Math.cos(t),
    s = Math.sin(t)
  return [c, -s, 0, s, c, 0, 0, 0, 1]
}
/** The elementary rotation about 'x', 'y' or 'z'. */
export function R(axis: string, t: number): number[] {
  return axis === 'x' ? Rx(t) : axis === 'y' ? Ry(t) : Rz(t)
}
/** Plain triple-loop matrix product of row-major 3×3 matrices (any number of factors, left to right). */
export function mul(...ms: number[][]): number[] {
  return ms.reduce((a, b) => {
    const out = new Array<number>(9).fill(0)
    for (let i = 0; i < 3; i++)
      for (let j = 0; j < 3; j++) for (let k = 0; k < 3; k++) out[3 * i + j] += a[3 * i + k] * b[3 * k + j]
    return out
  })
}
/** Row-major M times column v. */
export function mulVec(m: ArrayLike<number>, v: ArrayLike<number>): number[] {
  return [0, 1, 2].map((i) => m[3 * i] * v[0] + m[3 * i + 1] * v[1] + m[3 * i + 2] * v[2])
}
export function det(m: ArrayLike<number>): number {
  return (
    m[0] * (m[4] * m[8] - m[5] * m[7]) -
    m[1] * (m[3] * m[8] - m[5] * m[6]) +
    m[2] * (m[3] * m[7] - m[4] * m[6])
  )
}
export function transposed(m: ArrayLike<number>): number[] {
  return [m[0], m[3], m[6], m[1], m[4], m[7], m[2], m[5], m[8]]
}
export function norm(v: ArrayLike<number>): number {
  return Math.hypot(...Array.from(v))
}

// fast-check arbitraries
/**
 * A double in [min, max]. fc.double alone spreads its values evenly over the float64 *encodings*, so most of them
 * are tiny; mix in values spread evenly over the interval (4 in 5), keeping fc.double's edge cases (1 in 5).
 */
export function real(min: number, max: number): fc.Arbitrary<number> {
  return fc.oneof(
    {
      weight: 4,
      arbitrary: fc
        .integer({ min: 0, max: 2 ** 30 })
        .map((k) => Math.min(max, min + ((max - min) * k) / 2 ** 30)),
    },
    { weight: 1, arbitrary: fc.double({ min, max, noNaN: true }) },
  )
}
const unitInterval = real(-1, 1)
export const angleArb = real(-Math.PI, Math.PI)
export const vec3Arb = fc.tuple(real(-10, 10), real(-10, 10), real(-10, 10))
/** A direction (unit after normalizing; the raw vector has norm ≥ 0.1). */
export const axisArb = fc
  .tuple(unitInterval, unitInterval, unitInterval)
  .filter((v) => Math.hypot(...v) > 0.1)
  .map((v) => {
    const n = Math.hypot(...v)
    return [v[0] / n, v[1] / n, v[2] / n]
  })
/** A unit quaternion [s, x, y, z], either sign. */
export const unitQuatArb = fc
  .tuple(unitInterval, unitInterval, unitInterval, unitInterval)
  .filter((q) => Math.hypot(...q) > 0.1)
  .map((q) => {
    const n = Math.hypot(...q)
    return q.map((x) => x / n)
  })
/** Any quaternion with entries in [−10, 10] and norm ≥ 0.1. */
export const quatArb = fc
  .tuple(real(-10, 10), real(-10, 10), real(-10, 10), real(-10, 10))
  .filter((q) => Math.hypot(...q) > 0.1)
  .map((q) => [...q])

export const RUNS = { numRuns: 3000 }

/** The difference of two angles, reduced to [−π, π] (so −π and π are 0 apart). */
function angleDiff(a: number, b: number): number {
  const d = (a - b) % (2 * Math.PI)
  return d > Math.PI ? d - 2 * Math.PI : d < -Math.PI ? d + 2 * Math.PI : d
}
/** Expects angle triples equal modulo 2π within tol. */
export function expectAnglesClose(actual: ArrayLike<number>, expected: ArrayLike<number>, tol: number): void {
  const d = Math.max(...[0, 1, 2].map((i) => Math.abs(angleDiff(actual[i], expected[i]))))
  if (!(d <= tol))
    throw new Error(
      `angles differ by ${d} > ${tol}\n  actual   ${Array.from(actual)}\n  expected ${Array.from(expected)}`,
    )
}
