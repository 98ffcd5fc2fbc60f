/**
 * The axis–angle scene's state: its type, defaults, URL codec, presets (as data) and the one table of
 * limits. No three.js, no DOM (tests/axis-angle). Angles are in degrees here and radians in model.ts.
 */
import { angles, type Order } from '../../math'
import { ParamReader, formatParamNumber, formatParamNumbers } from '../../app/params'
import type { Decoded } from '../../app/scene'

/** The one table of limits. */
export const LIMITS = {
  /** Angles a person types or a URL carries stay within two turns either way. */
  angleDegrees: 720,
  /** An axis's components (any length but zero). */
  axisComponent: 1e6,
  /** ← / → move k by this much. */
  kStep: 0.05,
  /** The k slider's step. */
  kSlider: 0.005,
  /** Playback: one pass of k from 0 to 1 in this many seconds. */
  passSeconds: 4,
} as const

const ANGLE_LIMIT_DEGREES = LIMITS.angleDegrees
export const K_STEP = LIMITS.kStep
export const ORDER_CHOICES: readonly Order[] = angles.ORDERS

export interface AxisAngleState {
  /** The start orientation as fixed angles (degrees) about the axes of `order`. */
  fromDegrees: number[]
  /** The end orientation, likewise. */
  toDegrees: number[]
  order: Order
  /** How far along: the single turn by k·θ, the interpolations at k, the composition at k. */
  k: number
  /** Composition: rotation 1 (first) and rotation 2 (second), each an axis (any length, not zero) and an angle in degrees. */
  firstAxis: number[]
  firstAngleDegrees: number
  secondAxis: number[]
  secondAngleDegrees: number
  loop: boolean
}

export function defaults(): AxisAngleState {
  return {
    fromDegrees: [0, 90, 0],
    toDegrees: [90, 45, 90],
    order: 'xyz',
    k: 0.5,
    firstAxis: [1, 0, 0],
    firstAngleDegrees: 90,
    secondAxis: [0, 1, 0],
    secondAngleDegrees: 90,
    loop: true,
  }
}

export interface Preset {
  readonly id: 'slide' | 'aircraft' | 'oblique' | 'opposite' | 'halfTurn'
  readonly fromDegrees: number[]
  readonly toDegrees: number[]
}

export const PRESETS: readonly Preset[] = [
  // The interpolation slide: "the second is the first turned 45° about the x axis".
  { id: 'slide', fromDegrees: [0, 90, 0], toDegrees: [90, 45, 90] },
  // The slides' aircraft: from the initial pose to the angles (10, 45, 90).
  { id: 'aircraft', fromDegrees: [0, 0, 0], toDegrees: [10, 45, 90] },
  // 90° about x to 90° about y: 120° about (−1, 1, 1)/√3.
  { id: 'oblique', fromDegrees: [90, 0, 0], toDegrees: [0, 90, 0] },
  // 170° about x and 170° about −x: opposite axes, so the lecture's axis interpolation swings through 180°.
  { id: 'opposite', fromDegrees: [170, 0, 0], toDegrees: [-170, 0, 0] },
  { id: 'halfTurn', fromDegrees: [0, 0, 0], toDegrees: [90, 0, 180] },
]

export function decode(params: URLSearchParams): Decoded<AxisAngleState> {
  const read = new ParamReader(params)
  const base = defaults()
  const angleRange = { min: -ANGLE_LIMIT_DEGREES, max: ANGLE_LIMIT_DEGREES }
  const axis = (name: string, fallback: number[]): number[] => {
    const value = read.numbers(name, fallback, { min: -LIMITS.axisComponent, max: LIMITS.axisComponent })
    if (Math.hypot(value[0], value[1], value[2]) > 0) return value
    read.invalid.push(name)
    return [...fallback]
  }
  return read.result({
    fromDegrees: read.numbers('from', base.fromDegrees, angleRange),
    toDegrees: read.numbers('to', base.toDegrees, angleRange),
    order: read.choice('order', ORDER_CHOICES, base.order),
    k: read.number('k', base.k, { min: 0, max: 1 }),
    firstAxis: axis('axis1', base.firstAxis),
    firstAngleDegrees: read.number('angle1', base.firstAngleDegrees, angleRange),
    secondAxis: axis('axis2', base.secondAxis),
    secondAngleDegrees: read.number('angle2', base.secondAngleDegrees, angleRange),
    loop: read.boolean('loop', base.loop),
  })
}

export function encode(state: AxisAngleState): URLSearchParams {
  const base = defaults()
  const params = new URLSearchParams()
  params.set('from', formatParamNumbers(state.fromDegrees))
  params.set('to', formatParamNumbers(state.toDegrees))
  params.set('k', formatParamNumber(state.k))
  if (state.order !== base.order) params.set('order', state.order)
  const same = (a: number[], b: number[]): boolean => a.every((v, i) => v === b[i])
  if (!same(state.firstAxis, base.firstAxis)) params.set('axis1', formatParamNumbers(state.firstAxis))
  if (state.firstAngleDegrees !== base.firstAngleDegrees)
    params.set('angle1', formatParamNumber(state.firstAngleDegrees))
  if (!same(state.secondAxis, base.secondAxis)) params.set('axis2', formatParamNumbers(state.secondAxis))
  if (state.secondAngleDegrees !== base.secondAngleDegrees)
    params.set('angle2', formatParamNumber(state.secondAngleDegrees))
  if (state.loop !== base.loop) params.set('loop', state.loop ? '1' : '0')
  return params
}

/** The keys that change the two keyframes (and so the turn and the lecture's interpolation). */
export const KEYFRAME_KEYS = ['fromDegrees', 'toDegrees', 'order'] as const
/** The keys that change the two rotations in a row. */
export const COMPOSITION_KEYS = [
  'firstAxis',
  'firstAngleDegrees',
  'secondAxis',
  'secondAngleDegrees',
] as const
