/** vec3, mat3 and axis–angle basics; orthonormalization properties. */
import fc from 'fast-check'
import { describe, expect, it } from 'vitest'
import { axisAngle, mat3, orthonormalize, quat, vec3 } from '../../src/math'
import {
  RUNS,
  angleArb,
  axisArb,
  det,
  expectClose,
  mul,
  mulVec,
  real,
  transposed,
  unitQuatArb,
  vec3Arb,
  U,
  measured,
} from './helpers'

const mat3Arb = fc.array(real(-3, 3), { minLength: 9, maxLength: 9 })

describe('vec3', () => {
  it('add, sub, scale, dot, cross, length, distance, normalize', () => {
    expect(vec3.add([1, 2, 3], [4, 5, 6])).toEqual([5, 7, 9])
    expect(vec3.sub([1, 2, 3], [4, 5, 6])).toEqual([-3, -3, -3])
    expect(vec3.scale([1, 2, 3], -2)).toEqual([-2, -4, -6])
    expect(vec3.dot([1, 2, 3], [4, 5, 6])).toBe(32)
    expect(vec3.cross([1, 0, 0], [0, 1, 0])).toEqual([0, 0, 1]) // right-handed
    expect(vec3.cross([1, 2, 3], [4, 5, 6])).toEqual([-3, 6, -3])
    expect(vec3.length([3, 4, 12])).toBe(13)
    expect(vec3.distance([1, 1, 1], [4, 5, 13])).toBe(13)
    expect(vec3.normalize([3, 4, 12])).toEqual([3 / 13, 4 / 13, 12 / 13])
    expect(vec3.normalize([1e-200, 0, 0])).toEqual([1, 0, 0])
    const a = [1, 2, 3]
    expect(vec3.crossInto(a, a, [4, 5, 6])).toEqual([-3, 6, -3]) // aliasing
  })
})

describe('mat3', () => {
  it('fromRows, fromColumns, row, column, identity', () => {
    const m = mat3.fromRows([1, 2, 3], [4, 5, 6], [7, 8, 9])
    expect(m).toEqual([1, 2, 3, 4, 5, 6, 7, 8, 9])
    expect(mat3.fromColumns([1, 4, 7], [2, 5, 8], [3, 6, 9])).toEqual(m)
    expect(mat3.row(m, 1)).toEqual([4, 5, 6])
    expect(mat3.column(m, 2)).toEqual([3, 6, 9])
    expect(() => mat3.row(m, 3)).toThrow(RangeError)
    expect(mat3.multiplyScalar(m, 2)[8]).toBe(18)
    expect(mat3.determinant(m)).toBe(0)
    expect(mat3.determinant([2, 0, 0, 0, 3, 0, 0, 0, 4])).toBe(24)
  })
  it('multiply, transpose, apply agree with the plain definitions; the Into variants alias safely', () => {
    fc.assert(
      fc.property(mat3Arb, mat3Arb, vec3Arb, (a, b, v) => {
        // the same sums of the same products, left to right (mul starts from 0, which adds nothing but the sign of a
        // zero): equal, ±0 aside
        expectClose(mat3.multiply(a, b), mul(a, b), 0)
        expect(mat3.transpose(a)).toEqual(transposed(a))
        expectClose(mat3.apply(a, v), mulVec(a, v), 0)
        expect(Math.abs(mat3.determinant(a) - det(a))).toBe(0)
        const ab = mat3.multiply(a, b)
        const a1 = [...a]
        expect(mat3.multiplyInto(a1, a1, b)).toEqual(ab)
        const b1 = [...b]
        expect(mat3.multiplyInto(b1, a, b1)).toEqual(ab)
        const sq = [...a]
        expect(mat3.multiplyInto(sq, sq, sq)).toEqual(mat3.multiply(a, a))
        const t = [...a]
        expect(mat3.transposeInto(t, t)).toEqual(transposed(a))
        const v1 = [...v]
        expect(mat3.applyInto(v1, a, v1)).toEqual(mat3.apply(a, v))
        const v2 = [...v]
        expect(mat3.applyTransposeInto(v2, a, v2)).toEqual(mat3.apply(transposed(a), v))
      }),
      RUNS,
    )
  })
  it('orthonormalityError ‖MᵀM − I‖_F: 0 for rotations, exact for a scaled identity', () => {
    expect(mat3.orthonormalityError(mat3.identity())).toBe(0)
    expect(mat3.orthonormalityError([2, 0, 0, 0, 2, 0, 0, 0, 2])).toBe(Math.sqrt(27)) // 3 entries of 4 − 1
    expect(mat3.orthonormalityError([1, 0, 0, 0, 1, 0, 0, 0, -1])).toBe(0) // a reflection is orthonormal too
    fc.assert(
      fc.property(axisArb, angleArb, (axis, theta) => {
        expect(mat3.orthonormalityError(mat3.rotationAxis(axis, theta))).toBeLessThanOrEqual(
          measured('rotationAxisOrthonormal'),
        )
      }),
      RUNS,
    )
  })
  it('rotationXInto/YInto/ZInto equal rotationX/Y/Z', () => {
    for (const t of [0, 0.5, -2, Math.PI]) {
      expect(mat3.rotationXInto(new Array(9), t)).toEqual(mat3.rotationX(t))
      expect(mat3.rotationYInto(new Float64Array(9), t)).toEqual(new Float64Array(mat3.rotationY(t)))
      expect(mat3.rotationZInto(new Array(9), t)).toEqual(mat3.rotationZ(t))
    }
  })
})

