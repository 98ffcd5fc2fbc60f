import fc from 'fast-check'
import { Matrix4, Quaternion, Vector3 } from 'three'
import { describe, expect, it } from 'vitest'
import { angles, quat } from '../../src/math'
import {
  LOCK_WARNING_DEGREES,
  anglesFromQuat,
  arcballPoint,
  canonicalQuat,
  demoAngles,
  derive,
  displayNumber,
  formulaFactors,
  formulaTex,
  largestAngleChange,
  lockCompensation,
  lockInfo,
  otherName,
  wrapDegrees,
  rotationBetween,
} from '../../src/scenes/gimbal/model'
import { PRESETS, decode, defaults, encode } from '../../src/scenes/gimbal/state'
import {
  ALL_ORDERS,
  DEG,
  KINDS,
  TAIT_BRYAN,
  angleBetweenDegrees,
  expectSameOrientation,
  sxyz,
  threeEulerOrientation,
  threeOrientation,
} from './oracle'
import {
  ORIENTATION_ERR,
  ORIENTATION_360_ERR,
  U,
  anglePerturbationDistance,
  angleBetweenTolDegrees,
  expectAllWithin,
  expectWithin,
  lockDistanceTolDegrees,
  lockMissDistance,
  oneMoreTurnErr,
  rotationProductEntryErr,
  sameOrientationTol,
  threeFromMat3TraceBound,
} from '../bounds'

const angle = fc.double({ min: -180, max: 180, noNaN: true })
const triple = fc.tuple(angle, angle, angle)
const order = fc.constantFrom(...ALL_ORDERS)
const kind = fc.constantFrom(...KINDS)

/**
 * Measured (scripts/measure-bounds/scenes.ts arcball, 10⁷ pairs of view points in [−1.5, 1.5]², fc.double-like tiny
 * and subnormal coordinates, equal, opposite and nearly opposite pairs, the outline z = 0): the largest |moved − to|
 * (exact: ≤ ||from| − |to|| ≤ 4u) was ARCBALL_MEASURED: it comes from rotationBetween's threshold, which returns the
 * identity for |from × to| < 1e-12 (then |moved − to| = |from − to| ≈ |from × to|), not from rounding. Margin 4.
 */
const ARCBALL_MEASURED = 9.999e-13
const ARCBALL_ERR = 4 * ARCBALL_MEASURED
/**
 * anglesFromQuat rounds each angle to 1e-9° (the rounding itself computed with ≤ 1e-4 of that error): three angles
 * each moved by ≤ 0.5e-9°, a distance ≤ anglePerturbationDistance(3·0.5e-9°); plus the float error of angles.fromQuat
 * and re-forming the orientation, measured (scenes.ts orient, three(fromQuat(three(abc)))) at ANGLES_BACK_MEASURED over
 * 10⁷ triples (half of them at or beside the lock, where the outer angles are ill-conditioned), margin 4.
 */
const ANGLES_BACK_MEASURED = 1.002e-14
const ANGLES_BACK_ERR = anglePerturbationDistance(3 * (0.5e-9 + 1e-13) * DEG) + 4 * ANGLES_BACK_MEASURED

describe('the URL codec', () => {
  it("reads the issue's example link", () => {
    const { state, invalid } = decode(new URLSearchParams('angles=10,45,90&order=xyz&kind=fixed'))
    expect(invalid).toEqual([])
    expect(state).toEqual({ angles: [10, 45, 90], order: 'xyz', kind: 'fixed' })
  })

  it('round-trips every order and kind', () => {
    for (const o of ALL_ORDERS)
      for (const k of KINDS) {
        const state = { angles: [12.5, -89.25, 170] as [number, number, number], order: o, kind: k }
        expect(decode(encode(state)).state).toEqual(state)
      }
  })

  it('rejects broken parameters one by one and keeps the defaults for them', () => {
    const cases: [string, string[]][] = [
      ['angles=10,a,90', ['angles']],
      ['angles=10,45', ['angles']],
      ['angles=10,45,400', ['angles']],
      ['angles=NaN,0,0', ['angles']],
      ['order=abc', ['order']],
      ['order=xyz&kind=intrinsic', ['kind']],
      ['angles=1e400,0,0&order=zz&kind=', ['angles', 'order', 'kind']],
    ]
    for (const [query, names] of cases) {
      const { state, invalid } = decode(new URLSearchParams(query))
      expect(invalid.sort(), query).toEqual([...names].sort())
      for (const name of names)
        expect(state[name as keyof typeof state], query).toEqual(defaults()[name as keyof typeof state])
    }
  })
})

