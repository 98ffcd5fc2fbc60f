/**
 * Accuracy against exact or high-precision references (exact rationals, or closed forms whose error is below 1e-20),
 * and where three.js and gl-matrix lose digits (docs/math.md, "Oracle findings"): the math core must not.
 */
import fc from 'fast-check'
import { describe, expect, it } from 'vitest'
import { angles, axisAngle, quat } from '../../src/math'
import { Q, dotQ } from './exact'
import {
  NORMALIZE_ERR,
  U,
  expectClose,
  fromMat3Bound,
  gamma,
  maxAbsDiff,
  measured,
  quatArb,
  real,
  toMat3EntryBound,
  unitQuatArb,
  vec3Arb,
} from './helpers'
import { THREE, fromThreeMatrix4, fromThreeQuat, gl, toGlQuat, toThreeMatrix4, toThreeQuat } from './oracles'

/** The exact rotation matrix of q/|q| (the lecture's formula with 2/|q|²), rounded once. */
function exactMat3(q: number[]): number[] {
  const [s, x, y, z] = q.map(Q.of)
  const n = dotQ(q, q)
  const f = (a: Q) => a.mul(2).div(n)
  const one = Q.of(1)
  return [
    one.sub(f(y.mul(y).add(z.mul(z)))),
    f(x.mul(y).sub(s.mul(z))),
    f(x.mul(z).add(s.mul(y))),
    f(x.mul(y).add(s.mul(z))),
    one.sub(f(x.mul(x).add(z.mul(z)))),
    f(y.mul(z).sub(s.mul(x))),
    f(x.mul(z).sub(s.mul(y))),
    f(y.mul(z).add(s.mul(x))),
    one.sub(f(x.mul(x).add(y.mul(y)))),
  ].map((e) => e.toNumber())
}

// Exact BigInt rationals are slow (inputs like 1e-300 make 2^1000 denominators): fewer runs, and room on a busy machine.
const EXACT = { numRuns: 400 }
const EXACT_TIMEOUT_MS = 30_000

