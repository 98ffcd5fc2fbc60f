/** Quaternion properties (fast-check, thousands of random inputs) and the out-parameter variants. */
import fc from 'fast-check'
import { describe, expect, it } from 'vitest'
import { mat3, quat } from '../../src/math'
import {
  RUNS,
  angleArb,
  axisArb,
  det,
  expectClose,
  expectSameRotation,
  mul,
  mulVec,
  norm,
  quatArb,
  transposed,
  unitQuatArb,
  vec3Arb,
  MAT3_LIPSCHITZ,
  NORMALIZE_ERR,
  fromMat3Bound,
  gamma,
  toMat3EntryBound,
  U,
  measured,
  etas,
  rotateUnderflowBound,
} from './helpers'

const I3 = [1, 0, 0, 0, 1, 0, 0, 0, 1]

/** ½·2⁻¹⁰⁷⁴ per multiplication that may underflow (Higham (2.8)), for the subnormal components the arbitraries make. */
const TINY = 32 * Number.MIN_VALUE

describe('quaternion algebra (properties)', () => {
  it('|ab| = |a||b|', () => {
    fc.assert(
      fc.property(quatArb, quatArb, (a, b) => {
        const lhs = quat.norm(quat.multiply(a, b))
        // ab is within γ₄|a||b| per component (4 products summed, Cauchy–Schwarz), 2γ₄|a||b| in 2-norm; norm (hypot,
        // ≤ 2u) adds 2u. The right side: 2u + 2u + u. In all (2γ₄ + 7u)|a||b|, γ₇ covering the second-order terms.
        const nab = quat.norm(a) * quat.norm(b)
        expect(Math.abs(lhs - nab)).toBeLessThanOrEqual((2 * gamma(4) + gamma(7)) * nab + TINY)
      }),
      RUNS,
    )
  })
  it('(ab)* = b* a*', () => {
    fc.assert(
      fc.property(quatArb, quatArb, (a, b) => {
        // the same sums of 4 products, in another order: each side within γ₄|a||b| of the exact value
        const tol = 2 * gamma(4) * quat.norm(a) * quat.norm(b) + TINY
        expectClose(
          quat.conjugate(quat.multiply(a, b)),
          quat.multiply(quat.conjugate(b), quat.conjugate(a)),
          tol,
        )
      }),
      RUNS,
    )
  })
  it('q q⁻¹ = q⁻¹ q = 1', () => {
    fc.assert(
      fc.property(quatArb, (q) => {
        // q⁻¹ = (q*/N)(1 + θ₅) componentwise (N: γ₄, the division: u), so q·q⁻¹ = 1 + q·E with |q·E| ≤ |q||E| ≤ γ₅;
        // the product adds γ₄|q||q⁻¹| per component: γ₉
        expectClose(quat.multiply(q, quat.inverse(q)), [1, 0, 0, 0], gamma(9) + TINY)
        expectClose(quat.multiply(quat.inverse(q), q), [1, 0, 0, 0], gamma(9) + TINY)
      }),
      RUNS,
    )
  })
  it('the product is associative and the 4×4 form agrees with it', () => {
    fc.assert(
      fc.property(quatArb, quatArb, quatArb, (a, b, c) => {
        const abc = quat.multiply(quat.multiply(a, b), c)
        // Each component of a product is a sum of 4 products, within γ₄·Σ|aᵢbⱼ| ≤ γ₄|a||b| (Cauchy–Schwarz), so the
        // computed ab is within 2γ₄|a||b| in 2-norm; times c that error grows by |c| (|xy| = |x||y|), and the second
        // product adds γ₄|ab||c|: 3γ₄|a||b||c| per component, for either bracketing, 6γ₄|a||b||c| between them.
        const nabc = quat.norm(a) * quat.norm(b) * quat.norm(c)
        expectClose(abc, quat.multiply(a, quat.multiply(b, c)), 6 * gamma(4) * nabc)
        const M = quat.productMatrix(a)
        const viaMatrix = [0, 1, 2, 3].map((i) => [0, 1, 2, 3].reduce((s, j) => s + M[4 * i + j] * b[j], 0))
        // the same 4 products summed in another order: each within γ₄|a||b| of the exact value
        expectClose(viaMatrix, quat.multiply(a, b), 2 * gamma(4) * quat.norm(a) * quat.norm(b))
      }),
      RUNS,
    )
  })
  it('normalize gives |q| = 1 and keeps the direction', () => {
    fc.assert(
      fc.property(quatArb, (q) => {
        const n = quat.normalize(q)
        // n is within NORMALIZE_ERR (3u relative per component) of q/|q|; norm (hypot) adds 2u
        expect(Math.abs(norm(n) - 1)).toBeLessThanOrEqual(NORMALIZE_ERR + 2 * U)
        // nᵢ·|q| = (qᵢ/|q|)(1 + 3u)·|q|(1 + 2u)(1 + u): 6u relative
        expectClose(
          n.map((x) => x * quat.norm(q)),
          q,
          6 * U * Math.max(...q.map(Math.abs)),
        )
      }),
      RUNS,
    )
  })
})