describe('the orientation readouts', () => {
  it("give the slide's (10, 45, 90) fixed x-y-z as R = Rz(90°)·Ry(45°)·Rx(10°) (three.js matrices)", () => {
    const derived = derive({ angles: [10, 45, 90], order: 'xyz', kind: 'fixed' })
    const expected = new Matrix4()
      .makeRotationZ(90 * DEG)
      .multiply(new Matrix4().makeRotationY(45 * DEG))
      .multiply(new Matrix4().makeRotationX(10 * DEG))
    const e = expected.elements // column-major
    const rowMajor = [e[0], e[4], e[8], e[1], e[5], e[9], e[2], e[6], e[10]]
    // Both are products of three elementary rotations (src: R_z·R_y·R_x built in place; three.js: Matrix4 products).
    const entryErr = rotationProductEntryErr(3)
    expectAllWithin(derived.matrix, rowMajor, 2 * entryErr)
    // three.js's setFromRotationMatrix takes its trace > 0 branch here.
    expect(rowMajor[0] + rowMajor[4] + rowMajor[8]).toBeGreaterThan(0)
    expectSameOrientation(
      derived.quaternion,
      sxyz(new Quaternion().setFromRotationMatrix(expected)),
      sameOrientationTol(ORIENTATION_ERR, threeFromMat3TraceBound(entryErr)),
    )
    // The nose (body x) points along the first column: (0, cos 45°, −sin 45°).
    expect(
      [derived.matrix[0], derived.matrix[3], derived.matrix[6]].map((v) => Math.round(v * 1e6) / 1e6),
    ).toEqual([0, 0.707107, -0.707107])
  })

  it('match three.js for every order and kind', () => {
    fc.assert(
      fc.property(triple, order, kind, (abc, o, k) => {
        const derived = derive({ angles: abc, order: o, kind: k })
        expectSameOrientation(derived.quaternion, sxyz(threeOrientation(abc, o, k)))
        if ((TAIT_BRYAN as readonly string[]).includes(o))
          expectSameOrientation(derived.quaternion, sxyz(threeEulerOrientation(abc, o, k)))
      }),
      { numRuns: 500 },
    )
  })

  it('show the quaternion with s ≥ 0, the same orientation as −q', () => {
    expect(canonicalQuat([-0.5, 0.5, -0.5, 0.5])).toEqual([0.5, -0.5, 0.5, -0.5])
    expect(canonicalQuat([0, -1, 0, 0])).toEqual([0, 1, 0, 0])
    fc.assert(
      fc.property(triple, order, kind, (abc, o, k) => {
        expect(derive({ angles: abc, order: o, kind: k }).quaternion[0]).toBeGreaterThanOrEqual(0)
      }),
    )
  })

  it('show rounding noise as zero but keep small real values', () => {
    expect(displayNumber(4.33e-17, 'en', 3)).toBe('0.000')
    expect(displayNumber(-4.33e-17, 'pl', 3)).toBe('0,000')
    expect(displayNumber(0.0006, 'en', 3)).toBe('0.001')
    expect(displayNumber(-0.70710678, 'pl', 3)).toBe('−0,707')
  })
})

