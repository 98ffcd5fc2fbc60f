/** Edge cases by name, and bad input: each gets a documented result or a RangeError, never silent garbage. */
import { describe, expect, it } from 'vitest'
import { angles, axisAngle, mat3, orthonormalize, precision, quat, vec3 } from '../../src/math'
import {
  DEG,
  MAT3_LIPSCHITZ,
  NORMALIZE_ERR,
  Rx,
  Ry,
  Rz,
  U,
  expectClose,
  expectSameRotation,
  fromMat3Bound,
  gamma,
  maxAbsDiff,
  measured,
  toMat3EntryBound,
} from './helpers'

const I3 = [1, 0, 0, 0, 1, 0, 0, 0, 1]

describe('identity', () => {
  it('quat.identity, mat3.identity and their conversions', () => {
    expect(quat.identity()).toEqual([1, 0, 0, 0])
    expect(mat3.identity()).toEqual(I3)
    expect(quat.toMat3(quat.identity())).toEqual(I3)
    expect(quat.fromMat3(I3)).toEqual([1, 0, 0, 0])
    expect(axisAngle.fromMat3(I3)).toEqual({ axis: [1, 0, 0], angle: 0 }) // documented axis for angle 0
    for (const order of angles.ORDERS) {
      for (const kind of ['fixed', 'euler'] as const) {
        expectClose(angles.fromMat3(I3, order, kind), [0, 0, 0], 0)
        expectClose(angles.toQuat([0, 0, 0], order, kind), [1, 0, 0, 0], 0)
      }
    }
    expect(quat.slerp([1, 0, 0, 0], [1, 0, 0, 0], 0.3)).toEqual([1, 0, 0, 0])
    expect(quat.angleBetween([1, 0, 0, 0], [-1, 0, 0, 0])).toBe(0)
  })
})

