/**
 * Every number and claim of the lecture digest (/work/shared/lecture/DIGEST.md), checked against the math core.
 * Expected values come from the lecture or are computed independently here (helpers.ts), never from src/math.
 */
import { describe, expect, it } from 'vitest'
import { angles, axisAngle, mat3, orthonormalize, precision, quat } from '../../src/math'
import {
  DEG,
  MAT3_LIPSCHITZ,
  NORMALIZE_ERR,
  R,
  ROTATE_ERR,
  Rx,
  Ry,
  Rz,
  U,
  degErr,
  det,
  expectClose,
  gamma,
  measured,
  mul,
  mulVec,
  toMat3EntryBound,
  transposed,
} from './helpers'

const qa = [2, -2, 3, -4]
const qb = [1, -2, 5, -6]

/*
 * Bounds for the worked examples, first order in u (the lecture's angles are whole degrees, k·DEG, within degErr):
 * - fromAxisAngle(axis, θ) is within 5u per component of [cos θ/2, sin θ/2·â] (sin, cos < 1 ulp ≤ u; unitVector 3u;
 *   the product u), and an angle off by dθ moves it by dθ/2; in the 2-norm (4 components) twice that.
 * - angles.toQuat multiplies three half-angle quaternions out at once: each component is two triple products of
 *   sines and cosines (each within u), |p₁| + |p₂| ≤ 1, so 3u + 3u + 2u + u = 9u per component, 18u in the 2-norm,
 *   plus half of the angles' errors.
 * - rotating by a unit quaternion off by Δ moves p by ≤ 2|Δ||p| (Δq p q* + q p Δq*); quat.rotate adds ROTATE_ERR·|p|.
 * - quat.angleBetween: both inputs normalized (3u), so the angle moves by ≤ 2(3u + 3u); the chords |â ∓ b̂| are
 *   within 4u relative (differences, γ₄ sums of squares, √), which moves atan2(lo, hi) by ≤ 4u, ×4; atan2's own
 *   ulp (≤ 2u·π/4) ×4: 12u + 16u + 2πu < 35u. Two inputs each within δ of the exact quaternions move it by 2δ more.
 */
const axisAngleQuatErr = (theta: number) => 2 * (5 * U + degErr(theta) / 2)
const toQuatErr = (abc: number[]) => 18 * U + abc.reduce((e, x) => e + degErr(x), 0) / 2
const ANGLE_BETWEEN_ERR = 35 * U
/**
 * mat3.rotationAxis(â, θ) entries against the exact R_B for the given unit â: c (< 1 ulp: u), t = 2 sin²(θ/2) (3u·t),
 * t·x·y (2 more), ± s·z (u), one sum: ≤ 6u; an axis off by δ (2-norm) moves the entries by ≤ 2δ more.
 */
const RODRIGUES_ERR = 6 * U
const angleErr = (abc1: number[], abc2: number[], expected: number) =>
  ANGLE_BETWEEN_ERR + 2 * (toQuatErr(abc1) + toQuatErr(abc2)) + degErr(expected)

