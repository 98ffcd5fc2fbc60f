/**
 * Every number and claim of the lecture digest (/work/shared/lecture/DIGEST.md), checked against the math core.
 * Expected values come from the lecture or are computed independently here (helpers.ts), never from src/math.
 */
import { describe, expect, it } from 'vitest'
import { angles, axisAngle, mat3, orthonormalize, precision, quat } from '../../src/math'
import { DEG, R, Rx, Ry, Rz, det, expectClose, mul, mulVec, transposed } from './helpers'

const qa = [2, -2, 3, -4]
const qb = [1, -2, 5, -6]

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
    expect(quat.norm(quat.multiply(qa, qb))).toBeCloseTo(Math.sqrt(33 * 66), 13)
  })
  it('inverse q⁻¹ = q*/|q|²: qa⁻¹ = [2, 2, −3, 4]/33 and (qa qb)⁻¹ = qb⁻¹ qa⁻¹', () => {
    expectClose(quat.inverse(qa), [2 / 33, 2 / 33, -3 / 33, 4 / 33], 1e-17)
    expectClose(quat.inverse(quat.multiply(qa, qb)), quat.multiply(quat.inverse(qb), quat.inverse(qa)), 1e-17)
  })
  it('q = [cos θ/2, sin θ/2 · v̂] rotates p by θ as q p q⁻¹; q⁻¹ p q rotates by −θ', () => {
    const q = quat.fromAxisAngle([0, 0, 1], 90 * DEG)
    expectClose(quat.rotate(q, [1, 0, 0]), [0, 1, 0], 4e-16)
    expectClose(quat.rotateInverse(q, [1, 0, 0]), [0, -1, 0], 4e-16)
    // an oblique axis: 120° about (1,1,1) permutes the axes x → y → z → x
    const q3 = quat.fromAxisAngle([1, 1, 1], 120 * DEG)
    expectClose(quat.rotate(q3, [1, 0, 0]), [0, 1, 0], 1e-15)
    expectClose(quat.rotateInverse(q3, [1, 0, 0]), [0, 0, 1], 1e-15)
    // the product written out: [0, p'] = q [0, p] q⁻¹
    const p = [0.3, -1.2, 2.5]
    const full = quat.multiply(quat.multiply(q3, [0, ...p]), quat.inverse(q3))
    expectClose(quat.rotate(q3, p), full.slice(1), 1e-15)
    expect(Math.abs(full[0])).toBeLessThan(1e-15)
    const fullInv = quat.multiply(quat.multiply(quat.inverse(q3), [0, ...p]), q3)
    expectClose(quat.rotateInverse(q3, p), fullInv.slice(1), 1e-15)
  })
  it("the lecture's rotation matrix of q, for rotations about z: [cos −sin 0; sin cos 0; 0 0 1]", () => {
    for (const t of [0.1, 1, 2, 3]) {
      const [c, s] = [Math.cos(t), Math.sin(t)]
      expectClose(quat.toMat3(quat.fromAxisAngle([0, 0, 1], t)), [c, -s, 0, s, c, 0, 0, 0, 1], 2e-16)
    }
  })
  it('two rotations q1 then q2: (q2 q1) p (q2 q1)⁻¹ = q2 (q1 p q1⁻¹) q2⁻¹', () => {
    const q1 = quat.fromAxisAngle([1, 2, 3], 0.7)
    const q2 = quat.fromAxisAngle([-1, 0, 2], 1.9)
    const p = [1, -2, 0.5]
    expectClose(quat.rotate(quat.compose(q1, q2), p), quat.rotate(q2, quat.rotate(q1, p)), 1e-15)
    expect(quat.compose(q1, q2)).toEqual(quat.multiply(q2, q1))
    // and the matrix route agrees: M(q2 q1) = M(q2) M(q1)
    expectClose(quat.toMat3(quat.compose(q1, q2)), mul(quat.toMat3(q2), quat.toMat3(q1)), 1e-15)
  })
})