describe('the formula', () => {
  it("is the lecture's R = Rz(γ)·Ry(β)·Rx(α) for fixed x-y-z and Rx(α)·Ry(β)·Rz(γ) for Euler x-y-z", () => {
    const fixed = formulaTex({ angles: [10, 45, 90], order: 'xyz', kind: 'fixed' }, 'en')
    expect(fixed).toContain('R_{z}(\\gamma)\\,R_{y}(\\beta)\\,R_{x}(\\alpha)')
    expect(fixed).toContain('R_{z}(90^\\circ)\\,R_{y}(45^\\circ)\\,R_{x}(10^\\circ)')
    const euler = formulaTex({ angles: [10, 45, 90], order: 'xyz', kind: 'euler' }, 'en')
    expect(euler).toContain('R_{x}(\\alpha)\\,R_{y}(\\beta)\\,R_{z}(\\gamma)')
    expect(formulaTex({ angles: [10, 67.5, 90], order: 'xyz', kind: 'fixed' }, 'pl')).toContain(
      'R_{y}(67{,}5^\\circ)',
    )
    expect(formulaTex({ angles: [-10, 0, 0], order: 'zxz', kind: 'euler' }, 'en')).toContain(
      'R_{z}(-10^\\circ)',
    )
  })

  it('is, factor by factor, the product of the orientation shown (three.js axis rotations)', () => {
    fc.assert(
      fc.property(triple, order, kind, (abc, o, k) => {
        const product = new Quaternion()
        for (const factor of formulaFactors(o, k)) {
          const axis = new Vector3(
            ...(['x', 'y', 'z'].map((a) => (a === factor.axis ? 1 : 0)) as [number, number, number]),
          )
          product.multiply(new Quaternion().setFromAxisAngle(axis, abc[factor.angle] * DEG))
        }
        expectSameOrientation(sxyz(product), derive({ angles: abc, order: o, kind: k }).quaternion)
      }),
      { numRuns: 300 },
    )
  })
})