describe('180° turns', () => {
  const cases: [string, number[], number[]][] = [
    ['about x', [1, 0, 0], [1, 0, 0, 0, -1, 0, 0, 0, -1]],
    ['about y', [0, 1, 0], [-1, 0, 0, 0, 1, 0, 0, 0, -1]],
    ['about z', [0, 0, 1], [-1, 0, 0, 0, -1, 0, 0, 0, 1]],
    // 2 n nᵀ − I for n = (1, 2, 3)/√14, by hand: entries 2 nᵢnⱼ/1 − δᵢⱼ with nᵢnⱼ = ij/14
    [
      'about the oblique axis (1, 2, 3)',
      [1, 2, 3],
      [2 / 14 - 1, 4 / 14, 6 / 14, 4 / 14, 8 / 14 - 1, 12 / 14, 6 / 14, 12 / 14, 18 / 14 - 1],
    ],
  ]
  for (const [name, axis, M] of cases) {
    it(name, () => {
      const n = Math.hypot(...axis)
      const unit = axis.map((x) => x / n)
      // The expected entries ij/7 − δᵢⱼ round twice (≤ 2u). R_B at fl(π): cos = −1 and sin(fl(π)/2) = 1 round
      // exactly, t = 2, sin(fl(π)) = π − fl(π) ≤ 2u; the unit axis (3u relative) enters 2x² and 2xy: 12u, plus the
      // products' and the sum's 2u
      expectClose(mat3.rotationAxis(axis, Math.PI), M, 16 * U)
      // fromAxisAngle at π: [cos(fl(π)/2) ≤ u, â] with â within NORMALIZE_ERR; entries move by ≤ 4|Δq|₂
      const q1 = quat.fromAxisAngle(axis, Math.PI)
      expectClose(quat.toMat3(q1), M, toMat3EntryBound(q1) + MAT3_LIPSCHITZ * (U + 2 * NORMALIZE_ERR) + 2 * U)
      const q = quat.fromMat3(M)
      expect(q[0]).toBeGreaterThanOrEqual(0)
      // M within 2u of the exact matrix; unit within NORMALIZE_ERR of the exact axis
      const dq = fromMat3Bound(2 * U)
      expectSameRotation(q, [0, ...unit], dq + NORMALIZE_ERR)
      const aa = axisAngle.fromMat3(M)
      // 2·atan2(|v|, s) with q within dq: 2dq, atan2's ulp (2u·π/2) doubled, and fl(π) is 2u from π
      expect(Math.abs(aa.angle - Math.PI)).toBeLessThanOrEqual(2 * dq + (2 * Math.PI + 2) * U)
      // v/|v| with |v| ≈ 1: the direction moves by ≤ 2dq; its normalization and unit's 3u each
      expectSameRotation(aa.axis, unit, 2 * dq + 2 * NORMALIZE_ERR)
      // slightly less than 180°: still accurate (s tiny, from the largest-diagonal branch). As in quat.test.ts, with
      // q2's distance from q2/|q2| (its norm, within 2u) in place of normalize's
      const q2 = quat.fromAxisAngle(axis, Math.PI - 1e-9)
      expectSameRotation(
        quat.fromMat3(quat.toMat3(q2)),
        q2,
        fromMat3Bound(toMat3EntryBound(q2)) + Math.abs(quat.norm(q2) - 1) + 2 * U,
      )
      // s = cos((fl(π) − 1e-9)/2): the argument is within (2u + 2u)/2 of π/2 − 5e-10, so s is within 2u + its ulp;
      // 2·atan2(|v|, s) moves by 2·Δs (|v| ≈ 1), atan2's ulp (2u·π/2) doubled, π − 1e-9 rounds (2u)
      expect(Math.abs(axisAngle.fromQuat(q2).angle - (Math.PI - 1e-9))).toBeLessThanOrEqual(
        2 * (2 * U + 1e-25) + 2 * Math.PI * U + 2 * U,
      )
    })
  }
  it('elementary rotations by 180° match Rx, Ry, Rz of the lecture', () => {
    expectClose(mat3.rotationX(Math.PI), Rx(Math.PI), 0)
    expectClose(mat3.rotationY(Math.PI), Ry(Math.PI), 0)
    expectClose(mat3.rotationZ(Math.PI), Rz(Math.PI), 0)
  })
})

describe('an angle of 1e-8', () => {
  it('keeps its digits in R_B, in the quaternion and back', () => {
    const M = mat3.rotationAxis([0, 0, 1], 1e-8)
    expect(M[3]).toBe(Math.sin(1e-8)) // sin θ exactly
    expect(M[0]).toBe(1) // cos θ = 1 − 5e-17 rounds to 1
    // The (1 − cos θ) b bᵀ term survives where it is not added to 1: about (1, 1, 0)/√2 the entry [0][1] is
    // (1 − cos θ)/2 = θ²/4 = 2.5e-17 (relative error O(θ²)); 1 − Math.cos(θ) would give 0.
    // relative: h = sin(θ/2) (< 1 ulp, 2u), t = 2h² (2 roundings), x = y = 1/√2 (unitVector, 3u each), x·y and t·xy
    // (u each): 14u; sin²(θ/2) is θ²/4 to θ²/12 = 1e-17 relative
    const oblique = mat3.rotationAxis([1, 1, 0], 1e-8)
    expect(Math.abs(oblique[1] - 2.5e-17) / 2.5e-17).toBeLessThanOrEqual(14 * U)
    // relative: sin θ (2u), the normalization's two roundings (scale-free in the ratio: 2u), atan2 (2u), and s = 4
    // instead of 2(1 + cos θ) (θ²/4 relative): 7u
    const aa = axisAngle.fromMat3(M)
    expect(Math.abs(aa.angle - 1e-8) / 1e-8).toBeLessThanOrEqual(7 * U)
    expectClose(aa.axis, [0, 0, 1], 0)
    // relative: sin (2u), â (3u), the product (u), hypot of v (2u), atan2 (2u): 10u; cos(5e-9) rounds to 1
    const q = quat.fromAxisAngle([1, 1, 0], 1e-8)
    expect(Math.abs(axisAngle.fromQuat(q).angle - 1e-8) / 1e-8).toBeLessThanOrEqual(10 * U)
    // 4·atan2(|v|, 2): v as above (6u) and normalized (3u), |v| (3u), atan2 (2u): 14u relative
    expect(Math.abs(quat.angleBetween(quat.identity(), q) - 1e-8)).toBeLessThanOrEqual(14 * U * 1e-8)
  })
})