describe('§4 fixed angles: the interpolation example (0, 90, 0) → (90, 45, 90), x-y-z', () => {
  const start = [0, 90 * DEG, 0]
  const end = [90 * DEG, 45 * DEG, 90 * DEG]
  const qStart = angles.toQuat(start, 'xyz', 'fixed')
  const qEnd = angles.toQuat(end, 'xyz', 'fixed')

  it('fixed x-y-z means R = Rz(γ) Ry(β) Rx(α)', () => {
    const abc = [0.3, -1.1, 2.2]
    expectClose(angles.toMat3(abc, 'xyz', 'fixed'), mul(Rz(abc[2]), Ry(abc[1]), Rx(abc[0])), 4e-16)
  })
  it('the end is the start rotated by 45° about the global x axis: R_end = Rx(45°)·R_start', () => {
    expectClose(
      angles.toMat3(end, 'xyz', 'fixed'),
      mul(Rx(45 * DEG), angles.toMat3(start, 'xyz', 'fixed')),
      4e-16,
    )
    expect(quat.angleBetween(qStart, qEnd) / DEG).toBeCloseTo(45, 12)
  })
  it('the naive midpoint is (45, 67.5, 45)', () => {
    expectClose(angles.lerp(start, end, 0.5), [45 * DEG, 67.5 * DEG, 45 * DEG], 1e-15)
  })
  it('the naive midpoint is 22.5° from the start, 32.96° from the end and 17.1° off the true midpoint', () => {
    const qNaive = angles.toQuat([45 * DEG, 67.5 * DEG, 45 * DEG], 'xyz', 'fixed')
    const qTrue = angles.toQuat([90 * DEG, 67.5 * DEG, 90 * DEG], 'xyz', 'fixed')
    expect(quat.angleBetween(qStart, qNaive) / DEG).toBeCloseTo(22.5, 10)
    expect(Math.abs(quat.angleBetween(qNaive, qEnd) / DEG - 32.96)).toBeLessThan(0.005)
    expect(Math.abs(quat.angleBetween(qNaive, qTrue) / DEG - 17.1)).toBeLessThan(0.05)
    // "45° apart in all": start → naive → end is 22.5° + 32.96° > 45°, a detour
    expect(quat.angleBetween(qStart, qNaive) + quat.angleBetween(qNaive, qEnd)).toBeGreaterThan(
      45 * DEG + 0.17,
    )
  })
  it('the true midpoint (slerp) is (90, 67.5, 90), 22.5° from both ends; along the path (90, 90 − 45t, 90)', () => {
    const mid = quat.slerp(qStart, qEnd, 0.5)
    expect(
      quat.angleBetween(mid, angles.toQuat([90 * DEG, 67.5 * DEG, 90 * DEG], 'xyz', 'fixed')),
    ).toBeLessThan(1e-15)
    expect(quat.angleBetween(qStart, mid) / DEG).toBeCloseTo(22.5, 12)
    expect(quat.angleBetween(mid, qEnd) / DEG).toBeCloseTo(22.5, 12)
    for (const t of [0, 0.1, 0.25, 0.6, 0.9, 1]) {
      const onPath = angles.toQuat([90 * DEG, (90 - 45 * t) * DEG, 90 * DEG], 'xyz', 'fixed')
      expect(quat.angleBetween(quat.slerp(qStart, qEnd, t), onPath)).toBeLessThan(2e-15)
    }
  })
  it("erratum: the slide's expected (90, 22.5, 90) is 67.5° from the start, not 22.5°", () => {
    const qSlide = angles.toQuat([90 * DEG, 22.5 * DEG, 90 * DEG], 'xyz', 'fixed')
    expect(quat.angleBetween(qStart, qSlide) / DEG).toBeCloseTo(67.5, 11)
  })
  it('the start is in gimbal lock: (0, 90, 0) and (90, 90, 90) are the same orientation', () => {
    expect(angles.gimbalLock(start, 'xyz', 'fixed')).toMatchObject({ distance: 0, locked: true })
    expect(angles.gimbalLock(end, 'xyz', 'fixed').locked).toBe(false)
    expect(angles.gimbalLock(end, 'xyz', 'fixed').distance).toBeCloseTo(45 * DEG, 15)
    expect(
      quat.angleBetween(qStart, angles.toQuat([90 * DEG, 90 * DEG, 90 * DEG], 'xyz', 'fixed')),
    ).toBeLessThan(1e-15)
    // the documented choice at the lock: c = 0, a carries the rotation
    for (const name of [start, [90 * DEG, 90 * DEG, 90 * DEG]]) {
      expectClose(angles.fromMat3(angles.toMat3(name, 'xyz', 'fixed'), 'xyz', 'fixed'), start, 1e-15)
    }
  })
  it('at β = 90°: Rz(γ)·Ry(90°)·Rx(α) = Rz(γ − α)·Ry(90°)', () => {
    for (const [a, g] of [
      [0.3, 1.1],
      [-2, 0.4],
      [1.5, -1.5],
    ]) {
      expectClose(mul(Rz(g), Ry(90 * DEG), Rx(a)), mul(Rz(g - a), Ry(90 * DEG)), 1e-15)
      expectClose(
        angles.toMat3([a, 90 * DEG, g], 'xyz', 'fixed'),
        angles.toMat3([0, 90 * DEG, g - a], 'xyz', 'fixed'),
        1e-15,
      )
    }
  })
  it('interpolating the angles from (90, 90, 90) instead follows the true arc', () => {
    for (const t of [0.2, 0.5, 0.8]) {
      const named = angles.toQuat(angles.lerp([90 * DEG, 90 * DEG, 90 * DEG], end, t), 'xyz', 'fixed')
      expect(quat.angleBetween(named, quat.slerp(qStart, qEnd, t))).toBeLessThan(2e-15)
    }
  })
})