describe('against exact rational arithmetic', () => {
  it(
    'quat.multiply is within γ₄|a||b| of the exact product',
    () => {
      fc.assert(
        fc.property(quatArb, quatArb, (a, b) => {
          const [as, ax, ay, az] = a
          const [bs, bx, by, bz] = b
          const exact = [
            dotQ([as, -ax, -ay, -az], [bs, bx, by, bz]),
            dotQ([as, ax, ay, -az], [bx, bs, bz, by]),
            dotQ([as, -ax, ay, az], [by, bz, bs, bx]),
            dotQ([as, ax, -ay, az], [bz, by, bx, bs]),
          ].map((e) => e.toNumber())
          // 4 products summed: γ₄·Σ|aᵢbⱼ| ≤ γ₄|a||b| (Cauchy–Schwarz); the reference rounds once (u/2 relative); a
          // subnormal product may add ½·2⁻¹⁰⁷⁴ each
          const tol =
            gamma(4) * quat.norm(a) * quat.norm(b) +
            (U / 2) * Math.max(...exact.map(Math.abs)) +
            2 * Number.MIN_VALUE
          expectClose(quat.multiply(a, b), exact, tol)
        }),
        EXACT,
      )
    },
    EXACT_TIMEOUT_MS,
  )
  it(
    'quat.toMat3 (any non-zero q) is within its derived bound (≤ 17u) of the exact matrix of q/|q|',
    () => {
      fc.assert(
        fc.property(fc.oneof(quatArb, unitQuatArb), (q) => {
          expectClose(quat.toMat3(q), exactMat3(q), toMat3EntryBound(q, true))
        }),
        EXACT,
      )
    },
    EXACT_TIMEOUT_MS,
  )
  it(
    'quat.rotate is within 31u·|p| of the exact q p q⁻¹',
    () => {
      fc.assert(
        fc.property(fc.oneof(quatArb, unitQuatArb), vec3Arb, (q, p) => {
          const M = exactMat3(q) // exact rotation of q/|q|, rounded (u/2 per entry); M p exact, rounded once more
          const exact = [0, 1, 2].map((r) => dotQ([M[3 * r], M[3 * r + 1], M[3 * r + 2]], p).toNumber())
          // rotate: p + f(s·(v×p) + v×(v×p)), f = 2/|q|² (always divided, src/math/quat.ts). With â = |s|/|q|,
          // b̂ = |v|/|q| (â² + b̂² = 1) and per component: v×p within γ₂b̂|p| (Cauchy–Schwarz on 2 products), v×(v×p)
          // within γ₂b̂²|p| + b̂·√3γ₂b̂|p|, s·(v×p) within (γ₂ + u)âb̂|p|, their sum adds u(âb̂ + b̂²)|p|, f = fl(2/n)
          // is relative γ₅ (n: γ₄), f·(…) adds u, so in units of u|p|: 20âb̂ + 24.9b̂² ≤ 28.4 (maximum over the
          // circle: 12.45 + √(10² + 12.45²)); p + … adds u|p'ᵢ| ≤ u|p|. The reference adds (√3 + 1)u|p|/2 ≤ 1.4u|p|.
          // Subnormal p: each rounding below 2⁻¹⁰²² errs by up to ½·2⁻¹⁰⁷⁴ absolutely; 16 of them is generous.
          expectClose(quat.rotate(q, p), exact, 31 * U * Math.hypot(...p) + 16 * Number.MIN_VALUE)
        }),
        EXACT,
      )
    },
    EXACT_TIMEOUT_MS,
  )
  it(
    'quat.fromMat3 of the exact matrix (rounded) recovers q/|q| to fromMat3Bound(u/2), for every trace (incl. 180° turns)',
    () => {
      const near180 = fc
        .tuple(real(-1e-8, 1e-8), real(-1, 1), real(-1, 1), real(-1, 1))
        .filter((q) => Math.hypot(...q) > 0.1)
        .map((q) => [...q])
      fc.assert(
        fc.property(fc.oneof(quatArb, near180), (q) => {
          const unit = q.map((x) => x / Math.hypot(...q))
          const back = quat.fromMat3(exactMat3(q))
          const d = Math.min(
            maxAbsDiff(back, unit),
            maxAbsDiff(
              back,
              unit.map((x) => -x),
            ),
          )
          // the matrix is exact rounded once (u/2 per entry); unit is q/hypot(q) (NORMALIZE_ERR)
          expect(d).toBeLessThanOrEqual(fromMat3Bound(U / 2) + NORMALIZE_ERR)
        }),
        EXACT,
      )
    },
    EXACT_TIMEOUT_MS,
  )
})