describe('antipodal slerp', () => {
  const a = quat.fromAxisAngle([1, 2, 3], 0.8)
  const b = quat.negate(a) // the same orientation
  it('with the sign flip (default): b = −a is a, so every t gives a', () => {
    // the nlerp branch: (1 − t)a + ta (2u) normalized (γ₄/2 + 2u ≤ 4u) and the product (u), plus a's own distance
    // from unit
    const tol = 7 * U + Math.abs(quat.norm(a) - 1)
    for (const t of [0, 0.3, 0.5, 1]) expectClose(quat.slerp(a, b, t), a, tol)
  })
  it('without it: the documented great circle a·(cos πt + i sin πt), a full turn about the local x axis', () => {
    // a is unit to rounding (not renormalized), so slerp computes cos(t·fl(π))·a + sin(t·fl(π))·(a·i) with the very
    // roundings of the product a·[cos, sin, 0, 0] (the zero terms add nothing): equal
    expect(Math.abs(a[0] ** 2 + a[1] ** 2 + a[2] ** 2 + a[3] ** 2 - 1)).toBeLessThanOrEqual(
      quat.UNIT_TOLERANCE,
    )
    for (const t of [0, 0.25, 0.5, 0.75, 1]) {
      const q = quat.slerp(a, b, t, { shortest: false })
      expectClose(q, quat.multiply(a, [Math.cos(Math.PI * t), Math.sin(Math.PI * t), 0, 0]), 0)
      // |q|² = |a|²(c² + s²) to c's and s's ulps (u each), two products and a sum per entry (3u), hypot (2u)
      expect(Math.abs(Math.hypot(...q) - 1)).toBeLessThanOrEqual(Math.abs(quat.norm(a) - 1) + 7 * U)
    }
  })
  it('nearly opposite (1e-9 apart): the flip makes them nearly equal, and the result is accurate', () => {
    const c = quat.negate(quat.multiply(a, [Math.cos(5e-10), 0, Math.sin(5e-10), 0]))
    const mid = quat.slerp(a, c, 0.5)
    // c is a·r within γ₄ (the product), the reference a·r^½ within γ₄ + u; slerp's own error as measured for
    // a (a⁻¹b)^t (quat.test.ts)
    expectClose(
      mid,
      quat.multiply(a, [Math.cos(2.5e-10), 0, Math.sin(2.5e-10), 0]),
      measured('slerpPower') + 2 * gamma(4) + U,
    )
  })
  it('nearly opposite without the flip: the long way stays unit and orthogonal, even for |a|² = 1 + ulps', () => {
    // |a|² = 1 + 3.2e-16 (within UNIT_TOLERANCE, so not renormalized); b is 1e-13 from −a
    const a2 = [0.6, 0.8000000000000002, 0, 0]
    const b2 = [-0.6, -0.8000000000000002, 1e-13, 0]
    const mid = quat.slerp(a2, b2, 0.5, { shortest: false })
    expect(Math.abs(Math.hypot(...mid) - 1)).toBeLessThanOrEqual(measured('slerpNorm'))
    // halfway along a great circle of length π − 1e-13: 90° − 5e-14 from a in 4-D, so a·mid = sin(5e-14). θ = fl(π) −
    // asin|c| is within 2u + 2u of the exact angle, so cos(θ/2)·|a|² moves by ≤ 2u; ĉ ⊥ â to u after the second
    // Gram–Schmidt; the dot product adds γ₄
    expect(Math.abs(quat.dot(a2, mid) - 5e-14)).toBeLessThanOrEqual(3 * U + gamma(4))
    // at t = 1: cos θ ≈ −1 and sin θ = |c| within 4u absolute (θ's error), times ĉ; |b2| is within u of 1 and not
    // renormalized; two products and a sum per entry: 4u + 4u + u + 2u
    expectClose(quat.slerp(a2, b2, 1, { shortest: false }), b2, 11 * U)
  })
  it('nlerp of opposite quaternions without the flip is zero at t = ½: RangeError', () => {
    expect(() => quat.nlerp(a, b, 0.5, { shortest: false })).toThrow(RangeError)
  })
})

