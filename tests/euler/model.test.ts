import fc from 'fast-check'
import { Quaternion, Vector3 } from 'three'
import { describe, expect, it } from 'vitest'
import {
  derivationTex,
  primedAxisNames,
  reversedOrder,
  rotationName,
  sideQuaternions,
  stepAxes,
  stepFraction,
} from '../../src/scenes/euler/model'
import { decode, defaults, encode } from '../../src/scenes/euler/state'
import {
  ALL_ORDERS,
  DEG,
  TAIT_BRYAN,
  angleBetweenDegrees,
  axisQuaternion,
  expectSameOrientation,
  sxyz,
  threeEulerOrientation,
  threeOrientation,
} from '../gimbal/oracle'
import { sameOrientationTol } from '../bounds'

/**
 * Measured (scripts/measure-bounds/scenes.ts sides, 10⁷ triples, orders, steps 2 and 3 and fractions in [0, 1] with
 * 0, 1 and tiny ones, against the exact product): src sideQuaternions part-way (SIDES_MEASURED) and this test's
 * three.js construction (the turned local axis, or the global axis, turned by angle·f, times the orientation before:
 * THREE_TURN_MEASURED). Margin 4.
 */
const SIDES_MEASURED = 5.157e-16
const THREE_TURN_MEASURED = 5.937e-16
const PART_WAY_TOL = sameOrientationTol(4 * SIDES_MEASURED, 4 * THREE_TURN_MEASURED)

const angle = fc.double({ min: -180, max: 180, noNaN: true })
const triple = fc.tuple(angle, angle, angle)
const order = fc.constantFrom(...ALL_ORDERS)
const UNIT: Record<string, Vector3> = {
  x: new Vector3(1, 0, 0),
  y: new Vector3(0, 1, 0),
  z: new Vector3(0, 0, 1),
}

describe('the two sides', () => {
  it('end equal: Euler 1-2-3 about local axes = fixed 3-2-1 about global axes, for every order (three.js)', () => {
    fc.assert(
      fc.property(triple, order, (abc, o) => {
        const { local, global } = sideQuaternions(abc, o, 3)
        expectSameOrientation(local, global)
        expectSameOrientation(local, sxyz(threeOrientation(abc, o, 'euler')))
        // The fixed reading: angles (γ, β, α) about the reversed order's global axes.
        expectSameOrientation(
          global,
          sxyz(threeOrientation([abc[2], abc[1], abc[0]], reversedOrder(o), 'fixed')),
        )
        if ((TAIT_BRYAN as readonly string[]).includes(o))
          expectSameOrientation(local, sxyz(threeEulerOrientation(abc, o, 'euler')))
      }),
      { numRuns: 400 },
    )
  })

  it("give the lecture's example: Rx(α)Ry(β)Rz(γ) for Euler x-y-z", () => {
    const abc = [10, 45, 90]
    const expected = axisQuaternion('x', 10)
      .multiply(axisQuaternion('y', 45))
      .multiply(axisQuaternion('z', 90))
    expectSameOrientation(sideQuaternions(abc, 'xyz', 3).local, sxyz(expected))
    expectSameOrientation(sideQuaternions(abc, 'xyz', 3).global, sxyz(expected))
  })

  it('start at the identity and differ between the steps', () => {
    const abc = [10, 45, 90]
    const start = sideQuaternions(abc, 'xyz', 0)
    expectSameOrientation(start.local, [1, 0, 0, 0])
    expectSameOrientation(start.global, [1, 0, 0, 0])
    // Step 1: local turns by α about x; global by γ about the global z.
    const one = sideQuaternions(abc, 'xyz', 1)
    expectSameOrientation(one.local, sxyz(axisQuaternion('x', 10)))
    expectSameOrientation(one.global, sxyz(axisQuaternion('z', 90)))
    // Step 2: Rx(α)Ry(β) against Ry(β)Rz(γ).
    const two = sideQuaternions(abc, 'xyz', 2)
    expectSameOrientation(two.local, sxyz(axisQuaternion('x', 10).multiply(axisQuaternion('y', 45))))
    expectSameOrientation(two.global, sxyz(axisQuaternion('y', 45).multiply(axisQuaternion('z', 90))))
    expect(angleBetweenDegrees(two.local, two.global)).toBeGreaterThan(10)
    // Half of step 1: half the angle.
    expectSameOrientation(sideQuaternions(abc, 'xyz', 0.5).local, sxyz(axisQuaternion('x', 5)))
  })

  it('turn about the already turned local axis: R′y(β) = Rx(α)Ry(β)Rx(−α), so R′y(β)Rx(α) = Rx(α)Ry(β)', () => {
    fc.assert(
      fc.property(triple, order, fc.double({ min: 0, max: 1, noNaN: true }), (abc, o, fraction) => {
        for (const step of [2, 3]) {
          const before = sideQuaternions(abc, o, step - 1).local
          const beforeThree = new Quaternion(before[1], before[2], before[3], before[0])
          // The local axis of this step, turned by the steps before, in world coordinates.
          const axis = UNIT[o[step - 1]].clone().applyQuaternion(beforeThree)
          const turn = new Quaternion().setFromAxisAngle(axis, abc[step - 1] * fraction * DEG)
          expectSameOrientation(
            sideQuaternions(abc, o, step - 1 + fraction).local,
            sxyz(turn.multiply(beforeThree)),
            PART_WAY_TOL,
          )
          // The global side turns about a global axis.
          const globalBefore = sideQuaternions(abc, o, step - 1).global
          const globalTurn = new Quaternion().setFromAxisAngle(
            UNIT[o[3 - step]],
            abc[3 - step] * fraction * DEG,
          )
          const expectedGlobal = globalTurn.multiply(
            new Quaternion(globalBefore[1], globalBefore[2], globalBefore[3], globalBefore[0]),
          )
          expectSameOrientation(
            sideQuaternions(abc, o, step - 1 + fraction).global,
            sxyz(expectedGlobal),
            PART_WAY_TOL,
          )
        }
      }),
      { numRuns: 200 },
    )
  })

  it('split the progress into three steps', () => {
    expect([0, 0.5, 1, 2.5, 3].map((p) => stepFraction(p, 2))).toEqual([0, 0, 0, 1, 1])
    expect(stepFraction(1.25, 2)).toBe(0.25) // 1.25 − 1: exact (Sterbenz)
  })
})

