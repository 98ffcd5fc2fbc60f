/**
 * The axis–angle scene's pure logic (lecture, "Kąt i oś obrotu"): Euler's rotation theorem (1776) between two
 * orientations, the axis as longitude and latitude, the lecture's interpolation of axis–angle pairs beside slerp,
 * and the composition of two rotations via quaternions. No three.js, no DOM: unit-tested in node (tests/axis-angle).
 *
 * Frames: z is up, as on the aircraft stages. Latitude is the angle above the xy-plane (+90° is +z); longitude is
 * the angle about +z from +x towards +y. Angles are degrees in the state (state.ts) and radians everywhere else.
 */
import { DEG, angles, axisAngle, quat, vec3, type Order, type Quat, type Vec3 } from '../../math'

/** Trails sample k at this many segments. */
export const SAMPLE_SEGMENTS = 96

/**
 * Longitude and latitude of an axis with z up (radians). The math core's axisAngle.toSpherical measures them with
 * y up; the proper rotation (x, y, z) ↦ (x, z, −y) takes our z-up frame to its y-up frame, so its latitude above the
 * xz-plane is ours above the xy-plane and its longitude (about +y from +x, +90° at −z) is ours about +z (+90° at +y).
 */
export function sphericalZUp(axis: ArrayLike<number>): { longitude: number; latitude: number } {
  return axisAngle.toSpherical([axis[0], axis[2], -axis[1]])
}

export interface AxisAnglePair {
  axis: Vec3
  angle: number
}

/**
 * The rotation angle below which an orientation is the initial pose (θ = 0) for the lecture's interpolation: every
 * axis describes it, so the axis taken is the other orientation's (A₁ := A₂ when θ₁ = 0, A₂ := A₁ when θ₂ = 0).
 * Then B = A₁ × A₂ = 0 and the axis stays put (lecture: "when A₁ ∥ A₂ the axis stays put"), which is also exactly
 * slerp from the initial pose: a turn about A₂ by kθ₂. 1e-9 rad covers the rounding of (360, 0, 0) and the like.
 */
const IDENTITY_ANGLE = 1e-9

/**
 * The lecture's pairs (A₁, θ₁), (A₂, θ₂) of two orientations, with the axis of an identity (θ = 0) taken from the
 * other one; `borrowed` says which axis was taken over ('first': A₁ := A₂, 'second': A₂ := A₁).
 */
function lecturePairs(
  qStart: Quat,
  qEnd: Quat,
): { first: AxisAnglePair; second: AxisAnglePair; borrowed: 'first' | 'second' | null } {
  const first = axisAngle.fromQuat(qStart)
  const second = axisAngle.fromQuat(qEnd)
  const firstIdentity = first.angle <= IDENTITY_ANGLE
  const secondIdentity = second.angle <= IDENTITY_ANGLE
  if (firstIdentity && !secondIdentity)
    return { first: { ...first, axis: [...second.axis] }, second, borrowed: 'first' }
  if (secondIdentity && !firstIdentity)
    return { first, second: { ...second, axis: [...first.axis] }, borrowed: 'second' }
  return { first, second, borrowed: null }
}

/** Euler's theorem between the start and the end: the one rotation R that takes the start to the end, q = q_end·q_start⁻¹. */
export class EulerTurn {
  readonly qFrom: Quat
  readonly qTo: Quat
  /** The rotation from the start to the end (axis unit, angle in [0, π]). */
  readonly turn: AxisAnglePair
  readonly spherical: { longitude: number; latitude: number }
  /** The lecture's interpolation works on the orientations themselves, each as one rotation from the initial pose. */
  readonly first: AxisAnglePair
  readonly second: AxisAnglePair
  /** Which pair took over the other's axis because its own angle is 0 (see {@link lecturePairs}), or null. */
  readonly borrowedAxis: 'first' | 'second' | null
  /** B = A₁ × A₂ and φ = ∠(A₁, A₂) (the slide's arccos, computed as atan2 for accuracy). */
  readonly lectureB: Vec3
  readonly lecturePhi: number

  constructor(
    fromDegrees: readonly number[],
    toDegrees: readonly number[],
    readonly order: Order,
  ) {
    this.qFrom = angles.toQuat(
      fromDegrees.map((a) => a * DEG),
      order,
      'fixed',
    )
    this.qTo = angles.toQuat(
      toDegrees.map((a) => a * DEG),
      order,
      'fixed',
    )
    this.turn = axisAngle.fromQuat(quat.multiply(this.qTo, quat.inverse(this.qFrom)))
    this.spherical = sphericalZUp(this.turn.axis)
    const pairs = lecturePairs(this.qFrom, this.qTo)
    this.first = pairs.first
    this.second = pairs.second
    this.borrowedAxis = pairs.borrowed
    this.lectureB = vec3.cross(this.first.axis, this.second.axis)
    this.lecturePhi = Math.atan2(vec3.length(this.lectureB), vec3.dot(this.first.axis, this.second.axis))
  }