describe('gimbal lock', () => {
  it('warns exactly near the lock: at 89.5° and −89.5°, not at 80° (Tait–Bryan)', () => {
    expect(lockInfo([10, 89.5, 90], 'xyz', 'fixed')).toMatchObject({
      warning: true,
      nearestDegrees: 90,
      locked: false,
    })
    expectWithin(
      lockInfo([10, 89.5, 90], 'xyz', 'fixed').distanceDegrees,
      0.5,
      lockDistanceTolDegrees(89.5, 90, 0.5),
    )
    expect(lockInfo([10, -89.5, 90], 'zyx', 'euler')).toMatchObject({ warning: true, nearestDegrees: -90 })
    expect(lockInfo([10, 80, 90], 'xyz', 'fixed').warning).toBe(false)
    expect(lockInfo([10, 90 - LOCK_WARNING_DEGREES - 0.01, 90], 'xyz', 'fixed').warning).toBe(false)
    expect(lockInfo([10, 90, 90], 'xyz', 'fixed')).toMatchObject({ warning: true, locked: true, glow: 1 })
  })

  it('is at 0° and 180° for the proper orders', () => {
    expect(lockInfo([10, 0.5, 20], 'zxz', 'euler').warning).toBe(true)
    expect(lockInfo([10, 179, 20], 'xyx', 'fixed')).toMatchObject({ warning: true, nearestDegrees: 180 })
    expect(lockInfo([10, 90, 20], 'zxz', 'euler').warning).toBe(false)
    expectWithin(
      lockInfo([10, 45, 20], 'zxz', 'euler').distanceDegrees,
      45,
      lockDistanceTolDegrees(45, 0, 45),
    )
  })

  it('names (0, 90, 0) and (90, 90, 90) the same orientation (the lecture: Rz(γ)Ry(90°)Rx(α) = Rz(γ − α)Ry(90°))', () => {
    expectSameOrientation(
      sxyz(threeEulerOrientation([0, 90, 0], 'xyz', 'fixed')),
      sxyz(threeEulerOrientation([90, 90, 90], 'xyz', 'fixed')),
    )
    expectSameOrientation(
      derive(PRESETS[3].state).quaternion,
      derive({ angles: [90, 90, 90], order: 'xyz', kind: 'fixed' }).quaternion,
    )
  })

  it('the interpolation end (90, 45, 90) is the start (0, 90, 0) turned 45° about the global x axis', () => {
    const start = threeEulerOrientation(PRESETS[3].state.angles, 'xyz', 'fixed')
    const end = sxyz(threeEulerOrientation(PRESETS[4].state.angles, 'xyz', 'fixed'))
    const turned = new Quaternion().setFromAxisAngle(new Vector3(1, 0, 0), 45 * DEG).multiply(start)
    expectSameOrientation(
      end,
      sxyz(turned),
      sameOrientationTol(ORIENTATION_ERR, oneMoreTurnErr(ORIENTATION_ERR, 45 * DEG)),
    )
    expectWithin(
      angleBetweenDegrees(derive(PRESETS[3].state).quaternion, derive(PRESETS[4].state).quaternion),
      45,
      angleBetweenTolDegrees(ORIENTATION_ERR, ORIENTATION_ERR, 45),
    )
  })

  it('at the lock, turning the first angle by t and the third by the compensation·t leaves the orientation; elsewhere it does not', () => {
    for (const o of ALL_ORDERS)
      for (const k of KINDS) {
        const lockValue = angles.isProper(o)
          ? 180 * Math.round(Math.random())
          : 90 * (Math.random() < 0.5 ? -1 : 1)
        const base: [number, number, number] = [20, lockValue, -35]
        const c = lockCompensation(base, o, k)
        const before = sxyz(threeOrientation(base, o, k))
        expectSameOrientation(
          sxyz(threeOrientation([base[0] + 40, lockValue, base[2] + c * 40], o, k)),
          before,
        )
        // The opposite combination turns the aircraft by 80°, and away from the lock the compensation fails.
        expectWithin(
          angleBetweenDegrees(
            sxyz(threeOrientation([base[0] + 40, lockValue, base[2] - c * 40], o, k)),
            before,
          ),
          80,
          angleBetweenTolDegrees(ORIENTATION_ERR, ORIENTATION_ERR, 80),
        )
        const free: [number, number, number] = [20, lockValue + 30, -35]
        const moved = sxyz(
          threeOrientation([free[0] + 40, free[1], free[2] + lockCompensation(free, o, k) * 40], o, k),
        )
        expect(angleBetweenDegrees(moved, sxyz(threeOrientation(free, o, k)))).toBeGreaterThan(5)
      }
  })

  it('has a demonstration that goes to the lock, swings the first, then the third angle, then both with no motion', () => {
    const start = [10, 45, 90]
    const phases: string[] = []
    const restPose = sxyz(threeOrientation([10, 90, 90], 'xyz', 'fixed'))
    let swungFirst = 0
    let swungThird = 0
    for (let time = 0; time < 12; time += 0.05) {
      const frame = demoAngles(start, 'xyz', 'fixed', time)
      if (phases[phases.length - 1] !== frame.phase) phases.push(frame.phase)
      const q = sxyz(threeOrientation(frame.angles, 'xyz', 'fixed'))
      if (frame.phase === 'first') swungFirst = Math.max(swungFirst, angleBetweenDegrees(q, restPose))
      if (frame.phase === 'third') swungThird = Math.max(swungThird, angleBetweenDegrees(q, restPose))
      if (frame.phase === 'both') {
        expect(frame.angles[1]).toBe(90)
        // (10 + s, 90, 90 + s) is (10, 90, 90) exactly; the sums 10 + s, 90 + s (≤ 50°, 130°) are rounded once
        // (u·|sum| each), and fl(90°·DEG) misses the lock (lockMissDistance of the swing, |s| ≤ 40°).
        expectSameOrientation(
          q,
          restPose,
          sameOrientationTol(ORIENTATION_ERR) +
            anglePerturbationDistance((50 + 130) * U * DEG) +
            lockMissDistance(40 * DEG),
        )
      }
    }
    expect(phases).toEqual(['toLock', 'first', 'third', 'both', 'done'])
    expect(swungFirst).toBeGreaterThan(40)
    expect(swungThird).toBeGreaterThan(40)
    expect(demoAngles(start, 'xyz', 'fixed', 100).angles).toEqual([10, 90, 90])
    // Already at the lock: no 'toLock' phase.
    expect(demoAngles([0, 90, 0], 'xyz', 'fixed', 0).phase).toBe('first')
  })
})