describe('near 0 and near 180°: closed forms with O(ε³) error', () => {
  it('axisAngle.fromQuat: angle 2|v| for q = [1, v] with |v| = ε; π − 2δ for q = [δ, v̂]', () => {
    for (const eps of [1e-8, 1e-12, 1e-300]) {
      const q = [1, eps * 0.6, 0, eps * 0.8] // |q| = 1 + O(ε²): unit to rounding
      const r = axisAngle.fromQuat(q)
      // relative: ε·0.6 and ε·0.8 (u), |v| = hypot (2u; hypot(0.6, 0.8) = 1 ± u), atan2 (2u), 2atan2(ε, 1) = 2ε(1 − ε²/3)
      expect(Math.abs(r.angle - 2 * eps) / (2 * eps)).toBeLessThanOrEqual(7 * U)
      // v/|v|: the products (u) and the normalization (NORMALIZE_ERR), relative to entries ≤ 0.8
      expectClose(r.axis, [0.6, 0, 0.8], (NORMALIZE_ERR + U) * 0.8)
    }
    for (const delta of [1e-8, 1e-12, 0]) {
      const r = axisAngle.fromQuat([delta, 0.6, 0, 0.8])
      // 2·atan2(|v|, δ) = π − 2δ/|v| + O(δ³), |v| = 1 ± u: atan2's ulp (2u·π/2) doubled, fl(π) − 2δ (2u + 2u)
      expect(Math.abs(r.angle - (Math.PI - 2 * delta))).toBeLessThanOrEqual((2 * Math.PI + 4) * U)
      expectClose(r.axis, [0.6, 0, 0.8], NORMALIZE_ERR * 0.8)
    }
  })
  it('an angle of 1e-8 survives quaternion → matrix → axis–angle to relative 24u', () => {
    fc.assert(
      fc.property(unitQuatArb, (dir) => {
        const axis = dir.slice(1)
        fc.pre(Math.hypot(...axis) > 0.1)
        const q = quat.fromAxisAngle(axis, 1e-8)
        const r = axisAngle.fromMat3(quat.toMat3(q))
        // relative, first order: q's |v| = sin(5e-9)·|â| (2u + 3u + u); toMat3's off-diagonal entries xy ∓ sz are
        // ~1e-8 and within their own ρ + 2u ≤ 11u relative (toMat3EntryBound's ρ, unit q); fromMat3's differences
        // m₇ − m₅ etc. add u and its normalization cancels in atan2(|v|, s) (2u), |v| (2u), atan2 (2u): 24u
        expect(Math.abs(r.angle - 1e-8) / 1e-8).toBeLessThanOrEqual(24 * U)
      }),
      { numRuns: 500 },
    )
  })
  it('quat.angleBetween: 2·atan2 form, exact for q and q·[cos ε/2, sin ε/2·e] to a few u absolute', () => {
    for (const eps of [1e-9, 1e-5, Math.PI - 1e-9]) {
      const a = [0.5, 0.5, 0.5, 0.5]
      const b = quat.multiply(a, [Math.cos(eps / 2), Math.sin(eps / 2), 0, 0])
      expect(Math.abs(quat.angleBetween(a, b) - eps)).toBeLessThanOrEqual(measured('angleBetweenKnown'))
    }
  })
  it('slerp of nearly equal and nearly opposite inputs: within a few u of a·[cos(tε/2), sin(tε/2)·e]', () => {
    for (const eps of [1e-3, 1e-7, 1e-12]) {
      const a = quat.normalize([0.3, -0.5, 0.7, 0.4])
      const rel = (t: number) => [Math.cos((t * eps) / 2), 0, Math.sin((t * eps) / 2), 0]
      const b = quat.multiply(a, rel(1))
      // slerp as measured for a (a⁻¹b)^t (quat.test.ts); b = a·rel(1) and the reference a·rel(t) each round (γ₄ + u)
      const tol = measured('slerpPower') + 2 * (gamma(4) + U)
      for (const t of [0.1, 0.5, 0.9]) {
        expectClose(quat.slerp(a, b, t), quat.multiply(a, rel(t)), tol)
        expectClose(quat.slerp(a, quat.negate(b), t), quat.multiply(a, rel(t)), tol) // the sign flip
      }
    }
  })
  it('the middle angle 1e-9 from gimbal lock keeps its digits (b = atan2(sin, cos) of exact entries)', () => {
    for (const order of angles.TAIT_BRYAN_ORDERS) {
      for (const kind of ['fixed', 'euler'] as const) {
        for (const b of [Math.PI / 2 - 1e-9, -Math.PI / 2 + 1e-9, Math.PI / 2 - 1e-13]) {
          const abc = kind === 'euler' ? [0.3, b, -1.2] : [-1.2, b, 0.3]
          // instances of the lock properties (angles.test.ts, measured)
          const back = angles.fromMat3(angles.toMat3(abc, order, kind), order, kind)
          expect(Math.abs(back[1] - b)).toBeLessThanOrEqual(measured('lockB') * Math.abs(b))
          const q = angles.toQuat(abc, order, kind)
          const backQ = angles.fromQuat(q, order, kind)
          expect(Math.abs(backQ[1] - b)).toBeLessThanOrEqual(measured('lockBQuat') * Math.abs(b))
          expect(quat.angleBetween(angles.toQuat(backQ, order, kind), q)).toBeLessThanOrEqual(
            measured('lockQuatAngle'),
          )
        }
      }
    }
  })
})

