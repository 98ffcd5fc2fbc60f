/**
 * The pure logic of #/euler (no three.js, no DOM): the two sides' orientations at any point of the step-by-step
 * animation, and the lecture's derivation for any order. The state and its URL codec are in ./state.ts.
 *
 * Lecture, "Kąty Eulera": rotations about the LOCAL axes, which turn with the object. For order x-y-z and angles
 * (α, β, γ): first Rx(α); then R′y(β) about the once-turned y axis, R′y(β) = Rx(α)Ry(β)Rx(−α), so
 * R′y(β)Rx(α) = Rx(α)Ry(β); then R″z(γ) about the twice-turned z axis, giving
 * R″z(γ)R′y(β)Rx(α) = Rx(α)Ry(β)Rz(γ): Euler x-y-z equals fixed angles (global axes) in the reverse order z-y-x,
 * first Rz(γ), then Ry(β), then Rx(α).
 *
 * The animation's progress p runs from 0 to 3: step n (1, 2, 3) turns during p ∈ [n − 1, n].
 */
import { DEG, angles, type Order, type Quat } from '../../math'
import { STEP_COUNT } from './state'

/** The order read backwards: the fixed-angle order that equals the Euler order (x-y-z → z-y-x). */
export function reversedOrder(order: Order): Order {
  return [...order].reverse().join('') as Order
}

function clamp01(x: number): number {
  return Math.min(1, Math.max(0, x))
}

/** How much of step n (1…3) is done at progress p. */
export function stepFraction(progress: number, step: number): number {
  return clamp01(progress - (step - 1))
}

/**
 * The two sides' orientations at progress p ∈ [0, 3], as unit quaternions [s, x, y, z]:
 * - local (Euler, order 1-2-3 with angles (α, β, γ)): R_1(α·f1)·R_2(β·f2)·R_3(γ·f3), each factor about the axis
 *   of the frame turned by the factors before it;
 * - global (fixed angles, the reversed order 3-2-1 with angles (γ, β, α)): first R_3(γ·f1), then R_2(β·f2), then
 *   R_1(α·f3), each about a global axis: R_1(α·f3)·R_2(β·f2)·R_3(γ·f1).
 * Here f_n is the fraction of step n done. At p = 3 both are R_1(α)·R_2(β)·R_3(γ).
 */
export function sideQuaternions(
  anglesDegrees: readonly number[],
  order: Order,
  progress: number,
): { local: Quat; global: Quat } {
  const f1 = stepFraction(progress, 1)
  const f2 = stepFraction(progress, 2)
  const f3 = stepFraction(progress, 3)
  const [a, b, c] = [anglesDegrees[0] * DEG, anglesDegrees[1] * DEG, anglesDegrees[2] * DEG]
  return {
    local: angles.toQuat([a * f1, b * f2, c * f3], order, 'euler'),
    global: angles.toQuat([c * f1, b * f2, a * f3], reversedOrder(order), 'fixed'),
  }
}

export interface StepAxis {
  /** The axis letter (x, y or z). */
  axis: string
  /** Which angle (0 α, 1 β, 2 γ) turns about it. */
  angle: number
}

/** Step n (1…3) of each side: the local side turns about the order's n-th axis, the global side about the (4 − n)-th. */
export function stepAxes(order: Order, step: number): { local: StepAxis; global: StepAxis } {
  return {
    local: { axis: order[step - 1], angle: step - 1 },
    global: { axis: order[STEP_COUNT - step], angle: STEP_COUNT - step },
  }
}

/** The aircraft's roll–pitch–yaw names by body axis (x nose: roll, y wing: pitch, z up: yaw). */
export function rotationName(axis: string): 'roll' | 'pitch' | 'yaw' {
  return axis === 'x' ? 'roll' : axis === 'y' ? 'pitch' : 'yaw'
}

const GREEK = ['\\alpha', '\\beta', '\\gamma'] as const
const PRIMES = ['', "'", "''"] as const

/**
 * The lecture's derivation for any order, one line per step, in TeX. Local side (Euler), e.g. x-y-z:
 * 1: Rx(α); 2: R′y(β)Rx(α) = Rx(α)Ry(β)Rx(−α)Rx(α) = Rx(α)Ry(β); 3: R″z(γ)R′y(β)Rx(α) =
 * Rx(α)Ry(β)Rz(γ)Ry(−β)Rx(−α)Rx(α)Ry(β) = Rx(α)Ry(β)Rz(γ). Global side (fixed z-y-x): 1: Rz(γ); 2: Ry(β)Rz(γ);
 * 3: Rx(α)Ry(β)Rz(γ).
 */
export function derivationTex(order: Order): { local: string[]; global: string[] } {
  const R = (n: number, primes = 0, negative = false): string =>
    `R${PRIMES[primes]}_{${order[n]}}(${negative ? '-' : ''}${GREEK[n]})`
  const plain = (...factors: string[]): string => factors.join('\\,')
  const lines = (...parts: string[]): string =>
    `\\begin{aligned}${parts.map((part, i) => (i === 0 ? `&${part}` : `\\\\ &= ${part}`)).join('')}\\end{aligned}`
  const local = [
    R(0),
    lines(plain(R(1, 1), R(0)), plain(R(0), R(1), R(0, 0, true), R(0)), plain(R(0), R(1))),
    lines(
      plain(R(2, 2), R(1, 1), R(0)),
      plain(R(0), R(1), R(2), R(1, 0, true), R(0, 0, true), R(0), R(1)),
      plain(R(0), R(1), R(2)),
    ),
  ]
  const global = [R(2), plain(R(1), R(2)), plain(R(0), R(1), R(2))]
  return { local, global }
}

/** Local axis names after `applied` steps: x, x′, x″, x‴ (the lecture's primes). */
export function primedAxisNames(applied: number): [string, string, string] {
  const mark = ['', '′', '″', '‴'][Math.min(Math.max(applied, 0), 3)]
  return [`x${mark}`, `y${mark}`, `z${mark}`]
}
