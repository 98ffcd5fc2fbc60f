/**
 * The axis–angle scene's logic against the lecture, closed forms and three.js as an independent oracle.
 */
import { describe, expect, it } from 'vitest'
import { Euler, Quaternion, Vector3 } from 'three'
import { DEG } from '../../src/math'
import { EulerTurn, compose, compositionAt, parseAxis, sphericalZUp } from '../../src/scenes/axis-angle/model'
import { PRESETS, decode, defaults, encode } from '../../src/scenes/axis-angle/state'

/** three.js: fixed x-y-z angles (α, β, γ) are R = Rz(γ)Ry(β)Rx(α), three.js's intrinsic order 'ZYX'. */
function threeFixedXyz(abcDegrees: readonly number[]): Quaternion {
  return new Quaternion().setFromEuler(
    new Euler(abcDegrees[0] * DEG, abcDegrees[1] * DEG, abcDegrees[2] * DEG, 'ZYX'),
  )
}
function toThree(q: number[]): Quaternion {
  return new Quaternion(q[1], q[2], q[3], q[0])
}
/** Rotation angle between two three.js quaternions in degrees, by atan2 (accurate near 0). */
function angleDegrees(a: Quaternion, b: Quaternion): number {
  const d = a.clone().invert().multiply(b)
  return (2 * Math.atan2(Math.hypot(d.x, d.y, d.z), Math.abs(d.w))) / DEG
}

describe("Euler's theorem between two orientations", () => {
  it('the slide pair is one 45° turn about x ("the second is the first turned 45° about the x axis")', () => {
    const turn = new EulerTurn([0, 90, 0], [90, 45, 90], 'xyz')
    expect(turn.turn.angle / DEG).toBeCloseTo(45, 10)
    turn.turn.axis.forEach((v, i) => expect(v).toBeCloseTo([1, 0, 0][i], 10))
    expect(turn.spherical.longitude).toBeCloseTo(0, 10)
    expect(turn.spherical.latitude).toBeCloseTo(0, 10)
  })

  it('turning A by θ about the axis gives B, for every preset and random pairs (three.js checks)', () => {
    const pairs = PRESETS.map((p) => [p.fromDegrees, p.toDegrees])
    for (let i = 0; i < 40; i++) {
      pairs.push([
        [((i * 37) % 360) - 180, ((i * 23) % 180) - 90, ((i * 71) % 360) - 180],
        [((i * 53) % 360) - 180, ((i * 41) % 180) - 90, ((i * 13) % 360) - 180],
      ])
    }
    for (const [from, to] of pairs) {
      const turn = new EulerTurn(from, to, 'xyz')
      const a = threeFixedXyz(from)
      const b = threeFixedXyz(to)
      const rotated = new Quaternion()
        .setFromAxisAngle(new Vector3(...turn.turn.axis), turn.turn.angle)
        .multiply(a)
      expect(angleDegrees(rotated, b)).toBeLessThan(1e-6)
      expect(angleDegrees(toThree(turn.turnedAt(1)), b)).toBeLessThan(1e-6)
      expect(angleDegrees(toThree(turn.turnedAt(0)), a)).toBeLessThan(1e-6)
      // The angle is the one between the orientations, at most 180°.
      expect(turn.turn.angle / DEG).toBeCloseTo(angleDegrees(a, b), 6)
      expect(turn.turn.angle).toBeLessThanOrEqual(Math.PI + 1e-12)
    }
  })

  it('halfway, the turned aircraft is θ/2 from either end', () => {
    const turn = new EulerTurn([90, 0, 0], [0, 90, 0], 'xyz')
    const mid = toThree(turn.turnedAt(0.5))
    expect(angleDegrees(mid, threeFixedXyz([90, 0, 0]))).toBeCloseTo(60, 6)
    expect(angleDegrees(mid, threeFixedXyz([0, 90, 0]))).toBeCloseTo(60, 6)
  })
})

describe('longitude and latitude, z up', () => {
  it('matches the closed form: lat = atan2(z, √(x² + y²)), lon = atan2(y, x)', () => {
    for (const axis of [
      [1, 0, 0],
      [0, 1, 0],
      [-1, 1, 1],
      [0.3, -0.4, -0.8],
      [-2, -0.1, 0.5],
    ]) {
      const { longitude, latitude } = sphericalZUp(axis)
      expect(latitude).toBeCloseTo(Math.atan2(axis[2], Math.hypot(axis[0], axis[1])), 12)
      expect(longitude).toBeCloseTo(Math.atan2(axis[1], axis[0]), 12)
    }
    expect(sphericalZUp([0, 0, 1]).latitude).toBeCloseTo(Math.PI / 2, 12)
  })
})