describe('the arcball', () => {
  it('maps the view onto the front of the unit sphere', () => {
    expect(arcballPoint(0, 0)).toEqual([0, 0, 1])
    expect(arcballPoint(3, 4)).toEqual([0.6, 0.8, 0])
    fc.assert(
      fc.property(
        fc.double({ min: -3, max: 3, noNaN: true }),
        fc.double({ min: -3, max: 3, noNaN: true }),
        (x, y) => {
          const p = arcballPoint(x, y)
          // |p|² − 1: x² + y² carries γ₂, 1 − r² and √ add 3u·(1 − r²) (or r = √(x² + y²) and x/r: 4u); hypot adds
          // 1 ulp (2u): ||p| − 1| ≤ 6u.
          expectWithin(Math.hypot(...p), 1, 6 * U)
          expect(p[2]).toBeGreaterThanOrEqual(0)
        },
      ),
    )
  })

  it('turns the grabbed point onto the point under the pointer', () => {
    const point = fc.tuple(
      fc.double({ min: -1.5, max: 1.5, noNaN: true }),
      fc.double({ min: -1.5, max: 1.5, noNaN: true }),
    )
    fc.assert(
      fc.property(point, point, ([x0, y0], [x1, y1]) => {
        const from = arcballPoint(x0, y0)
        const to = arcballPoint(x1, y1)
        const q = rotationBetween(from, to)
        const moved = new Vector3(...from).applyQuaternion(new Quaternion(q[1], q[2], q[3], q[0]))
        expect(moved.distanceTo(new Vector3(...to))).toBeLessThanOrEqual(ARCBALL_ERR)
        // fromAxisAngle: the axis normalized (3u), cos and sin 1 ulp (2u relative each), s·x (u), quat.norm (2u).
        expectWithin(quat.norm(q), 1, 8 * U)
      }),
    )
    expect(rotationBetween([0, 0, 1], [0, 0, 1])).toEqual([1, 0, 0, 0])
  })
})

describe('angles back from a dragged orientation', () => {
  it('name the same orientation', () => {
    fc.assert(
      fc.property(triple, order, kind, (abc, o, k) => {
        const q = sxyz(threeOrientation(abc, o, k))
        expectSameOrientation(
          sxyz(threeOrientation(anglesFromQuat(q, o, k), o, k)),
          q,
          sameOrientationTol(ORIENTATION_ERR, ANGLES_BACK_ERR),
        )
      }),
      { numRuns: 300 },
    )
  })

  it('jump near the lock: a 1° turn there changes the outer angles by far more than 1°', () => {
    const near = sxyz(threeOrientation([0, 89.8, 0], 'xyz', 'fixed'))
    const turn = new Quaternion().setFromAxisAngle(new Vector3(1, 0, 0), 1 * DEG)
    const q = new Quaternion(near[1], near[2], near[3], near[0]).premultiply(turn)
    const before = anglesFromQuat(near, 'xyz', 'fixed')
    const after = anglesFromQuat(sxyz(q), 'xyz', 'fixed')
    expect(largestAngleChange(before, after)).toBeGreaterThan(45)
  })

  it('measure angle changes without whole turns', () => {
    // Integers throughout (−358 % 360 + 540 = 182, …): exact.
    expect(largestAngleChange([179, 0, 0], [-179, 0, 0])).toBe(2)
    expect(largestAngleChange([0, 0, 0], [0, 90, 0])).toBe(90)
    expect(largestAngleChange([10, 20, 30], [10, 20, 30 + 720])).toBe(0)
  })
})

describe('one orientation, many names', () => {
  it('gives another name of the same orientation for every order and kind (three.js)', () => {
    fc.assert(
      fc.property(triple, order, kind, (abc, o, k) => {
        const other = otherName(abc, o)
        expectSameOrientation(
          sxyz(threeOrientation(other, o, k)),
          sxyz(threeOrientation(abc, o, k)),
          sameOrientationTol(ORIENTATION_ERR, ORIENTATION_360_ERR),
        )
        for (const value of other) {
          expect(value).toBeGreaterThan(-180)
          expect(value).toBeLessThanOrEqual(180)
        }
      }),
      { numRuns: 300 },
    )
    expect(otherName([10, 45, 90], 'xyz')).toEqual([-170, 135, -90])
    expect(otherName([10, 45, 90], 'zxz')).toEqual([-170, -45, -90])
    expect([wrapDegrees(180), wrapDegrees(-180), wrapDegrees(540), wrapDegrees(-190)]).toEqual([
      180, 180, 180, 170,
    ])
  })
})
