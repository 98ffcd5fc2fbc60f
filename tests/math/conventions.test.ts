/**
 * The math core's documented choices, each at the one input where another choice would show: the sign of a 180°
 * quaternion, no sign flip for orthogonal slerp inputs, every row and column index, the Gram matrix's off-diagonal
 * entries. Expected values are worked by hand from the definitions (integers and halves, exact in float64).
 */
import { describe, expect, it } from 'vitest'
import { mat3, quat } from '../../src/math'
import { U, fromMat3Bound } from './helpers'

describe('quat.fromMat3 at exactly 180°: s = 0, and the largest component of the vector part is positive', () => {
  it('about x, y and z', () => {
    // Rotation by π about a coordinate axis: +1 on that axis' diagonal entry, −1 on the other two.
    expect(quat.fromMat3([1, 0, 0, 0, -1, 0, 0, 0, -1])).toEqual([0, 1, 0, 0])
    expect(quat.fromMat3([-1, 0, 0, 0, 1, 0, 0, 0, -1])).toEqual([0, 0, 1, 0])
    expect(quat.fromMat3([-1, 0, 0, 0, -1, 0, 0, 0, 1])).toEqual([0, 0, 0, 1])
  })
  it('about (2, −1, 2)/3, whose largest component is x and z alike, and (−1, 2, 2)/3', () => {
    // R = 2nnᵀ − I: for n = (2, −1, 2)/3, 2nnᵀ = (2/9)[4 −2 4; −2 1 −2; 4 −2 4]. The trace is −1, so Shepperd takes
    // the largest diagonal entry, m00 = m22 = 8/9 − 1 = −1/9 (a tie between x and z: x is taken first).
    const R1 = [8 / 9 - 1, -4 / 9, 8 / 9, -4 / 9, 2 / 9 - 1, -4 / 9, 8 / 9, -4 / 9, 8 / 9 - 1]
    const q1 = quat.fromMat3(R1)
    // q = ±[0, n]; x chosen, so x > 0: [0, 2/3, −1/3, 2/3]. Each entry is a ninth rounded once (u/2), less 1 on the
    // diagonal (exact, Sterbenz): entries within u of R, hence fromMat3Bound(u); the reference thirds round by u/2.
    const tol = fromMat3Bound(U) + U / 2
    expect(q1[0]).toBe(0)
    expect(q1[1]).toBeGreaterThan(0)
    for (const [i, v] of [0, 2 / 3, -1 / 3, 2 / 3].entries())
      expect(Math.abs(q1[i] - v)).toBeLessThanOrEqual(tol)
    const R2 = [2 / 9 - 1, -4 / 9, -4 / 9, -4 / 9, 8 / 9 - 1, 8 / 9, -4 / 9, 8 / 9, 8 / 9 - 1]
    const q2 = quat.fromMat3(R2)
    expect(q2[0]).toBe(0)
    expect(q2[2]).toBeGreaterThan(0)
    for (const [i, v] of [0, -1 / 3, 2 / 3, 2 / 3].entries())
      expect(Math.abs(q2[i] - v)).toBeLessThanOrEqual(tol)
  })
})

describe('quat.slerp of orthogonal quaternions (a·b = 0 exactly)', () => {
  it('does not flip b: the sign flip is for a·b < 0 only', () => {
    // a = 1, b = i: the path is [cos(πt/2), sin(πt/2), 0, 0]; flipping b would give −sin.
    const mid = quat.slerp([1, 0, 0, 0], [0, 1, 0, 0], 0.5)
    expect(mid[1]).toBeGreaterThan(0)
    // θ = acos(0) is within an ulp (2u) of π/2, so tθ within u of π/4; cos and sin add an ulp each (u
    // below 1), and the products with the exact 1 and 0 entries add nothing: 2u, and √½'s own rounding u/2.
    expect(Math.abs(mid[0] - Math.SQRT1_2)).toBeLessThanOrEqual(2.5 * U)
    expect(Math.abs(mid[1] - Math.SQRT1_2)).toBeLessThanOrEqual(2.5 * U)
    expect(quat.slerp([0, 0, 1, 0], [0, 0, 0, 1], 1)[3]).toBeGreaterThan(0) // b itself, not −b
  })
})

describe('mat3 parts', () => {
  const m = [1, 2, 3, 4, 5, 6, 7, 8, 9]
  it('every row and every column', () => {
    expect([0, 1, 2].map((i) => mat3.row(m, i))).toEqual([
      [1, 2, 3],
      [4, 5, 6],
      [7, 8, 9],
    ])
    expect([0, 1, 2].map((j) => mat3.column(m, j))).toEqual([
      [1, 4, 7],
      [2, 5, 8],
      [3, 6, 9],
    ])
    expect(() => mat3.column(m, 3)).toThrow(RangeError)
  })
  it('clone is a plain copy, also of a Float32Array', () => {
    const c = mat3.clone(new Float32Array(m))
    expect(Array.isArray(c)).toBe(true)
    expect(c).toEqual(m)
    expect(mat3.multiplyScalar(m, -0.5)).toEqual(m.map((x) => -x / 2))
    expect(mat3.transpose(m)).toEqual([1, 4, 7, 2, 5, 8, 3, 6, 9])
  })
  it('determinant by cofactors, each of its six products', () => {
    // det [2 −3 1; 2 0 −1; 1 4 5] = 2(0 + 4) + 3(10 + 1) + 1(8 − 0) = 49
    expect(mat3.determinant([2, -3, 1, 2, 0, -1, 1, 4, 5])).toBe(49)
    // a permutation matrix of each sign
    expect(mat3.determinant([0, 1, 0, 0, 0, 1, 1, 0, 0])).toBe(1)
    expect(mat3.determinant([0, 1, 0, 1, 0, 0, 0, 0, 1])).toBe(-1)
    expect(mat3.determinant([0, 0, 1, 0, 1, 0, 1, 0, 0])).toBe(-1)
  })
  it('orthonormalityError counts the off-diagonal entries of MᵀM − I', () => {
    // Columns (1, 0, 0), (1, 1, 0), (0, 0, 1): MᵀM − I = [0 1 0; 1 1 0; 0 0 0], Frobenius norm √3.
    expect(mat3.orthonormalityError([1, 1, 0, 0, 1, 0, 0, 0, 1])).toBe(Math.sqrt(3))
    // Columns (0, 0, 2), (0, 1, 0), (1, 0, 0): MᵀM − I = diag(3, 0, 0): 3.
    expect(mat3.orthonormalityError([0, 0, 1, 0, 1, 0, 2, 0, 0])).toBe(3)
  })
})

