/**
 * The pure logic of #/gimbal (no three.js, no DOM; the state, its codec and presets are in ./state.ts): the numbers
 * the scene shows (matrix, quaternion, closeness to gimbal lock), the formula for an order and kind, the lock
 * demonstration's timeline, and the arcball (trackball) used to drag the aircraft.
 *
 * Angles are in degrees here (the UI edge) and converted to radians for the math core.
 * Lecture, "Reprezentacja z ustalonymi osiami": R = Rz(γ)·Ry(β)·Rx(α) for fixed x-y-z; "blokada przegubu".
 */
import { formatNumber, type Lang } from '../../ui/i18n'
import { DEG, angles, mat3, quat, type AngleKind, type Mat3, type Order, type Quat } from '../../math'
import type { GimbalState } from './state'

export type { GimbalState } from './state'

/**
 * The lock warning shows when the middle angle is within this many degrees of a lock value. At 5° the outer and
 * middle rings are visibly almost coplanar, and dragging the aircraft there makes the outer angles swing by tens of
 * degrees for a few degrees of motion; at 10° and more the gimbal still behaves like three free axes.
 */
export const LOCK_WARNING_DEGREES = 5
/** The rings start to glow this far from the lock, growing to full glow at the lock. */
const LOCK_GLOW_DEGREES = 20
/** A change of an angle by more than this within one drag move is a jump to another name (reported to the user). */
export const ANGLE_JUMP_DEGREES = 25

function toRadians(anglesDegrees: readonly number[]): [number, number, number] {
  return [anglesDegrees[0] * DEG, anglesDegrees[1] * DEG, anglesDegrees[2] * DEG]
}

/**
 * A matrix entry or quaternion component (|value| ≤ 1) for display with a fixed number of decimals, so the columns
 * line up: rounding noise (4.3·10⁻¹⁷) shows as 0, never as "−0", with a true minus and the language's decimal mark.
 */
export function displayNumber(value: number, lang: Lang, digits: number): string {
  if (!Number.isFinite(value)) return formatNumber(value, lang, digits)
  let text = value.toFixed(digits)
  if (Number(text) === 0) text = (0).toFixed(digits)
  text = text.replace(/^-/, '−')
  return lang === 'pl' ? text.replace('.', ',') : text
}

/** q with s ≥ 0: q and −q are the same orientation; one sign makes the readout stable. */
export function canonicalQuat(q: ArrayLike<number>): Quat {
  const sign =
    q[0] < 0 || (q[0] === 0 && (q[1] < 0 || (q[1] === 0 && (q[2] < 0 || (q[2] === 0 && q[3] < 0))))) ? -1 : 1
  return [sign * q[0] + 0, sign * q[1] + 0, sign * q[2] + 0, sign * q[3] + 0] // + 0: no −0
}

export interface LockInfo {
  /** Degrees from the middle angle to the nearest lock value. */
  distanceDegrees: number
  /** The nearest lock value of the middle angle, in degrees (±90 Tait–Bryan, 0 or 180 proper, + whole turns). */
  nearestDegrees: number
  /** Within {@link LOCK_WARNING_DEGREES}: the warning shows. */
  warning: boolean
  /** Exactly at the lock (the math core's tolerance). */
  locked: boolean
  /** 0…1 for the rings' glow. */
  glow: number
}

export interface Derived {
  radians: [number, number, number]
  matrix: Mat3
  quaternion: Quat
  lock: LockInfo
}

export function lockInfo(anglesDegrees: readonly number[], order: Order, kind: AngleKind): LockInfo {
  const lock = angles.gimbalLock(toRadians(anglesDegrees), order, kind)
  const distanceDegrees = lock.distance / DEG
  return {
    distanceDegrees,
    nearestDegrees: lock.nearest / DEG,
    warning: distanceDegrees < LOCK_WARNING_DEGREES,
    locked: lock.locked,
    glow: Math.max(0, 1 - distanceDegrees / LOCK_GLOW_DEGREES),
  }
}

export function derive(state: GimbalState): Derived {
  const radians = toRadians(state.angles)
  return {
    radians,
    matrix: angles.toMat3(radians, state.order, state.kind),
    quaternion: canonicalQuat(angles.toQuat(radians, state.order, state.kind)),
    lock: lockInfo(state.angles, state.order, state.kind),
  }
}

/** The three axis letters in the order the matrices are multiplied, left to right, with their angle's index. */
export function formulaFactors(order: Order, kind: AngleKind): { axis: string; angle: number }[] {
  const factors = [0, 1, 2].map((n) => ({ axis: order[n], angle: n }))
  return kind === 'fixed' ? factors.reverse() : factors
}

