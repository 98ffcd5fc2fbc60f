import { describe, expect, it } from 'vitest'
import fc from 'fast-check'
import { Matrix3, Matrix4, Quaternion, Vector3 } from 'three'
import { DEG, mat3, orthonormalize } from '../../src/math'
import {
  COMPARED,
  frobeniusDistance,
  moonExact,
  moonMatrix,
  noiseMatrix,
  perturb,
  recipeSteps,
  repair,
  rotationAngleBetween,
  scaledRotation,
  type Method,
} from '../../src/scenes/orthonormalization/model'
import { mulberry32 } from '../../src/math/random'

/** A rotation from three.js (an independent implementation), as a row-major 3×3. */
function threeRotation(axis: [number, number, number], angleDeg: number): number[] {
  const q = new Quaternion().setFromAxisAngle(new Vector3(...axis).normalize(), angleDeg * DEG)
  const e = new Matrix3().setFromMatrix4(new Matrix4().makeRotationFromQuaternion(q)).elements // column-major
  return [e[0], e[3], e[6], e[1], e[4], e[7], e[2], e[5], e[8]]
}

const noisy = perturb(threeRotation([1, 2, 3], 40), 0.1, 7)

const U = 2 ** -53 // Higham's u (tests/math/helpers.ts)
/**
 * Measured (scripts/measure-bounds/scenes.ts, margin 4 unless said otherwise):
 * - repairs: 10⁷ matrices (2744 s niced; six maxima grew by up to 25% from 2·10⁶) s·R + noise (R three.js rotations
 *   about random axes, s ∈ {1, 2, [0.5, 3]}, noise ≤ 0.1 incl. 0 and tiny), one repair of each kind per matrix: the statistics the tests check, whose exact values are the closed
 *   forms 0, 1, −1, L³, L;
 * - ortho: 10⁷ matrices (1056 s niced; the maxima were the same at 6·10⁶) of entries k/1000 in [−2, 2] with
 *   |det| > 1e-3, half of them with a second row (or column) nearly parallel to the first and a large third (the
 *   ill-conditioned end): the lecture's recipe and Gram–Schmidt against the exact frame (double-double), and the tests'
 *   statistics;
 * - moon-repair: the moon's float32 R (method (b)) at every frame 1…72 000 (1000 orbits; deterministic), repaired.
 */
const MEASURED = {
  unitOrthonormality: 1.045e-15, // ‖RᵀR − I‖ after a unit repair (closed form 0)
  unitDet: 8.882e-16, // |det − 1|
  scaledOrthonormality: 2.315e-15, // 'first'/'mean': ‖(R/L)ᵀ(R/L) − I‖
  scaledDet: 1.11e-15, // |det/L³ − 1|
  scaledLength: 4.466e-16, // ||row| − L|/L
  recipe: 3.025e-15, // recipeSteps' last step against orthonormalize (Frobenius; the same method, other roundings)
  slideDet: 6.661e-16, // |det + 1| of the slide's literal recipe
  gsRecovers: 1.11e-15, // Gram–Schmidt undoing R·S, S·R, R·H: Frobenius to R
  gsAngle: 1.009e-15, // its angleToTrue
  angleBetween: 2.22e-15, // rotationAngleBetween of three.js rotations against the exact angle
  lectureVsExact: 2.129e-12, // ortho: the lecture's recipe against the exact frame (Frobenius)
  gsVsExact: 1.196e-11, // ortho: Gram–Schmidt against the exact frame
  detOfFrame: 8.882e-16, // ortho: |det(gs) + 1|, |det(lecture) − 1| for det M < 0
  moonRepairAngle: 2.065e-6, // moon-repair: the largest angleToTrue over all 72 000 frames (margin 2)
}

describe('seeded noise', () => {
  it('is reproducible for a seed and differs between seeds', () => {
    expect(noiseMatrix(42)).toEqual(noiseMatrix(42))
    expect(frobeniusDistance(noiseMatrix(42), noiseMatrix(43))).toBeGreaterThan(0.1)
  })
  it('stays within [−1, 1) and is roughly uniform', () => {
    const random = mulberry32(1)
    let sum = 0
    let min = 1
    let max = 0
    for (let i = 0; i < 20000; i++) {
      const x = random()
      sum += x
      min = Math.min(min, x)
      max = Math.max(max, x)
    }
    expect(min).toBeGreaterThanOrEqual(0)
    expect(max).toBeLessThan(1)
    expect(min).toBeLessThan(0.01)
    expect(max).toBeGreaterThan(0.99)
    // The mean of n uniform draws has σ = 1/√(12n) (0.0020 for n = 20 000): within 5σ of 1/2.
    expect(Math.abs(sum / 20000 - 0.5)).toBeLessThan(5 / Math.sqrt(12 * 20000))
  })
  it('moves every entry by at most the amplitude', () => {
    const base = mat3.identity()
    const m = perturb(base, 0.05, 3)
    for (let i = 0; i < 9; i++) expect(Math.abs(m[i] - base[i])).toBeLessThanOrEqual(0.05)
    expect(perturb(base, 0, 3)).toEqual(base)
  })
})