describe('rotation (properties)', () => {
  it('rotation preserves length and angles; q and −q rotate alike; any non-zero scale of q rotates alike', () => {
    fc.assert(
      fc.property(
        unitQuatArb,
        vec3Arb,
        vec3Arb,
        fc.double({ min: 0.01, max: 100, noNaN: true }),
        (q, p, r, k) => {
          const qp = quat.rotate(q, p),
            qr = quat.rotate(q, r)
          const np = norm(p)
          // Subnormal points: each component of a rotated point carries up to rotateUnderflowBound absolutely, √3 of
          // it as a vector; a norm or a dot of subnormal vectors adds up to 2η per rounding of its own (etas, in
          // whole units of 2η).
          const under = rotateUnderflowBound(q)
          expect(Math.abs(norm(qp) - np)).toBeLessThanOrEqual(
            measured('rotateNorm') * np + Math.sqrt(3) * under + etas(4),
          )
          const dot = (u: number[], v: number[]) => u[0] * v[0] + u[1] * v[1] + u[2] * v[2]
          expect(Math.abs(dot(qp, qr) - dot(p, r))).toBeLessThanOrEqual(
            measured('rotateDot') * np * norm(r) +
              Math.sqrt(3) * under * (np + norm(r)) +
              3 * under ** 2 +
              etas(6),
          )
          // −q negates s and v, so every product in rotate keeps its value and sign: equal (±0 aside)
          expectClose(quat.rotate(quat.negate(q), p), qp, 0)
          const kq = quat.scale(q, k)
          expectClose(quat.rotate(kq, p), qp, measured('rotateScale') * np + under + rotateUnderflowBound(kq))
        },
      ),
      RUNS,
    )
  })
  it('rotations compose: rotate(q2·q1, p) = rotate(q2, rotate(q1, p))', () => {
    fc.assert(
      fc.property(unitQuatArb, unitQuatArb, vec3Arb, (q1, q2, p) => {
        expectClose(
          quat.rotate(quat.compose(q1, q2), p),
          quat.rotate(q2, quat.rotate(q1, p)),
          // the inner rotation's underflow (√3 of it as a vector) is carried through the outer one, which adds its own
          measured('rotateCompose') * norm(p) +
            rotateUnderflowBound(quat.compose(q1, q2)) +
            Math.sqrt(3) * (1 + 4 * U) * rotateUnderflowBound(q1) +
            rotateUnderflowBound(q2),
        )
      }),
      RUNS,
    )
  })
  it('q⁻¹ p q undoes q p q⁻¹ and equals rotating by −θ', () => {
    fc.assert(
      fc.property(axisArb, angleArb, vec3Arb, (axis, theta, p) => {
        const q = quat.fromAxisAngle(axis, theta)
        expectClose(
          quat.rotateInverse(q, quat.rotate(q, p)),
          p,
          measured('rotateUndo') * norm(p) + (Math.sqrt(3) * (1 + 4 * U) + 1) * rotateUnderflowBound(q),
        )
        // fromAxisAngle(axis, −θ) is q* to the bit (cos is even, sin odd), and rotateInverse rotates by −q* = [−s, v],
        // whose products in rotate all equal those of q* (see −q above): equal, ±0 aside (measured: 0 in 10⁷, rotate-inverse)
        expectClose(quat.rotateInverse(q, p), quat.rotate(quat.fromAxisAngle(axis, -theta), p), 0)
      }),
      RUNS,
    )
  })
  it('toMat3 is a rotation (orthonormal, det +1) and M p = q p q⁻¹, for any non-zero q', () => {
    fc.assert(
      fc.property(quatArb, vec3Arb, (q, p) => {
        const M = quat.toMat3(q)
        expectClose(mul(transposed(M), M), I3, measured('toMat3Orthonormal'))
        expect(Math.abs(det(M) - 1)).toBeLessThanOrEqual(measured('toMat3Det'))
        // M p: three products of entries ≤ 1 per component, ≤ 3η absolutely
        expectClose(
          mulVec(M, p),
          quat.rotate(q, p),
          measured('toMat3Apply') * norm(p) + rotateUnderflowBound(q) + etas(3),
        )
      }),
      RUNS,
    )
  })
  it('the axis of fromAxisAngle is fixed by the rotation, and Rodrigues R_B(θ) agrees', () => {
    fc.assert(
      fc.property(axisArb, angleArb, fc.double({ min: 0.1, max: 10, noNaN: true }), (axis, theta, k) => {
        const q = quat.fromAxisAngle(
          axis.map((x) => k * x),
          theta,
        )
        expect(Math.abs(norm(q) - 1)).toBeLessThanOrEqual(measured('axisAngleNorm'))
        expectClose(quat.rotate(q, axis), axis, measured('axisFixed'))
        expectClose(quat.toMat3(q), mat3.rotationAxis(axis, theta), measured('rodrigues'))
      }),
      RUNS,
    )
  })
  it('fromMat3(toMat3(q)) = ±q/|q|, with s ≥ 0; toMat3(fromMat3(M)) = M', () => {
    fc.assert(
      fc.property(quatArb, (q) => {
        const M = quat.toMat3(q)
        const back = quat.fromMat3(M)
        expect(back[0]).toBeGreaterThanOrEqual(0)
        // fromMat3 ends with x·(1/√(Σ squares)): γ₄/2 + 3u ≤ 5u relative per component; norm (hypot) adds 2u
        expect(Math.abs(norm(back) - 1)).toBeLessThanOrEqual(7 * U)
        // M is within e = toMat3EntryBound(q) of the exact matrix; fromMat3 turns that into ≤ fromMat3Bound(e) in
        // the quaternion, and normalize(q) is ≤ NORMALIZE_ERR from q/|q|.
        const dq = fromMat3Bound(toMat3EntryBound(q))
        expectSameRotation(back, quat.normalize(q), dq + NORMALIZE_ERR)
        // toMat3(back) is within its own entry bound of back's exact matrix, that one within 4·dq of q's, and M within
        // q's entry bound of that (issue 15: each side ~5 ulps from exact, so 6ε was too tight for their difference).
        expectClose(quat.toMat3(back), M, toMat3EntryBound(back) + MAT3_LIPSCHITZ * dq + toMat3EntryBound(q))
      }),
      RUNS,
    )
  })
})