describe('§7 quaternions: the lecture example', () => {
  it('qa·qb = [−41, −4i + 9j − 20k]', () => {
    expect(quat.multiply(qa, qb)).toEqual([-41, -4, 9, -20])
  })
  it('qb·qa = [−41, −8i + 17j − 12k] (not commutative)', () => {
    expect(quat.multiply(qb, qa)).toEqual([-41, -8, 17, -12])
  })
  it('the 4×4 matrix form: productMatrix(qa) · qb = qa·qb, and likewise for qb·qa', () => {
    const times = (M: number[], v: number[]) =>
      [0, 1, 2, 3].map((i) => [0, 1, 2, 3].reduce((s, j) => s + M[4 * i + j] * v[j], 0))
    expect(times(quat.productMatrix(qa), qb)).toEqual([-41, -4, 9, -20])
    expect(times(quat.productMatrix(qb), qa)).toEqual([-41, -8, 17, -12])
    // the slide's layout, row by row
    expect(quat.productMatrix([1, 2, 3, 4])).toEqual([1, -2, -3, -4, 2, 1, -4, 3, 3, 4, 1, -2, 4, -3, 2, 1])
  })
  it('ij = k, jk = i, ki = j, ji = −k, kj = −i, ik = −j, i² = j² = k² = ijk = −1', () => {
    const [one, i, j, k] = [
      [1, 0, 0, 0],
      [0, 1, 0, 0],
      [0, 0, 1, 0],
      [0, 0, 0, 1],
    ]
    const neg = (q: number[]) => q.map((x) => -x)
    // exact: tolerance 0 (expectClose compares numerically, so −0 equals 0)
    expectClose(quat.multiply(i, j), k, 0)
    expectClose(quat.multiply(j, k), i, 0)
    expectClose(quat.multiply(k, i), j, 0)
    expectClose(quat.multiply(j, i), neg(k), 0)
    expectClose(quat.multiply(k, j), neg(i), 0)
    expectClose(quat.multiply(i, k), neg(j), 0)
    for (const u of [i, j, k]) expectClose(quat.multiply(u, u), neg(one), 0)
    expectClose(quat.multiply(quat.multiply(i, j), k), neg(one), 0)
  })
  it('sum, difference, scalar multiple: [sa ± sb, a ± b], λ[s, v] = [λs, λv]', () => {
    expect(quat.add(qa, qb)).toEqual([3, -4, 8, -10])
    expect(quat.sub(qa, qb)).toEqual([1, 0, -2, 2])
    expect(quat.scale(qa, 2)).toEqual([4, -4, 6, -8])
  })
  it('conjugate: q* = [s, −v], qq* = q*q = |q|², (qa qb)* = qb* qa*', () => {
    expect(quat.conjugate(qa)).toEqual([2, 2, -3, 4])
    expect(quat.multiply(qa, quat.conjugate(qa))).toEqual([33, 0, 0, 0])
    expect(quat.multiply(quat.conjugate(qa), qa)).toEqual([33, 0, 0, 0])
    expect(quat.conjugate(quat.multiply(qa, qb))).toEqual([-41, 4, -9, 20])
    expect(quat.multiply(quat.conjugate(qb), quat.conjugate(qa))).toEqual([-41, 4, -9, 20])
  })
  it('norm: |qa| = √33, |qb| = √66, |qa qb| = |qa||qb| = √2178', () => {
    expect(quat.norm(qa)).toBe(Math.sqrt(33))
    expect(quat.norm(qb)).toBe(Math.sqrt(66))
    // the product is exact (integers); hypot is within 1 ulp (2u), √2178 within u
    expect(Math.abs(quat.norm(quat.multiply(qa, qb)) - Math.sqrt(33 * 66))).toBeLessThanOrEqual(
      3 * U * Math.sqrt(33 * 66),
    )
  })
  it('inverse q⁻¹ = q*/|q|²: qa⁻¹ = [2, 2, −3, 4]/33 and (qa qb)⁻¹ = qb⁻¹ qa⁻¹', () => {
    // |qa|² = 33 exactly, and each entry is one correctly rounded division, as is 2/33: equal
    expectClose(quat.inverse(qa), [2 / 33, 2 / 33, -3 / 33, 4 / 33], 0)
    // left: each entry within u relative; right: the inverses' entries within u each, and a product of 4 terms whose
    // absolute sum is ≤ |qb⁻¹||qa⁻¹| = 1/√2178 (Cauchy–Schwarz): (γ₄ + 3u)/√2178
    expectClose(
      quat.inverse(quat.multiply(qa, qb)),
      quat.multiply(quat.inverse(qb), quat.inverse(qa)),
      (gamma(4) + 3 * U) / Math.sqrt(2178),
    )
  })
  it('q = [cos θ/2, sin θ/2 · v̂] rotates p by θ as q p q⁻¹; q⁻¹ p q rotates by −θ', () => {
    const q = quat.fromAxisAngle([0, 0, 1], 90 * DEG)
    const tol90 = ROTATE_ERR + 2 * axisAngleQuatErr(90 * DEG) // |p| = 1
    expectClose(quat.rotate(q, [1, 0, 0]), [0, 1, 0], tol90)
    expectClose(quat.rotateInverse(q, [1, 0, 0]), [0, -1, 0], tol90)
    // an oblique axis: 120° about (1,1,1) permutes the axes x → y → z → x
    const q3 = quat.fromAxisAngle([1, 1, 1], 120 * DEG)
    const tol120 = ROTATE_ERR + 2 * axisAngleQuatErr(120 * DEG)
    expectClose(quat.rotate(q3, [1, 0, 0]), [0, 1, 0], tol120)
    expectClose(quat.rotateInverse(q3, [1, 0, 0]), [0, 0, 1], tol120)
    // the product written out: [0, p'] = q [0, p] q⁻¹. The same rotation of the same q3: rotate within ROTATE_ERR·|p|;
    // the first product within 2γ₄|q3||p| (2-norm), carried by |q3⁻¹| = 1/|q3|, q3⁻¹ within γ₅ relative (2γ₅ for
    // the 2-norm of 4 entries), and the second product adds γ₄ per component
    const p = [0.3, -1.2, 2.5]
    const np = Math.hypot(...p)
    const productErr = (3 * gamma(4) + 2 * gamma(5)) * np
    const full = quat.multiply(quat.multiply(q3, [0, ...p]), quat.inverse(q3))
    expectClose(quat.rotate(q3, p), full.slice(1), ROTATE_ERR * np + productErr)
    expect(Math.abs(full[0])).toBeLessThanOrEqual(productErr)
    const fullInv = quat.multiply(quat.multiply(quat.inverse(q3), [0, ...p]), q3)
    expectClose(quat.rotateInverse(q3, p), fullInv.slice(1), ROTATE_ERR * np + productErr)
  })
  it("the lecture's rotation matrix of q, for rotations about z: [cos −sin 0; sin cos 0; 0 0 1]", () => {
    for (const t of [0.1, 1, 2, 3]) {
      const [c, s] = [Math.cos(t), Math.sin(t)]
      // q = [cos t/2, 0, 0, sin t/2] within u per entry (t/2 is exact): the entries move by ≤ 4·√2u; toMat3's own
      // bound; cos t and sin t within u
      const q = quat.fromAxisAngle([0, 0, 1], t)
      const tol = toMat3EntryBound(q) + MAT3_LIPSCHITZ * Math.SQRT2 * U + U
      expectClose(quat.toMat3(q), [c, -s, 0, s, c, 0, 0, 0, 1], tol)
    }
  })
  it('two rotations q1 then q2: (q2 q1) p (q2 q1)⁻¹ = q2 (q1 p q1⁻¹) q2⁻¹', () => {
    const q1 = quat.fromAxisAngle([1, 2, 3], 0.7)
    const q2 = quat.fromAxisAngle([-1, 0, 2], 1.9)
    const p = [1, -2, 0.5]
    // an instance of the property in quat.test.ts (measured there)
    expectClose(
      quat.rotate(quat.compose(q1, q2), p),
      quat.rotate(q2, quat.rotate(q1, p)),
      measured('rotateCompose') * Math.hypot(...p),
    )
    expect(quat.compose(q1, q2)).toEqual(quat.multiply(q2, q1))
    // and the matrix route agrees: M(q2 q1) = M(q2) M(q1). q2q1 is within 2γ₄ of the exact product (2-norm), which
    // moves its matrix by ≤ 4·2γ₄; each toMat3 within its entry bound e; M(q2)M(q1): the factors' errors are carried
    // by rows and columns of length 1 (≤ √3e each) and the product adds γ₃
    const e = Math.max(toMat3EntryBound(q1), toMat3EntryBound(q2), toMat3EntryBound(quat.compose(q1, q2)))
    expectClose(
      quat.toMat3(quat.compose(q1, q2)),
      mul(quat.toMat3(q2), quat.toMat3(q1)),
      e * (1 + 2 * Math.sqrt(3)) + MAT3_LIPSCHITZ * 2 * gamma(4) + gamma(3),
    )
  })
})

