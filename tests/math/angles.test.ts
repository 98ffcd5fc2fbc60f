/** Fixed and Euler angles in all 12 orders × 2 kinds: products, round trips, branches and gimbal lock. */
import fc from 'fast-check'
import { describe, expect, it } from 'vitest'
import { angles, quat, type AngleKind, type Order } from '../../src/math'
import {
  DEG,
  R,
  U,
  degErr,
  expectAnglesClose,
  expectClose,
  expectSameRotation,
  measured,
  mul,
  real,
} from './helpers'

const KINDS: AngleKind[] = ['fixed', 'euler']
const outer = real(-Math.PI, Math.PI)
const middleFor = (order: Order) =>
  angles.isProper(order) ? real(0, Math.PI) : real(-Math.PI / 2, Math.PI / 2)

/** The expected matrix, from the definition: Euler = R_a R_b R_c about the written axes, fixed = the reverse product. */
function reference(abc: number[], order: Order, kind: AngleKind): number[] {
  const [m1, m2, m3] = [R(order[0], abc[0]), R(order[1], abc[1]), R(order[2], abc[2])]
  return kind === 'euler' ? mul(m1, m2, m3) : mul(m3, m2, m1)
}

describe('the order lists', () => {
  it('12 orders: 6 Tait–Bryan, 6 proper', () => {
    expect(angles.ORDERS).toHaveLength(12)
    expect(new Set(angles.ORDERS).size).toBe(12)
    expect(angles.TAIT_BRYAN_ORDERS.every((o) => !angles.isProper(o) && new Set(o).size === 3)).toBe(true)
    expect(angles.PROPER_ORDERS.every((o) => angles.isProper(o) && o[0] === o[2] && o[0] !== o[1])).toBe(true)
  })
})

for (const order of angles.ORDERS) {
  for (const kind of KINDS) {
    describe(`${order} ${kind}`, () => {
      const abcArb = fc.tuple(outer, middleFor(order), outer).map((t) => [...t])
      it('toMat3 is the product of the elementary rotations, toQuat the same rotation', () => {
        fc.assert(
          fc.property(abcArb, (abc) => {
            const M = angles.toMat3(abc, order, kind)
            // the same three factors multiplied in the same order as the definition: equal to the bit
            expectClose(M, reference(abc, order, kind), 0)
            expectClose(quat.toMat3(angles.toQuat(abc, order, kind)), M, measured('viaQuat'))
          }),
          { numRuns: 300 },
        )
      })
      it('angles round-trip through the matrix and the quaternion, on the documented branch', () => {
        fc.assert(
          fc.property(abcArb, (abc) => {
            const { distance } = angles.gimbalLock(abc, order, kind)
            fc.pre(distance > 1e-3)
            const fromM = angles.fromMat3(angles.toMat3(abc, order, kind), order, kind)
            // a and c are ill-conditioned by 1/sin(distance) near the lock; b is not. (−π comes back as π.)
            const tol = measured('anglesFromMat3') / Math.sin(distance)
            expectAnglesClose(fromM, abc, tol)
            const q = angles.toQuat(abc, order, kind)
            const tolQ = measured('anglesFromQuat') / Math.sin(distance)
            expectAnglesClose(angles.fromQuat(q, order, kind), abc, tolQ)
            expectAnglesClose(angles.fromQuat(quat.negate(q), order, kind), abc, tolQ)
          }),
          { numRuns: 300 },
        )
      })
      it('any angles: fromMat3 gives a branch angle triple for the same matrix', () => {
        const anyAngle = real(-10, 10)
        fc.assert(
          fc.property(anyAngle, anyAngle, anyAngle, (a, b, c) => {
            const M = angles.toMat3([a, b, c], order, kind)
            const back = angles.fromMat3(M, order, kind)
            // within GIMBAL_LOCK_EPSILON of the lock, choosing c = 0 costs up to 2·sin(distance) (documented)
            const { distance } = angles.gimbalLock([a, b, c], order, kind)
            const lockCost = distance < angles.GIMBAL_LOCK_EPSILON ? 2 * distance : 0
            expectClose(angles.toMat3(back, order, kind), M, measured('anyBranch') + lockCost)
            if (angles.isProper(order)) expect(back[1] >= 0 && back[1] <= Math.PI).toBe(true)
            else expect(back[1] >= -Math.PI / 2 && back[1] <= Math.PI / 2).toBe(true)
            for (const x of [back[0], back[2]]) expect(x > -Math.PI && x <= Math.PI).toBe(true)
          }),
          { numRuns: 300 },
        )
      })
      it('at the lock (and 1e-9 away) the matrix round-trips; at the lock c = 0', () => {
        const locks = angles.isProper(order) ? [0, Math.PI] : [Math.PI / 2, -Math.PI / 2]
        fc.assert(
          fc.property(
            outer,
            outer,
            fc.constantFrom(...locks),
            fc.constantFrom(0, 1e-9, -1e-9),
            (a, c, lock, off) => {
              const b =
                angles.isProper(order) && lock === 0
                  ? Math.abs(off)
                  : lock === Math.PI
                    ? lock - Math.abs(off)
                    : lock + (lock > 0 ? -Math.abs(off) : Math.abs(off))
              const abc = [a, b, c]
              const M = angles.toMat3(abc, order, kind)
              const back = angles.fromMat3(M, order, kind)
              expectClose(angles.toMat3(back, order, kind), M, measured('lockMatrix'))
              // b keeps full precision (atan2, not asin)
              expect(Math.abs(back[1] - b)).toBeLessThanOrEqual(measured('lockB') * Math.abs(b))
              if (off === 0) {
                expect(angles.gimbalLock(abc, order, kind).locked).toBe(true)
                expect(back[2]).toBe(0)
              } else {
                expect(angles.gimbalLock(abc, order, kind).locked).toBe(false)
                // 1e-9 from the lock the angles themselves come back (from the matrix built by toMat3)
                expectAnglesClose(back, abc, measured('lockAngles'))
              }
              // and through the quaternion: the orientation round-trips
              const q = angles.toQuat(abc, order, kind)
              const qBack = angles.toQuat(angles.fromQuat(q, order, kind), order, kind)
              expectSameRotation(qBack, q, measured('lockQuat'))
              expect(quat.angleBetween(qBack, q)).toBeLessThanOrEqual(measured('lockQuatAngle'))
            },
          ),
          { numRuns: 200 },
        )
      })
    })
  }
}