describe('the steps', () => {
  it('name the axes: local 1-2-3, global 3-2-1, with the lecture’s primes and roll, pitch, yaw', () => {
    expect(reversedOrder('xyz')).toBe('zyx')
    expect(reversedOrder('zxz')).toBe('zxz')
    expect(stepAxes('xyz', 1)).toEqual({ local: { axis: 'x', angle: 0 }, global: { axis: 'z', angle: 2 } })
    expect(stepAxes('xyz', 3)).toEqual({ local: { axis: 'z', angle: 2 }, global: { axis: 'x', angle: 0 } })
    expect(primedAxisNames(0)).toEqual(['x', 'y', 'z'])
    expect(primedAxisNames(2)).toEqual(['x″', 'y″', 'z″'])
    expect(['x', 'y', 'z'].map(rotationName)).toEqual(['roll', 'pitch', 'yaw'])
  })

  it("write the lecture's derivation for x-y-z", () => {
    const tex = derivationTex('xyz')
    expect(tex.local[0]).toBe('R_{x}(\\alpha)')
    expect(tex.local[1]).toContain("R'_{y}(\\beta)\\,R_{x}(\\alpha)")
    expect(tex.local[1]).toContain('R_{x}(\\alpha)\\,R_{y}(\\beta)\\,R_{x}(-\\alpha)\\,R_{x}(\\alpha)')
    expect(tex.local[2]).toContain("R''_{z}(\\gamma)\\,R'_{y}(\\beta)\\,R_{x}(\\alpha)")
    expect(tex.local[2]).toContain(
      'R_{x}(\\alpha)\\,R_{y}(\\beta)\\,R_{z}(\\gamma)\\,R_{y}(-\\beta)\\,R_{x}(-\\alpha)\\,R_{x}(\\alpha)\\,R_{y}(\\beta)',
    )
    expect(tex.local[2].endsWith('&= R_{x}(\\alpha)\\,R_{y}(\\beta)\\,R_{z}(\\gamma)\\end{aligned}')).toBe(
      true,
    )
    expect(tex.global).toEqual([
      'R_{z}(\\gamma)',
      'R_{y}(\\beta)\\,R_{z}(\\gamma)',
      'R_{x}(\\alpha)\\,R_{y}(\\beta)\\,R_{z}(\\gamma)',
    ])
    expect(derivationTex('zxz').global[2]).toBe('R_{z}(\\alpha)\\,R_{x}(\\beta)\\,R_{z}(\\gamma)')
  })
})

describe('the URL codec', () => {
  it('round-trips and rejects broken parameters', () => {
    const state = { angles: [10, -45.5, 90] as [number, number, number], order: 'zxz' as const, step: 2 }
    expect(decode(encode(state)).state).toEqual(state)
    for (const [query, name] of [
      ['step=4', 'step'],
      ['step=1.5', 'step'],
      ['step=x', 'step'],
      ['order=xyw', 'order'],
      ['angles=1,2', 'angles'],
      ['angles=1,2,<b>', 'angles'],
    ]) {
      const decoded = decode(new URLSearchParams(query))
      expect(decoded.invalid, query).toEqual([name])
      expect(decoded.state).toEqual(defaults())
    }
  })
})