describe('§4 fixed angles: the interpolation example (0, 90, 0) → (90, 45, 90), x-y-z', () => {
  const start = [0, 90 * DEG, 0]
  const end = [90 * DEG, 45 * DEG, 90 * DEG]
  const qStart = angles.toQuat(start, 'xyz', 'fixed')
  const qEnd = angles.toQuat(end, 'xyz', 'fixed')

  it('fixed x-y-z means R = Rz(γ) Ry(β) Rx(α)', () => {
    const abc = [0.3, -1.1, 2.2]
    // the same factors multiplied in the same order: equal
    expectClose(angles.toMat3(abc, 'xyz', 'fixed'), mul(Rz(abc[2]), Ry(abc[1]), Rx(abc[0])), 0)
  })
  it('the end is the start rotated by 45° about the global x axis: R_end = Rx(45°)·R_start', () => {
    // each side: elementary rotations with entries within u (sin, cos), multiplied (γ₃ per product: rows and columns
    // have length 1), off by at most the sum of their angles' degErr; 3 + 3 factors, 2 + 2 products
    const angleSum = degErr(90 * DEG) * 3 + degErr(45 * DEG) * 2
    expectClose(
      angles.toMat3(end, 'xyz', 'fixed'),
      mul(Rx(45 * DEG), angles.toMat3(start, 'xyz', 'fixed')),
      angleSum + 6 * U + 4 * gamma(3),
    )
    expect(Math.abs(quat.angleBetween(qStart, qEnd) - 45 * DEG)).toBeLessThanOrEqual(
      angleErr(start, end, 45 * DEG),
    )
  })
  it('the naive midpoint is (45, 67.5, 45)', () => {
    // (1 − ½)·x + ½·y: halving is exact, one rounding of the sum (and 67.5·DEG rounds differently from the mean of
    // 90·DEG and 45·DEG by at most their degErr)
    expectClose(
      angles.lerp(start, end, 0.5),
      [45 * DEG, 67.5 * DEG, 45 * DEG],
      U * 1.6 + degErr(90 * DEG) + degErr(67.5 * DEG),
    )
  })
  it('the naive midpoint is 22.5° from the start, 32.96° from the end and 17.1° off the true midpoint', () => {
    const qNaive = angles.toQuat([45 * DEG, 67.5 * DEG, 45 * DEG], 'xyz', 'fixed')
    const qTrue = angles.toQuat([90 * DEG, 67.5 * DEG, 90 * DEG], 'xyz', 'fixed')
    expect(Math.abs(quat.angleBetween(qStart, qNaive) - 22.5 * DEG)).toBeLessThanOrEqual(
      angleErr(start, [45 * DEG, 67.5 * DEG, 45 * DEG], 22.5 * DEG),
    )
    expect(Math.abs(quat.angleBetween(qNaive, qEnd) / DEG - 32.96)).toBeLessThan(0.005)
    expect(Math.abs(quat.angleBetween(qNaive, qTrue) / DEG - 17.1)).toBeLessThan(0.05)
    // "45° apart in all": start → naive → end is 22.5° + 32.96° > 45°, a detour
    expect(quat.angleBetween(qStart, qNaive) + quat.angleBetween(qNaive, qEnd)).toBeGreaterThan(
      45 * DEG + 0.17,
    )
  })
  it('the true midpoint (slerp) is (90, 67.5, 90), 22.5° from both ends; along the path (90, 90 − 45t, 90)', () => {
    // slerp of qStart and qEnd (each within toQuatErr) follows its inputs' arc to within slerp's own error
    // (measured: slerp-props 'a(a⁻¹b)^t'), the angle between the results moves by twice the quaternions' errors
    const midAngles = [90 * DEG, 67.5 * DEG, 90 * DEG]
    const slerpErr = (t: number) =>
      ANGLE_BETWEEN_ERR +
      2 * (toQuatErr(start) + toQuatErr(end) + toQuatErr([90 * DEG, (90 - 45 * t) * DEG, 90 * DEG])) +
      2 * measured('slerpPower')
    const mid = quat.slerp(qStart, qEnd, 0.5)
    expect(quat.angleBetween(mid, angles.toQuat(midAngles, 'xyz', 'fixed'))).toBeLessThanOrEqual(
      slerpErr(0.5),
    )
    expect(Math.abs(quat.angleBetween(qStart, mid) - 22.5 * DEG)).toBeLessThanOrEqual(
      slerpErr(0.5) + degErr(22.5 * DEG),
    )
    expect(Math.abs(quat.angleBetween(mid, qEnd) - 22.5 * DEG)).toBeLessThanOrEqual(
      slerpErr(0.5) + degErr(22.5 * DEG),
    )
    for (const t of [0, 0.1, 0.25, 0.6, 0.9, 1]) {
      const onPath = angles.toQuat([90 * DEG, (90 - 45 * t) * DEG, 90 * DEG], 'xyz', 'fixed')
      expect(quat.angleBetween(quat.slerp(qStart, qEnd, t), onPath)).toBeLessThanOrEqual(slerpErr(t))
    }
  })
  it("erratum: the slide's expected (90, 22.5, 90) is 67.5° from the start, not 22.5°", () => {
    const qSlide = angles.toQuat([90 * DEG, 22.5 * DEG, 90 * DEG], 'xyz', 'fixed')
    expect(Math.abs(quat.angleBetween(qStart, qSlide) - 67.5 * DEG)).toBeLessThanOrEqual(
      angleErr(start, [90 * DEG, 22.5 * DEG, 90 * DEG], 67.5 * DEG),
    )
  })
  it('the start is in gimbal lock: (0, 90, 0) and (90, 90, 90) are the same orientation', () => {
    expect(angles.gimbalLock(start, 'xyz', 'fixed')).toMatchObject({ distance: 0, locked: true })
    expect(angles.gimbalLock(end, 'xyz', 'fixed').locked).toBe(false)
    // fl(π/2) − fl(45·DEG), exact (Sterbenz): within u + degErr(45°) of π/4, and 45·DEG within degErr(45°)
    expect(Math.abs(angles.gimbalLock(end, 'xyz', 'fixed').distance - 45 * DEG)).toBeLessThanOrEqual(
      U + 2 * degErr(45 * DEG),
    )
    const all90 = [90 * DEG, 90 * DEG, 90 * DEG]
    expect(quat.angleBetween(qStart, angles.toQuat(all90, 'xyz', 'fixed'))).toBeLessThanOrEqual(
      angleErr(start, all90, 0),
    )
    // the documented choice at the lock: c = 0, a carries the rotation (measured: angles-lock 'matrix' and 'b')
    for (const name of [start, all90]) {
      expectClose(
        angles.fromMat3(angles.toMat3(name, 'xyz', 'fixed'), 'xyz', 'fixed'),
        start,
        measured('lockMatrix') + measured('lockB') * (Math.PI / 2),
      )
    }
  })
  it('at β = 90°: Rz(γ)·Ry(90°)·Rx(α) = Rz(γ − α)·Ry(90°)', () => {
    for (const [a, g] of [
      [0.3, 1.1],
      [-2, 0.4],
      [1.5, -1.5],
    ]) {
      // as above: factors within u per entry, γ₃ per product; g − a rounds (u·|g − a| ≤ 4u) and cos 90·DEG is
      // degErr(90°) from 0
      const tol = 5 * U + 3 * gamma(3) + 4 * U + 2 * degErr(90 * DEG)
      expectClose(mul(Rz(g), Ry(90 * DEG), Rx(a)), mul(Rz(g - a), Ry(90 * DEG)), tol)
      expectClose(
        angles.toMat3([a, 90 * DEG, g], 'xyz', 'fixed'),
        angles.toMat3([0, 90 * DEG, g - a], 'xyz', 'fixed'),
        tol,
      )
    }
  })
  it('interpolating the angles from (90, 90, 90) instead follows the true arc', () => {
    for (const t of [0.2, 0.5, 0.8]) {
      const named = angles.lerp([90 * DEG, 90 * DEG, 90 * DEG], end, t)
      expect(
        quat.angleBetween(angles.toQuat(named, 'xyz', 'fixed'), quat.slerp(qStart, qEnd, t)),
      ).toBeLessThanOrEqual(angleErr(named, start, 0) + 2 * toQuatErr(end) + 2 * measured('slerpPower'))
    }
  })
})

