/**
 * The lab's derived numbers against the lecture's worked example and against three.js (an independent
 * implementation: Quaternion.multiplyQuaternions, Vector3.applyAxisAngle, Matrix4.makeRotationFromQuaternion).
 */
import fc from 'fast-check'
import { Matrix4, Quaternion, Vector3 } from 'three'
import { describe, expect, it } from 'vitest'
import { U, expectAllWithin, gamma, quatProductPairBound } from '../bounds'
import {
  compositionReadout,
  formatUnitProduct,
  operations,
  productSteps,
  rotationCircleInto,
  rotationReadout,
  unitProduct,
  type UnitName,
} from '../../src/scenes/quaternions/model'

const DEG = Math.PI / 180
/** Every |actual[i] − expected[i]| ≤ tol (one number, or one per entry). */
const close = expectAllWithin

/**
 * Measured (scripts/measure-bounds/scenes.ts rotation and composition: 10⁷ inputs each, of axes in [−10, 10]³ with
 * fc.double-like tiny, subnormal and huge-ratio components, angles in [−2π, 2π] with 0, ±π, ±2π, points in [−2, 2]³),
 * the largest entry error against the exact rotation of the exact (axis, θ), in double-double. Margin 4 on each; a
 * comparison of two of them allows the sum.
 */
const MEASURED = {
  rotated: 1.533e-15, // src q p q⁻¹: rotatedInverse 1.533e-15 (rotated and rotatedByNegative 1.529e-15)
  matrixTimesPoint: 3.201e-15, // src R p
  threeRotate: 3.215e-15, // three.js Vector3.applyAxisAngle (θ and −θ; θ alone 3.119e-15)
  matrix: 1.613e-15, // src quat.toMat3 (and three.js makeRotationFromQuaternion of src's q: 1.613e-15)
  circle: 3.395e-15, // the circle's point at ±θ, drawn with this test's cos/sin (at 0: 4.441e-16 from p)
  circleAtZero: 4.441e-16,
  inTurn: 2.025e-15, // src composition in turn and in one go (in one go 2.025e-15, in turn 1.999e-15)
  throughMatrices: 4.446e-15, // src R2·R1·p
  otherOrder: 1.764e-15,
  threeInTurn: 4.621e-15, // three.js applyAxisAngle twice (R2 R1 p; R1 R2 p 4.214e-15)
}
const ERR = Object.fromEntries(Object.entries(MEASURED).map(([k, v]) => [k, 4 * v])) as typeof MEASURED
/** three.js stores (x, y, z, w); the lecture writes [s, x, y, z]. */
const threeProduct = (a: number[], b: number[]): number[] => {
  const q = new Quaternion().multiplyQuaternions(
    new Quaternion(a[1], a[2], a[3], a[0]),
    new Quaternion(b[1], b[2], b[3], b[0]),
  )
  return [q.w, q.x, q.y, q.z]
}
const threeRotate = (axis: number[], theta: number, p: number[]): number[] => {
  const v = new Vector3(p[0], p[1], p[2]).applyAxisAngle(
    new Vector3(axis[0], axis[1], axis[2]).normalize(),
    theta,
  )
  return [v.x, v.y, v.z]
}

const small = fc.double({ min: -10, max: 10, noNaN: true, noDefaultInfinity: true })
const quaternion = fc.tuple(small, small, small, small).filter((q) => Math.hypot(...q) > 1e-3)
const direction = fc.tuple(small, small, small).filter((v) => Math.hypot(...v) > 1e-3)
const point = fc.tuple(small, small, small).map((v) => v.map((c) => c / 5))
const angle = fc.double({ min: -2 * Math.PI, max: 2 * Math.PI, noNaN: true })

describe('the product, step by step (the slide’s example)', () => {
  const qa = [2, -2, 3, -4]
  const qb = [1, -2, 5, -6]

  it('qa·qb: s = 2·1 − 43 = −41, a × b = 2i − 4j − 4k, v = −4i + 9j − 20k', () => {
    const steps = productSteps(qa, qb)
    expect(steps.scalarProduct).toBe(2)
    expect(steps.dotTerms).toEqual([4, 15, 24])
    expect(steps.dot).toBe(43)
    expect(steps.scalar).toBe(-41)
    expect(steps.saB).toEqual([-4, 10, -12])
    expect(steps.sbA).toEqual([-2, 3, -4])
    expect(steps.cross).toEqual([2, -4, -4])
    expect(steps.vector).toEqual([-4, 9, -20])
    expect(steps.product).toEqual([-41, -4, 9, -20])
  })

  it('qb·qa = [−41, −8i + 17j − 12k]: the cross product changes sign, nothing else', () => {
    const steps = productSteps(qb, qa)
    expect(steps.scalar).toBe(-41)
    expect(steps.cross).toEqual([-2, 4, 4])
    expect(steps.vector).toEqual([-8, 17, -12])
    expect(steps.product).toEqual([-41, -8, 17, -12])
  })

  it('the steps add up to the product, which agrees with three.js, for random quaternions', () => {
    fc.assert(
      fc.property(quaternion, quaternion, (a, b) => {
        const steps = productSteps(a, b)
        // Each is a sum of 4 products per component, in three orders (derived: quatProductPairBound).
        close([steps.scalar, ...steps.vector], steps.product, quatProductPairBound(a, b))
        close(steps.product, threeProduct(a, b), quatProductPairBound(a, b))
      }),
      { numRuns: 2000 },
    )
  })
})