describe('R from the moon (lecture method (b))', () => {
  it('in float64 stays a rotation and lands on Ry(N·5°)', () => {
    const r = moonMatrix(1000, 52)
    // Worst-case linear growth (tests/moon/simulation.test.ts B_PER_FRAME): ‖ΔR‖_F ≤ 9.2u a frame; moonExact is
    // within 2 ulps (4u) per entry, ‖·‖_F ≤ 6u; ‖RᵀR − I‖_F ≤ 2‖ΔR‖_F + ‖ΔR‖²_F + 9γ₃.
    const e = 1000 * 9.2 * U
    expect(mat3.orthonormalityError(r)).toBeLessThanOrEqual(2 * e + e * e + 27 * U)
    expect(frobeniusDistance(r, moonExact(1000))).toBeLessThanOrEqual(e + 6 * U)
  })
  it('after 72 frames (one orbit) float64 is back at the identity', () => {
    expect(frobeniusDistance(moonMatrix(72, 52), mat3.identity())).toBeLessThanOrEqual(72 * 9.2 * U) // as above
  })
  it('in float32 drifts to the ‖RᵀR − I‖ the digest reports (~6e-4) over long runs', () => {
    const error = mat3.orthonormalityError(moonMatrix(20000, 23))
    // The digest gives one significant digit (6e-4): [5.5e-4, 6.5e-4).
    expect(error).toBeGreaterThanOrEqual(5.5e-4)
    expect(error).toBeLessThan(6.5e-4)
  })
  it('with fewer mantissa bits drifts much further', () => {
    expect(mat3.orthonormalityError(moonMatrix(1000, 10))).toBeGreaterThan(
      100 * mat3.orthonormalityError(moonMatrix(1000, 23)),
    )
  })
  it('float32 is exactly what a Math.fround loop written out by hand gives', () => {
    const f = Math.fround
    const c = f(Math.cos(5 * DEG))
    const s = f(Math.sin(5 * DEG))
    // Ry = [c 0 s; 0 1 0; −s 0 c], rounded; R·Ry with each product and sum rounded, zeros included.
    const ry = [c, 0, s, 0, 1, 0, -s, 0, c]
    let r = [1, 0, 0, 0, 1, 0, 0, 0, 1]
    for (let n = 0; n < 300; n++) {
      const next = new Array<number>(9)
      for (let i = 0; i < 3; i++)
        for (let j = 0; j < 3; j++)
          next[3 * i + j] = f(
            f(f(r[3 * i] * ry[j]) + f(r[3 * i + 1] * ry[3 + j])) + f(r[3 * i + 2] * ry[6 + j]),
          )
      r = next
    }
    expect(moonMatrix(300, 23)).toEqual(r)
  })
})

describe('the recipe, step by step', () => {
  for (const by of ['rows', 'columns'] as const)
    for (const method of ['lecture', 'slide-literal', 'gram-schmidt'] as Method[])
      for (const scale of ['unit', 'first', 'mean'] as const)
        it(`ends where orthonormalize() ends (${by}, ${method}, ${scale})`, () => {
          const steps = recipeSteps(noisy, { by, method, scale })
          expect(steps).toHaveLength(4)
          expect(steps[0]).toEqual(noisy)
          expect(
            frobeniusDistance(steps[3], orthonormalize(noisy, { by, method, scale })),
          ).toBeLessThanOrEqual(4 * MEASURED.recipe)
        })

  it('step 1 changes only the first row; step 2 only the third; step 3 only the second (lecture, rows)', () => {
    const [m0, m1, m2, m3] = recipeSteps(noisy, { by: 'rows', method: 'lecture', scale: 'unit' })
    const changedRows = (a: number[], b: number[]): number[] =>
      [0, 1, 2].filter(
        (r) =>
          frobeniusDistance(
            mat3.row(a, r).concat(0, 0, 0, 0, 0, 0),
            mat3.row(b, r).concat(0, 0, 0, 0, 0, 0),
          ) > 0,
      )
    expect(changedRows(m0, m1)).toEqual([0])
    expect(changedRows(m1, m2)).toEqual([2])
    expect(changedRows(m2, m3)).toEqual([1])
  })

  it('the erratum: the slide’s row1 × row3 gives det −1, row3 × row1 gives +1', () => {
    const slide = recipeSteps(noisy, { by: 'rows', method: 'slide-literal', scale: 'unit' })[3]
    const lecture = recipeSteps(noisy, { by: 'rows', method: 'lecture', scale: 'unit' })[3]
    expect(Math.abs(mat3.determinant(slide) + 1)).toBeLessThanOrEqual(4 * MEASURED.slideDet)
    expect(Math.abs(mat3.determinant(lecture) - 1)).toBeLessThanOrEqual(4 * MEASURED.unitDet)
    // The mirror differs only in the sign of the second row.
    expect(mat3.row(slide, 1).map((x) => -x)).toEqual(mat3.row(lecture, 1).map((x) => x + 0))
  })
})