describe('§5 Euler angles', () => {
  it('Euler x-y-z means R = Rx(α) Ry(β) Rz(γ)', () => {
    const abc = [0.3, -1.1, 2.2]
    expectClose(angles.toMat3(abc, 'xyz', 'euler'), mul(Rx(abc[0]), Ry(abc[1]), Rz(abc[2])), 0) // same products
  })
  it('Euler x-y-z (α, β, γ) = fixed z-y-x (γ, β, α), in every order: Euler ijk = fixed kji', () => {
    for (const order of angles.ORDERS) {
      const reversed = [...order].reverse().join('') as typeof order
      const abc = [0.4, 1.2, -2.7]
      // one product of the same three factors in the same order, however it is named: equal
      expectClose(
        angles.toMat3(abc, order, 'euler'),
        angles.toMat3([abc[2], abc[1], abc[0]], reversed, 'fixed'),
        0,
      )
      expectClose(
        angles.toMat3(abc, order, 'euler'),
        mul(R(order[0], abc[0]), R(order[1], abc[1]), R(order[2], abc[2])),
        0,
      )
      expectClose(
        angles.toMat3(abc, order, 'fixed'),
        mul(R(order[2], abc[2]), R(order[1], abc[1]), R(order[0], abc[0])),
        0,
      )
    }
  })
  it('rotations about the local axes, one at a time, give Rx(α)Ry(β)Rz(γ): R″z(γ) R′y(β) Rx(α)', () => {
    const [a, b, c] = [0.7, -0.4, 1.9]
    const first = Rx(a)
    const yLocal = mulVec(first, [0, 1, 0]) // the local y axis after the first rotation
    const second = mul(mat3.rotationAxis(yLocal, b), first)
    const zLocal = mulVec(second, [0, 0, 1])
    const third = mul(mat3.rotationAxis(zLocal, c), second)
    // three factors (Rx within u per entry, two rotationAxis within RODRIGUES_ERR, their axes yLocal within u and
    // zLocal within 2u + γ₃ per entry, ×√3 for the 2-norm and ×2 for the entries), two products (γ₃ each);
    // toMat3: three factors within u, two products
    const axesErr = 2 * Math.sqrt(3) * (U + 2 * U + gamma(3))
    expectClose(
      third,
      angles.toMat3([a, b, c], 'xyz', 'euler'),
      U + 2 * RODRIGUES_ERR + axesErr + 2 * gamma(3) + 3 * U + 2 * gamma(3),
    )
    // R′y(β) = Rx(α) Ry(β) Rx(−α): rotationAxis with its axis within u per entry; three factors within u, two products
    expectClose(
      mat3.rotationAxis(yLocal, b),
      mul(Rx(a), Ry(b), Rx(-a)),
      RODRIGUES_ERR + 2 * Math.sqrt(3) * U + 3 * U + 2 * gamma(3),
    )
  })
  it('Euler x-y-z has gimbal lock at β = ±90° like fixed angles', () => {
    expect(angles.gimbalLock([0.2, -90 * DEG, 1], 'xyz', 'euler').locked).toBe(true)
    expect(angles.gimbalLock([0.2, 90 * DEG, 1], 'zyx', 'fixed').locked).toBe(true)
  })
})

