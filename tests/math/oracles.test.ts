/** three.js and gl-matrix (float64) agree with the math core on random inputs, for everything they implement. */
import fc from 'fast-check'
import { describe, expect, it } from 'vitest'
import { angles, axisAngle, mat3, quat, type Order } from '../../src/math'
import {
  NORMALIZE_ERR,
  U,
  absProductMax,
  angleArb,
  gamma,
  axisArb,
  permanentAbs,
  toMat3EntryBound,
  toMat3NoDivideBound,
  expectAnglesClose,
  expectClose,
  expectSameRotation,
  quatArb,
  real,
  unitQuatArb,
  vec3Arb,
  measured,
} from './helpers'
import {
  THREE,
  fromGlMat3,
  fromGlQuat,
  fromThreeEuler,
  fromThreeMatrix3,
  fromThreeMatrix4,
  fromThreeQuat,
  gl,
  glMat3,
  toGlQuat,
  toThreeEuler,
  toThreeMatrix3,
  toThreeMatrix4,
  toThreeQuat,
} from './oracles'

const RUNS = { numRuns: 1500 }

const mat3Arb = fc.array(real(-3, 3), { minLength: 9, maxLength: 9 })
const tArb = real(0, 1)

describe('the conversions themselves', () => {
  it('three and gl-matrix read [x, y, z, w] and column-major as we assume', () => {
    // 90° about z in both: w = cos 45°, z = sin 45°; the matrix takes x to y
    // sin and cos (V8: fdlibm, < 1 ulp = u at 0.707) of fl(π/2)/2, which is within u/2 of π/4 (derivative ≤ 0.71),
    // against SQRT1_2 (within u/2 of √½): u + 0.36u + 0.5u < 2u
    const tq = new THREE.Quaternion().setFromAxisAngle(new THREE.Vector3(0, 0, 1), Math.PI / 2)
    expectClose(fromThreeQuat(tq), [Math.SQRT1_2, 0, 0, Math.SQRT1_2], 2 * U)
    const gq = gl.quat.setAxisAngle(gl.quat.create(), [0, 0, 1], Math.PI / 2)
    expectClose(fromGlQuat(gq), [Math.SQRT1_2, 0, 0, Math.SQRT1_2], 2 * U)
    // cos(fl(π/2)) = 6.1e-17 is |fl(π/2) − π/2| ≤ u; sin(fl(π/2)) rounds to 1
    expectClose(
      fromThreeMatrix4(new THREE.Matrix4().makeRotationZ(Math.PI / 2)),
      [0, -1, 0, 1, 0, 0, 0, 0, 1],
      U,
    )
    // gq's w and z are within δ = 2u of √½ (above): 2z² and 2wz are off by ≤ 2√2·δ, plus one rounding of a value ≤ 1
    // (1 − 2z² is exact by Sterbenz): 4√2u + u < 7u
    expectClose(fromGlMat3(gl.mat3.fromQuat(gl.mat3.create(), gq)), [0, -1, 0, 1, 0, 0, 0, 0, 1], 7 * U)
    expect(Array.isArray(gl.quat.create())).toBe(true) // float64, not Float32Array
  })
})