describe('§5 Euler angles', () => {
  it('Euler x-y-z means R = Rx(α) Ry(β) Rz(γ)', () => {
    const abc = [0.3, -1.1, 2.2]
    expectClose(angles.toMat3(abc, 'xyz', 'euler'), mul(Rx(abc[0]), Ry(abc[1]), Rz(abc[2])), 4e-16)
  })
  it('Euler x-y-z (α, β, γ) = fixed z-y-x (γ, β, α), in every order: Euler ijk = fixed kji', () => {
    for (const order of angles.ORDERS) {
      const reversed = [...order].reverse().join('') as typeof order
      const abc = [0.4, 1.2, -2.7]
      expectClose(
        angles.toMat3(abc, order, 'euler'),
        angles.toMat3([abc[2], abc[1], abc[0]], reversed, 'fixed'),
        1e-15,
      )
      expectClose(
        angles.toMat3(abc, order, 'euler'),
        mul(R(order[0], abc[0]), R(order[1], abc[1]), R(order[2], abc[2])),
        1e-15,
      )
      expectClose(
        angles.toMat3(abc, order, 'fixed'),
        mul(R(order[2], abc[2]), R(order[1], abc[1]), R(order[0], abc[0])),
        1e-15,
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
    expectClose(third, angles.toMat3([a, b, c], 'xyz', 'euler'), 1e-15)
    // R′y(β) = Rx(α) Ry(β) Rx(−α)
    expectClose(mat3.rotationAxis(yLocal, b), mul(Rx(a), Ry(b), Rx(-a)), 1e-15)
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
      expectClose(r.axis, expected, 1e-15)
      expect(r.angle).toBeCloseTo((1 - k) * 0.5 + k * 2.5, 15)
    }
    expectClose(axisAngle.interpolate(A1, 0.5, A2, 2.5, 1).axis, A2, 1e-15)
  })
  it('parallel axes (B = 0): the axis stays put', () => {
    const r = axisAngle.interpolate([0, 2, 0], 1, [0, 5, 0], 3, 0.3)
    expect(r.axis).toEqual([0, 1, 0])
    expect(r.angle).toBeCloseTo(1.6, 15)
  })
})

describe('§2 orthonormalization', () => {
  // A rotation with rounding-like noise (not orthonormal any more).
  const noisy = angles.toMat3([0.3, 0.5, 0.7], 'xyz', 'fixed').map((x, i) => x + 1e-3 * Math.sin(7 * i + 1))

  it("erratum: the slide's literal step 3 (row1 × row3) gives det −1, the fix (row3 × row1) det +1", () => {
    expect(det(orthonormalize(noisy, { method: 'slide-literal' }))).toBeCloseTo(-1, 14)
    expect(det(orthonormalize(noisy))).toBeCloseTo(1, 14)
    expect(det(orthonormalize(noisy, { by: 'columns' }))).toBeCloseTo(1, 14)
  })
  it('the result is orthonormal, and on rows and on columns the results differ', () => {
    const rows = orthonormalize(noisy, { by: 'rows' })
    const cols = orthonormalize(noisy, { by: 'columns' })
    expect(mat3.orthonormalityError(noisy)).toBeGreaterThan(1e-3)
    expect(mat3.orthonormalityError(rows)).toBeLessThan(1e-15)
    expect(mat3.orthonormalityError(cols)).toBeLessThan(1e-15)
    expect(Math.max(...rows.map((x, i) => Math.abs(x - cols[i])))).toBeGreaterThan(1e-4)
  })
  it("the lecture's steps: row 1 keeps its direction, row 3 ∥ row1 × row2", () => {
    const out = orthonormalize(noisy)
    const r1 = noisy.slice(0, 3)
    const n1 = Math.hypot(...r1)
    expectClose(
      out.slice(0, 3),
      r1.map((x) => x / n1),
      1e-16,
    )
    const c = [
      r1[1] * noisy[5] - r1[2] * noisy[4],
      r1[2] * noisy[3] - r1[0] * noisy[5],
      r1[0] * noisy[4] - r1[1] * noisy[3],
    ]
    const nc = Math.hypot(...c)
    expectClose(
      out.slice(6, 9),
      c.map((x) => x / nc),
      1e-15,
    )
  })
  it('uniform scale: the rows get the first row length or the mean length', () => {
    const scaled = noisy.map((x) => 3 * x)
    const rowLen = (m: number[], r: number) => Math.hypot(m[3 * r], m[3 * r + 1], m[3 * r + 2])
    const first = orthonormalize(scaled, { scale: 'first' })
    const mean = orthonormalize(scaled, { scale: 'mean' })
    const want = (rowLen(scaled, 0) + rowLen(scaled, 1) + rowLen(scaled, 2)) / 3
    for (let r = 0; r < 3; r++) {
      expect(rowLen(first, r)).toBeCloseTo(rowLen(scaled, 0), 14)
      expect(rowLen(mean, r)).toBeCloseTo(want, 14)
    }
    expectClose(
      first.map((x) => x / rowLen(scaled, 0)),
      orthonormalize(noisy),
      1e-15,
    )
  })
  it('Gram–Schmidt on the columns recovers R from R·S (non-uniform scale applied first) plus noise', () => {
    const Rot = angles.toMat3([0.9, -0.2, 0.4], 'zyx', 'euler')
    const S = [2, 0, 0, 0, 0.5, 0, 0, 0, 3]
    const RS = mul(Rot, S).map((x, i) => x + 1e-9 * Math.cos(3 * i))
    const gs = orthonormalize(RS, { by: 'columns', method: 'gram-schmidt' })
    expectClose(gs, Rot, 2e-9)
    // the lecture recipe on rows does not recover it: rows of R·S are not orthogonal
    expect(Math.max(...orthonormalize(RS).map((x, i) => Math.abs(x - Rot[i])))).toBeGreaterThan(0.1)
  })
  it('an orthonormal input comes back unchanged (rows, columns, Gram–Schmidt)', () => {
    const Rot = angles.toMat3([0.1, 0.2, 0.3], 'xyz', 'euler')
    for (const by of ['rows', 'columns'] as const) {
      for (const method of ['lecture', 'gram-schmidt'] as const)
        expectClose(orthonormalize(Rot, { by, method }), Rot, 1e-15)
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
    expect(precision.spacing(1, 23)).toBeCloseTo(1.19e-7, 9)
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