describe('§6 axis and angle: the lecture interpolation', () => {
  it('B = A1 × A2, φ = ∠(A1, A2), A_k = R_B(kφ) A1, θ_k = (1 − k)θ1 + kθ2', () => {
    const A1 = [1, 0, 0],
      A2 = [0, 0.6, 0.8]
    const B = [0, -0.8, 0.6] // A1 × A2, by hand
    for (const k of [0, 0.25, 0.5, 1]) {
      const r = axisAngle.interpolate(A1, 0.5, A2, 2.5, k)
      const expected = mulVec(mat3.rotationAxis(B, (k * Math.PI) / 2), A1)
      // B = A1 × A2 is exact here and φ = atan2(hypot(0.8, 0.6), 0) = fl(π/2); both sides rotate A1 = e_x about B̂
      // by fl(kπ/2): interpolate as cos·A1 + sin·(B̂ × A1) normalized (B̂ within 3u, 3 roundings, normalization 3u),
      // the reference by rotationAxis (RODRIGUES_ERR) times e_x (exact)
      expectClose(r.axis, expected, RODRIGUES_ERR + 9 * U)
      expect(r.angle).toBe((1 - k) * 0.5 + k * 2.5) // the lecture's θ_k, evaluated the same way
    }
    // k = 1: cos(fl(π/2)) ≤ u and sin(fl(π/2)) = 1, B̂ × A1 within 3u of A2, normalized (3u)
    expectClose(axisAngle.interpolate(A1, 0.5, A2, 2.5, 1).axis, A2, 7 * U)
  })
  it('parallel axes (B = 0): the axis stays put', () => {
    const r = axisAngle.interpolate([0, 2, 0], 1, [0, 5, 0], 3, 0.3)
    expect(r.axis).toEqual([0, 1, 0])
    // (1 − 0.3)·1 + 0.3·3 rounds 0.7 and 0.9 (with the literals' own rounding) and their sum: ≤ 3u·1.6
    expect(Math.abs(r.angle - 1.6)).toBeLessThanOrEqual(3 * U * 1.6)
  })
})

