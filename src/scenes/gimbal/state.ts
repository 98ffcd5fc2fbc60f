/**
 * #/gimbal's state: the angles (degrees), the order and the kind; its URL codec, its limits and the presets.
 */
import { ParamReader, formatParamNumbers } from '../../app/params'
import type { Decoded } from '../../app/scene'
import { angles, type AngleKind, type Order } from '../../math'

export interface GimbalState {
  /** The angles (a, b, c) about the order's axes, as written, in degrees. */
  angles: [number, number, number]
  order: Order
  kind: AngleKind
}

export const ORDERS: readonly Order[] = angles.ORDERS
export const KINDS: readonly AngleKind[] = ['fixed', 'euler']

/** The one table of limits. Typed and URL angles: any name of an orientation within two turns; sliders: one turn. */
export const LIMITS = {
  angle: { min: -360, max: 360 },
  slider: { min: -180, max: 180 },
} as const

export function defaults(): GimbalState {
  return { angles: [10, 45, 90], order: 'xyz', kind: 'fixed' }
}

export function decode(params: URLSearchParams): Decoded<GimbalState> {
  const read = new ParamReader(params)
  const fallback = defaults()
  const values = read.numbers('angles', fallback.angles, LIMITS.angle)
  return read.result({
    angles: [values[0], values[1], values[2]],
    order: read.choice('order', ORDERS, fallback.order),
    kind: read.choice('kind', KINDS, fallback.kind),
  })
}

/** Always writes all three parameters: a copied link names its convention explicitly. */
export function encode(state: GimbalState): URLSearchParams {
  const params = new URLSearchParams()
  params.set('angles', formatParamNumbers(state.angles))
  params.set('order', state.order)
  params.set('kind', state.kind)
  return params
}

export interface Preset {
  /** The strings key of the preset's label. */
  readonly label: 'presetInitial' | 'presetSlide' | 'presetLock' | 'presetInterpStart' | 'presetInterpEnd'
  readonly state: GimbalState
}

/** The slides' examples, all in the slides' convention: fixed angles x-y-z. */
export const PRESETS: readonly Preset[] = [
  { label: 'presetInitial', state: { angles: [0, 0, 0], order: 'xyz', kind: 'fixed' } },
  { label: 'presetSlide', state: { angles: [10, 45, 90], order: 'xyz', kind: 'fixed' } },
  { label: 'presetLock', state: { angles: [30, 90, 60], order: 'xyz', kind: 'fixed' } },
  { label: 'presetInterpStart', state: { angles: [0, 90, 0], order: 'xyz', kind: 'fixed' } },
  { label: 'presetInterpEnd', state: { angles: [90, 45, 90], order: 'xyz', kind: 'fixed' } },
]
