/**
 * The interpolation scene's logic against the lecture's numbers, closed forms and three.js as an independent oracle.
 */
import { describe, expect, it } from 'vitest'
import { Euler, Quaternion, Vector3 } from 'three'
import { DEG } from '../../src/math'
import {
  Interpolation,
  SAMPLE_SEGMENTS,
  maxTrailSeparation,
  summarizeSpeed,
} from '../../src/scenes/interpolation/model'
import { randomPair } from '../../src/scenes/interpolation/random-pair'
import { nearGimbalLock } from '../../src/scenes/interpolation/panel-model'
import { PRESETS, decode, defaults, encode, shownMethods } from '../../src/scenes/interpolation/state'
import {
  ORIENTATION_ERR,
  U,
  angleBetweenTolDegrees,
  angleFromQuatErr,
  anglePerturbationDistance,
  axisFromQuatErr,
  degreesErr,
  fixedAnglesReadoutErr,
  gamma,
  lockMissDistance,
  oneMoreTurnErr,
  reformedTurnErr,
  slerpErr,
  threeAngleTolDegrees,
} from '../bounds'

/** |actual − expected| ≤ bound. */
function within(actual: number, expected: number, bound: number): void {
  expect(Math.abs(actual - expected)).toBeLessThanOrEqual(bound)
}
/**
 * lerp's angles (1 − t)·a + t·b in radians, each a = fl(d·DEG) (2u relative) and two products and a sum (2u
 * relative more, of terms ≤ the larger angle): the orientation moves by ≤ anglePerturbationDistance of their sum, on
 * top of toQuat's ORIENTATION_ERR.
 */
function lerpErr(maxAngles: number[]): number {
  return ORIENTATION_ERR + anglePerturbationDistance(4 * U * maxAngles.reduce((x, y) => x + Math.abs(y), 0))
}

const NOSE = [1, 0, 0]
const WING = [0, -1, 0]

/** three.js: fixed x-y-z angles (α, β, γ) are R = Rz(γ)Ry(β)Rx(α), i.e. three.js's intrinsic order 'ZYX'. */
function threeFixedXyz(abcDegrees: number[]): Quaternion {
  return new Quaternion().setFromEuler(
    new Euler(abcDegrees[0] * DEG, abcDegrees[1] * DEG, abcDegrees[2] * DEG, 'ZYX'),
  )
}
/** The rotation angle between two three.js quaternions, in degrees: 2·atan2(|v|, |s|) of a⁻¹b (three's angleTo uses
 * acos and loses ~1e-6° near 0, so it is not used here). */
function angleBetweenThree(a: Quaternion, b: Quaternion): number {
  const d = a.clone().invert().multiply(b)
  return (2 * Math.atan2(Math.hypot(d.x, d.y, d.z), Math.abs(d.w))) / DEG
}