describe('repairs', () => {
  it('bring ‖RᵀR − I‖ down to rounding level, with det +1', () => {
    expect(mat3.orthonormalityError(noisy)).toBeGreaterThan(0.05)
    for (const { by, method } of COMPARED) {
      const r = repair(noisy, by, method, 'unit', null)
      expect(r.orthonormalityError).toBeLessThanOrEqual(4 * MEASURED.unitOrthonormality)
      expect(Math.abs(r.determinant - 1)).toBeLessThanOrEqual(4 * MEASURED.unitDet)
    }
  })
  it('rows and columns give different results on a noisy matrix (lecture)', () => {
    const rows = repair(noisy, 'rows', 'lecture', 'unit', null).matrix
    const columns = repair(noisy, 'columns', 'lecture', 'unit', null).matrix
    expect(frobeniusDistance(rows, columns)).toBeGreaterThan(0.01)
  })
  it('the uniform-scale variants keep a uniform scale of 2', () => {
    const m = perturb(
      threeRotation([0, 0, 1], 30).map((x) => 2 * x),
      0.01,
      5,
    )
    const lengths = [0, 1, 2].map((k) => Math.hypot(...mat3.row(m, k)))
    for (const scale of ['first', 'mean'] as const) {
      const r = repair(m, 'rows', 'lecture', scale, null)
      // Rows of length L (the first row's, or the mean): det = L³, close to 2³ (the noise is 0.01).
      const L = scale === 'first' ? lengths[0] : (lengths[0] + lengths[1] + lengths[2]) / 3
      expect(Math.abs(mat3.determinant(r.matrix) / L ** 3 - 1)).toBeLessThanOrEqual(4 * MEASURED.scaledDet)
      expect(Math.abs(L - 2)).toBeLessThan(0.01 * Math.sqrt(3))
      expect(r.orthonormalityError).toBeLessThanOrEqual(4 * MEASURED.scaledOrthonormality)
    }
    const mean = repair(m, 'rows', 'lecture', 'mean', null).matrix
    const L = (lengths[0] + lengths[1] + lengths[2]) / 3
    expect(Math.abs(Math.hypot(...mat3.row(mean, 2)) - L) / L).toBeLessThanOrEqual(4 * MEASURED.scaledLength)
  })
  it('repairing the moon’s float32 R gives a rotation a few 1e-4 rad or less from the true Ry', () => {
    const truth = moonExact(20000)
    const r = repair(moonMatrix(20000, 23), 'rows', 'lecture', 'unit', truth)
    expect(r.orthonormalityError).toBeLessThanOrEqual(4 * MEASURED.unitOrthonormality)
    expect(r.angleToTrue).toBeLessThanOrEqual(2 * MEASURED.moonRepairAngle)
  })
})

