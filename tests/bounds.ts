/**
 * Error bounds shared by the scene tests (issue 15), in the notation of tests/math/helpers.ts (Higham: u = 2⁻⁵³,
 * γₙ = nu/(1 − nu)). Each constant is either derived (the derivation beside it) or measured: the maximum error over
 * random and adversarial inputs (10⁷, or as many as the comment says) against a double-double reference, printed by
 * `nice -n 10 npx tsx scripts/measure-bounds/scenes.ts <name>`, times a stated margin. Bounds are 2-norm distances
 * for quaternions and vectors unless they say otherwise.
 */
import { expect } from 'vitest'
import { MAT3_LIPSCHITZ, NORMALIZE_ERR, U, gamma, toMat3EntryBound } from './math/helpers'

export { NORMALIZE_ERR, U, gamma }

const DEG = Math.PI / 180

/**
 * Measured (`scenes.ts orient`: 10⁷ random (order, kind, triple) inputs over all 12 orders and both kinds, half of
 * them with the middle angle at or beside the lock, with ±180°, tiny and subnormal angles; `scenes.ts rings`,
 * 10⁷ inputs, for the rings' mount): the largest distance from the direction of an orientation built from three angles in degrees to the
 * exact one (double-double), over three.js's axis product (tests/gimbal/oracle.ts threeOrientation), three.js's
 * Euler class, src's angles.toQuat (gimbal derive, Euler sideQuaternions) and the gimbal rings' mount
 * (Object3D.getWorldQuaternion). Margin 4.
 */
const ORIENTATION_MEASURED = 5.867e-16 // the rings' mount at 10⁷ (orient alone: 5.576e-16)
export const ORIENTATION_ERR = 4 * ORIENTATION_MEASURED

/**
 * The computed distance between two orientations as tests/gimbal/oracle.ts expectSameOrientation computes it:
 * min over the sign of |â − b̂|₂, each normalized in float64. If a and b are within errA and errB of one exact
 * orientation, the exact distance of their directions is ≤ errA + errB; normalizing each adds NORMALIZE_ERR, and the
 * differences, squares, sum and square root add at most γ₄ relative.
 */
export function sameOrientationTol(errA: number, errB: number = errA): number {
  return (errA + errB + 2 * NORMALIZE_ERR) * (1 + gamma(4))
}
/** Two orientations, each built from three angles (ORIENTATION_ERR). */
export const SAME_ORIENTATION_TOL = sameOrientationTol(ORIENTATION_ERR)

/**
 * Quaternion distance of a turn by φ from the identity: |q − 1| = 2 sin(φ/4) ≤ φ/2. Moving each of three angles by δᵢ
 * turns the orientation by at most Σ|δᵢ| (the composition of the three small turns), so the distance is ≤ Σ|δᵢ|/2.
 */
export function anglePerturbationDistance(deltaRadians: number): number {
  return deltaRadians / 2
}

/**
 * The angle between two orientations, as 4·atan2(|â − b̂|, |â + b̂|) (tests/gimbal/oracle.ts angleBetweenDegrees):
 * the point (|â − b̂|, |â + b̂|) lies on the circle of radius 2, where atan2 is 1/2-Lipschitz; each coordinate moves by
 * at most errA + errB + 2·NORMALIZE_ERR, so the angle moves by ≤ 4·(1/2)·√2·that; atan2 adds ≤ 1 ulp (2u relative)
 * of φ/4, the factor 4 and /DEG add 2u more: ≤ 4u·φ all told. In degrees.
 */
export function angleBetweenTolDegrees(errA: number, errB: number, degrees: number): number {
  return (2 * Math.SQRT2 * (errA + errB + 2 * NORMALIZE_ERR)) / DEG + 4 * U * Math.abs(degrees)
}

/**
 * One component of a quaternion product a·b is a sum of 4 products; computed in any order it is within
 * γ₄·Σ|aᵢbⱼ| of the exact value (Higham (3.5)). Two such computations (src's and three.js's, or the slide's steps
 * and the product) differ by at most twice that. Returns the bound for each component [s, x, y, z].
 */