describe('the slide example (0, 90, 0) → (90, 45, 90), fixed x-y-z', () => {
  const model = new Interpolation([0, 90, 0], [90, 45, 90], 'xyz', true)

  it('lerp at t = ½ is (45, 67.5, 45): 22.5° from the start, 32.96° from the end (DIGEST §4)', () => {
    const s = model.sample('lerp', 0.5)
    // (½·a + ½·b)/DEG with a, b = fl(d·DEG): 2u relative per term, u for the sum, 2u for /DEG.
    within(s.anglesDegrees[0], 45, 4 * U * 45)
    within(s.anglesDegrees[1], 67.5, 5 * U * 67.5)
    within(s.anglesDegrees[2], 45, 4 * U * 45)
    const lerpAtHalf = lerpErr([90 * DEG, 90 * DEG, 90 * DEG])
    within(s.fromStartDegrees, 22.5, angleBetweenTolDegrees(ORIENTATION_ERR, lerpAtHalf, 22.5))
    // The digest gives 32.96° (two decimals): within half a unit of the last.
    within(s.toEndDegrees, 32.96, 0.005)
    // The same distances by three.js.
    const naive = threeFixedXyz([45, 67.5, 45])
    within(
      angleBetweenThree(threeFixedXyz([0, 90, 0]), naive),
      22.5,
      threeAngleTolDegrees(ORIENTATION_ERR, ORIENTATION_ERR, 22.5),
    )
    within(angleBetweenThree(naive, threeFixedXyz([90, 45, 90])), 32.96, 0.005)
  })

  it('slerp at t = ½ is (90, 67.5, 90), 22.5° from each end; along the path the angles are (90, 90 − 45t, 90)', () => {
    const s = model.sample('slerp', 0.5)
    // 45° apart: the 4D angle θ is 22.5°.
    const mid = slerpErr(ORIENTATION_ERR, ORIENTATION_ERR, 22.5 * DEG, 0.5)
    within(s.fromStartDegrees, 22.5, angleBetweenTolDegrees(ORIENTATION_ERR, mid, 22.5))
    within(s.toEndDegrees, 22.5, angleBetweenTolDegrees(mid, ORIENTATION_ERR, 22.5))
    for (const t of [0.1, 0.25, 0.5, 0.75, 0.9]) {
      const sample = model.sample('slerp', t)
      const a = sample.anglesDegrees
      // Read off slerp's quaternion (within slerpErr), near the lock for small t (tests/bounds.ts
      // fixedAnglesReadoutErr); 90 − 45t rounds once (u·90).
      const beta = 90 - 45 * t
      const [dA, dB, dC] = fixedAnglesReadoutErr(
        slerpErr(ORIENTATION_ERR, ORIENTATION_ERR, 22.5 * DEG, t),
        sample.quaternion,
        beta * DEG,
      )
      within(a[0], 90, degreesErr(dA, 90))
      within(a[1], beta, degreesErr(dB, beta) + U * 90)
      within(a[2], 90, degreesErr(dC, 90))
    }
  })

  it('the end is the start turned 45° about the global x axis, and slerp follows that turn (closed form)', () => {
    const start = threeFixedXyz([0, 90, 0])
    for (const t of [0.2, 0.5, 0.8]) {
      const expected = new Quaternion().setFromAxisAngle(new Vector3(1, 0, 0), 45 * t * DEG).multiply(start)
      const q = model.sample('slerp', t).quaternion
      const got = new Quaternion(q[1], q[2], q[3], q[0])
      expect(angleBetweenThree(got, expected)).toBeLessThanOrEqual(
        threeAngleTolDegrees(
          slerpErr(ORIENTATION_ERR, ORIENTATION_ERR, 22.5 * DEG, t),
          oneMoreTurnErr(ORIENTATION_ERR, 45 * t * DEG),
          0,
        ),
      )
    }
  })

  it("the slide's (90, 22.5, 90) is 67.5° from the start: the model's distances along that pair", () => {
    // (90, 22.5, 90) is (0, 90, 0) turned 67.5° about the global x axis, so slerp covers 67.5° at constant speed
    const pair = new Interpolation([0, 90, 0], [90, 22.5, 90], 'xyz', true)
    for (const t of [0.5, 1]) {
      const q = slerpErr(ORIENTATION_ERR, ORIENTATION_ERR, (67.5 / 2) * DEG, t)
      within(
        pair.sample('slerp', t).fromStartDegrees,
        67.5 * t,
        angleBetweenTolDegrees(ORIENTATION_ERR, q, 67.5 * t),
      )
      within(
        pair.sample('slerp', t).toEndDegrees,
        67.5 * (1 - t),
        angleBetweenTolDegrees(q, ORIENTATION_ERR, 67.5 * (1 - t)),
      )
    }
  })

  it('slerp has a constant angular speed equal to the 45° separation; lerp does not', () => {
    const slerp = summarizeSpeed(model.curves('slerp', NOSE, WING).speedDegrees)
    // Each speed is n times an angleBetween of two slerp samples 45°/n apart (θ = 22.5°); the mean is their sum.
    const n = SAMPLE_SEGMENTS
    const step = slerpErr(ORIENTATION_ERR, ORIENTATION_ERR, 22.5 * DEG, 1)
    const speedErr = n * angleBetweenTolDegrees(step, step, 45 / n) + gamma(n) * 45
    within(slerp.mean, 45, speedErr)
    expect(slerp.maxDeviation).toBeLessThanOrEqual(2 * speedErr)
    const lerp = summarizeSpeed(model.curves('lerp', NOSE, WING).speedDegrees)
    expect(lerp.maxDeviation).toBeGreaterThan(5)
    const nlerp = summarizeSpeed(model.curves('nlerp', NOSE, WING).speedDegrees)
    // nlerp: the same path at a varying speed. Its exact angular speed is 2 sin Ω/((1 − t)² + 2t(1 − t)cos Ω + t²)
    // (Ω = 22.5°): 2 sin Ω = 43.85°/unit t at the ends against the mean 45°; the first segment's average is within
    // 0.1% of the end value (n = 120), so the deviation is more than half that deficit.
    expect(nlerp.maxDeviation).toBeGreaterThan((45 - (2 * Math.sin(22.5 * DEG)) / DEG) / 2)
  })

  it("the nose and wing of slerp move on a 45° great arc (both are ⟂ the x axis); the angles' trail is longer", () => {
    const slerp = model.curves('slerp', NOSE, WING)
    // Each trail point is quat.rotate of a unit vector by a slerp sample (within S): it moves by ≤ 2S, and quat.rotate
    // itself is within 8ε = 16u of the exact rotation (issue 15 §1.3, tests/math). Each of the n arcs
    // atan2(|a × b|, a·b) then moves by ≤ 2(|Δa| + |Δb|) + 2γ₃ (+ 1 ulp); the sum of n rounds γₙ. In degrees.
    const n = SAMPLE_SEGMENTS
    const point = 2 * slerpErr(ORIENTATION_ERR, ORIENTATION_ERR, 22.5 * DEG, 1) + 16 * U
    const arcErr = degreesErr(n * (4 * point + 2 * gamma(3)) + 2 * U * 45 * DEG, 45) + gamma(n) * 45
    within(slerp.trail.noseLengthDegrees, 45, arcErr)
    within(slerp.trail.wingLengthDegrees, 45, arcErr)
    const lerp = model.curves('lerp', NOSE, WING)
    expect(lerp.trail.noseLengthDegrees).toBeGreaterThan(46)
    expect(maxTrailSeparation(lerp.trail.nose, slerp.trail.nose)).toBeGreaterThan(5)
  })

  it('maxTrailSeparation is the largest angle between matching points (closed form, any lengths)', () => {
    // a: points on the equator at φᵢ; b: the same turned by δᵢ about z and scaled by 2 (only directions count)
    const phi = [0, 40, 100, 200, 300],
      delta = [0, 10, 35, 20, 179]
    const a = new Float64Array(phi.flatMap((p) => [Math.cos(p * DEG), Math.sin(p * DEG), 0]))
    const b = new Float64Array(
      phi.flatMap((p, i) => [2 * Math.cos((p + delta[i]) * DEG), 2 * Math.sin((p + delta[i]) * DEG), 0]),
    )
    // Each point's direction is within 2u·|φ| (the angle fl(φ°·DEG)) + 2u (cos, sin) of exact (×2 is exact); the
    // atan2(|a × b|, a·b) readout adds 2γ₃ and 1 ulp, /DEG 2u: in degrees.
    const tol = (pa: number, pb: number, degrees: number): number =>
      (2 * U * (pa + pb) * DEG + 4 * U + 2 * gamma(3)) / DEG + 4 * U * degrees
    within(maxTrailSeparation(a, b), 179, tol(300, 479, 179))
    within(maxTrailSeparation(a.subarray(0, 12), b.subarray(0, 12)), 35, tol(100, 135, 35))
    expect(maxTrailSeparation(b.subarray(0, 3), a.subarray(0, 3))).toBe(0)
  })

  it('every method starts at the start and ends at the end', () => {
    // Against the end quaternions themselves: lerp's angles at t = 0, 1 are the ends' exactly; slerp at 0 is â, at
    // 1 within slerpErr(0, 0, θ, 1) of b̂; nlerp normalizes (3u); the axis–angle pairs are read off the ends and re-formed
    // (reformedTurnErr(0, ·) ≤ its value at π).
    const endErr = Math.max(slerpErr(0, 0, 22.5 * DEG, 1), reformedTurnErr(0, Math.PI), 3 * U)
    for (const method of ['lerp', 'slerp', 'axisAngle', 'nlerp'] as const) {
      const c = model.curves(method, NOSE, WING)
      expect(c.fromStartDegrees[0]).toBeLessThanOrEqual(angleBetweenTolDegrees(0, endErr, 0))
      expect(c.toEndDegrees[SAMPLE_SEGMENTS]).toBeLessThanOrEqual(angleBetweenTolDegrees(endErr, 0, 0))
    }
  })
})