describe('quaternions against three.js and gl-matrix', () => {
  it('multiply', () => {
    fc.assert(
      fc.property(quatArb, quatArb, (a, b) => {
        const ours = quat.multiply(a, b)
        // each side sums the same 4 products in its own order: within γ₄Σ|aᵢbⱼ| ≤ γ₄|a||b| of the exact value
        const tol = 2 * gamma(4) * quat.norm(a) * quat.norm(b)
        expectClose(
          fromThreeQuat(new THREE.Quaternion().multiplyQuaternions(toThreeQuat(a), toThreeQuat(b))),
          ours,
          tol,
        )
        expectClose(fromGlQuat(gl.quat.multiply(gl.quat.create(), toGlQuat(a), toGlQuat(b))), ours, tol)
      }),
      RUNS,
    )
  })
  it('rotate a point (q p q⁻¹)', () => {
    fc.assert(
      fc.property(unitQuatArb, vec3Arb, (q, p) => {
        const ours = quat.rotate(q, p)
        const t = new THREE.Vector3(p[0], p[1], p[2]).applyQuaternion(toThreeQuat(q))
        // measured, relative to |p|; a subnormal p adds ≤ ½·2⁻¹⁰⁷⁴ for each of the ≤ 64 roundings on both sides
        const tol = measured('oracleRotate') * Math.hypot(...p) + 32 * Number.MIN_VALUE
        expectClose([t.x, t.y, t.z], ours, tol)
        expectClose(gl.vec3.transformQuat(gl.vec3.create(), p, toGlQuat(q)) as number[], ours, tol)
      }),
      RUNS,
    )
  })
  it('toMat3', () => {
    fc.assert(
      fc.property(unitQuatArb, (q) => {
        const ours = quat.toMat3(q)
        // each within its derived bound of the exact matrix of q/|q|; three and gl-matrix never divide by |q|²
        const tol = toMat3EntryBound(q) + toMat3NoDivideBound(q)
        expectClose(
          fromThreeMatrix4(new THREE.Matrix4().makeRotationFromQuaternion(toThreeQuat(q))),
          ours,
          tol,
        )
        expectClose(fromGlMat3(gl.mat3.fromQuat(gl.mat3.create(), toGlQuat(q))), ours, tol)
      }),
      RUNS,
    )
  })
  it('fromMat3 (up to sign)', () => {
    fc.assert(
      fc.property(unitQuatArb, (q) => {
        const M = quat.toMat3(q)
        const ours = quat.fromMat3(M)
        expectSameRotation(
          fromThreeQuat(new THREE.Quaternion().setFromRotationMatrix(toThreeMatrix4(M))),
          ours,
          measured('oracleFromMat3'),
        )
        expectSameRotation(
          fromGlQuat(gl.quat.fromMat3(gl.quat.create(), glMat3(M))),
          ours,
          measured('oracleFromMat3'),
        )
      }),
      RUNS,
    )
  })
  it('fromAxisAngle', () => {
    fc.assert(
      fc.property(axisArb, angleArb, (axis, theta) => {
        const ours = quat.fromAxisAngle(axis, theta)
        const t = new THREE.Quaternion().setFromAxisAngle(new THREE.Vector3(axis[0], axis[1], axis[2]), theta)
        // All three take cos and sin of the same θ/2 (exact), so s is bit-equal. The vector parts are sin(θ/2)·a
        // (theirs, a as given) and sin(θ/2)·â (ours renormalizes): a is within 3u (NORMALIZE_ERR, axisArb) of a
        // unit vector, so |a| = 1 ± 3u and â = unitVector(a) is within 3u + 3u of a, relatively; each side's product
        // adds u: 8u·|sin(θ/2)·aᵢ| ≤ 8u.
        expectClose(fromThreeQuat(t), ours, 2 * NORMALIZE_ERR + 2 * U)
        expectClose(
          fromGlQuat(gl.quat.setAxisAngle(gl.quat.create(), axis, theta)),
          ours,
          2 * NORMALIZE_ERR + 2 * U,
        )
      }),
      RUNS,
    )
  })
  it('conjugate, inverse, norm, normalize', () => {
    fc.assert(
      fc.property(quatArb, (q) => {
        expectClose(fromGlQuat(gl.quat.conjugate(gl.quat.create(), toGlQuat(q))), quat.conjugate(q), 0)
        // q*/|q|²: |q|² (4 squares summed) is within γ₄ relative on both sides; ours divides (u), gl-matrix takes
        // 1/|q|² and multiplies (2u): (γ₅ + γ₆)|qᵢ|/|q|² ≤ γ₁₁/|q|
        expectClose(
          fromGlQuat(gl.quat.invert(gl.quat.create(), toGlQuat(q))),
          quat.inverse(q),
          gamma(11) / quat.norm(q),
        )
        // gl-matrix: √(Σ squares), γ₄/2 + u ≤ 3u relative; ours: Math.hypot, within 1 ulp (2u)
        expect(Math.abs(gl.quat.length(toGlQuat(q)) - quat.norm(q))).toBeLessThanOrEqual(5 * U * quat.norm(q))
        // gl-matrix and three: x·(1/√(Σ squares)), 3u + u + u = 5u relative; ours: NORMALIZE_ERR (3u)
        expectClose(
          fromGlQuat(gl.quat.normalize(gl.quat.create(), toGlQuat(q))),
          quat.normalize(q),
          NORMALIZE_ERR + 5 * U,
        )
        expectClose(fromThreeQuat(toThreeQuat(q).normalize()), quat.normalize(q), NORMALIZE_ERR + 5 * U)
        expectClose(fromThreeQuat(toThreeQuat(q).conjugate()), quat.conjugate(q), 0)
      }),
      RUNS,
    )
  })
  it('slerp (away from nearly equal inputs, where three switches to nlerp and gl-matrix to lerp)', () => {
    fc.assert(
      fc.property(unitQuatArb, unitQuatArb, tArb, (a, b, t) => {
        const d = quat.dot(a, b)
        // |a·b| within rounding of 0 (a 180° turn between them): each library may or may not flip b, both right
        fc.pre(Math.abs(d) < 0.999 && Math.abs(d) > 16 * U)
        const ours = quat.slerp(a, b, t)
        // measured; their acos/atan2 and division by sin θ make it grow as 1/sin θ
        const tol = measured('oracleSlerp') / Math.sqrt(1 - d * d)
        expectSameRotation(
          fromThreeQuat(new THREE.Quaternion().slerpQuaternions(toThreeQuat(a), toThreeQuat(b), t)),
          ours,
          tol,
        )
        expectSameRotation(
          fromGlQuat(gl.quat.slerp(gl.quat.create(), toGlQuat(a), toGlQuat(b), t)),
          ours,
          tol,
        )
      }),
      RUNS,
    )
  })
  it('angleBetween (three angleTo, gl-matrix getAngle), away from 0 where their acos loses digits', () => {
    fc.assert(
      fc.property(unitQuatArb, unitQuatArb, (a, b) => {
        const ours = quat.angleBetween(a, b)
        fc.pre(ours > 1e-3 && ours < Math.PI - 1e-3)
        // measured: the acos of a·b (error ~u) amplifies it by 2/sin(θ/2) (three) and by 1/sin θ (gl-matrix)
        expect(Math.abs(toThreeQuat(a).angleTo(toThreeQuat(b)) - ours)).toBeLessThanOrEqual(
          measured('oracleAngleThree') / Math.sin(ours / 2),
        )
        expect(Math.abs(gl.quat.getAngle(toGlQuat(a), toGlQuat(b)) - ours)).toBeLessThanOrEqual(
          measured('oracleAngleGl') / Math.sin(ours),
        )
      }),
      RUNS,
    )
  })
  it('axisAngle.fromQuat against gl-matrix getAxisAngle (for s > 0, where its angle is in [0, π])', () => {
    fc.assert(
      fc.property(unitQuatArb, (q0) => {
        const q = q0[0] < 0 ? q0.map((x) => -x) : q0
        const ours = axisAngle.fromQuat(q)
        fc.pre(ours.angle > 0.1) // below, its 2·acos(w) loses digits (see accuracy.test.ts)
        const axis = gl.vec3.create()
        const angle = gl.quat.getAxisAngle(axis, toGlQuat(q))
        // The bound is mostly the oracle's (issue 15). q's components are within κ = NORMALIZE_ERR = 3u relative of
        // the exact unit quaternion [cos θ/2, sin θ/2·â] (unitQuatArb normalizes with hypot). gl-matrix takes
        // 2·acos(w): d(2 acos w)/dw = −2/sin(θ/2), so its angle is off by 2κ·cot(θ/2), plus acos's and the ×2's
        // rounding (≤ 2u·π/2 each way, 2πu); ours, 2·atan2(|v|, s), is scale-free: 2κ + u from the perturbed ratio
        // and 2πu from atan2. Its axis is v/sin(rad/2), and sin(θ/2 + κ·cot(θ/2)) = sin(θ/2)(1 + κ·cot²(θ/2)): with
        // v's own κ, sin's and the division's u and acos's 2u, κ/sin²(θ/2) + 4u (θ/2 = 0.05 gives 389κ); ours (unit
        // vector of the perturbed v) is within 2κ + 3u. First order: κ·cot² ≤ 400κ keeps the next terms below 1e-28.
        const k = NORMALIZE_ERR
        const half = ours.angle / 2
        expect(Math.abs(angle - ours.angle)).toBeLessThan(
          (2 * k) / Math.tan(half) + 2 * k + (1 + 4 * Math.PI) * U,
        )
        expectClose(axis as number[], ours.axis, k / Math.sin(half) ** 2 + 2 * k + 7 * U)
      }),
      RUNS,
    )
  })
})