describe('slerp (properties)', () => {
  const tArb = fc.double({ min: 0, max: 1, noNaN: true })
  it('unit norm, the endpoints, constant angular speed and the shorter arc', () => {
    fc.assert(
      fc.property(unitQuatArb, unitQuatArb, tArb, tArb, (a, b, t1, t2) => {
        const q1 = quat.slerp(a, b, t1),
          q2 = quat.slerp(a, b, t2)
        expect(Math.abs(norm(q1) - 1)).toBeLessThanOrEqual(measured('slerpNorm'))
        // a itself, up to its own normalization: at t = 0 the result is a·k or (unit to rounding, not nearly equal
        // to b) a exactly; k = fl(1/fl(√|a|²)) is within |‖a‖² − 1|/2 + 2u of 1, and the product adds u
        const n2 = a[0] * a[0] + a[1] * a[1] + a[2] * a[2] + a[3] * a[3]
        expectClose(quat.slerp(a, b, 0), a, Math.abs(n2 - 1) / 2 + 3 * U)
        expectSameRotation(quat.slerp(a, b, 1), b, measured('slerpEnd'))
        const total = quat.angleBetween(a, b) // in [0, π]: the shorter arc
        expect(total).toBeLessThanOrEqual(Math.PI)
        // constant angular speed along the shorter arc: the angle covered is proportional to Δt
        expect(Math.abs(quat.angleBetween(q1, q2) - Math.abs(t2 - t1) * total)).toBeLessThanOrEqual(
          measured('slerpSpeed'),
        )
        expect(Math.abs(quat.angleBetween(a, q1) - t1 * total)).toBeLessThanOrEqual(measured('slerpSpeed'))
      }),
      RUNS,
    )
  })
  it('slerp(a, b, t) = a (a⁻¹b)^t: the rotation a then t·(the relative rotation)', () => {
    fc.assert(
      fc.property(unitQuatArb, unitQuatArb, tArb, (a, b, t) => {
        let rel = quat.multiply(quat.conjugate(a), b)
        if (rel[0] < 0) rel = quat.negate(rel) // shorter arc
        const half = Math.atan2(Math.hypot(rel[1], rel[2], rel[3]), rel[0])
        const v = Math.hypot(rel[1], rel[2], rel[3])
        const power =
          v === 0
            ? [1, 0, 0, 0]
            : [Math.cos(t * half), ...rel.slice(1).map((x) => (x / v) * Math.sin(t * half))]
        expectSameRotation(quat.slerp(a, b, t), quat.multiply(a, power), measured('slerpPower'))
      }),
      RUNS,
    )
  })
  it('without the sign flip the path is the long way round when a·b < 0', () => {
    fc.assert(
      fc.property(unitQuatArb, unitQuatArb, (a, b) => {
        fc.pre(quat.dot(a, b) < -0.01)
        const shortMid = quat.slerp(a, b, 0.5)
        const longMid = quat.slerp(a, b, 0.5, { shortest: false })
        const total = quat.angleBetween(a, b)
        expect(Math.abs(quat.angleBetween(a, shortMid) - total / 2)).toBeLessThanOrEqual(
          measured('slerpShortMid'),
        )
        // the long way covers 2π − total of rotation, so its midpoint is (2π − total)/2 from a (≥ π/2)
        expect(
          Math.abs(quat.angleBetween(a, longMid) - Math.min(Math.PI - total / 2, total / 2 + Math.PI)),
        ).toBeLessThanOrEqual(measured('slerpLongMid'))
        // (within SLERP_PARALLEL_EPSILON of −a the documented great circle is used, off b by up to that much)
        expectClose(
          quat.slerp(a, b, 1, { shortest: false }),
          b,
          measured('slerpLongEnd') + quat.SLERP_PARALLEL_EPSILON,
        )
      }),
      RUNS,
    )
  })
  it('nlerp follows the same path, but not at constant speed', () => {
    const a = [1, 0, 0, 0],
      b = quat.fromAxisAngle([0, 0, 1], 2.5)
    for (const t of [0.25, 0.5, 0.75]) {
      const n = quat.nlerp(a, b, t),
        s = quat.slerp(a, b, t)
      expect(Math.abs(n[1]) + Math.abs(n[2])).toBe(0) // still about z
      // at t = ½ both aim at the direction of a + b/|b|: nlerp's normalized b (3u), halving (exact), the sum (u) and
      // the normalization (3u), over |a + b̂| = 2cos(0.625) ≥ 1.6: < 6u; slerp as measured for a (a⁻¹b)^t
      if (t === 0.5) expectSameRotation(n, s, 6 * U + measured('slerpPower'))
      else expect(Math.abs(quat.angleBetween(a, n) - t * 2.5)).toBeGreaterThan(0.05)
    }
  })
})