describe('§2 orthonormalization', () => {
  // A rotation with rounding-like noise (not orthonormal any more).
  const noisy = angles.toMat3([0.3, 0.5, 0.7], 'xyz', 'fixed').map((x, i) => x + 1e-3 * Math.sin(7 * i + 1))

  it("erratum: the slide's literal step 3 (row1 × row3) gives det −1, the fix (row3 × row1) det +1", () => {
    // instances of the orthonormalize property in basics.test.ts (measured there)
    expect(Math.abs(det(orthonormalize(noisy, { method: 'slide-literal' })) + 1)).toBeLessThanOrEqual(
      measured('det'),
    )
    expect(Math.abs(det(orthonormalize(noisy)) - 1)).toBeLessThanOrEqual(measured('det'))
    expect(Math.abs(det(orthonormalize(noisy, { by: 'columns' })) - 1)).toBeLessThanOrEqual(measured('det'))
  })
  it('the result is orthonormal, and on rows and on columns the results differ', () => {
    const rows = orthonormalize(noisy, { by: 'rows' })
    const cols = orthonormalize(noisy, { by: 'columns' })
    expect(mat3.orthonormalityError(noisy)).toBeGreaterThan(1e-3)
    expect(mat3.orthonormalityError(rows)).toBeLessThanOrEqual(measured('orthonormal'))
    expect(mat3.orthonormalityError(cols)).toBeLessThanOrEqual(measured('orthonormal'))
    expect(Math.max(...rows.map((x, i) => Math.abs(x - cols[i])))).toBeGreaterThan(1e-4)
  })
  it("the lecture's steps: row 1 keeps its direction, row 3 ∥ row1 × row2", () => {
    const out = orthonormalize(noisy)
    const r1 = noisy.slice(0, 3)
    const n1 = Math.hypot(...r1)
    expectClose(
      out.slice(0, 3),
      r1.map((x) => x / n1),
      2 * NORMALIZE_ERR, // two normalizations of the same row, 3u each
    )
    const c = [
      r1[1] * noisy[5] - r1[2] * noisy[4],
      r1[2] * noisy[3] - r1[0] * noisy[5],
      r1[0] * noisy[4] - r1[1] * noisy[3],
    ]
    const nc = Math.hypot(...c)
    // each side a cross product (γ₂|a||b| per entry; the rows are within 1e-3 of orthonormal, so |a × b| ≈ |a||b|)
    // and a normalization (3u); row 2's orthogonalization stays in the plane of rows 1 and 2 and moves the cross
    // product's direction only by its own rounding (γ₃)
    expectClose(
      out.slice(6, 9),
      c.map((x) => x / nc),
      2 * (1.01 * gamma(2) + NORMALIZE_ERR) + gamma(3),
    )
  })
  it('uniform scale: the rows get the first row length or the mean length', () => {
    const scaled = noisy.map((x) => 3 * x)
    const rowLen = (m: number[], r: number) => Math.hypot(m[3 * r], m[3 * r + 1], m[3 * r + 2])
    const first = orthonormalize(scaled, { scale: 'first' })
    const mean = orthonormalize(scaled, { scale: 'mean' })
    const want = (rowLen(scaled, 0) + rowLen(scaled, 1) + rowLen(scaled, 2)) / 3
    for (let r = 0; r < 3; r++) {
      // a unit row (3u) times the length (u), measured by hypot (2u) on both sides: 8u relative; the mean adds the
      // three lengths' 2u and its own sum and division (3u)
      expect(Math.abs(rowLen(first, r) - rowLen(scaled, 0))).toBeLessThanOrEqual(8 * U * rowLen(scaled, 0))
      expect(Math.abs(rowLen(mean, r) - want)).toBeLessThanOrEqual(13 * U * want)
    }
    // 3·noisy rounds (u per entry), then the same orthonormalization: its directions move by ≤ 2u; the scale out and
    // back in adds 2u, both sides' normalizations 3u each
    expectClose(
      first.map((x) => x / rowLen(scaled, 0)),
      orthonormalize(noisy),
      2 * NORMALIZE_ERR + 4 * U,
    )
  })
  it('Gram–Schmidt on the columns recovers R from R·S (non-uniform scale applied first) plus noise', () => {
    const Rot = angles.toMat3([0.9, -0.2, 0.4], 'zyx', 'euler')
    const S = [2, 0, 0, 0, 0.5, 0, 0, 0, 3]
    const noise = [0, 1, 2, 3, 4, 5, 6, 7, 8].map((i) => 1e-9 * Math.cos(3 * i))
    const RS = mul(Rot, S).map((x, i) => x + noise[i])
    const gs = orthonormalize(RS, { by: 'columns', method: 'gram-schmidt' })
    // not rounding but the noise: the Q factor of A = R·S moves by ≤ √2·‖A⁻¹‖₂·‖ΔA‖_F to first order (Sun 1991,
    // "Perturbation bounds for the Cholesky and QR factorizations"), ‖A⁻¹‖₂ = 1/0.5
    expectClose(gs, Rot, Math.SQRT2 * 2 * Math.hypot(...noise))
    // the lecture recipe on rows does not recover it: rows of R·S are not orthogonal
    expect(Math.max(...orthonormalize(RS).map((x, i) => Math.abs(x - Rot[i])))).toBeGreaterThan(0.1)
  })
  it('an orthonormal input comes back unchanged (rows, columns, Gram–Schmidt)', () => {
    const Rot = angles.toMat3([0.1, 0.2, 0.3], 'xyz', 'euler')
    for (const by of ['rows', 'columns'] as const) {
      for (const method of ['lecture', 'gram-schmidt'] as const)
        expectClose(orthonormalize(Rot, { by, method }), Rot, measured('idempotent')) // as in basics.test.ts
    }
    expectClose(transposed(Rot), mat3.transpose(Rot), 0)
  })
})