export function quatProductPairBound(a: ArrayLike<number>, b: ArrayLike<number>): number[] {
  const [as, ax, ay, az] = Array.from(a, Math.abs)
  const [bs, bx, by, bz] = Array.from(b, Math.abs)
  const sums = [
    as * bs + ax * bx + ay * by + az * bz,
    as * bx + ax * bs + ay * bz + az * by,
    as * by + ax * bz + ay * bs + az * bx,
    as * bz + ax * by + ay * bx + az * bs,
  ]
  return sums.map((s) => 2 * gamma(4) * s * (1 + gamma(4)))
}

/** Expects |actual − expected| ≤ bound, with both numbers in the message. */
export function expectWithin(actual: number, expected: number, bound: number, label = ''): void {
  const d = Math.abs(actual - expected)
  if (!(d <= bound))
    throw new Error(`${label ? label + ': ' : ''}|${actual} − ${expected}| = ${d} > ${bound}`)
}

/** Expects every |actual[i] − expected[i]| ≤ bound (a number, or one bound per entry). */
export function expectAllWithin(
  actual: ArrayLike<number>,
  expected: ArrayLike<number>,
  bound: number | ArrayLike<number>,
  label = '',
): void {
  expect(actual.length).toBe(expected.length)
  for (let i = 0; i < actual.length; i++) {
    const b = typeof bound === 'number' ? bound : bound[i]
    if (!(Math.abs(actual[i] - expected[i]) <= b))
      throw new Error(
        `${label ? label + ' ' : ''}[${i}]: |${actual[i]} − ${expected[i]}| > ${b}\n  actual   ${Array.from(actual)}\n  expected ${Array.from(expected)}`,
      )
  }
}

/**
 * An elementary rotation matrix of an angle in degrees, θ = fl(d·DEG) with |θ| ≤ π: DEG is rounded (u) and so is
 * the product (u), so θ is within 2u·|θ| ≤ 2πu of d° and each entry moves by at most that; V8's sin and cos are
 * within 1 ulp (< 2u·|value| ≤ 2u). Entry error e₀ = (2π + 2)u.
 */
const ELEMENTARY_ENTRY_ERR = (2 * Math.PI + 2) * U
/**
 * Entrywise error of a product of k such matrices (src angles.toMat3, three.js Matrix4 products): with |A|·|B| ≤ 1
 * entrywise for rotations and Σₖ|Bₖⱼ| ≤ √3, |Δ(AB)| ≤ √3(e_A + e_B) + γ₃ (Higham (3.5) for the 3-term sums).
 */
export function rotationProductEntryErr(k: number): number {
  let e = ELEMENTARY_ENTRY_ERR
  for (let n = 1; n < k; n++) e = Math.sqrt(3) * (e + ELEMENTARY_ENTRY_ERR) + gamma(3)
  return e
}
/**
 * three.js Quaternion.setFromRotationMatrix on its trace > 0 branch, when each entry is within e of a rotation's:
 * t = m₁₁ + m₂₂ + m₃₃ + 1 carries 3e + 10u (3 entries, 3 roundings of sums ≤ 4), and t = 4w² ≥ 1, so √t is within
 * (3e + 10u)/2 + u relative; s = 0.5/√t and w = 0.25/s add 2u; x = (m₃₂ − m₂₃)·s, with s ≤ 1/2, is within
 * e + u + |x|·(relative error of s). 2-norm: ≤ (3e + 10u)/2 + 3u + √3(e + u) ≤ 3.25e + 10u.
 */
export function threeFromMat3TraceBound(e: number): number {
  return 3.25 * e + 10 * U
}
/**
 * src angles.gimbalLock's distance, in degrees: β = fl(b·DEG) is within 2u·|b| (in degrees), the nearest lock
 * offset + π·round(…) within 3u·|nearest| (fl(π), the product and the sum), |β − nearest| is then exact or one
 * rounding, and /DEG adds 2u·d.
 */