describe('renaming the start (90, 90, 90)', () => {
  it('is the same orientation as (0, 90, 0), and interpolating from it follows the true arc', () => {
    // Exactly the same at β = 90°; fl(90·DEG) misses the lock (lockMissDistance of the 90° moved).
    expect(angleBetweenThree(threeFixedXyz([0, 90, 0]), threeFixedXyz([90, 90, 90]))).toBeLessThanOrEqual(
      threeAngleTolDegrees(ORIENTATION_ERR + lockMissDistance(90 * DEG), ORIENTATION_ERR, 0),
    )
    const renamed = new Interpolation([90, 90, 90], [90, 45, 90], 'xyz', true)
    for (const t of [0.25, 0.5, 0.75]) {
      const lerp = renamed.sample('lerp', t)
      const q = lerpErr([90 * DEG, 90 * DEG, 90 * DEG])
      within(lerp.fromStartDegrees, 45 * t, angleBetweenTolDegrees(ORIENTATION_ERR, q, 45 * t))
      within(lerp.toEndDegrees, 45 * (1 - t), angleBetweenTolDegrees(q, ORIENTATION_ERR, 45 * (1 - t)))
    }
  })
})

describe('the shorter arc: (170, 0, 0) → (−170, 0, 0)', () => {
  it('is a 20° turn; q₁·q₂ = cos 170° < 0, so slerp flips q₂ and turns 20°, or 340° without the flip', () => {
    const m = new Interpolation([170, 0, 0], [-170, 0, 0], 'xyz', true)
    const n = SAMPLE_SEGMENTS
    within(m.separation / DEG, 20, angleBetweenTolDegrees(ORIENTATION_ERR, ORIENTATION_ERR, 20))
    // q₁·q₂: each within ORIENTATION_ERR, the 4-term sum γ₄; cos(fl(170·DEG)) moves by sin 170°·2u·2.97 ≈ u, plus 1 ulp.
    within(m.dot, Math.cos(170 * DEG), 2 * ORIENTATION_ERR + gamma(4) + 2 * U)
    expect(m.flipped).toBe(true)
    // The mean speed is the sum of the n steps, each an angleBetween of two slerp samples 20°/n apart (θ = 10°).
    const shortStep = slerpErr(ORIENTATION_ERR, ORIENTATION_ERR, 10 * DEG, 1)
    within(
      summarizeSpeed(m.curves('slerp', NOSE, WING).speedDegrees).mean,
      20,
      n * angleBetweenTolDegrees(shortStep, shortStep, 20 / n) + gamma(n) * 20,
    )
    // The angles go the long way round: 340° of rotation, through 0 (lerp's angles, each step 340°/n about x).
    const lerpStep = lerpErr([170 * DEG, 0, 0])
    within(
      m.curves('lerp', NOSE, WING).travelDegrees,
      340,
      n * angleBetweenTolDegrees(lerpStep, lerpStep, 340 / n) + gamma(n) * 340,
    )
    const long = new Interpolation([170, 0, 0], [-170, 0, 0], 'xyz', false)
    expect(long.flipped).toBe(false)
    // 2π − separation: the separation's error, and 2π's rounding (u·2π), /DEG.
    within(
      long.slerpTravel / DEG,
      340,
      angleBetweenTolDegrees(ORIENTATION_ERR, ORIENTATION_ERR, 20) + degreesErr(4 * U * Math.PI, 340),
    )
    // Without the flip the 4D angle is θ = 170°, so slerp's c/|c| is ill-conditioned by 1/sin 170°.
    const longStep = slerpErr(ORIENTATION_ERR, ORIENTATION_ERR, 170 * DEG, 1)
    within(
      long.curves('slerp', NOSE, WING).travelDegrees,
      340,
      n * angleBetweenTolDegrees(longStep, longStep, 340 / n) + gamma(n) * 340,
    )
    // Halfway the long slerp passes through the initial pose (α = 0), 170° from either end.
    within(
      long.sample('slerp', 0.5).fromStartDegrees,
      170,
      angleBetweenTolDegrees(
        ORIENTATION_ERR,
        slerpErr(ORIENTATION_ERR, ORIENTATION_ERR, 170 * DEG, 0.5),
        170,
      ),
    )
  })
})

