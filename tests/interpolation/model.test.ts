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
  nearGimbalLock,
  randomPair,
  summarizeSpeed,
} from '../../src/scenes/interpolation/model'
import { PRESETS, decode, defaults, encode, shownMethods } from '../../src/scenes/interpolation/state'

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
    expect(s.anglesDegrees[0]).toBeCloseTo(45, 12)
    expect(s.anglesDegrees[1]).toBeCloseTo(67.5, 12)
    expect(s.anglesDegrees[2]).toBeCloseTo(45, 12)
    expect(s.fromStartDegrees).toBeCloseTo(22.5, 10)
    expect(s.toEndDegrees).toBeCloseTo(32.96, 2)
    // The same distances by three.js.
    const naive = threeFixedXyz([45, 67.5, 45])
    expect(angleBetweenThree(threeFixedXyz([0, 90, 0]), naive)).toBeCloseTo(22.5, 6)
    expect(angleBetweenThree(naive, threeFixedXyz([90, 45, 90]))).toBeCloseTo(32.96, 2)
  })

  it('slerp at t = ½ is (90, 67.5, 90), 22.5° from each end; along the path the angles are (90, 90 − 45t, 90)', () => {
    const s = model.sample('slerp', 0.5)
    expect(s.fromStartDegrees).toBeCloseTo(22.5, 10)
    expect(s.toEndDegrees).toBeCloseTo(22.5, 10)
    for (const t of [0.1, 0.25, 0.5, 0.75, 0.9]) {
      const a = model.sample('slerp', t).anglesDegrees
      expect(a[0]).toBeCloseTo(90, 9)
      expect(a[1]).toBeCloseTo(90 - 45 * t, 9)
      expect(a[2]).toBeCloseTo(90, 9)
    }
  })

  it('the end is the start turned 45° about the global x axis, and slerp follows that turn (closed form)', () => {
    const start = threeFixedXyz([0, 90, 0])
    for (const t of [0.2, 0.5, 0.8]) {
      const expected = new Quaternion().setFromAxisAngle(new Vector3(1, 0, 0), 45 * t * DEG).multiply(start)
      const q = model.sample('slerp', t).quaternion
      const got = new Quaternion(q[1], q[2], q[3], q[0])
      expect(angleBetweenThree(got, expected)).toBeLessThan(1e-6)
    }
  })

  it("the slide's (90, 22.5, 90) is 67.5° from the start: the model's distances along that pair", () => {
    // (90, 22.5, 90) is (0, 90, 0) turned 67.5° about the global x axis, so slerp covers 67.5° at constant speed
    const pair = new Interpolation([0, 90, 0], [90, 22.5, 90], 'xyz', true)
    for (const t of [0.5, 1]) {
      expect(pair.sample('slerp', t).fromStartDegrees).toBeCloseTo(67.5 * t, 9)
      expect(pair.sample('slerp', t).toEndDegrees).toBeCloseTo(67.5 * (1 - t), 9)
    }
  })

  it('slerp has a constant angular speed equal to the 45° separation; lerp does not', () => {
    const slerp = summarizeSpeed(model.curves('slerp', NOSE, WING).speedDegrees)
    expect(slerp.mean).toBeCloseTo(45, 9)
    expect(slerp.maxDeviation).toBeLessThan(1e-9)
    const lerp = summarizeSpeed(model.curves('lerp', NOSE, WING).speedDegrees)
    expect(lerp.maxDeviation).toBeGreaterThan(5)
    const nlerp = summarizeSpeed(model.curves('nlerp', NOSE, WING).speedDegrees)
    expect(nlerp.maxDeviation).toBeGreaterThan(1e-3) // nlerp: the same path at a varying speed
  })

  it("the nose and wing of slerp move on a 45° great arc (both are ⟂ the x axis); the angles' trail is longer", () => {
    const slerp = model.curves('slerp', NOSE, WING)
    expect(slerp.trail.noseLengthDegrees).toBeCloseTo(45, 6)
    expect(slerp.trail.wingLengthDegrees).toBeCloseTo(45, 6)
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
    expect(maxTrailSeparation(a, b)).toBeCloseTo(179, 9)
    expect(maxTrailSeparation(a.subarray(0, 12), b.subarray(0, 12))).toBeCloseTo(35, 9)
    expect(maxTrailSeparation(b.subarray(0, 3), a.subarray(0, 3))).toBe(0)
  })

  it('every method starts at the start and ends at the end', () => {
    for (const method of ['lerp', 'slerp', 'axisAngle', 'nlerp'] as const) {
      const c = model.curves(method, NOSE, WING)
      expect(c.fromStartDegrees[0]).toBeLessThan(1e-6)
      expect(c.toEndDegrees[SAMPLE_SEGMENTS]).toBeLessThan(1e-6)
    }
  })
})