describe('§1 and §3 precision', () => {
  it('float32 spacing: 0.0625 m at 1e6 m (1000 km: 6.25 cm) and 1 m at 1e7 m (10 000 km)', () => {
    expect(precision.spacing(1e6, precision.FLOAT32_BITS)).toBe(0.0625)
    expect(precision.spacing(1e7, precision.FLOAT32_BITS)).toBe(1)
    // and they are the real float32 gaps: 1e6 + spacing/2 is a tie, rounding to even
    expect(Math.fround(1e6 + 0.0625)).toBe(1e6 + 0.0625)
    expect(Math.fround(1e6 + 0.03)).toBe(1e6)
    expect(Math.fround(1e7 + 1)).toBe(1e7 + 1)
    expect(Math.fround(1e7 + 0.4)).toBe(1e7)
  })
  it('float32 has ~7 significant digits: relative spacing 2^-23 ≈ 1.19e-7', () => {
    expect(precision.spacing(1, 23)).toBe(2 ** -23)
    // the lecture's 1.19e-7 is 2⁻²³ to 3 significant digits: within half a unit of the third
    expect(Math.abs(precision.spacing(1, 23) - 1.19e-7)).toBeLessThanOrEqual(0.005e-7)
  })
  it('the moon: rotating incrementally drifts in float32, building the matrix afresh does not accumulate', () => {
    const round = precision.makeRounder(precision.FLOAT32_BITS)
    const r = 384_400 // km
    const step = 5 * DEG
    const Rdy = precision.roundArrayInto(new Array<number>(9), Ry(step), round)
    const frames = 72 * 200 // 200 orbits
    // (a) rotate the point incrementally
    const p = [r, 0, 0]
    // (b) update the matrix incrementally
    let M = [1, 0, 0, 0, 1, 0, 0, 0, 1]
    let worstA = 0,
      worstB = 0,
      worstC = 0,
      errAt150 = 0
    for (let f = 1; f <= frames; f++) {
      precision.applyMat3Into(p, Rdy, p, round)
      M = precision.multiplyMat3Into(M, M, Rdy, round)
      const pb = precision.applyMat3Into([0, 0, 0], M, [r, 0, 0], round)
      // (c) afresh, with the step count reduced mod 72 (digest: keep y an integer count of steps)
      const Rc = precision.roundArrayInto(new Array<number>(9), Ry((f % 72) * step), round)
      const pc = precision.applyMat3Into([0, 0, 0], Rc, [r, 0, 0], round)
      worstA = Math.max(worstA, Math.abs(Math.hypot(...p) - r) / r)
      worstB = Math.max(worstB, Math.abs(Math.hypot(...pb) - r) / r)
      worstC = Math.max(worstC, Math.abs(Math.hypot(...pc) - r) / r)
      if (f === 72 * 150) errAt150 = mat3.orthonormalityError(M)
    }
    // (c) stays within a few float32 roundings of r; (a) and (b) drift well beyond that
    expect(worstC).toBeLessThan(4 * 2 ** -24)
    expect(worstA).toBeGreaterThan(10 * worstC)
    expect(worstB).toBeGreaterThan(10 * worstC)
    // the digest: (a) ~1e-5 of r, (b) ~2e-4 of r, ‖RᵀR − I‖ ~ 6e-4 (to within a factor of 2)
    expect(worstA).toBeGreaterThan(0.5e-5)
    expect(worstA).toBeLessThan(2e-5)
    expect(worstB).toBeGreaterThan(1e-4)
    expect(worstB).toBeLessThan(4e-4)
    const err = mat3.orthonormalityError(M)
    expect(err).toBeGreaterThan(3e-4)
    expect(err).toBeLessThan(1.2e-3)
    // the rounded iteration became periodic (within 133 orbits), so the error stopped growing
    expect(err).toBe(errAt150)
  })
})