describe('the near-lock preset', () => {
  it('is 20° apart while the angles sweep 180° each, and lerp travels far more than 20°', () => {
    const preset = PRESETS.find((p) => p.id === 'nearLock')!
    const m = new Interpolation(preset.fromDegrees, preset.toDegrees, 'xyz', true)
    within(m.separation / DEG, 20, angleBetweenTolDegrees(ORIENTATION_ERR, ORIENTATION_ERR, 20))
    expect(m.curves('lerp', NOSE, WING).travelDegrees).toBeGreaterThan(300)
  })
})

describe("the lecture's axis–angle interpolation", () => {
  it('interpolates the axis–angle pairs of the two orientations: θ_k = (1 − k)θ₁ + kθ₂', () => {
    const m = new Interpolation([0, 90, 0], [90, 45, 90], 'xyz', true)
    // Start: 90° about y (an independent reading of Ry(90°)).
    within(m.axisAngleFrom.angle / DEG, 90, degreesErr(angleFromQuatErr(ORIENTATION_ERR, 90 * DEG), 90))
    within(m.axisAngleFrom.axis[1], 1, axisFromQuatErr(ORIENTATION_ERR, 90 * DEG))
    const mid = m.sample('axisAngle', 0.5).quaternion
    const angle = (2 * Math.acos(Math.min(1, Math.abs(mid[0])))) / DEG
    // θ_½ = ½θ₁ + ½θ₂ is (θ₁ + θ₂)/2 bit for bit; mid[0] = cos(θ_½/2) within 1 ulp (2u·|cos|), which acos turns into
    // 2u·cot(θ_½/2), plus acos's ulp; doubled, in degrees.
    const half = (m.axisAngleFrom.angle + m.axisAngleTo.angle) / 4
    within(
      angle,
      (2 * half) / DEG,
      degreesErr(2 * (2 * U * (Math.cos(half) / Math.sin(half)) + 2 * U * half), (2 * half) / DEG),
    )
  })
})