describe('middle angle of exactly ±90° and 1e-9 away', () => {
  for (const b of [90 * DEG, -90 * DEG]) {
    for (const off of [0, 1e-9]) {
      const middle = b > 0 ? b - off : b + off
      it(`b = ${b > 0 ? '' : '−'}90°${off ? ' ∓ 1e-9' : ''}: all Tait–Bryan orders, both kinds`, () => {
        for (const order of angles.TAIT_BRYAN_ORDERS) {
          for (const kind of ['fixed', 'euler'] as const) {
            const abc = [0.4, middle, -2.1]
            const M = angles.toMat3(abc, order, kind)
            const back = angles.fromMat3(M, order, kind)
            // instances of the lock property in angles.test.ts (measured there)
            expect(maxAbsDiff(angles.toMat3(back, order, kind), M)).toBeLessThanOrEqual(
              measured('lockMatrix'),
            )
            expect(Math.abs(back[1] - middle)).toBeLessThanOrEqual(measured('lockB') * Math.abs(middle))
            expect(angles.gimbalLock(abc, order, kind).locked).toBe(off === 0)
            if (off === 0)
              expect(back[2]).toBe(0) // the documented choice: c = 0
            else expectClose(back, abc, measured('lockAngles'))
          }
        }
      })
    }
  }
})