describe('the i, j, k table (Hamilton: i² = j² = k² = ijk = −1)', () => {
  const table: [UnitName, UnitName, string][] = [
    ['i', 'j', 'k'],
    ['j', 'k', 'i'],
    ['k', 'i', 'j'],
    ['j', 'i', '−k'],
    ['k', 'j', '−i'],
    ['i', 'k', '−j'],
    ['i', 'i', '−1'],
    ['j', 'j', '−1'],
    ['k', 'k', '−1'],
    ['1', 'k', 'k'],
    ['j', '1', 'j'],
    ['1', '1', '1'],
  ]
  it.each(table)('%s·%s = %s', (row, column, expected) => {
    expect(formatUnitProduct(unitProduct(row, column))).toBe(expected)
  })
})

describe('the other operations', () => {
  const ops = operations([2, -2, 3, -4], [1, -2, 5, -6], 2)

  it('sum, difference, scalar multiple and conjugates, by the lecture’s formulas', () => {
    expect(ops.sum).toEqual([3, -4, 8, -10])
    expect(ops.difference).toEqual([1, 0, -2, 2])
    expect(ops.scaled).toEqual([4, -4, 6, -8])
    expect(ops.conjugateA).toEqual([2, 2, -3, 4])
    expect(ops.conjugateB).toEqual([1, 2, -5, 6])
  })

  it('|qa| = √33, |qb| = √66 and |qa qb| = |qa||qb|', () => {
    expect(ops.normSquaredA).toBe(33)
    // quat.norm is Math.hypot (1 ulp: 2u relative), Math.sqrt is correctly rounded (u/2); qa qb = [−41, −4, 9, −20]
    // is exact (integers), so |qa qb| is one hypot; |qa||qb| is two and a product (5u) against one sqrt.
    close([ops.normA], [Math.sqrt(33)], 3 * U * Math.sqrt(33))
    close([ops.normB], [Math.sqrt(66)], 3 * U * Math.sqrt(66))
    close([ops.normOfProduct], [Math.sqrt(33 * 66)], 3 * U * Math.sqrt(33 * 66))
    close([ops.productOfNorms], [Math.sqrt(33 * 66)], 6 * U * Math.sqrt(33 * 66))
  })

  it('qa⁻¹ = qa*/|qa|² = [2, 2, −3, 4]/33, and qa qa⁻¹ = 1', () => {
    expect(ops.inverseA.ok && ops.inverseA.value).toEqual([2 / 33, 2 / 33, -3 / 33, 4 / 33])
    // qa⁻¹'s components are rounded once (u relative); each component of qa·qa⁻¹ sums 4 products with
    // Σ|aᵢ||a⁻¹ⱼ| ≤ |qa||qa⁻¹| = 1 (Cauchy–Schwarz), so it is within (u + γ₄)·1 of the exact [1, 0, 0, 0].
    close(ops.checkInverseA.ok ? ops.checkInverseA.value : [], [1, 0, 0, 0], (U + gamma(4)) * (1 + U))
    const normalized = ops.normalizedA.ok ? ops.normalizedA.value : []
    // normalize: 3u relative per component (NORMALIZE_ERR); the reference c/√33: u more.
    const exactUnit = [2, -2, 3, -4].map((c) => c / Math.sqrt(33))
    close(
      normalized,
      exactUnit,
      exactUnit.map((c) => 4 * U * Math.abs(c)),
    )
  })

  it('qa qb − qb qa = [0, 2 a × b] = [0, 4, −8, −8]', () => {
    expect(ops.commutator).toEqual([0, 4, -8, -8])
  })

  it('the zero quaternion has no inverse and no normalization (a reason, not a throw)', () => {
    const zero = operations([0, 0, 0, 0], [1, 0, 0, 0], 1)
    expect(zero.inverseA).toEqual({ ok: false, reason: 'zero' })
    expect(zero.normalizedA).toEqual({ ok: false, reason: 'zero' })
    expect(zero.checkInverseA.ok).toBe(false)
  })
})