describe('gimbal lock detection', () => {
  it('sees the slide start (0, 90, 0) as locked and the end (90, 45, 90) as not', () => {
    expect(nearGimbalLock([0, 90, 0], 'xyz')).toBe(true)
    expect(nearGimbalLock([90, 45, 90], 'xyz')).toBe(false)
    expect(nearGimbalLock([0, 0, 0], 'zyz')).toBe(true)
  })
})

describe('the URL codec', () => {
  it('opens the slide example exactly from the brief’s URL', () => {
    const { state, invalid } = decode(new URLSearchParams('from=0,90,0&to=90,45,90&t=0.5'))
    expect(invalid).toEqual([])
    expect(state).toEqual({ ...defaults(), fromDegrees: [0, 90, 0], toDegrees: [90, 45, 90], t: 0.5 })
  })

  it('round-trips a non-default state', () => {
    const state = {
      ...defaults(),
      fromDegrees: [12.5, -30, 170],
      toDegrees: [-170, 10, 0],
      t: 0.35,
      order: 'zyz' as const,
      showAxisAngle: true,
      showNlerp: true,
      shortest: false,
      layout: 'overlay' as const,
      trails: false,
      speed: 4,
      loop: false,
    }
    const { state: back, invalid } = decode(encode(state))
    expect(invalid).toEqual([])
    expect(back).toEqual(state)
  })

  it('rejects broken parameters by name and keeps the defaults for them', () => {
    const { state, invalid } = decode(
      new URLSearchParams('from=0,90&to=a,b,c&t=2&order=abc&show=foo&layout=x&speed=0'),
    )
    expect(invalid.sort()).toEqual(['from', 'layout', 'order', 'show', 'speed', 't', 'to'])
    expect(state).toEqual(defaults())
  })

  it('lists the shown methods in a fixed order', () => {
    expect(shownMethods({ showAxisAngle: false, showNlerp: true })).toEqual(['lerp', 'slerp', 'nlerp'])
  })
})

describe('the random preset', () => {
  it('is reproducible per seed, in whole degrees within the documented ranges', () => {
    expect(randomPair(7)).toEqual(randomPair(7))
    expect(randomPair(7)).not.toEqual(randomPair(8))
    for (let seed = 1; seed < 50; seed++) {
      const { fromDegrees, toDegrees } = randomPair(seed)
      for (const abc of [fromDegrees, toDegrees]) {
        expect(abc.every(Number.isInteger)).toBe(true)
        expect(Math.abs(abc[1])).toBeLessThanOrEqual(90)
        expect(abc[0]).toBeGreaterThanOrEqual(-180)
        expect(abc[0]).toBeLessThan(180)
      }
    }
  })
})