describe('axis–angle', () => {
  it('fromMat3/fromQuat: angle in [0, π], and the axis–angle rebuilds the rotation', () => {
    fc.assert(
      fc.property(unitQuatArb, (q) => {
        const a = axisAngle.fromQuat(q)
        expect(a.angle >= 0 && a.angle <= Math.PI).toBe(true)
        expect(Math.abs(Math.hypot(...a.axis) - 1)).toBeLessThanOrEqual(measured('axisNorm'))
        expect(quat.angleBetween(axisAngle.toQuat(a.axis, a.angle), q)).toBeLessThanOrEqual(
          measured('axisAngleQuat'),
        )
        const m = axisAngle.fromMat3(quat.toMat3(q))
        expectClose(axisAngle.toMat3(m.axis, m.angle), quat.toMat3(q), measured('axisAngleMat'))
      }),
      RUNS,
    )
  })
  it('interpolate: the axis turns in the plane of A1 and A2 at constant speed, the angle blends linearly', () => {
    fc.assert(
      fc.property(axisArb, axisArb, real(0, 1), (a1, a2, k) => {
        // φ and the angle turned as atan2(|u × v|, u·v), accurate to a few u (acos loses digits near 0 and π)
        const angleOf = (u: ArrayLike<number>, v: ArrayLike<number>) =>
          Math.atan2(vec3.length(vec3.cross(u, v)), vec3.dot(u, v))
        const phi = angleOf(a1, a2)
        fc.pre(phi > 1e-3 && phi < Math.PI - 1e-3)
        const r = axisAngle.interpolate(a1, 0.2, a2, 1.4, k)
        const B = vec3.cross(a1, a2)
        expect(Math.abs(vec3.dot(r.axis, B))).toBeLessThanOrEqual(measured('interpolatePlane')) // stays ⊥ B
        expect(Math.abs(angleOf(r.axis, a1) - k * phi)).toBeLessThanOrEqual(measured('interpolateTurn'))
        expect(Math.abs(r.angle - (0.2 + 1.2 * k))).toBeLessThanOrEqual(measured('interpolateAngle'))
      }),
      RUNS,
    )
  })
  it('interpolate with opposite axes: B is the documented perpendicular, the axis sweeps half a circle', () => {
    // B = [0, 0, 1] × [1, 0, 0] = [0, 1, 0] exactly, φ = fl(π); the axis is [sin kφ, 0, cos kφ] rounded, and
    // |cos(fl(π)/2)| = |sin(fl(π))| = |fl(π) − π| ≤ 2u (half an ulp of π) to first order
    const r = axisAngle.interpolate([0, 0, 1], 1, [0, 0, -1], 1, 0.5)
    expect(Math.abs(r.axis[2])).toBeLessThanOrEqual(2 * U) // halfway: perpendicular to both
    expectClose(axisAngle.interpolate([0, 0, 1], 1, [0, 0, -1], 1, 1).axis, [0, 0, -1], 2 * U)
  })
  it('spherical: latitude above the xz-plane (y up), longitude right-handed about +y from +x', () => {
    expect(axisAngle.toSpherical([1, 0, 0])).toEqual({ longitude: 0, latitude: 0 })
    // atan2(±1, 0) is ±π/2 correctly rounded (fdlibm returns its constant)
    expect(axisAngle.toSpherical([0, 0, -1]).longitude).toBe(Math.PI / 2)
    expect(axisAngle.toSpherical([0, 0, 1]).longitude).toBe(-Math.PI / 2)
    expect(axisAngle.toSpherical([-1, 0, 0]).longitude).toBe(Math.PI) // (−π, π]
    expect(axisAngle.toSpherical([0, 2, 0])).toEqual({ longitude: 0, latitude: Math.PI / 2 }) // pole: longitude 0
    expect(axisAngle.toSpherical([0, -1, 0]).latitude).toBe(-Math.PI / 2)
    // longitude λ is Ry(λ) applied to the direction at longitude 0
    fc.assert(
      fc.property(real(-Math.PI, Math.PI), real(-1.5, 1.5), (lon, lat) => {
        const axis = axisAngle.fromSpherical(lon, lat)
        // fromSpherical(0, φ) = [cos φ, sin φ, −0]: Ry's products with 0 and 1 are exact, so this is equal
        expectClose(axis, mulVec(mat3.rotationY(lon), axisAngle.fromSpherical(0, lat)), 0)
        const back = axisAngle.toSpherical(axis)
        expect(Math.abs(back.latitude - lat)).toBeLessThanOrEqual(measured('latitude'))
        if (lon > -Math.PI) expect(Math.abs(back.longitude - lon)).toBeLessThanOrEqual(measured('longitude'))
      }),
      RUNS,
    )
  })
})

