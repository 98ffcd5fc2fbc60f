/**
 * #/euler issue 14: the presets (the slide's (10, 45, 90), a gimbal-lock case, a case where the order matters) and
 * the Euler exercise's marks, each field judged on its own. Expected orientations come from three.js's Euler
 * (an independent implementation: 'XYZ' is intrinsic, Rx(α)·Ry(β)·Rz(γ)), never from the scene's own code.
 */
import { Euler, Quaternion } from 'three'
import { describe, expect, it } from 'vitest'
import { exercises, checkFixedAngles } from '../../src/scenes/euler/exercises'
import { eulerExerciseStrings } from '../../src/scenes/euler/exercise-strings'
import { PRESETS, decode, encode } from '../../src/scenes/euler/state'
import { strings } from '../../src/scenes/euler/strings'
import { angleBetweenDegrees, sxyz } from '../gimbal/oracle'
import { ORIENTATION_360_ERR, angleBetweenTolDegrees, lockMissDistance } from '../bounds'

const DEG = Math.PI / 180
const three = (angles: readonly number[], order: string): Quaternion =>
  new Quaternion().setFromEuler(
    new Euler(
      ...(() => {
        // three.js takes the angle about x, y, z in that slot order whatever the order string is.
        const byAxis = { x: 0, y: 0, z: 0 } as Record<string, number>
        order.split('').forEach((axis, i) => (byAxis[axis] = angles[i] * DEG))
        return [byAxis.x, byAxis.y, byAxis.z] as const
      })(),
      order.toUpperCase() as 'XYZ',
    ),
  )
/** The angle between two orientations in degrees (the oracle's accurate atan2 form). */
const angleBetween = (a: Quaternion, b: Quaternion): number => angleBetweenDegrees(sxyz(a), sxyz(b))

describe('#/euler presets', () => {
  it('preset 1 is the slide’s aircraft: Euler x-y-z (10, 45, 90)', () => {
    expect(PRESETS[0].state).toEqual({ angles: [10, 45, 90], order: 'xyz', step: 3 })
  })

  it('preset 2 is in gimbal lock: β = 90°, and only α + γ counts', () => {
    const { angles, order } = PRESETS[1].state
    expect(order).toBe('xyz')
    expect(Math.abs(angles[1])).toBe(90)
    const sum = angles[0] + angles[2]
    // The same orientation with the whole of α + γ on α, or on γ: three.js's Euler (within ORIENTATION_360_ERR,
    // |sum| ≤ 360°), and fl(90°·DEG) misses the lock, which makes moving γ (or α) not exact (lockMissDistance).
    const tol = (moved: number): number =>
      angleBetweenTolDegrees(ORIENTATION_360_ERR + lockMissDistance(moved * DEG), ORIENTATION_360_ERR, 0)
    expect(angleBetween(three(angles, order), three([sum, 90, 0], order))).toBeLessThanOrEqual(tol(angles[2]))
    expect(angleBetween(three(angles, order), three([0, 90, sum], order))).toBeLessThanOrEqual(tol(angles[0]))
  })

  it('preset 3 takes preset 1’s three turns in another order, and ends elsewhere', () => {
    const a = PRESETS[0].state
    const b = PRESETS[2].state
    const turns = (s: typeof a): string[] =>
      s.order
        .split('')
        .map((axis, i) => `${axis}${s.angles[i]}`)
        .sort()
    expect(turns(b)).toEqual(turns(a))
    expect(b.order).not.toBe(a.order)
    expect(angleBetween(three(a.angles, a.order), three(b.angles, b.order))).toBeGreaterThan(10)
  })

  it('each preset survives the URL and has a label in both languages', () => {
    for (const preset of PRESETS) {
      expect(decode(encode(preset.state))).toEqual({ state: preset.state, invalid: [] })
      expect(strings.pl[preset.label]).toBeTruthy()
      expect(strings.en[preset.label]).toBeTruthy()
    }
    // Polish tuples with semicolons.
    expect(strings.pl.presetSlide).toContain('(10; 45; 90)')
  })
})

describe('#/euler exercise 1: each mark belongs to its field', () => {
  const exercise = exercises[0].create(1, 'pl')
  const check = (values: number[]): Record<string, boolean> =>
    exercise.check!({ first: values[0], second: values[1], third: values[2] })
  // Seed 1 is Euler x-y-z; the answer is the reversed list.
  const expected = exercise.answers.map((a) => a.expected!)
  const [u, v, w] = expected

  it('the reversed angles are right, and so is the other name of the same orientation', () => {
    expect(check(expected)).toEqual({ first: true, second: true, third: true })
    const other = [u + 180, 180 - v, w - 180]
    // Independently: three.js says both name one orientation (fixed z-y-x = three.js's intrinsic 'XYZ' read back).
    expect(
      angleBetween(three([...expected].reverse(), 'xyz'), three([...other].reverse(), 'xyz')),
    ).toBeLessThanOrEqual(angleBetweenTolDegrees(ORIENTATION_360_ERR, ORIENTATION_360_ERR, 0))
    expect(check(other)).toEqual({ first: true, second: true, third: true })
    expect(check([u + 360, v - 360, w])).toEqual({ first: true, second: true, third: true })
  })

  it('angles left unreversed: the right middle angle is not marked wrong', () => {
    if (u === w) return // a palindrome variant has nothing to swap
    expect(check([w, v, u])).toEqual({ first: false, second: true, third: false })
  })

  it('an empty field is wrong and does not mark the others right', () => {
    expect(check([NaN, v + 20, w + 30])).toEqual({ first: false, second: false, third: false })
    expect(check([NaN, v, w + 30])).toEqual({ first: false, second: true, third: false })
    expect(check([NaN, NaN, NaN])).toEqual({ first: false, second: false, third: false })
  })

  it('checkFixedAngles holds every seed’s answer against its orientation', () => {
    for (let seed = 1; seed <= 40; seed++) {
      const e = exercises[0].create(seed, 'en')
      const right = e.answers.map((a) => a.expected!)
      expect(checkFixedAngles(right, ['a', 'b', 'c'], { a: right[0], b: right[1], c: right[2] })).toEqual({
        a: true,
        b: true,
        c: true,
      })
      expect(
        checkFixedAngles(right, ['a', 'b', 'c'], { a: right[0], b: right[1] + 10, c: right[2] }),
      ).toEqual({
        a: true,
        b: false,
        c: true,
      })
    }
  })
})

describe('#/euler exercise strings', () => {
  it('the nose is "dziób" in Polish, as on the slides', () => {
    for (const text of Object.values(eulerExerciseStrings.pl)) expect(text).not.toMatch(/\bnos\b/i)
  })
})