describe('the zero quaternion', () => {
  const zero = [0, 0, 0, 0]
  const fns: [string, () => unknown][] = [
    ['inverse', () => quat.inverse(zero)],
    ['normalize', () => quat.normalize(zero)],
    ['normalizeInto', () => quat.normalizeInto([0, 0, 0, 0], zero)],
    ['rotate', () => quat.rotate(zero, [1, 2, 3])],
    ['rotateInto', () => quat.rotateInto([0, 0, 0], zero, [1, 2, 3])],
    ['rotateInverse', () => quat.rotateInverse(zero, [1, 2, 3])],
    ['toMat3', () => quat.toMat3(zero)],
    ['toMat3Into', () => quat.toMat3Into(new Array(9), zero)],
    ['slerp', () => quat.slerp(zero, [1, 0, 0, 0], 0.5)],
    ['slerpInto', () => quat.slerpInto([0, 0, 0, 0], [1, 0, 0, 0], zero, 0.5)],
    ['nlerp', () => quat.nlerp(zero, [1, 0, 0, 0], 0.5)],
    ['angleBetween', () => quat.angleBetween(zero, [1, 0, 0, 0])],
    ['angles.fromQuat', () => angles.fromQuat(zero, 'xyz', 'fixed')],
    ['axisAngle.fromQuat', () => axisAngle.fromQuat(zero)],
  ]
  for (const [name, f] of fns) {
    it(`${name} throws a RangeError naming the zero quaternion`, () => {
      expect(f).toThrow(RangeError)
      expect(f).toThrow(/zero quaternion/)
    })
  }
  it('the operations that need no inverse are fine: norm 0, conjugate, multiply, add', () => {
    expect(quat.norm(zero)).toBe(0)
    expectClose(quat.conjugate(zero), zero, 0)
    expectClose(quat.multiply(zero, [1, 2, 3, 4]), zero, 0)
    expect(quat.add(zero, [1, 2, 3, 4])).toEqual([1, 2, 3, 4])
  })
  it('tiny but non-zero quaternions: under/overflow of |q|² is a RangeError that says so', () => {
    expect(() => quat.inverse([1e-200, 0, 0, 0])).toThrow(/underflows/)
    expect(() => quat.inverse([1e200, 0, 0, 0])).toThrow(/overflows/)
    expect(quat.normalize([1e-200, 0, 0, 0])).toEqual([1, 0, 0, 0]) // hypot: no underflow here
  })
  it('a subnormal |q|² (components around 1e-160) is a RangeError, not NaN, in every function that divides by it', () => {
    // 3e-160² = 9e-320 is subnormal: 1/|q|² overflows, and toMat3Into returned NaN before the range check.
    const q = [3e-160, 0, 0, 0]
    const p = [1, 2, 3]
    const calls: [string, () => unknown][] = [
      ['toMat3Into', () => quat.toMat3Into(new Array(9).fill(0), q)],
      ['normalizeInto', () => quat.normalizeInto([0, 0, 0, 0], q)],
      ['inverse', () => quat.inverse(q)],
      ['rotateInto', () => quat.rotateInto([0, 0, 0], q, p)],
      ['rotateInverseInto', () => quat.rotateInverseInto([0, 0, 0], q, p)],
      ['slerpInto a', () => quat.slerpInto([0, 0, 0, 0], q, [1, 0, 0, 0], 0.5)],
      ['slerpInto b', () => quat.slerpInto([0, 0, 0, 0], [1, 0, 0, 0], q, 0.5)],
    ]
    for (const [name, call] of calls) expect(call, name).toThrow(/underflows/)
  })
  it('from |q|² = 2⁻¹⁰²² up the same functions are exact under scaling by a power of two', () => {
    // Scaling q by 2^−k scales every intermediate by a power of two (x by 2^−k, |q|² by 2^−2k, 2/|q|² by 2^2k), which
    // is exact while no square is subnormal: the results are the same bits as for the unscaled q. The smallest
    // component, 0.125 = 2^−3, squares to a normal number up to k = 508 (2^−1022 exactly); from k = 512 on |q|²
    // itself (0.89·2^−2k) is below 2⁻¹⁰²², and the functions refuse it.
    const q = [0.5, -0.25, 0.75, 0.125]
    const tiny = (k: number) => q.map((x) => x * 2 ** -k)
    expect(quat.MIN_NORM_SQUARED).toBe(2 ** -1022)
    for (const k of [500, 505, 508]) {
      const scaled = tiny(k)
      const n = scaled.reduce((sum, x) => sum + x * x, 0)
      expect(n).toBeGreaterThanOrEqual(quat.MIN_NORM_SQUARED)
      expect(quat.toMat3Into(new Array(9).fill(0), scaled)).toEqual(quat.toMat3Into(new Array(9).fill(0), q))
      expect(quat.rotateInto([0, 0, 0], scaled, [1, 2, 3])).toEqual(quat.rotateInto([0, 0, 0], q, [1, 2, 3]))
      // normalizeInto divides by √|q|², which is scaled by 2^−k exactly too.
      expect(quat.normalizeInto([0, 0, 0, 0], scaled)).toEqual(quat.normalizeInto([0, 0, 0, 0], q))
    }
    expect(() => quat.toMat3Into(new Array(9).fill(0), tiny(512))).toThrow(/underflows/)
  })
})