describe("the lecture's axis–angle interpolation", () => {
  const turn = new EulerTurn([0, 90, 0], [90, 45, 90], 'xyz')

  it('has the pairs of the two orientations: A = 90° about y; B has s = cos 22.5°·cos 45°', () => {
    turn.first.axis.forEach((v, i) => expect(v).toBeCloseTo([0, 1, 0][i], 10))
    expect(turn.first.angle / DEG).toBeCloseTo(90, 10)
    expect(turn.second.angle).toBeCloseTo(2 * Math.acos(Math.cos(22.5 * DEG) * Math.cos(45 * DEG)), 10)
  })

  it('B = A₁ × A₂ and φ = arccos(A₁·A₂); A_k turns from A₁ to A₂ in the plane ⟂ B; θ_k is linear', () => {
    const [x, y, z] = turn.second.axis
    turn.lectureB.forEach((v, i) => expect(v).toBeCloseTo([z, 0, -x][i], 10)) // (0, 1, 0) × (x, y, z)
    expect(turn.lecturePhi).toBeCloseTo(Math.acos(y), 10)
    for (const k of [0, 0.25, 0.5, 1]) {
      const { axis, angle } = turn.lectureAt(k)
      expect(angle).toBeCloseTo((1 - k) * turn.first.angle + k * turn.second.angle, 10)
      const a1 = new Vector3(...turn.first.axis)
      const ak = new Vector3(...axis)
      expect(a1.angleTo(ak)).toBeCloseTo(k * turn.lecturePhi, 6)
      expect(ak.dot(new Vector3(...turn.lectureB))).toBeCloseTo(0, 10)
    }
  })

  it('agrees with slerp at the ends but not in between', () => {
    expect(angleDegrees(toThree(turn.lectureAt(0).quaternion), toThree(turn.slerpAt(0)))).toBeLessThan(1e-6)
    expect(angleDegrees(toThree(turn.lectureAt(1).quaternion), toThree(turn.slerpAt(1)))).toBeLessThan(1e-6)
    expect(turn.maxLectureDeviation() / DEG).toBeGreaterThan(1)
  })

  it('with opposite axes (170° about x, 170° about −x) it swings far from slerp, which turns just 20°', () => {
    const opposite = new EulerTurn([170, 0, 0], [-170, 0, 0], 'xyz')
    expect(opposite.turn.angle / DEG).toBeCloseTo(20, 9)
    expect(opposite.lecturePhi / DEG).toBeCloseTo(180, 9)
    expect(opposite.maxLectureDeviation() / DEG).toBeGreaterThan(90)
  })
})

describe('composition via quaternions', () => {
  it('90° about x then 90° about y is 120° about (1, 1, −1)/√3; the other order differs; adding vectors is wrong', () => {
    const c = compose([1, 0, 0], 90 * DEG, [0, 1, 0], 90 * DEG)
    expect(c.equivalent.angle / DEG).toBeCloseTo(120, 10)
    c.equivalent.axis.forEach((v, i) => expect(v).toBeCloseTo([1, 1, -1][i] / Math.sqrt(3), 10))
    // three.js: q₂·q₁ applies q₁ first.
    const expected = new Quaternion()
      .setFromAxisAngle(new Vector3(0, 1, 0), 90 * DEG)
      .multiply(new Quaternion().setFromAxisAngle(new Vector3(1, 0, 0), 90 * DEG))
    expect(angleDegrees(toThree(c.product), expected)).toBeLessThan(1e-6)
    c.otherOrder.axis.forEach((v, i) => expect(v).toBeCloseTo([1, 1, 1][i] / Math.sqrt(3), 10))
    expect(c.naive.angle / DEG).toBeCloseTo(90 * Math.SQRT2, 10)
    expect(c.naiveErrorRadians / DEG).toBeGreaterThan(10)
  })

  it('rotations about one axis do compose by adding angles, and the naive sum is then right', () => {
    const c = compose([0, 0, 2], 30 * DEG, [0, 0, 1], 50 * DEG)
    expect(c.equivalent.angle / DEG).toBeCloseTo(80, 10)
    expect(c.naiveErrorRadians).toBeLessThan(1e-12)
  })

  it('the step-by-step animation and the single rotation meet at k = 1 and start together', () => {
    const c = compose([1, 0, 0], 90 * DEG, [0, 1, 0], 90 * DEG)
    const end = compositionAt(c, [1, 0, 0], 90 * DEG, [0, 1, 0], 90 * DEG, 1)
    expect(angleDegrees(toThree(end.stepwise), toThree(end.single))).toBeLessThan(1e-6)
    const half = compositionAt(c, [1, 0, 0], 90 * DEG, [0, 1, 0], 90 * DEG, 0.5)
    expect(
      angleDegrees(toThree(half.stepwise), new Quaternion().setFromAxisAngle(new Vector3(1, 0, 0), 90 * DEG)),
    ).toBeLessThan(1e-6)
  })
})

describe('parsing an axis', () => {
  it('takes commas, spaces, or semicolons with decimal commas; rejects zero and garbage', () => {
    expect(parseAxis('1, 0, 0')).toEqual({ ok: true, value: [1, 0, 0] })
    expect(parseAxis(' -1 2.5 3 ')).toEqual({ ok: true, value: [-1, 2.5, 3] })
    expect(parseAxis('0,5; −1; 2')).toEqual({ ok: true, value: [0.5, -1, 2] })
    expect(parseAxis('0, 0, 0')).toEqual({ ok: false, reason: 'zero' })
    for (const bad of ['', '1, 2', '1, x, 3', '1, 2, 3, 4', '1e400, 0, 0', 'NaN, 0, 0']) {
      expect(parseAxis(bad)).toMatchObject({ ok: false, reason: 'format' })
    }
  })
})

describe('the URL codec', () => {
  it('round-trips a non-default state', () => {
    const state = {
      ...defaults(),
      fromDegrees: [10, -20, 30.5],
      toDegrees: [-170, 0, 0],
      order: 'zyz' as const,
      k: 0.35,
      firstAxis: [0, 1, 1],
      firstAngleDegrees: 30,
      secondAxis: [1, 2, 3],
      secondAngleDegrees: -45,
      loop: false,
    }
    const { state: back, invalid } = decode(encode(state))
    expect(invalid).toEqual([])
    expect(back).toEqual(state)
  })

  it('rejects a zero axis and broken values by name', () => {
    const { state, invalid } = decode(new URLSearchParams('axis1=0,0,0&from=x&k=3&order=q'))
    expect(invalid.sort()).toEqual(['axis1', 'from', 'k', 'order'])
    expect(state).toEqual(defaults())
  })
})