// Findings about the oracles (three 0.187, gl-matrix 3.4.4 in float64), reported in docs/math.md. These assert that
// the oracle really loses the digits we say it does, next to the math core keeping them; if an upgrade fixes an
// oracle, the test names the finding to update.
describe('oracle findings (docs/math.md)', () => {
  const xyzNearLock = (d: number) => [0.7, Math.PI / 2 - d, -1.9]
  it('three Euler.setFromRotationMatrix: b = asin(m13) loses the distance to the lock below ~1e-8', () => {
    const M = angles.toMat3(xyzNearLock(1e-9), 'xyz', 'euler')
    const e = new THREE.Euler().setFromRotationMatrix(toThreeMatrix4(M), 'XYZ')
    expect(Math.abs(e.y - (Math.PI / 2 - 1e-9))).toBeGreaterThan(5e-10) // three: ~1e-9, all of it
    expect(Math.abs(angles.fromMat3(M, 'xyz', 'euler')[1] - (Math.PI / 2 - 1e-9))).toBeLessThanOrEqual(
      measured('lockB') * (Math.PI / 2),
    )
  })
  it('three Euler.setFromRotationMatrix: within ~4.5e-4 rad of the lock it sets z = 0 and the matrix no longer round-trips', () => {
    const M = angles.toMat3(xyzNearLock(1e-4), 'xyz', 'euler')
    const e = new THREE.Euler().setFromRotationMatrix(toThreeMatrix4(M), 'XYZ')
    const threeBack = fromThreeMatrix4(new THREE.Matrix4().makeRotationFromEuler(e))
    expect(maxAbsDiff(threeBack, M)).toBeGreaterThan(1e-5) // three: ~2e-4
    expect(
      maxAbsDiff(angles.toMat3(angles.fromMat3(M, 'xyz', 'euler'), 'xyz', 'euler'), M),
    ).toBeLessThanOrEqual(measured('anyBranch'))
  })
  it('three Euler.setFromQuaternion: at the lock itself b is off by ~3e-8 (asin of 1 − ulp)', () => {
    let worst = 0
    for (let n = 0; n < 200; n++) {
      const q = angles.toQuat([Math.sin(n) * 3, Math.PI / 2, Math.cos(n * 1.3) * 3], 'xyz', 'euler')
      worst = Math.max(
        worst,
        Math.abs(new THREE.Euler().setFromQuaternion(toThreeQuat(q), 'XYZ').y - Math.PI / 2),
      )
      expect(Math.abs(angles.fromQuat(q, 'xyz', 'euler')[1] - Math.PI / 2)).toBeLessThanOrEqual(
        measured('lockBQuat') * (Math.PI / 2),
      )
    }
    expect(worst).toBeGreaterThan(1e-8)
  })
  it('gl-matrix getAxisAngle: 2·acos(w) loses digits near 0, and below ~2e-6 it returns the axis [1, 0, 0]', () => {
    const axis = [0, 0.6, 0.8]
    for (const [theta, lossAbove] of [
      [1e-4, 1e-10],
      [1e-6, 1e-7],
    ]) {
      const q = quat.fromAxisAngle(axis, theta)
      const out = gl.vec3.create()
      const angle = gl.quat.getAxisAngle(out, toGlQuat(q))
      expect(Math.abs(angle - theta) / theta).toBeGreaterThan(lossAbove)
      const ours = axisAngle.fromQuat(q)
      // relative, as in edge.test.ts: sin (2u), â (3u), the product (u), |v| (2u), atan2 (2u)
      expect(Math.abs(ours.angle - theta) / theta).toBeLessThanOrEqual(10 * U)
      // â (NORMALIZE_ERR) scaled by sin and normalized again (NORMALIZE_ERR + u), entries ≤ 0.8
      expectClose(ours.axis, axis, (2 * NORMALIZE_ERR + U) * 0.8)
      if (theta === 1e-6) expect(Array.from(out)).toEqual([1, 0, 0])
    }
  })
  it('gl-matrix getAngle is NaN, and three angleTo 0, for some nearly equal orientations (acos of ~1)', () => {
    let glNaN = 0,
      threeZero = 0
    for (let n = 1; n <= 200; n++) {
      const a = quat.normalize([Math.sin(n), Math.cos(2 * n), Math.sin(3 * n), 0.5])
      const b = quat.multiply(a, [Math.cos(5e-10), Math.sin(5e-10), 0, 0]) // 1e-9 rad apart
      if (Number.isNaN(gl.quat.getAngle(toGlQuat(a), toGlQuat(b)))) glNaN++
      if (toThreeQuat(a).angleTo(toThreeQuat(b)) === 0) threeZero++
      expect(Math.abs(quat.angleBetween(a, b) - 1e-9)).toBeLessThanOrEqual(measured('angleBetweenKnown'))
    }
    expect(glNaN).toBeGreaterThan(0)
    expect(threeZero).toBeGreaterThan(0)
  })
  it('three slerp switches to nlerp below 3.6° (dot ≥ 0.9995): off the slerp path by ~4e-7 at 3.4°', () => {
    const a = quat.normalize([0.3, -0.5, 0.7, 0.4])
    const w = 0.06 // rotation angle between the endpoints, rad
    const rel = (t: number) => [Math.cos((t * w) / 2), Math.sin((t * w) / 2), 0, 0]
    const b = quat.multiply(a, rel(1))
    const t = 0.25
    const three = fromThreeQuat(new THREE.Quaternion().slerpQuaternions(toThreeQuat(a), toThreeQuat(b), t))
    expect(maxAbsDiff(three, quat.multiply(a, rel(t)))).toBeGreaterThan(1e-7)
    expectClose(quat.slerp(a, b, t), quat.multiply(a, rel(t)), measured('slerpPower') + 2 * (gamma(4) + U))
  })
  it('gl-matrix slerp lerps without normalizing below 1 − cos = 1e-6 (about 0.16°): |q| off by ~1e-7', () => {
    const a = quat.normalize([0.3, -0.5, 0.7, 0.4])
    const b = quat.multiply(a, [Math.cos(1e-3), Math.sin(1e-3), 0, 0]) // 2e-3 rad apart
    const g = gl.quat.slerp(gl.quat.create(), toGlQuat(a), toGlQuat(b), 0.5)
    expect(Math.abs(Math.hypot(...Array.from(g)) - 1)).toBeGreaterThan(1e-8)
    expect(Math.abs(Math.hypot(...quat.slerp(a, b, 0.5)) - 1)).toBeLessThanOrEqual(measured('slerpNorm'))
  })
  it('quaternion from a matrix near 180°: three and gl-matrix keep full precision too (largest-diagonal branch)', () => {
    const q = quat.normalize([1e-9, 0.3, -0.4, 0.5])
    const M = exactMat3(q)
    const t = fromThreeQuat(new THREE.Quaternion().setFromRotationMatrix(toThreeMatrix4(M)))
    const g = gl.quat.fromMat3(gl.quat.create(), [M[0], M[3], M[6], M[1], M[4], M[7], M[2], M[5], M[8]])
    // ours: the exact matrix rounded (u/2 per entry), q normalized (NORMALIZE_ERR); three and gl-matrix: within
    // their measured distance from ours (oracles.test.ts)
    const oursTol = fromMat3Bound(U / 2) + NORMALIZE_ERR
    for (const [r, tol] of [
      [t, oursTol + measured('oracleFromMat3')],
      [[g[3], g[0], g[1], g[2]], oursTol + measured('oracleFromMat3')],
      [quat.fromMat3(M), oursTol],
    ] as const) {
      expect(
        Math.min(
          maxAbsDiff(r, q),
          maxAbsDiff(
            r,
            q.map((x) => -x),
          ),
        ),
      ).toBeLessThanOrEqual(tol)
    }
  })
})
