/**
 * The axis–angle scene's logic against the lecture, closed forms and three.js as an independent oracle.
 */
import { describe, expect, it } from 'vitest'
import { Euler, Quaternion, Vector3 } from 'three'
import { DEG } from '../../src/math'
import { EulerTurn, compose, compositionAt, sphericalZUp } from '../../src/scenes/axis-angle/model'
import { parseAxis } from '../../src/scenes/axis-angle/panel-model'
import { PRESETS, decode, defaults, encode } from '../../src/scenes/axis-angle/state'
import {
  NORMALIZE_ERR,
  ORIENTATION_ERR,
  RELATIVE_TURN_ERR,
  U,
  angleFromQuatErr,
  axisFromQuatErr,
  degreesErr,
  expectAllWithin,
  expectWithin,
  gamma,
  reformedTurnErr,
  sameOrientationTol,
  threeAngleTolDegrees,
} from '../bounds'

/** quat.fromAxisAngle / setFromAxisAngle of a unit coordinate axis and θ = fl(d·DEG): u·|θ| (θ/2's share of the
 * angle's 2u relative) + 2u (cos, sin). */
const axisQuatErr = (theta: number): number => U * Math.abs(theta) + 2 * U
/** acos near 1 loses half the digits: |acos(c + δ) − acos(c)| ≤ acos(1 − |δ|) = 2·asin(√(|δ|/2)) (its worst case). */
const acosTol = (delta: number): number => 2 * Math.asin(Math.sqrt(Math.abs(delta) / 2)) * (1 + 4 * U)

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
    // The turn q_to·q_from⁻¹ is within RELATIVE_TURN_ERR of exact; its readouts as in tests/bounds.ts.
    expectWithin(turn.turn.angle / DEG, 45, degreesErr(angleFromQuatErr(RELATIVE_TURN_ERR, 45 * DEG), 45))
    const axisErr = axisFromQuatErr(RELATIVE_TURN_ERR, 45 * DEG)
    expectAllWithin(turn.turn.axis, [1, 0, 0], axisErr)
    // Near (1, 0, 0), atan2(y, x) and atan2(z, hypot(x, y)) move by ≤ |Δ|/(1 − |Δ|), hypot adds 2u.
    expectWithin(turn.spherical.longitude, 0, axisErr * (1 + 2 * axisErr) + 2 * U)
    expectWithin(turn.spherical.latitude, 0, axisErr * (1 + 2 * axisErr) + 2 * U)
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
      // A (three.js Euler) and B within ORIENTATION_ERR; the turn re-formed from its readouts (reformedTurnErr)
      // times A adds 2γ₄. turnedAt(0) is q_from itself (fromAxisAngle(â, 0) = 1 exactly).
      const theta = turn.turn.angle
      const turned = ORIENTATION_ERR + reformedTurnErr(RELATIVE_TURN_ERR, theta) + 2 * gamma(4)
      expect(angleDegrees(rotated, b)).toBeLessThanOrEqual(threeAngleTolDegrees(turned, ORIENTATION_ERR, 0))
      expect(angleDegrees(toThree(turn.turnedAt(1)), b)).toBeLessThanOrEqual(
        threeAngleTolDegrees(turned, ORIENTATION_ERR, 0),
      )
      expect(angleDegrees(toThree(turn.turnedAt(0)), a)).toBeLessThanOrEqual(
        threeAngleTolDegrees(ORIENTATION_ERR, ORIENTATION_ERR, 0),
      )
      // The angle is the one between the orientations, at most 180° (2·atan2(|v|, s ≥ 0) ≤ 2·fl(π/2) = fl(π)).
      const between = angleDegrees(a, b)
      expectWithin(
        theta / DEG,
        between,
        degreesErr(angleFromQuatErr(RELATIVE_TURN_ERR, theta), between) +
          threeAngleTolDegrees(ORIENTATION_ERR, ORIENTATION_ERR, between),
      )
      expect(turn.turn.angle).toBeLessThanOrEqual(Math.PI)
    }
  })

  it('halfway, the turned aircraft is θ/2 from either end', () => {
    const turn = new EulerTurn([90, 0, 0], [0, 90, 0], 'xyz')
    const mid = toThree(turn.turnedAt(0.5))
    const midErr = ORIENTATION_ERR + reformedTurnErr(RELATIVE_TURN_ERR, 120 * DEG) + 2 * gamma(4)
    expectWithin(
      angleDegrees(mid, threeFixedXyz([90, 0, 0])),
      60,
      threeAngleTolDegrees(midErr, ORIENTATION_ERR, 60),
    )
    expectWithin(
      angleDegrees(mid, threeFixedXyz([0, 90, 0])),
      60,
      threeAngleTolDegrees(midErr, ORIENTATION_ERR, 60),
    )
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
      // The same operations on the same numbers (hypot(x, −y) = hypot(x, y)): bit for bit.
      expect(latitude).toBe(Math.atan2(axis[2], Math.hypot(axis[0], axis[1])))
      expect(longitude).toBe(Math.atan2(axis[1], axis[0]))
    }
    expect(sphericalZUp([0, 0, 1]).latitude).toBe(Math.PI / 2) // atan2(1, 0) = fl(π/2)
  })
})