describe('NaN and Infinity inputs', () => {
  const bad = [NaN, Infinity, -Infinity]
  for (const x of bad) {
    it(`${x} in any value-returning function: RangeError`, () => {
      const q = [1, x, 0, 0],
        v = [x, 0, 0],
        m = [1, 0, 0, 0, 1, 0, 0, 0, x]
      const calls: (() => unknown)[] = [
        () => quat.multiply(q, [1, 0, 0, 0]),
        () => quat.add(q, q),
        () => quat.sub(q, q),
        () => quat.scale([1, 0, 0, 0], x),
        () => quat.conjugate(q),
        () => quat.norm(q),
        () => quat.normalize(q),
        () => quat.inverse(q),
        () => quat.fromAxisAngle(v, 1),
        () => quat.fromAxisAngle([1, 0, 0], x),
        () => quat.rotate(q, [1, 0, 0]),
        () => quat.rotate([1, 0, 0, 0], v),
        () => quat.rotateInverse(q, [1, 0, 0]),
        () => quat.toMat3(q),
        () => quat.fromMat3(m),
        () => quat.slerp(q, [1, 0, 0, 0], 0.5),
        () => quat.slerp([1, 0, 0, 0], [1, 0, 0, 0], x),
        () => quat.nlerp(q, [1, 0, 0, 0], 0.5),
        () => quat.angleBetween(q, [1, 0, 0, 0]),
        () => quat.productMatrix(q),
        () => quat.dot(q, q),
        () => quat.negate(q),
        () => quat.compose(q, q),
        () => mat3.multiply(m, I3),
        () => mat3.transpose(m),
        () => mat3.determinant(m),
        () => mat3.apply(I3, v),
        () => mat3.orthonormalityError(m),
        () => mat3.rotationX(x),
        () => mat3.rotationY(x),
        () => mat3.rotationZ(x),
        () => mat3.rotationAxis(v, 1),
        () => mat3.fromRows(v, v, v),
        () => mat3.row(m, 0),
        () => mat3.multiplyScalar(I3, x),
        () => angles.toMat3(v, 'xyz', 'fixed'),
        () => angles.fromMat3(m, 'xyz', 'euler'),
        () => angles.toQuat(v, 'zxz', 'euler'),
        () => angles.fromQuat(q, 'zxz', 'fixed'),
        () => angles.lerp(v, [0, 0, 0], 0.5),
        () => angles.gimbalLock(v, 'xyz', 'fixed'),
        () => axisAngle.fromMat3(m),
        () => axisAngle.fromQuat(q),
        () => axisAngle.toMat3(v, 1),
        () => axisAngle.interpolate(v, 1, [0, 1, 0], 1, 0.5),
        () => axisAngle.toSpherical(v),
        () => axisAngle.fromSpherical(x, 0),
        () => orthonormalize(m),
        () => vec3.add(v, v),
        () => vec3.cross(v, v),
        () => vec3.normalize(v),
        () => vec3.length(v),
        () => precision.spacing(x, 23),
      ]
      for (const call of calls) expect(call).toThrow(RangeError)
    })
  }
  it('too-short arrays: RangeError', () => {
    expect(() => quat.multiply([1, 0, 0], [1, 0, 0, 0])).toThrow(RangeError)
    expect(() => mat3.apply([1, 0, 0], [1, 0, 0])).toThrow(RangeError)
  })
  it('the unchecked …Into variants propagate NaN into the output (documented)', () => {
    expect(quat.multiplyInto([0, 0, 0, 0], [1, NaN, 0, 0], [1, 0, 0, 0]).some(Number.isNaN)).toBe(true)
    expect(mat3.applyInto([0, 0, 0], [1, 0, 0, 0, 1, 0, 0, 0, NaN], [0, 0, 1]).some(Number.isNaN)).toBe(true)
    expect(mat3.multiplyInto(new Array(9), I3, [Infinity, 0, 0, 0, 1, 0, 0, 0, 1]).some(Number.isNaN)).toBe(
      true,
    )
    expect(angles.toQuatInto([0, 0, 0, 0], [NaN, 0, 0], 'xyz', 'euler').some(Number.isNaN)).toBe(true)
    expect(angles.toMat3Into(new Array(9), [0, Infinity, 0], 'xyz', 'euler').some(Number.isNaN)).toBe(true)
    expect(quat.fromMat3Into([0, 0, 0, 0], [NaN, 0, 0, 0, 1, 0, 0, 0, 1]).some(Number.isNaN)).toBe(true)
    expect(quat.slerpInto([0, 0, 0, 0], [1, 0, 0, 0], [0, 1, 0, 0], NaN).some(Number.isNaN)).toBe(true)
  })
  it('…Into variants that divide by |q|² check it, so a NaN/±Infinity quaternion is a RangeError there too', () => {
    expect(() => quat.toMat3Into(new Array(9), [NaN, 0, 0, 0])).toThrow(/NaN or Infinity/)
    expect(() => quat.rotateInto([0, 0, 0], [Infinity, 0, 0, 0], [1, 0, 0])).toThrow(/NaN or Infinity/)
    expect(() => quat.normalizeInto([0, 0, 0, 0], [1, NaN, 0, 0])).toThrow(/NaN or Infinity/)
    expect(() => quat.slerpInto([0, 0, 0, 0], [1, NaN, 0, 0], [1, 0, 0, 0], 0.5)).toThrow(/NaN or Infinity/)
    expect(() => angles.fromQuatInto([0, 0, 0], [NaN, 0, 0, 0], 'xyz', 'euler')).toThrow(/NaN or Infinity/)
  })
  it('precision: NaN and ±Infinity round to themselves (documented)', () => {
    for (const bits of [10, 23, 52]) {
      const r = precision.makeRounder(bits)
      expect(r(NaN)).toBeNaN()
      expect(r(Infinity)).toBe(Infinity)
      expect(precision.roundToBits(-Infinity, bits)).toBe(-Infinity)
    }
  })
  it('unknown orders, kinds and options: RangeError', () => {
    expect(() => angles.toMat3([0, 0, 0], 'xxy' as never, 'fixed')).toThrow(RangeError)
    expect(() => angles.toMat3([0, 0, 0], 'xyz', 'intrinsic' as never)).toThrow(RangeError)
    expect(() => angles.toQuatInto([0, 0, 0, 0], [0, 0, 0], 'XYZ' as never, 'euler')).toThrow(RangeError)
    for (const name of ['toString', '__proto__', 'constructor', 'hasOwnProperty']) {
      expect(() => angles.toMat3([0, 0, 0], name as never, 'fixed')).toThrow(RangeError)
      expect(() => angles.fromMat3(I3, 'xyz', name as never)).toThrow(RangeError)
    }
    expect(() => orthonormalize(I3, { by: 'diagonal' as never })).toThrow(RangeError)
    expect(() => precision.makeRounder(3)).toThrow(RangeError)
    expect(() => precision.roundToBits(1, 53)).toThrow(RangeError)
    expect(() => precision.roundToBits(1, 10.5)).toThrow(RangeError)
  })
  it('zero axes and degenerate matrices: RangeError', () => {
    expect(() => quat.fromAxisAngle([0, 0, 0], 1)).toThrow(RangeError)
    expect(() => quat.fromAxisAngleInto([0, 0, 0, 0], [0, 0, 0], 1)).toThrow(RangeError)
    expect(() => mat3.rotationAxis([0, 0, 0], 1)).toThrow(RangeError)
    expect(() => axisAngle.interpolate([0, 0, 0], 1, [1, 0, 0], 1, 0.5)).toThrow(RangeError)
    expect(() => axisAngle.toSpherical([0, 0, 0])).toThrow(RangeError)
    expect(() => vec3.normalize([0, 0, 0])).toThrow(RangeError)
    expect(() => orthonormalize([0, 0, 0, 0, 1, 0, 0, 0, 1])).toThrow(RangeError)
    expect(() => orthonormalize([1, 0, 0, 2, 0, 0, 0, 0, 1])).toThrow(RangeError) // parallel rows
  })
  it('rows parallel but for rounding noise: RangeError by every method, not a made-up frame', () => {
    // Issue 14's cases: row 2 = 3 × row 1 in decimal (0.3, 2.1, 0.9 are not exactly 3 × 0.1, 0.7, 0.3 in binary),
    // and three equal rows.
    const nearlyParallel = [0.1, 0.7, 0.3, 0.3, 2.1, 0.9, 0, 0, 1]
    const equalRows = [5, 5, 5, 5, 5, 5, 5, 5, 5]
    for (const method of ['lecture', 'slide-literal', 'gram-schmidt'] as const) {
      for (const by of ['rows', 'columns'] as const) {
        if (by === 'rows') expect(() => orthonormalize(nearlyParallel, { method, by })).toThrow(/parallel/)
        expect(() => orthonormalize(equalRows, { method, by })).toThrow(/parallel/)
      }
    }
    // The residue rounding leaves really is above an exact zero test: it was let through before.
    const [a, b] = [nearlyParallel.slice(0, 3), nearlyParallel.slice(3, 6)]
    const cross = Math.hypot(a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])
    expect(cross).toBeGreaterThan(0)
  })
  it('rows at a small but real angle are still repaired', () => {
    // sin of the angle between rows 1 and 2 is 10⁻⁶, 10⁸ times above the tolerance.
    const m = [1, 0, 0, 1, 1e-6, 0, 0, 0, 1]
    const r = orthonormalize(m)
    // row 1 = e_x exactly, so row 2 − (row 2·row 1)·row 1 = [0, 1e-6, 0] exactly, and it normalizes to e_y
    expect(r[4]).toBe(1)
    expect(mat3.determinant(r)).toBe(1)
  })
})