describe('rotation by q p q⁻¹', () => {
  it('120° about (1, 1, 1)/√3 takes x to y, and q⁻¹ p q takes x to z (a closed form)', () => {
    const r = rotationReadout([1, 1, 1], 120 * DEG, [1, 0, 0])
    // q: fl(120·DEG) is within 2u·θ, so θ/2 within u·θ; cos and sin 1 ulp (< 2u·|value|), the axis normalized 3u.
    const theta = 120 * DEG
    close(r.q, [0.5, 0.5, 0.5, 0.5], U * theta + 2 * U * 0.5 + 3 * U * 0.5)
    close(r.rotated, [0, 1, 0], ERR.rotated)
    close(r.rotatedInverse, [0, 0, 1], ERR.rotated)
    close(r.matrix, [0, 0, 1, 1, 0, 0, 0, 1, 0], ERR.matrix)
  })

  it('θ = 360° gives q = [−1, 0, 0, 0], the same rotation as q = 1: p stays', () => {
    const r = rotationReadout([0, 0, 1], 360 * DEG, [1, 0, 0.5])
    // θ/2 = fl(360·DEG)/2 is within 2πu of π: cos is −1 to within (2πu)²/2, sin within 2πu of 0.
    close(r.q, [-1, 0, 0, 0], 2 * Math.PI * U * (1 + U))
    close(r.rotated, [1, 0, 0.5], ERR.rotated)
  })

  it('agrees with three.js for random axes, angles and points; −q gives the same point; R p = q p q⁻¹', () => {
    fc.assert(
      fc.property(direction, angle, point, (axis, theta, p) => {
        const r = rotationReadout(axis, theta, p)
        close(r.rotated, threeRotate(axis, theta, p), ERR.rotated + ERR.threeRotate)
        close(r.rotatedInverse, threeRotate(axis, -theta, p), ERR.rotated + ERR.threeRotate)
        close(r.rotatedByNegative, r.rotated, 2 * ERR.rotated)
        close(r.matrixTimesPoint, r.rotated, ERR.matrixTimesPoint + ERR.rotated)
        const m = new Matrix4().makeRotationFromQuaternion(new Quaternion(r.q[1], r.q[2], r.q[3], r.q[0]))
        const e = m.elements // column-major
        close(r.matrix, [e[0], e[4], e[8], e[1], e[5], e[9], e[2], e[6], e[10]], 2 * ERR.matrix)
        expect(Math.abs(r.pure[0])).toBe(0)
      }),
      { numRuns: 2000 },
    )
  })
})

describe('composition: q1 first, then q2', () => {
  it('90° about x, then 90° about y takes (0, 1, 0) to (1, 0, 0); the other order to (0, 0, 1)', () => {
    const q1 = [Math.SQRT1_2, Math.SQRT1_2, 0, 0]
    const q2 = [Math.SQRT1_2, 0, Math.SQRT1_2, 0]
    const c = compositionReadout(q1, q2, [0, 1, 0])
    close(c.afterFirst, [0, 0, 1], ERR.rotated)
    close(c.inTurn, [1, 0, 0], ERR.inTurn)
    close(c.inOneGo, [1, 0, 0], ERR.inTurn)
    close(c.otherOrder, [0, 0, 1], ERR.otherOrder)
  })

  it('(q2 q1) p (q2 q1)⁻¹ = q2(q1 p q1⁻¹)q2⁻¹ = R2 R1 p = three.js applying both in turn', () => {
    fc.assert(
      fc.property(direction, angle, direction, angle, point, (a1, t1, a2, t2, p) => {
        const q1 = rotationReadout(a1, t1, p).q
        const q2 = rotationReadout(a2, t2, p).q
        const c = compositionReadout(q1, q2, p)
        const expected = threeRotate(a2, t2, threeRotate(a1, t1, p))
        close(c.inTurn, expected, ERR.inTurn + ERR.threeInTurn)
        close(c.inOneGo, expected, ERR.inTurn + ERR.threeInTurn)
        close(c.throughMatrices, expected, ERR.throughMatrices + ERR.threeInTurn)
        close(c.otherOrder, threeRotate(a1, t1, threeRotate(a2, t2, p)), ERR.otherOrder + ERR.threeInTurn)
      }),
      { numRuns: 1000 },
    )
  })
})

describe('the circle p moves on', () => {
  it('its point at angle θ is q p q⁻¹, and at −θ is q⁻¹ p q', () => {
    fc.assert(
      fc.property(direction, angle, point, (axis, theta, p) => {
        const unit = axis.map((c) => c / Math.hypot(...axis))
        const circle = new Float64Array(9)
        const r = rotationCircleInto(circle, unit, p)
        fc.pre(r > 1e-6)
        const at = (alpha: number): number[] =>
          [0, 1, 2].map(
            (i) => circle[i] + r * (Math.cos(alpha) * circle[3 + i] + Math.sin(alpha) * circle[6 + i]),
          )
        close(at(0), p, ERR.circleAtZero)
        close(at(theta), threeRotate(axis, theta, p), ERR.circle + ERR.threeRotate)
        close(at(-theta), threeRotate(axis, -theta, p), ERR.circle + ERR.threeRotate)
      }),
      { numRuns: 1000 },
    )
  })

  it('a point on the axis has no circle (radius 0)', () => {
    expect(rotationCircleInto(new Float64Array(9), [0, 0, 1], [0, 0, 0.7])).toBe(0)
  })
})