describe("the lecture's axis–angle interpolation", () => {
  const turn = new EulerTurn([0, 90, 0], [90, 45, 90], 'xyz')

  it('has the pairs of the two orientations: A = 90° about y; B has s = cos 22.5°·cos 45°', () => {
    // Read off q_from and q_to (within ORIENTATION_ERR). The reference 2·acos(c₁c₂): c₁c₂ ≈ 0.653 carries 5u
    // relative, which acos turns into 5u·0.653/0.757 = 4.3u, plus its ulp (1.7u), doubled: 12u (+ the angles' 2u).
    expectAllWithin(turn.first.axis, [0, 1, 0], axisFromQuatErr(ORIENTATION_ERR, 90 * DEG))
    expectWithin(turn.first.angle / DEG, 90, degreesErr(angleFromQuatErr(ORIENTATION_ERR, 90 * DEG), 90))
    const reference = 2 * Math.acos(Math.cos(22.5 * DEG) * Math.cos(45 * DEG))
    expectWithin(turn.second.angle, reference, angleFromQuatErr(ORIENTATION_ERR, reference) + 14 * U)
  })

  it('B = A₁ × A₂ and φ = arccos(A₁·A₂); A_k turns from A₁ to A₂ in the plane ⟂ B; θ_k is linear', () => {
    const [x, y, z] = turn.second.axis
    // A₁ is within axisErr1 of (0, 1, 0): A₁ × A₂ moves by ≤ |ΔA₁|·|A₂|, and its 2-term differences round (γ₂).
    const axisErr1 = axisFromQuatErr(ORIENTATION_ERR, 90 * DEG)
    expectAllWithin(turn.lectureB, [z, 0, -x], axisErr1 + 2 * gamma(2)) // (0, 1, 0) × (x, y, z)
    // φ = atan2(|B|, A₁·A₂) is the angle between A₁ and A₂: it moves by ≤ |ΔA₁|, |B| and A₁·A₂ round (2γ₃), atan2
    // adds 2u·φ; acos(y) assumes |A₂| = 1 (3u: 3u/sin φ) and adds its ulp (2u·φ).
    const phi = turn.lecturePhi
    expectWithin(phi, Math.acos(y), axisErr1 + 2 * gamma(3) + 4 * U * phi + (3 * U) / Math.sin(phi))
    const phiErr = axisErr1 + 2 * gamma(3) + 2 * U * phi
    for (const k of [0, 0.25, 0.5, 1]) {
      const { axis, angle } = turn.lectureAt(k)
      expect(angle).toBe((1 - k) * turn.first.angle + k * turn.second.angle) // the same expression
      const a1 = new Vector3(...turn.first.axis)
      const ak = new Vector3(...axis)
      // A_k = cos(kφ)A₁ + sin(kφ)(B̂ × A₁): kφ carries k·phiErr, B̂ = B/|B| with |B| = sin φ carries γ₂/sin φ + 3u,
      // the terms round (4u); the cosine three.js's angleTo takes moves by that plus its own γ₃ + 3u, then acos.
      const akErr = k * phiErr + (2 * gamma(2)) / Math.sin(phi) + 7 * U
      expectWithin(a1.angleTo(ak), k * phi, acosTol(akErr + gamma(3) + 3 * U) + 2 * U * k * phi)
      expectWithin(ak.dot(new Vector3(...turn.lectureB)), 0, (akErr + gamma(3)) * Math.sin(phi))
    }
  })

  it('agrees with slerp at the ends but not in between', () => {
    // At k = 0 the lecture's pair is A₁, θ₁ (read off q_from, re-formed); at k = 1 A₂ up to the rotation's rounding
    // (as above, ≤ φErr + 2γ₂/sin φ + 7u) and θ₂. slerp returns q_from, q_to up to a normalization.
    const phi = turn.lecturePhi
    const a2Err =
      axisFromQuatErr(ORIENTATION_ERR, 90 * DEG) +
      2 * gamma(3) +
      2 * U * phi +
      (2 * gamma(2)) / Math.sin(phi) +
      7 * U
    const at0 = reformedTurnErr(ORIENTATION_ERR, turn.first.angle)
    const at1 = reformedTurnErr(ORIENTATION_ERR, turn.second.angle) + Math.sin(turn.second.angle / 2) * a2Err
    const slerpErr = ORIENTATION_ERR + NORMALIZE_ERR
    expect(angleDegrees(toThree(turn.lectureAt(0).quaternion), toThree(turn.slerpAt(0)))).toBeLessThanOrEqual(
      threeAngleTolDegrees(at0, slerpErr, 0),
    )
    expect(angleDegrees(toThree(turn.lectureAt(1).quaternion), toThree(turn.slerpAt(1)))).toBeLessThanOrEqual(
      threeAngleTolDegrees(at1, slerpErr, 0),
    )
    expect(turn.maxLectureDeviation() / DEG).toBeGreaterThan(1)
  })

  it('with opposite axes (170° about x, 170° about −x) it swings far from slerp, which turns just 20°', () => {
    const opposite = new EulerTurn([170, 0, 0], [-170, 0, 0], 'xyz')
    expectWithin(opposite.turn.angle / DEG, 20, degreesErr(angleFromQuatErr(RELATIVE_TURN_ERR, 20 * DEG), 20))
    // A₁ = x̂ and A₂ = −x̂, each within axisFromQuatErr of exact (170° read off q_from, q_to): φ within their sum.
    const oppositeAxisErr = axisFromQuatErr(ORIENTATION_ERR, 170 * DEG)
    expectWithin(opposite.lecturePhi / DEG, 180, degreesErr(2 * oppositeAxisErr + 2 * gamma(3), 180))
    expect(opposite.maxLectureDeviation() / DEG).toBeGreaterThan(90)
  })
})