describe('subnormal components (found by fast-check)', () => {
  // A vector part of two smallest subnormals: its norm keeps too few bits to normalize by directly.
  const q = [-1, 0, 5e-324, 5e-324]
  it('axisAngle.fromQuat still gives a unit axis, along −(0, 1, 1)/√2 once s ≥ 0', () => {
    const { axis, angle } = axisAngle.fromQuat(q)
    // rescaled by a power of 2 (exact), then normalized (NORMALIZE_ERR relative per entry); hypot adds 2u
    expect(Math.abs(Math.hypot(axis[0], axis[1], axis[2]) - 1)).toBeLessThanOrEqual(NORMALIZE_ERR + 2 * U)
    expect(Math.abs(axis[1] - -Math.SQRT1_2)).toBeLessThanOrEqual(NORMALIZE_ERR * Math.SQRT1_2 + U / 2)
    expect(Math.abs(axis[2] - -Math.SQRT1_2)).toBeLessThanOrEqual(NORMALIZE_ERR * Math.SQRT1_2 + U / 2)
    expect(angle).toBeLessThan(1e-300)
  })
  it('vec3.normalize, quat.normalize, quat.fromAxisAngle and mat3.rotationAxis give unit results', () => {
    // rescaled by a power of 2 (exact), normalized (NORMALIZE_ERR), measured by hypot (2u)
    const v = vec3.normalize([0, 5e-324, 5e-324])
    expect(Math.abs(Math.hypot(v[0], v[1], v[2]) - 1)).toBeLessThanOrEqual(NORMALIZE_ERR + 2 * U)
    const n = quat.normalize([0, 0, 5e-324, 5e-324])
    expect(Math.abs(Math.hypot(n[0], n[1], n[2], n[3]) - 1)).toBeLessThanOrEqual(NORMALIZE_ERR + 2 * U)
    // and sin, cos (< 1 ulp, ≤ u each) and the products (u)
    const r = quat.fromAxisAngle([0, 5e-324, 5e-324], 1)
    expect(Math.abs(quat.norm(r) - 1)).toBeLessThanOrEqual(NORMALIZE_ERR + 5 * U)
    // as for any axis (basics.test.ts)
    expect(mat3.orthonormalityError(mat3.rotationAxis([5e-324, 0, 5e-324], 1))).toBeLessThanOrEqual(
      measured('rotationAxisOrthonormal'),
    )
  })
})