const GREEK = ['\\alpha', '\\beta', '\\gamma'] as const

/** TeX of the product, e.g. R = R_z(\gamma)\,R_y(\beta)\,R_x(\alpha) for fixed x-y-z, with the values on a second line. */
export function formulaTex(state: GimbalState, lang: Lang): string {
  const factors = formulaFactors(state.order, state.kind)
  const symbolic = factors.map((f) => `R_{${f.axis}}(${GREEK[f.angle]})`).join('\\,')
  const numeric = factors
    .map((f) => `R_{${f.axis}}(${texNumber(state.angles[f.angle], lang)}^\\circ)`)
    .join('\\,')
  return `\\begin{aligned} R &= ${symbolic} \\\\ &= ${numeric} \\end{aligned}`
}

function texNumber(value: number, lang: Lang): string {
  const text = formatNumber(value, lang, Number.isInteger(value) ? 0 : 1).replace('−', '-')
  // The digit groups' narrow space as TeX writes it, after the decimal comma became {,}.
  return (lang === 'pl' ? text.replace(',', '{,}') : text).replace(/\u202f/g, '\\,')
}

/** The world axes of the outer ring (e_I) and the inner ring (R_I(A)·R_J(B)·e_K), as in src/render/gimbal-rings.ts. */
function ringAxes(order: Order, kind: AngleKind): [number, number, number] {
  const letters = [...order].map((letter) => 'xyz'.indexOf(letter))
  // Fixed angles: the outer ring turns about the last written axis (see src/render/gimbal-rings.ts).
  return (kind === 'fixed' ? [letters[2], letters[1], letters[0]] : letters) as [number, number, number]
}

/**
 * At the lock the outer and inner ring axes are parallel (cos = +1) or antiparallel (−1). Turning the first angle
 * by t and the third by −(cos)·t then leaves the orientation unchanged: returns that factor, −sign(u·w), where
 * u·w = e_I · R_J(B)·e_K. Away from the lock the value is still ±1 (the sign of u·w), but the orientation changes.
 */
export function lockCompensation(anglesDegrees: readonly number[], order: Order, kind: AngleKind): 1 | -1 {
  const [I, J, K] = ringAxes(order, kind)
  const rotation = mat3.rotationAboutAxisIndexInto(new Array<number>(9), J, anglesDegrees[1] * DEG)
  const eK = [0, 0, 0]
  eK[K] = 1
  const turned = mat3.apply(rotation, eK)
  return turned[I] >= 0 ? -1 : 1
}

/** The lock demonstration, one phase after the other. */
export type DemoPhase = 'toLock' | 'first' | 'third' | 'both' | 'done'

const DEMO_SECONDS = { toLock: 1.2, first: 2.4, third: 2.4, both: 3.2 } as const
/** How far the demonstration turns the outer angles: enough to see, little enough to keep the aircraft in view. */
const DEMO_SWING_DEGREES = 50

/**
 * The angles of the lock demonstration at `time` seconds after it started from `start`:
 * toLock — the middle angle goes to the nearest lock value (skipped when already there);
 * first — the first angle swings out and back; third — the third angle does the same, and the aircraft turns about
 * the same axis as before; both — the first and third angles turn together, one compensating the other, and the
 * aircraft stays still while the rings turn (one orientation, many names).
 */
/** How long the lock demonstration runs from `start` (demoAngles is 'done' from then on): a clip of it lasts this long. */
export function demoSeconds(start: readonly number[], order: Order, kind: AngleKind): number {
  return (
    toLockSeconds(lockInfo(start, order, kind)) + DEMO_SECONDS.first + DEMO_SECONDS.third + DEMO_SECONDS.both
  )
}

/** The demonstration's turn into the lock, where the start is not already in it. */
const toLockSeconds = (lock: LockInfo): number => (lock.distanceDegrees > 1e-9 ? DEMO_SECONDS.toLock : 0)

