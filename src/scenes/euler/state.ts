/**
 * The state of #/euler and its URL codec (pure: no three.js, no DOM).
 *
 * `angles` are the Euler angles (α, β, γ) in degrees, as written; `step` is how many of the three rotations
 * are applied (the animation in between is not state: it is the index's `progress`).
 */
import { ParamReader, formatParamNumbers } from '../../app/params'
import type { Decoded } from '../../app/scene'
import { angles, type Order } from '../../math'

export interface EulerState {
  /** The angles (α, β, γ) about the order's axes, as written, in degrees. */
  angles: [number, number, number]
  order: Order
  /** How many of the three rotations are applied (0…3). */
  step: number
}

export const ORDERS: readonly Order[] = angles.ORDERS

/** The one table of limits: what a field, the slider, the URL and the animation accept. */
export const LIMITS = {
  /** A typed angle (and one in the URL), in degrees. */
  angleDegrees: 360,
  /** The sliders' range, in degrees (a typed value may go beyond it, up to angleDegrees). */
  sliderDegrees: 180,
  /** The number of rotations, hence the largest step. */
  steps: 3,
  /** One step's animation: long enough to follow the turning axes from the back of a hall. */
  stepSeconds: 1.6,
} as const

export const STEP_COUNT = LIMITS.steps
export const STEP_SECONDS = LIMITS.stepSeconds

export function defaults(): EulerState {
  return { angles: [10, 45, 90], order: 'xyz', step: 3 }
}

/**
 * The presets (the toolbar's menu and keys 1–9), as data: a label key of strings.ts and the whole state.
 * - the slide's aircraft at (10, 45, 90), Euler x-y-z;
 * - gimbal lock: Euler x-y-z with β = 90°, where Rx(α)·Ry(90°)·Rz(γ) = Rx(α + γ)·Ry(90°), so only α + γ counts;
 * - the order matters: the slide's three turns (10° about x, 45° about y, 90° about z) taken in the order z-y-x
 *   end in another orientation than preset 1.
 */
export const PRESETS: readonly { label: 'presetSlide' | 'presetLock' | 'presetOrder'; state: EulerState }[] =
  [
    { label: 'presetSlide', state: { angles: [10, 45, 90], order: 'xyz', step: 3 } },
    { label: 'presetLock', state: { angles: [30, 90, 60], order: 'xyz', step: 3 } },
    { label: 'presetOrder', state: { angles: [90, 45, 10], order: 'zyx', step: 3 } },
  ]

export function decode(params: URLSearchParams): Decoded<EulerState> {
  const read = new ParamReader(params)
  const fallback = defaults()
  const values = read.numbers('angles', fallback.angles, {
    min: -LIMITS.angleDegrees,
    max: LIMITS.angleDegrees,
  })
  return read.result({
    angles: [values[0], values[1], values[2]],
    order: read.choice('order', ORDERS, fallback.order),
    step: read.number('step', fallback.step, { min: 0, max: STEP_COUNT, integer: true }),
  })
}

export function encode(state: EulerState): URLSearchParams {
  const params = new URLSearchParams()
  params.set('angles', formatParamNumbers(state.angles))
  params.set('order', state.order)
  params.set('step', String(state.step))
  return params
}