describe('renaming the start (90, 90, 90)', () => {
  it('is the same orientation as (0, 90, 0), and interpolating from it follows the true arc', () => {
    expect(angleBetweenThree(threeFixedXyz([0, 90, 0]), threeFixedXyz([90, 90, 90]))).toBeLessThan(1e-6)
    const renamed = new Interpolation([90, 90, 90], [90, 45, 90], 'xyz', true)
    for (const t of [0.25, 0.5, 0.75]) {
      const lerp = renamed.sample('lerp', t)
      expect(lerp.fromStartDegrees).toBeCloseTo(45 * t, 9)
      expect(lerp.toEndDegrees).toBeCloseTo(45 * (1 - t), 9)
    }
  })
})

describe('the shorter arc: (170, 0, 0) → (−170, 0, 0)', () => {
  it('is a 20° turn; q₁·q₂ = cos 170° < 0, so slerp flips q₂ and turns 20°, or 340° without the flip', () => {
    const m = new Interpolation([170, 0, 0], [-170, 0, 0], 'xyz', true)
    expect(m.separation / DEG).toBeCloseTo(20, 9)
    expect(m.dot).toBeCloseTo(Math.cos(170 * DEG), 12)
    expect(m.flipped).toBe(true)
    expect(summarizeSpeed(m.curves('slerp', NOSE, WING).speedDegrees).mean).toBeCloseTo(20, 9)
    // The angles go the long way round: 340° of rotation, through 0.
    expect(m.curves('lerp', NOSE, WING).travelDegrees).toBeCloseTo(340, 6)
    const long = new Interpolation([170, 0, 0], [-170, 0, 0], 'xyz', false)
    expect(long.flipped).toBe(false)
    expect(long.slerpTravel / DEG).toBeCloseTo(340, 9)
    expect(long.curves('slerp', NOSE, WING).travelDegrees).toBeCloseTo(340, 6)
    // Halfway the long slerp passes through the initial pose (α = 0), 170° from either end.
    expect(long.sample('slerp', 0.5).fromStartDegrees).toBeCloseTo(170, 6)
  })
})

describe('the near-lock preset', () => {
  it('is 20° apart while the angles sweep 180° each, and lerp travels far more than 20°', () => {
    const preset = PRESETS.find((p) => p.id === 'nearLock')!
    const m = new Interpolation(preset.fromDegrees, preset.toDegrees, 'xyz', true)
    expect(m.separation / DEG).toBeCloseTo(20, 6)
    expect(m.curves('lerp', NOSE, WING).travelDegrees).toBeGreaterThan(300)
  })
})

describe("the lecture's axis–angle interpolation", () => {
  it('interpolates the axis–angle pairs of the two orientations: θ_k = (1 − k)θ₁ + kθ₂', () => {
    const m = new Interpolation([0, 90, 0], [90, 45, 90], 'xyz', true)
    // Start: 90° about y (an independent reading of Ry(90°)).
    expect(m.axisAngleFrom.angle / DEG).toBeCloseTo(90, 9)
    expect(m.axisAngleFrom.axis[1]).toBeCloseTo(1, 9)
    const mid = m.sample('axisAngle', 0.5).quaternion
    const angle = (2 * Math.acos(Math.min(1, Math.abs(mid[0])))) / DEG
    expect(angle).toBeCloseTo((m.axisAngleFrom.angle + m.axisAngleTo.angle) / 2 / DEG, 6)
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
