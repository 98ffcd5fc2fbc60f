/**
 * The interpolation scene's pure logic: the four ways to interpolate between two orientations given as fixed
 * angles, and everything derived from them (readouts, trails, speed plots). No three.js, no DOM: unit-tested in node (tests/interpolation).
 *
 * The methods (lecture, "Reprezentacja z ustalonymi osiami", "Kąt i oś obrotu"; Shoemake 1985 for slerp):
 * - `lerp`: the naive interpolation of the three fixed angles, (1 − t)·abc₁ + t·abc₂ (what the lecture warns about);
 * - `slerp`: spherical linear interpolation of the unit quaternions, on the shorter arc unless `shortest` is off;
 * - `axisAngle`: the lecture's interpolation of the two orientations written as axis–angle pairs (A₁, θ₁), (A₂, θ₂):
 *   B = A₁ × A₂, φ = ∠(A₁, A₂), A_k = R_B(kφ) A₁, θ_k = (1 − k)θ₁ + kθ₂;
 * - `nlerp`: normalize((1 − t) q₁ + t q₂): slerp's path at a varying speed.
 *
 * Angles are in degrees in the state (the UI edge) and radians everywhere else; the names say which.
 */
import { DEG, angles, axisAngle, quat, type Order, type Quat, type Vec3 } from '../../math'
import type { Method } from './state'

/** Trails and plots sample t at this many segments: smooth on a projector, and cheap to recompute on every edit. */
export const SAMPLE_SEGMENTS = 120

// ----- the interpolation -----

export interface MethodSample {
  /** The fixed angles shown for this method at t, in degrees: for lerp the interpolated angles themselves, for the
   * others the math core's extraction (angles.fromQuat) on its documented branch. */
  anglesDegrees: Vec3
  /** The unit quaternion [s, x, y, z] of the orientation at t. */
  quaternion: Quat
  fromStartDegrees: number
  toEndDegrees: number
}

interface Trail {
  /** Points on the unit sphere, (SAMPLE_SEGMENTS + 1) × 3, in t order: the direction of the body point at each t. */
  nose: Float64Array
  wing: Float64Array
  /** Arc lengths on the unit sphere, in degrees. */
  noseLengthDegrees: number
  wingLengthDegrees: number
}

export interface MethodCurves {
  /** t of the samples, (SAMPLE_SEGMENTS + 1). */
  t: Float64Array
  fromStartDegrees: Float64Array
  toEndDegrees: Float64Array
  /** The angular speed on each segment, in degrees per unit of t: angle(q(tᵢ), q(tᵢ₊₁)) / Δt, at the segment midpoints. */
  speedT: Float64Array
  speedDegrees: Float64Array
  /** The total rotation travelled (sum of the segment angles), in degrees. */
  travelDegrees: number
  trail: Trail
}

export interface SpeedSummary {
  mean: number
  min: number
  max: number
  /** max |speed − mean| over the segments, in degrees per unit t. */
  maxDeviation: number
}

/**
 * One pair of keyframes, with the quantities every method needs precomputed. Evaluating an orientation at t is
 * allocation-free for lerp, slerp and nlerp (the axis–angle method calls the math core's value-returning
 * axisAngle.interpolate).
 */
export class Interpolation {
  readonly fromRadians: Vec3
  readonly toRadians: Vec3
  readonly qFrom: Quat
  readonly qTo: Quat
  /** ⟨q₁, q₂⟩, the 4D dot product (cos Ω): negative means q₂ and −q₂ lie on opposite sides, and the shorter arc needs the flip. */
  readonly dot: number
  /** The axis–angle pairs of the two orientations (each as one rotation from the initial pose). */
  readonly axisAngleFrom: { axis: Vec3; angle: number }
  readonly axisAngleTo: { axis: Vec3; angle: number }
  private readonly scratchAngles: number[] = [0, 0, 0]