describe('matrices against three.js and gl-matrix', () => {
  it('multiply, transpose, determinant, apply', () => {
    fc.assert(
      fc.property(mat3Arb, mat3Arb, vec3Arb, (a, b, v) => {
        const ab = mat3.multiply(a, b)
        // each entry a 3-term dot product on both sides, in any order: each within γ₃(|A||B|)ᵢⱼ of the exact one,
        // plus ½·2⁻¹⁰⁷⁴ for each of the 3 products per side that may underflow (Higham (2.8); additions are exact there)
        const tolAB = 2 * gamma(3) * absProductMax(a, b) + 3 * Number.MIN_VALUE
        expectClose(
          fromThreeMatrix3(new THREE.Matrix3().multiplyMatrices(toThreeMatrix3(a), toThreeMatrix3(b))),
          ab,
          tolAB,
        )
        expectClose(fromGlMat3(gl.mat3.multiply(gl.mat3.create(), glMat3(a), glMat3(b))), ab, tolAB)
        expectClose(fromThreeMatrix3(toThreeMatrix3(a).transpose()), mat3.transpose(a), 0)
        expectClose(fromGlMat3(gl.mat3.transpose(gl.mat3.create(), glMat3(a))), mat3.transpose(a), 0)
        // ours and gl-matrix: cofactor form, γ₅·per(|A|); three: 6 triple products summed, γ₇·per(|A|). Underflow:
        // each of the ≤ 12 multiplications per side adds ≤ ½·2⁻¹⁰⁷⁴, carried by later factors ≤ 3: 2·12·3/2 = 36
        const per = permanentAbs(a)
        const tiny = 36 * Number.MIN_VALUE
        expect(Math.abs(toThreeMatrix3(a).determinant() - mat3.determinant(a))).toBeLessThanOrEqual(
          (gamma(7) + gamma(5)) * per + tiny,
        )
        expect(Math.abs(gl.mat3.determinant(glMat3(a)) - mat3.determinant(a))).toBeLessThanOrEqual(
          2 * gamma(5) * per + tiny,
        )
        const t = new THREE.Vector3(v[0], v[1], v[2]).applyMatrix3(toThreeMatrix3(a))
        const tolAv = 2 * gamma(3) * absProductMax(a, v) + 3 * Number.MIN_VALUE // as for the product
        expectClose([t.x, t.y, t.z], mat3.apply(a, v), tolAv)
        expectClose(
          gl.vec3.transformMat3(gl.vec3.create(), v, glMat3(a)) as number[],
          mat3.apply(a, v),
          tolAv,
        )
      }),
      RUNS,
    )
  })
  it('rotationX/Y/Z and rotationAxis (R_B)', () => {
    fc.assert(
      fc.property(axisArb, angleArb, (axis, theta) => {
        expectClose(fromThreeMatrix4(new THREE.Matrix4().makeRotationX(theta)), mat3.rotationX(theta), 0)
        expectClose(fromThreeMatrix4(new THREE.Matrix4().makeRotationY(theta)), mat3.rotationY(theta), 0)
        expectClose(fromThreeMatrix4(new THREE.Matrix4().makeRotationZ(theta)), mat3.rotationZ(theta), 0)
        const t = new THREE.Matrix4().makeRotationAxis(new THREE.Vector3(axis[0], axis[1], axis[2]), theta)
        expectClose(fromThreeMatrix4(t), mat3.rotationAxis(axis, theta), measured('oracleRotationAxisThree'))
        const g = gl.mat4.fromRotation(gl.mat4.create(), theta, axis)
        expectClose(
          [g[0], g[4], g[8], g[1], g[5], g[9], g[2], g[6], g[10]],
          mat3.rotationAxis(axis, theta),
          measured('oracleRotationAxisGl'),
        )
      }),
      RUNS,
    )
  })
})