describe('orthonormalize (properties)', () => {
  const noisyRotation = fc
    .tuple(unitQuatArb, fc.array(real(-1e-3, 1e-3), { minLength: 9, maxLength: 9 }))
    .map(([q, noise]) => quat.toMat3(q).map((x, i) => x + noise[i]))
  it('every mode gives a rotation (det +1, ‖RᵀR − I‖ ≈ 0) near the input; slide-literal gives det −1', () => {
    fc.assert(
      fc.property(noisyRotation, (m) => {
        for (const by of ['rows', 'columns'] as const) {
          for (const method of ['lecture', 'gram-schmidt'] as const) {
            const r = orthonormalize(m, { by, method })
            expect(mat3.orthonormalityError(r)).toBeLessThanOrEqual(measured('orthonormal'))
            expect(Math.abs(det(r) - 1)).toBeLessThanOrEqual(measured('det'))
            expectClose(r, m, 1e-2) // not rounding: the noise is ≤ 1e-3 per entry, 3e-3 in the Frobenius norm
          }
          expect(Math.abs(det(orthonormalize(m, { by, method: 'slide-literal' })) + 1)).toBeLessThanOrEqual(
            measured('det'),
          )
        }
      }),
      { numRuns: 1000 },
    )
  })
  it('is idempotent', () => {
    fc.assert(
      fc.property(noisyRotation, (m) => {
        const r = orthonormalize(m)
        expectClose(orthonormalize(r), r, measured('idempotent'))
      }),
      { numRuns: 1000 },
    )
  })
})