  constructor(
    fromDegrees: readonly number[],
    toDegrees: readonly number[],
    readonly order: Order,
    readonly shortest: boolean,
  ) {
    this.fromRadians = fromDegrees.map((a) => a * DEG)
    this.toRadians = toDegrees.map((a) => a * DEG)
    this.qFrom = angles.toQuat(this.fromRadians, order, 'fixed')
    this.qTo = angles.toQuat(this.toRadians, order, 'fixed')
    this.dot = quat.dot(this.qFrom, this.qTo)
    this.axisAngleFrom = axisAngle.fromQuat(this.qFrom)
    this.axisAngleTo = axisAngle.fromQuat(this.qTo)
  }

  /** Whether slerp replaces q₂ by −q₂ (only when the shorter arc is asked for). */
  get flipped(): boolean {
    return this.shortest && this.dot < 0
  }

  /** The angle between the two orientations, in radians, in [0, π]. */
  get separation(): number {
    return quat.angleBetween(this.qFrom, this.qTo)
  }

  /** The rotation angle slerp travels, in radians: the separation, or 2π minus it without the sign flip when ⟨q₁, q₂⟩ < 0. */
  get slerpTravel(): number {
    const angle = this.separation
    return !this.shortest && this.dot < 0 ? 2 * Math.PI - angle : angle
  }

  /** The method's fixed angles at t (radians) into `out`: lerp's own angles, or the extraction for the others. */
  anglesInto(out: number[], method: Method, t: number, q: Quat): number[] {
    if (method === 'lerp') {
      for (let i = 0; i < 3; i++) out[i] = (1 - t) * this.fromRadians[i] + t * this.toRadians[i]
      return out
    }
    return angles.fromQuatInto(out, q, this.order, 'fixed')
  }

  /** The unit quaternion of the method's orientation at t into `out`. */
  orientationInto(out: Quat, method: Method, t: number): Quat {
    switch (method) {
      case 'lerp': {
        const abc = this.scratchAngles
        for (let i = 0; i < 3; i++) abc[i] = (1 - t) * this.fromRadians[i] + t * this.toRadians[i]
        return angles.toQuatInto(out, abc, this.order, 'fixed')
      }
      case 'slerp':
        return quat.slerpInto(out, this.qFrom, this.qTo, t, this.shortest)
      case 'nlerp': {
        const sign = this.flipped ? -1 : 1
        let n = 0
        for (let i = 0; i < 4; i++) {
          out[i] = (1 - t) * this.qFrom[i] + t * sign * this.qTo[i]
          n += out[i] * out[i]
        }
        // The blend is zero only for q₂ = −q₁ at t = ½ without the flip: the same orientation, so keep q₁.
        if (n < 1e-24) return copyQuat(out, this.qFrom)
        return quat.normalizeInto(out, out)
      }
      case 'axisAngle': {
        const { axis, angle } = axisAngle.interpolate(
          this.axisAngleFrom.axis,
          this.axisAngleFrom.angle,
          this.axisAngleTo.axis,
          this.axisAngleTo.angle,
          t,
        )
        return quat.fromAxisAngleInto(out, axis, angle)
      }
    }
  }

  /** The readouts of one method at t. */
  sample(method: Method, t: number): MethodSample {
    const q = this.orientationInto([0, 0, 0, 0], method, t)
    const abc = this.anglesInto([0, 0, 0], method, t, q)
    return {
      anglesDegrees: abc.map(toDegrees),
      quaternion: q,
      fromStartDegrees: quat.angleBetween(this.qFrom, q) / DEG,
      toEndDegrees: quat.angleBetween(q, this.qTo) / DEG,
    }
  }