export function demoAngles(
  start: readonly number[],
  order: Order,
  kind: AngleKind,
  time: number,
): { angles: [number, number, number]; phase: DemoPhase } {
  const lock = lockInfo(start, order, kind)
  const toLock = toLockSeconds(lock)
  const locked: [number, number, number] = [start[0], lock.nearestDegrees, start[2]]
  const swing = (phaseTime: number, duration: number): number =>
    DEMO_SWING_DEGREES * Math.sin(Math.PI * Math.min(Math.max(phaseTime / duration, 0), 1))
  let t = time
  if (t < toLock) {
    const eased = 0.5 - 0.5 * Math.cos((Math.PI * t) / toLock)
    return {
      angles: [start[0], start[1] + (lock.nearestDegrees - start[1]) * eased, start[2]],
      phase: 'toLock',
    }
  }
  t -= toLock
  if (t < DEMO_SECONDS.first) {
    return { angles: [locked[0] + swing(t, DEMO_SECONDS.first), locked[1], locked[2]], phase: 'first' }
  }
  t -= DEMO_SECONDS.first
  if (t < DEMO_SECONDS.third) {
    return { angles: [locked[0], locked[1], locked[2] + swing(t, DEMO_SECONDS.third)], phase: 'third' }
  }
  t -= DEMO_SECONDS.third
  if (t < DEMO_SECONDS.both) {
    const k = lockCompensation(locked, order, kind)
    const s = swing(t, DEMO_SECONDS.both)
    return { angles: [locked[0] + s, locked[1], locked[2] + k * s], phase: 'both' }
  }
  return { angles: locked, phase: 'done' }
}

/**
 * The arcball (K. Shoemake, "ARCBALL: a user interface for specifying three-dimensional orientation using a mouse",
 * Graphics Interface 1992): a pointer position (x, y) in [−1, 1]² (y up, the unit circle is the ball's outline)
 * maps to a point on the unit sphere facing the viewer; outside the outline, to the nearest point of the outline.
 */
export function arcballPoint(x: number, y: number): [number, number, number] {
  const r2 = x * x + y * y
  if (r2 <= 1) return [x, y, Math.sqrt(1 - r2)]
  const r = Math.sqrt(r2)
  return [x / r, y / r, 0]
}

/** The rotation [s, x, y, z] that takes the unit vector `from` to the unit vector `to` the short way. */
export function rotationBetween(from: readonly number[], to: readonly number[]): Quat {
  const axis = [
    from[1] * to[2] - from[2] * to[1],
    from[2] * to[0] - from[0] * to[2],
    from[0] * to[1] - from[1] * to[0],
  ]
  const sine = Math.hypot(axis[0], axis[1], axis[2])
  const cosine = from[0] * to[0] + from[1] * to[1] + from[2] * to[2]
  if (sine < 1e-12) {
    if (cosine > 0) return [1, 0, 0, 0] // no drag
    // Opposite points (on the front half of the ball only on its outline, z = 0): half a turn in the view's plane,
    // about the view axis; for any other pair, about some axis perpendicular to `from`.
    const perpendicular =
      Math.abs(from[2]) < 1e-9
        ? [0, 0, 1]
        : Math.abs(from[0]) < 0.9
          ? [0, from[2], -from[1]]
          : [from[2], 0, -from[0]]
    return quat.fromAxisAngle(perpendicular, Math.PI)
  }
  return quat.fromAxisAngle(axis, Math.atan2(sine, cosine))
}

/** An angle in degrees wrapped into (−180°, 180°]. */
export function wrapDegrees(degrees: number): number {
  let wrapped = degrees - 360 * Math.floor((degrees + 180) / 360)
  // Rounding in the division can leave the result a hair outside the interval.
  if (wrapped <= -180) wrapped += 360
  if (wrapped > 180) wrapped -= 360
  return wrapped + 0
}

/**
 * Another name of the same orientation: (α + 180°, 180° − β, γ + 180°) for the Tait–Bryan orders and
 * (α + 180°, −β, γ + 180°) for the proper orders, for both kinds, wrapped into (−180°, 180°]. (Proper orders:
 * R_i(π)·R_j(−β)·R_i(π) = R_j(β), since a half turn about i reverses j; Tait–Bryan: likewise with R_j(π − β).)
 */
export function otherName(anglesDegrees: readonly number[], order: Order): [number, number, number] {
  const middle = angles.isProper(order) ? -anglesDegrees[1] : 180 - anglesDegrees[1]
  return [wrapDegrees(anglesDegrees[0] + 180), wrapDegrees(middle), wrapDegrees(anglesDegrees[2] + 180)]
}

/** The largest change of an angle between two names, in degrees, with whole turns removed. */
export function largestAngleChange(before: readonly number[], after: readonly number[]): number {
  let largest = 0
  for (let n = 0; n < 3; n++) {
    const difference = Math.abs(((((after[n] - before[n]) % 360) + 540) % 360) - 180)
    largest = Math.max(largest, difference)
  }
  return largest
}

/** Angles of a quaternion on the math core's branch, in degrees, rounded to 1e-9° so the URL stays short. */
export function anglesFromQuat(
  q: ArrayLike<number>,
  order: Order,
  kind: AngleKind,
): [number, number, number] {
  const abc = angles.fromQuat(q, order, kind)
  const round = (radians: number): number => Math.round((radians / DEG) * 1e9) / 1e9
  return [round(abc[0]), round(abc[1]), round(abc[2])]
}