describe('rotation with non-uniform scale', () => {
  const anglesDeg = [10, 45, 90]
  const scale = [2, 1, 0.5]
  const truth = scaledRotation(anglesDeg, [1, 1, 1], 'RS')

  it('scale first (R·S): Gram–Schmidt on the columns recovers R exactly; the row recipe does not', () => {
    const m = scaledRotation(anglesDeg, scale, 'RS')
    expect(repair(m, 'columns', 'gram-schmidt', 'unit', truth).angleToTrue).toBeLessThanOrEqual(
      4 * MEASURED.gsAngle,
    )
    expect(
      frobeniusDistance(repair(m, 'columns', 'gram-schmidt', 'unit', truth).matrix, truth),
    ).toBeLessThanOrEqual(4 * MEASURED.gsRecovers)
    expect(repair(m, 'rows', 'lecture', 'unit', truth).angleToTrue).toBeGreaterThan(5 * DEG)
    expect(repair(m, 'rows', 'gram-schmidt', 'unit', truth).angleToTrue).toBeGreaterThan(5 * DEG)
  })
  it('rotation first (S·R): now the rows recover R and the columns do not — the matrix alone cannot say which', () => {
    const m = scaledRotation(anglesDeg, scale, 'SR')
    expect(
      frobeniusDistance(repair(m, 'rows', 'gram-schmidt', 'unit', truth).matrix, truth),
    ).toBeLessThanOrEqual(4 * MEASURED.gsRecovers)
    expect(repair(m, 'columns', 'gram-schmidt', 'unit', truth).angleToTrue).toBeGreaterThan(5 * DEG)
  })
  it('a shear applied first (R·H, H upper triangular) is also undone by Gram–Schmidt on the columns (QR)', () => {
    const shear = [1, 0.6, 0, 0, 1, 0.3, 0, 0, 1]
    const m = mat3.multiply(truth, shear)
    expect(
      frobeniusDistance(repair(m, 'columns', 'gram-schmidt', 'unit', truth).matrix, truth),
    ).toBeLessThanOrEqual(4 * MEASURED.gsRecovers)
  })
})

describe('rotationAngleBetween', () => {
  it('matches the angle of three.js rotations', () => {
    // The reference 25·DEG, 30·DEG is itself within 2u relative of the exact angle.
    const tol = (radians: number): number => 4 * MEASURED.angleBetween + 2 * U * radians
    expect(
      Math.abs(rotationAngleBetween(threeRotation([1, 1, 0], 30), mat3.identity()) - 30 * DEG),
    ).toBeLessThanOrEqual(tol(30 * DEG))
    expect(
      Math.abs(rotationAngleBetween(threeRotation([0, 1, 0], 10), threeRotation([0, 1, 0], 35)) - 25 * DEG),
    ).toBeLessThanOrEqual(tol(25 * DEG))
  })
  it('is NaN for a reflection', () => {
    expect(rotationAngleBetween([1, 0, 0, 0, -1, 0, 0, 0, 1], mat3.identity())).toBeNaN()
  })
})

describe('the lecture’s recipe and Gram–Schmidt in 3D (a property, over random matrices)', () => {
  it('agree when det M > 0 and differ only in the sign of the last vector when det M < 0', () => {
    const entry = fc.integer({ min: -2000, max: 2000 }).map((n) => n / 1000)
    fc.assert(
      fc.property(
        fc.array(entry, { minLength: 9, maxLength: 9 }),
        fc.constantFrom('rows' as const, 'columns' as const),
        (m, by) => {
          const det = mat3.determinant(m)
          fc.pre(Math.abs(det) > 1e-3)
          const lecture = orthonormalize(m, { by, method: 'lecture' })
          const gs = orthonormalize(m, { by, method: 'gram-schmidt' })
          if (det > 0)
            return frobeniusDistance(lecture, gs) <= 4 * (MEASURED.lectureVsExact + MEASURED.gsVsExact)
          return (
            Math.abs(mat3.determinant(gs) + 1) <= 4 * MEASURED.detOfFrame &&
            Math.abs(mat3.determinant(lecture) - 1) <= 4 * MEASURED.detOfFrame
          )
        },
      ),
      { numRuns: 2000 },
    )
  })
})

describe('(nearly) parallel rows: no repair, in the recipe as in the math core (issue 14 §7)', () => {
  // Row 2 = 3 × row 1 (and column 2 = 7 × column 1): the rounding noise of row1 × row2 is not a direction.
  const parallel = [0.1, 0.7, 0.3, 0.3, 2.1, 0.9, 0, 0, 1]
  const fives = [5, 5, 5, 5, 5, 5, 5, 5, 5]
  for (const [name, m] of [
    ['row 2 = 3·row 1', parallel],
    ['all fives', fives],
  ] as const) {
    for (const method of ['lecture', 'gram-schmidt'] as const) {
      it(`${name}, ${method}: recipeSteps throws a RangeError, like orthonormalize`, () => {
        for (const by of ['rows', 'columns'] as const) {
          expect(() => orthonormalize(m, { by, method })).toThrow(RangeError)
          expect(() => recipeSteps(m, { by, method, scale: 'unit' })).toThrow(RangeError)
        }
      })
    }
  }
})