describe('composition via quaternions', () => {
  it('90° about x then 90° about y is 120° about (1, 1, −1)/√3; the other order differs; adding vectors is wrong', () => {
    const c = compose([1, 0, 0], 90 * DEG, [0, 1, 0], 90 * DEG)
    // q₂q₁ of two axis quaternions (axisQuatErr each) and the product's 2γ₄; the reference ±1/√3 is within 2u.
    const productErr = 2 * axisQuatErr(90 * DEG) + 2 * gamma(4)
    expectWithin(c.equivalent.angle / DEG, 120, degreesErr(angleFromQuatErr(productErr, 120 * DEG), 120))
    const axisErr = axisFromQuatErr(productErr, 120 * DEG) + (2 * U) / Math.sqrt(3)
    expectAllWithin(
      c.equivalent.axis,
      [1, 1, -1].map((v) => v / Math.sqrt(3)),
      axisErr,
    )
    // three.js: q₂·q₁ applies q₁ first.
    const expected = new Quaternion()
      .setFromAxisAngle(new Vector3(0, 1, 0), 90 * DEG)
      .multiply(new Quaternion().setFromAxisAngle(new Vector3(1, 0, 0), 90 * DEG))
    expect(angleDegrees(toThree(c.product), expected)).toBeLessThanOrEqual(
      threeAngleTolDegrees(productErr, productErr, 0),
    )
    expectAllWithin(
      c.otherOrder.axis,
      [1, 1, 1].map((v) => v / Math.sqrt(3)),
      axisErr,
    )
    // |θ₁x̂ + θ₂ŷ| = hypot(θ₁, θ₂): the angles 2u relative, hypot 2u, /DEG 2u; the reference 90·√2 1.5u.
    expectWithin(c.naive.angle / DEG, 90 * Math.SQRT2, 7.5 * U * 90 * Math.SQRT2)
    expect(c.naiveErrorRadians / DEG).toBeGreaterThan(10)
  })

  it('rotations about one axis do compose by adding angles, and the naive sum is then right', () => {
    const c = compose([0, 0, 2], 30 * DEG, [0, 0, 1], 50 * DEG)
    const productErr = axisQuatErr(30 * DEG) + axisQuatErr(50 * DEG) + 2 * gamma(4)
    expectWithin(c.equivalent.angle / DEG, 80, degreesErr(angleFromQuatErr(productErr, 80 * DEG), 80))
    // The naive turn about ẑ by fl(30·DEG) + fl(50·DEG) (one more rounding: u·θ/2 on the quaternion) against the
    // product; quat.angleBetween is 4·atan2(|â − b̂|, |â + b̂|) ≈ 2·distance.
    const naiveErr = axisQuatErr(80 * DEG) + (U * 80 * DEG) / 2
    expect(c.naiveErrorRadians).toBeLessThanOrEqual(
      2 * sameOrientationTol(productErr, naiveErr) * (1 + 4 * U),
    )
  })

  it('the step-by-step animation and the single rotation meet at k = 1 and start together', () => {
    const c = compose([1, 0, 0], 90 * DEG, [0, 1, 0], 90 * DEG)
    const end = compositionAt(c, [1, 0, 0], 90 * DEG, [0, 1, 0], 90 * DEG, 1)
    // stepwise is q₂q₁ again; single re-forms the equivalent pair read off it (reformedTurnErr).
    const productErr = 2 * axisQuatErr(90 * DEG) + 2 * gamma(4)
    expect(angleDegrees(toThree(end.stepwise), toThree(end.single))).toBeLessThanOrEqual(
      threeAngleTolDegrees(productErr, reformedTurnErr(productErr, c.equivalent.angle), 0),
    )
    // At k = 1/2 the second turn is by 0·θ₂ (exactly 1), so stepwise is q₁: two axis quaternions of 90°.
    const half = compositionAt(c, [1, 0, 0], 90 * DEG, [0, 1, 0], 90 * DEG, 0.5)
    expect(
      angleDegrees(toThree(half.stepwise), new Quaternion().setFromAxisAngle(new Vector3(1, 0, 0), 90 * DEG)),
    ).toBeLessThanOrEqual(threeAngleTolDegrees(axisQuatErr(90 * DEG), axisQuatErr(90 * DEG), 0))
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