describe('gimbalLock', () => {
  it('distance to the nearest lock value: ±90° (Tait–Bryan), 0° and 180° (proper)', () => {
    // The lock values are fl(π/2) (within u of π/2), −fl(π/2) = fl(π/2) − fl(π) and fl(π) (within 2u of π); the
    // distances are differences within a factor 2 (exact, Sterbenz); the angles in degrees carry degErr.
    const d80 = angles.gimbalLock([0, 80 * DEG, 0], 'xyz', 'fixed').distance
    expect(Math.abs(d80 - 10 * DEG)).toBeLessThanOrEqual(U + degErr(80 * DEG) + degErr(10 * DEG))
    const n85 = angles.gimbalLock([0, -85 * DEG, 0], 'zyx', 'euler').nearest
    expect(n85).toBe(-Math.PI / 2)
    expect(Math.abs(n85 - -90 * DEG)).toBeLessThanOrEqual(U + degErr(90 * DEG))
    const d170 = angles.gimbalLock([0, 170 * DEG, 0], 'zxz', 'euler').distance
    expect(Math.abs(d170 - 10 * DEG)).toBeLessThanOrEqual(2 * U + degErr(170 * DEG) + degErr(10 * DEG))
    expect(angles.gimbalLock([0, 170 * DEG, 0], 'zxz', 'euler').nearest).toBe(Math.PI) // π·1 + 0
    expect(angles.gimbalLock([0, 3 * DEG, 0], 'yxy', 'fixed').distance).toBe(3 * DEG) // nearest is 0
    expect(angles.gimbalLock([0, 0, 0], 'xyz', 'fixed')).toMatchObject({ locked: false })
    expect(angles.gimbalLock([0, 0, 0], 'xyx', 'fixed')).toMatchObject({ distance: 0, locked: true })
    // middle angles outside the branch: 270° is a lock of x-y-z too
    // fl(270·DEG) is within degErr (14u) of 3π/2, the lock fl(fl(π/2) + fl(π)) within u + 2u + 4u (half an ulp of
    // 4.7); their difference is exact
    expect(angles.gimbalLock([0, 270 * DEG, 0], 'xyz', 'fixed').distance).toBeLessThanOrEqual(
      degErr(270 * DEG) + 7 * U,
    )
  })
  it('locked is distance < GIMBAL_LOCK_EPSILON', () => {
    const e = angles.GIMBAL_LOCK_EPSILON
    expect(angles.gimbalLock([0, Math.PI / 2 - e / 2, 0], 'xyz', 'fixed').locked).toBe(true)
    expect(angles.gimbalLock([0, Math.PI / 2 - 2 * e, 0], 'xyz', 'fixed').locked).toBe(false)
  })
})

describe('angles.lerp', () => {
  it('interpolates each angle linearly, without wrapping', () => {
    expectClose(angles.lerp([0, 0, 3], [1, -2, -3], 0.25), [0.25, -0.5, 1.5], 0) // dyadic: every step is exact
    expectClose(angles.lerp([0.1, 0.2, 0.3], [0.4, 0.5, 0.6], 0), [0.1, 0.2, 0.3], 0)
    expectClose(angles.lerp([0.1, 0.2, 0.3], [0.4, 0.5, 0.6], 1), [0.4, 0.5, 0.6], 0)
  })
})

describe('out-parameter variants', () => {
  it('toMat3Into, toQuatInto, fromMat3Into, fromQuatInto equal the value functions', () => {
    fc.assert(
      fc.property(
        fc.constantFrom(...angles.ORDERS),
        fc.constantFrom(...KINDS),
        outer,
        outer,
        outer,
        (order, kind, a, b, c) => {
          const abc = [a, b, c]
          const M = angles.toMat3(abc, order, kind)
          expect(angles.toMat3Into(new Float64Array(9), abc, order, kind)).toEqual(new Float64Array(M))
          const q = angles.toQuat(abc, order, kind)
          expect(angles.toQuatInto([0, 0, 0, 0], abc, order, kind)).toEqual(q)
          expect(angles.fromMat3Into([0, 0, 0], M, order, kind)).toEqual(angles.fromMat3(M, order, kind))
          expect(angles.fromQuatInto([0, 0, 0], q, order, kind)).toEqual(angles.fromQuat(q, order, kind))
          const abc1 = [...abc]
          expect(angles.fromQuatInto(abc1, q, order, kind)).toEqual(angles.fromQuat(q, order, kind))
        },
      ),
      { numRuns: 500 },
    )
  })
})