  /**
   * The method's curves over t: angle from the start and to the end, the angular speed on each segment, and the
   * trails of two body points (given in the body frame; only their directions matter).
   */
  curves(method: Method, noseBody: readonly number[], wingBody: readonly number[]): MethodCurves {
    const n = SAMPLE_SEGMENTS
    const t = new Float64Array(n + 1)
    const fromStart = new Float64Array(n + 1)
    const toEnd = new Float64Array(n + 1)
    const speedT = new Float64Array(n)
    const speed = new Float64Array(n)
    const nose = new Float64Array(3 * (n + 1))
    const wing = new Float64Array(3 * (n + 1))
    const noseUnit = unit(noseBody)
    const wingUnit = unit(wingBody)
    const q = [0, 0, 0, 0]
    const previous = [0, 0, 0, 0]
    const point = [0, 0, 0]
    let travel = 0
    for (let i = 0; i <= n; i++) {
      const ti = i / n
      t[i] = ti
      this.orientationInto(q, method, ti)
      fromStart[i] = quat.angleBetween(this.qFrom, q) / DEG
      toEnd[i] = quat.angleBetween(q, this.qTo) / DEG
      quat.rotateInto(point, q, noseUnit)
      nose.set(point, 3 * i)
      quat.rotateInto(point, q, wingUnit)
      wing.set(point, 3 * i)
      if (i > 0) {
        const step = quat.angleBetween(previous, q) / DEG
        travel += step
        speedT[i - 1] = (i - 0.5) / n
        speed[i - 1] = step * n
      }
      copyQuat(previous, q)
    }
    return {
      t,
      fromStartDegrees: fromStart,
      toEndDegrees: toEnd,
      speedT,
      speedDegrees: speed,
      travelDegrees: travel,
      trail: { nose, wing, noseLengthDegrees: arcLength(nose), wingLengthDegrees: arcLength(wing) },
    }
  }

  /** Ω of slerp's formula, in radians: the 4D angle between q₁ and the q₂ slerp uses (−q₂ if flipped), half of slerpTravel. */
  get omega(): number {
    const cosOmega = this.flipped ? -this.dot : this.dot
    return Math.acos(Math.max(-1, Math.min(1, cosOmega)))
  }
}

export function summarizeSpeed(speed: ArrayLike<number>): SpeedSummary {
  let sum = 0,
    min = Infinity,
    max = -Infinity
  for (let i = 0; i < speed.length; i++) {
    sum += speed[i]
    min = Math.min(min, speed[i])
    max = Math.max(max, speed[i])
  }
  const mean = sum / speed.length
  return { mean, min, max, maxDeviation: Math.max(max - mean, mean - min) }
}

/** The largest distance (in degrees on the unit sphere) between corresponding points of two trails. */
export function maxTrailSeparation(a: Float64Array, b: Float64Array): number {
  let max = 0
  for (let i = 0; i < a.length; i += 3) max = Math.max(max, angleBetweenPoints(a, i, b, i))
  return max / DEG
}

/** The angle between the points at a[i…i+2] and b[j…j+2], by atan2(|a × b|, a·b): accurate near 0 (acos is not). */
function angleBetweenPoints(a: Float64Array, i: number, b: Float64Array, j: number): number {
  const dot = a[i] * b[j] + a[i + 1] * b[j + 1] + a[i + 2] * b[j + 2]
  const cross = Math.hypot(
    a[i + 1] * b[j + 2] - a[i + 2] * b[j + 1],
    a[i + 2] * b[j] - a[i] * b[j + 2],
    a[i] * b[j + 1] - a[i + 1] * b[j],
  )
  return Math.atan2(cross, dot)
}

function toDegrees(radians: number): number {
  return radians / DEG
}

function copyQuat(out: number[], q: ArrayLike<number>): number[] {
  out[0] = q[0]
  out[1] = q[1]
  out[2] = q[2]
  out[3] = q[3]
  return out
}

function unit(v: readonly number[]): number[] {
  const n = Math.hypot(v[0], v[1], v[2])
  return [v[0] / n, v[1] / n, v[2] / n]
}

function arcLength(points: Float64Array): number {
  let length = 0
  for (let i = 3; i < points.length; i += 3) length += angleBetweenPoints(points, i - 3, points, i)
  return length / DEG
}