export function lockDistanceTolDegrees(
  betaDegrees: number,
  nearestDegrees: number,
  distance: number,
): number {
  return 2 * U * Math.abs(betaDegrees) + 3 * U * Math.abs(nearestDegrees) + 3 * U * Math.abs(distance)
}
/**
 * One more axis turn by θ (three.js setFromAxisAngle, a unit coordinate axis) times an orientation within `base`:
 * the turn's quaternion is within u·|θ| (the angle's rounding, halved) + 2u (sin, cos) of exact, the product adds
 * ≤ γ₄ per component of unit size (2γ₄ in the 2-norm), and errors add (|ab − a′b′| ≤ |Δa| + |Δb| for unit a, b).
 */
export function oneMoreTurnErr(base: number, radians: number): number {
  return base + U * Math.abs(radians) + 2 * U + 2 * gamma(4)
}

/**
 * Measured (scenes.ts orient, 10⁷ inputs): as ORIENTATION_ERR, for angles up to 360° (the oracle's
 * (α + 180°, 180° − β, γ + 180°): 8.537e-16, and gimbal otherName: 6.001e-16). Margin 4.
 */
const ORIENTATION_360_MEASURED = 8.537e-16
export const ORIENTATION_360_ERR = 4 * ORIENTATION_360_MEASURED

/**
 * At a lock given in degrees (β = 90°, or 0°/180° for the proper orders) the computed β = fl(90·DEG) misses π/2 by
 * ε ≤ πu, so moving an angle γ from the third slot to the first is not exact: Ry(ε)R(γ) against R(γ)Ry(ε) differ by
 * a turn of ≤ 2|ε||γ|, a quaternion distance ≤ |ε||γ| ≤ πu|γ|.
 */
export function lockMissDistance(movedRadians: number): number {
  return Math.PI * U * Math.abs(movedRadians)
}

/**
 * Half a unit of the 10th significant digit of x: how far formatParamNumber's toPrecision(10) (the URL's numbers) can
 * move x. The exponent is read from toExponential(9) (the same 10 digits, after rounding), not from a log10 that could
 * round across a power of ten.
 */
export function halfTenthDigit(x: number): number {
  if (x === 0 || !Number.isFinite(x)) return 0
  return 0.5 * 10 ** (Number(x.toExponential(9).split('e')[1]) - 9)
}

/**
 * Readouts of a quaternion within e (2-norm) of an exact unit quaternion [cos θ/2, sin θ/2·â] (src axisAngle.fromQuat:
 * θ = 2·atan2(|v|, s), â = v/|v|):
 * - the point (s, |v|) moves by ≤ e (|v| by ≤ |Δv|), hypot adds 2u·|v|, and atan2 is 1/r-Lipschitz with r ≥ 1 − e,
 *   plus 1 ulp (2u) of θ/2: |Δθ| ≤ 2(e + 2u)/(1 − e) + 2u·θ;
 * - a vector moved by δ changes direction by ≤ 2δ/|v|, |v| ≥ sin(θ/2) − e, and unitVector adds 3u:
 *   |Δâ| ≤ 2(e + 2u)/(sin(θ/2) − e) + 3u.
 */
export function angleFromQuatErr(e: number, theta: number): number {
  return (2 * (e + 2 * U)) / (1 - e) + 2 * U * Math.abs(theta)
}
export function axisFromQuatErr(e: number, theta: number): number {
  return (2 * (e + 2 * U)) / (Math.sin(Math.abs(theta) / 2) - e) + 3 * U
}
/** Radians to degrees: the error /DEG, plus 2u relative (DEG's rounding and the division). */
export function degreesErr(radiansErr: number, degrees: number): number {
  return radiansErr / DEG + 2 * U * Math.abs(degrees)
}
/**
 * The turn from one orientation to another, q_to·q_from⁻¹, both within ORIENTATION_ERR: the inverse of a unit
 * quaternion (conjugate / |q|²: γ₅ relative per component) and the product (≤ γ₄·1 per component, 2γ₄ in the 2-norm).
 */