describe('Euler angles against three.js (its 6 intrinsic orders) and gl-matrix quat.fromEuler', () => {
  const orders = angles.TAIT_BRYAN_ORDERS as Order[]
  const abcArb = fc.tuple(angleArb, real(-Math.PI / 2, Math.PI / 2), angleArb).map((t) => [...t])
  it("three's Euler 'XYZ' is our 'euler' 'xyz', and our 'fixed' ijk is its kji with the angles reversed", () => {
    fc.assert(
      fc.property(fc.constantFrom(...orders), abcArb, (order, abc) => {
        const ours = angles.toMat3(abc, order, 'euler')
        expectClose(
          fromThreeMatrix4(new THREE.Matrix4().makeRotationFromEuler(toThreeEuler(abc, order))),
          ours,
          measured('oracleEulerMat'),
        )
        const q = angles.toQuat(abc, order, 'euler')
        expectSameRotation(
          fromThreeQuat(new THREE.Quaternion().setFromEuler(toThreeEuler(abc, order))),
          q,
          measured('oracleEulerQuat'),
        )
        // the same product of the same elementary rotations, computed the same way: equal (±0 aside)
        const reversed = [...order].reverse().join('') as Order
        const fixed = angles.toMat3([abc[2], abc[1], abc[0]], reversed, 'fixed')
        expectClose(fixed, ours, 0)
        // gl-matrix: degrees, intrinsic order, angles by axis
        const byAxis: Record<string, number> = {}
        for (let n = 0; n < 3; n++) byAxis[order[n]] = (abc[n] * 180) / Math.PI
        const g = gl.quat.fromEuler(gl.quat.create(), byAxis.x, byAxis.y, byAxis.z, order as never)
        expectSameRotation(fromGlQuat(g), q, measured('oracleEulerGl'))
      }),
      RUNS,
    )
  })
  it('fromMat3 agrees with Euler.setFromRotationMatrix on the same branch, away from the lock', () => {
    fc.assert(
      fc.property(fc.constantFrom(...orders), abcArb, (order, abc) => {
        fc.pre(angles.gimbalLock(abc, order, 'euler').distance > 1e-2)
        const M = angles.toMat3(abc, order, 'euler')
        const ours = angles.fromMat3(M, order, 'euler')
        const e = new THREE.Euler().setFromRotationMatrix(
          toThreeMatrix4(M),
          order.toUpperCase() as THREE.EulerOrder,
        )
        // three's b = asin(m) and a, c = atan2 of entries scaled by cos b: all grow as 1/sin(distance to the lock),
        // measured. (three may say −π where we say π.)
        const { distance } = angles.gimbalLock(abc, order, 'euler')
        expectAnglesClose(fromThreeEuler(e, order), ours, measured('oracleEulerFrom') / Math.sin(distance))
      }),
      RUNS,
    )
  })
})