describe('out-parameter variants: equal to the value functions, and safe when out aliases an input', () => {
  it('multiplyInto, composeInto, normalizeInto, fromAxisAngleInto', () => {
    fc.assert(
      fc.property(quatArb, quatArb, axisArb, angleArb, (a, b, axis, theta) => {
        const ab = quat.multiply(a, b)
        expect(quat.multiplyInto([0, 0, 0, 0], a, b)).toEqual(ab)
        expect(quat.multiplyInto([...a], [...a], b)).toEqual(ab) // fresh copies, to alias below
        const a1 = [...a]
        expect(quat.multiplyInto(a1, a1, b)).toEqual(ab)
        const b1 = [...b]
        expect(quat.multiplyInto(b1, a, b1)).toEqual(ab)
        const a2 = [...a]
        expect(quat.multiplyInto(a2, a2, a2)).toEqual(quat.multiply(a, a))
        const f = new Float64Array(a)
        expect(Array.from(quat.composeInto(f, b, f))).toEqual(quat.compose(b, a))
        // the Into variants use √(Σx²) where the value functions use Math.hypot: equal to an ulp
        const n = [...a]
        const nInto = quat.normalizeInto([0, 0, 0, 0], a)
        expect(quat.normalizeInto(n, n)).toEqual(nInto)
        // normalizeInto: x/√(Σ squares), γ₄/2 + 2u ≤ 4u relative; normalize: NORMALIZE_ERR (3u)
        expectClose(nInto, quat.normalize(a), NORMALIZE_ERR + 4 * U)
        // cos(θ/2) is the same; sin(θ/2)/√(Σ squares)·x (5u relative) against sin(θ/2)·unitVector(x) (3u + u)
        expectClose(quat.fromAxisAngleInto([0, 0, 0, 0], axis, theta), quat.fromAxisAngle(axis, theta), 9 * U)
      }),
      { numRuns: 500 },
    )
  })
  it('rotateInto, rotateInverseInto, toMat3Into, fromMat3Into, slerpInto', () => {
    fc.assert(
      fc.property(quatArb, quatArb, vec3Arb, fc.double({ min: 0, max: 1, noNaN: true }), (a, b, p, t) => {
        const p1 = [...p]
        expect(quat.rotateInto(p1, a, p1)).toEqual(quat.rotate(a, p))
        const p2 = [...p]
        expect(quat.rotateInverseInto(p2, a, p2)).toEqual(quat.rotateInverse(a, p))
        expect(quat.toMat3Into(new Array(9), a)).toEqual(quat.toMat3(a))
        const M = quat.toMat3(a)
        expect(quat.fromMat3Into([0, 0, 0, 0], M)).toEqual(quat.fromMat3(M))
        const s = quat.slerp(a, b, t)
        const a1 = [...a]
        expect(quat.slerpInto(a1, a1, b, t)).toEqual(s)
        const b1 = [...b]
        expect(quat.slerpInto(b1, a, b1, t)).toEqual(s)
        expect(Array.from(quat.slerpInto(new Float64Array(4), a, b, t, false))).toEqual(
          quat.slerp(a, b, t, { shortest: false }),
        )
      }),
      { numRuns: 500 },
    )
  })
})