export const RELATIVE_TURN_ERR = 2 * ORIENTATION_ERR + gamma(5) + 2 * gamma(4)
/**
 * A turn re-formed from its readouts (quat.fromAxisAngle or three.js setFromAxisAngle of â and θ read off a
 * quaternion within e): [cos θ/2, sin θ/2·â] moves by ≤ |Δθ|/2 + sin(θ/2)·|Δâ| (the 1/sin of |Δâ| cancels), plus
 * cos, sin (2u), the axis normalized again (3u) and the angle scaled by k (u·θ/2).
 */
export function reformedTurnErr(e: number, theta: number): number {
  const t = Math.abs(theta)
  return angleFromQuatErr(e, t) / 2 + Math.sin(t / 2) * axisFromQuatErr(e, t) + 5 * U + (U * t) / 2
}
/**
 * The angle in degrees between two three.js quaternions x, y within ex, ey of exact unit quaternions θ apart, as
 * 2·atan2(|d_v|, |d_w|) with d = x⁻¹y (three.js's invert is the conjugate): d is within ex + ey + 2γ₄ of the exact
 * [cos θ/2, sin θ/2·n̂], so as in angleFromQuatErr.
 */
export function threeAngleTolDegrees(ex: number, ey: number, degrees: number): number {
  return degreesErr(angleFromQuatErr(ex + ey + 2 * gamma(4), degrees * DEG), degrees)
}

/**
 * src quat.slerp(a, b, t) = cos(tθ)â + sin(tθ)·c/|c|, c = b̂ − (â·b̂)â, |c| = sin θ (θ the 4D angle, half the rotation
 * angle), with a, b within ea, eb of exact unit quaternions (left unnormalized within UNIT_TOLERANCE = 8u of |q|² = 1:
 * 4u more each):
 * - d = â·b̂ and c move by ≤ num = 2(ea + eb) + γ₄ + 2u; c/|c| turns by ≤ 2·num/sin θ, and is unit to 2u;
 * - θ (asin or acos, each where its slope is ≤ √2) moves by ≤ √2·num, which moves the result along the arc by t·that;
 * - cos(tθ), sin(tθ)/|c| (2u each) and the 2-term combinations (γ₂·√2 ≤ 3u).
 */
export function slerpErr(ea: number, eb: number, theta: number, t: number): number {
  const a = ea + 4 * U
  const b = eb + 4 * U
  const num = 2 * (a + b) + gamma(4) + 2 * U
  return (
    a + Math.abs(Math.sin(t * theta)) * ((2 * num) / Math.sin(theta) + 2 * U) + t * Math.SQRT2 * num + 7 * U
  )
}

/**
 * src angles.fromQuat (Tait–Bryan) of a quaternion q within S of an exact unit quaternion whose middle angle is β:
 * quat.toMat3 moves each entry by ≤ MAT3_LIPSCHITZ·S plus its own toMat3EntryBound(q) (tests/math/helpers.ts): e.
 * Day's extraction (src/math/angles.ts): B = atan2(±R_ik, hypot of two entries), a point of the unit circle moved
 * by ≤ √3·e; A = atan2 of two entries of size cos β (moved by ≤ √2·e, so ΔA ≤ √2·e/(cos β − √2·e)), 0 when locked;
 * C = atan2 of combinations of size 1 that turn with A (≤ √2·ΔA) and carry ≤ 2√2·e. Each atan2 adds 1 ulp (2u·|angle|,
 * here ≤ 2u·π) and hypot 2u. Returns [ΔA, ΔB, ΔC] in radians; `locked` for the A := 0 branch.
 */
export function fixedAnglesReadoutErr(
  S: number,
  q: ArrayLike<number>,
  betaRadians: number,
  locked = false,
): [number, number, number] {
  const e = MAT3_LIPSCHITZ * S + toMat3EntryBound(q)
  const ulp = 2 * U * Math.PI
  const dB = Math.sqrt(3) * e + ulp + 2 * U
  const dA = locked ? 0 : (Math.SQRT2 * e) / (Math.abs(Math.cos(betaRadians)) - Math.SQRT2 * e) + ulp
  const dC = Math.SQRT2 * dA + 2 * Math.SQRT2 * e + ulp
  return [dA, dB, dC]
}