  /** The orientation after turning the start by k·θ about the axis: R_axis(kθ)·start. At k = 1 it is the end. */
  turnedAt(k: number): Quat {
    return quat.compose(this.qFrom, quat.fromAxisAngle(this.turn.axis, k * this.turn.angle))
  }

  /** The lecture's interpolation at k: A_k = R_B(kφ)A₁, θ_k = (1 − k)θ₁ + kθ₂, as an axis–angle pair and a quaternion. */
  lectureAt(k: number): AxisAnglePair & { quaternion: Quat } {
    const { axis, angle } = axisAngle.interpolate(
      this.first.axis,
      this.first.angle,
      this.second.axis,
      this.second.angle,
      k,
    )
    return { axis, angle, quaternion: quat.fromAxisAngle(axis, angle) }
  }

  slerpAt(k: number): Quat {
    return quat.slerp(this.qFrom, this.qTo, k)
  }

  /** Nose-direction trails (unit sphere, (SAMPLE_SEGMENTS + 1) × 3) of the single turn, the lecture's method, slerp. */
  trails(noseBody: readonly number[]): { turn: Float64Array; lecture: Float64Array; slerp: Float64Array } {
    const n = SAMPLE_SEGMENTS
    const nose = vec3.normalize(noseBody)
    const result = {
      turn: new Float64Array(3 * (n + 1)),
      lecture: new Float64Array(3 * (n + 1)),
      slerp: new Float64Array(3 * (n + 1)),
    }
    for (let i = 0; i <= n; i++) {
      const k = i / n
      result.turn.set(quat.rotate(this.turnedAt(k), nose), 3 * i)
      result.lecture.set(quat.rotate(this.lectureAt(k).quaternion, nose), 3 * i)
      result.slerp.set(quat.rotate(this.slerpAt(k), nose), 3 * i)
    }
    return result
  }

  /** The largest angle between the lecture's interpolation and slerp over k (radians), sampled. */
  maxLectureDeviation(): number {
    let max = 0
    for (let i = 0; i <= SAMPLE_SEGMENTS; i++) {
      const k = i / SAMPLE_SEGMENTS
      max = Math.max(max, quat.angleBetween(this.lectureAt(k).quaternion, this.slerpAt(k)))
    }
    return max
  }
}

/** Two rotations in a row (first q₁, then q₂) and their single equivalent, q₂q₁ (lecture, "Kwaterniony"). */
export interface Composition {
  q1: Quat
  q2: Quat
  /** q₂q₁: q₁ first. */
  product: Quat
  equivalent: AxisAnglePair
  /** q₁q₂ (the other order), a different rotation in general: the product does not commute. */
  otherOrder: AxisAnglePair
  /** The tempting shortcut of adding the rotation vectors θ₁A₁ + θ₂A₂, and how far it lands from the truth. */
  naive: AxisAnglePair
  naiveErrorRadians: number
}

export function compose(
  firstAxis: readonly number[],
  firstAngle: number,
  secondAxis: readonly number[],
  secondAngle: number,
): Composition {
  const q1 = quat.fromAxisAngle(firstAxis, firstAngle)
  const q2 = quat.fromAxisAngle(secondAxis, secondAngle)
  const product = quat.compose(q1, q2)
  const a1 = vec3.normalize(firstAxis)
  const a2 = vec3.normalize(secondAxis)
  const sum = vec3.add(vec3.scale(a1, firstAngle), vec3.scale(a2, secondAngle))
  const sumLength = vec3.length(sum)
  const naive: AxisAnglePair =
    sumLength === 0
      ? { axis: [1, 0, 0], angle: 0 }
      : { axis: vec3.scale(sum, 1 / sumLength), angle: sumLength }
  const naiveQuat = quat.fromAxisAngle(naive.axis, naive.angle)
  return {
    q1,
    q2,
    product,
    equivalent: axisAngle.fromQuat(product),
    otherOrder: axisAngle.fromQuat(quat.multiply(q1, q2)),
    naive,
    naiveErrorRadians: quat.angleBetween(naiveQuat, product),
  }
}

/** The composition at k for the animation: k ∈ [0, ½] turns by rotation 1, k ∈ [½, 1] then by rotation 2. */
export function compositionAt(
  c: Composition,
  firstAxis: readonly number[],
  firstAngle: number,
  secondAxis: readonly number[],
  secondAngle: number,
  k: number,
): { stepwise: Quat; single: Quat } {
  const first = quat.fromAxisAngle(firstAxis, Math.min(1, 2 * k) * firstAngle)
  const second = quat.fromAxisAngle(secondAxis, Math.max(0, 2 * k - 1) * secondAngle)
  return {
    stepwise: quat.compose(first, second),
    single: quat.fromAxisAngle(c.equivalent.axis, k * c.equivalent.angle),
  }
}