describe('quat: the paths that only unusual inputs take', () => {
  it('nlerp flips b when a·b < 0 (the shorter arc, as slerp), unless shortest is false', () => {
    // b = −(rotation by 0.5 about z): the same orientation as +that rotation, so the default path is the short one.
    const a = [1, 0, 0, 0]
    const b = [-Math.cos(0.25), 0, 0, -Math.sin(0.25)]
    const short = quat.nlerp(a, b, 0.5)
    // normalize((a + (−b))/2) = [cos 0.125, 0, 0, sin 0.125]: a few roundings of values ≤ 1 (sum, halving, the norm)
    expect(Math.abs(short[0] - Math.cos(0.125))).toBeLessThanOrEqual(8 * U)
    expect(Math.abs(short[3] - Math.sin(0.125))).toBeLessThanOrEqual(8 * U)
    const long = quat.nlerp(a, b, 0.5, { shortest: false })
    // normalize(a + b) = [1 − cos 0.25, 0, 0, −sin 0.25]/|…|: s and z of opposite signs, the long way
    expect(long[0]).toBeGreaterThan(0)
    expect(long[3]).toBeLessThan(0)
  })
  it('normalize keeps huge and subnormal quaternions exact to rounding (the power-of-two rescale)', () => {
    // 3e200 and 4e200 are decimals rounded once (u/2 relative each); normalizing adds NORMALIZE_ERR (3u): 4u.
    const huge = quat.normalize([3e200, 0, 4e200, 0])
    for (const [i, v] of [0.6, 0, 0.8, 0].entries()) expect(Math.abs(huge[i] - v)).toBeLessThanOrEqual(4 * U)
    // Two equal subnormals: rescaled exactly by 2⁹⁰⁰, then normalized (NORMALIZE_ERR, 3u relative to √½).
    const tiny = quat.normalize([5e-324, 5e-324, 0, 0])
    for (const i of [0, 1]) expect(Math.abs(tiny[i] - Math.SQRT1_2)).toBeLessThanOrEqual(3 * U)
  })
  it('fromAxisAngleInto normalizes the axis', () => {
    const q = quat.fromAxisAngleInto([0, 0, 0, 0], [0, 0, 2], 1)
    // sin(½)/2·2 = sin(½) to 2 roundings (u each)
    expect(Math.abs(q[3] - Math.sin(0.5))).toBeLessThanOrEqual(2 * U)
    expect(q[0]).toBe(Math.cos(0.5))
  })
  it('|q|² that underflows is named so, whichever component is the non-zero one', () => {
    for (let i = 0; i < 4; i++) {
      const q = [0, 0, 0, 0]
      q[i] = 1e-200
      expect(() => quat.inverse(q)).toThrow(
        new RangeError('quat.inverse: |q|² underflows float64 (components must be above ~1e-154)'),
      )
    }
  })
})

describe('slerp and nlerp take any non-zero inputs', () => {
  it('slerp uses the directions of non-unit inputs', () => {
    // 2 and 3k are 1 and k scaled: halfway is [√½, 0, 0, √½]; acos(0), cos and sin as in the orthogonal case (2.5u),
    // plus the normalizations of a and b (3u each: NORMALIZE_ERR)
    const mid = quat.slerp([2, 0, 0, 0], [0, 0, 0, 3], 0.5)
    for (const [i, v] of [Math.SQRT1_2, 0, 0, Math.SQRT1_2].entries())
      expect(Math.abs(mid[i] - v)).toBeLessThanOrEqual(5.5 * U)
    expect(Math.abs(quat.slerp([0, 0, 0.5, 0], [1, 0, 0, 0], 0)[2] - 1)).toBeLessThanOrEqual(3 * U)
  })
  it('nlerp gives b and −b the same path (one orientation), by flipping whichever is on the far side', () => {
    const a = quat.fromAxisAngle([1, 2, 3], 0.3)
    for (const [axis, angle] of [
      [[3, -1, 2], 0.9],
      [[0, 1, -1], 2.8],
      [[-2, 0.5, 1], 4],
    ] as const) {
      const b = quat.fromAxisAngle(axis, angle)
      for (const t of [0.25, 0.5, 0.75]) expect(quat.nlerp(a, quat.negate(b), t)).toEqual(quat.nlerp(a, b, t))
    }
  })
})
