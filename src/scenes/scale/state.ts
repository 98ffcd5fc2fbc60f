/**
 * The scale scene's state and its URL codec (no DOM, no three.js: tested in node).
 * `distance` and `localOrigin` rebuild the vertex buffers; `drift` only moves the camera.
 */
import { ParamReader, formatParamNumber } from '../../app/params'
import type { Decoded } from '../../app/scene'
import { MAX_DISTANCE, MIN_DISTANCE } from './model'

export interface ScaleState {
  /** The airport's distance from the world origin, metres. */
  distance: number
  /** The remedy: a local data set with its own origin. */
  localOrigin: boolean
  /** A slow camera drift, so the jitter shows (never autoplays under prefers-reduced-motion). */
  drift: boolean
}

/** The limits of the distance field, the slider and the URL (one table, so all agree). */
export const LIMITS = {
  distance: { min: MIN_DISTANCE, max: MAX_DISTANCE },
} as const

export function defaults(): ScaleState {
  return { distance: 1e6, localOrigin: false, drift: true }
}

export function decode(params: URLSearchParams): Decoded<ScaleState> {
  const d = defaults()
  const read = new ParamReader(params)
  return read.result<ScaleState>({
    distance: read.number('d', d.distance, LIMITS.distance),
    localOrigin: read.boolean('local', d.localOrigin),
    drift: read.boolean('drift', d.drift),
  })
}

export function encode(state: ScaleState): URLSearchParams {
  const d = defaults()
  const params = new URLSearchParams()
  if (state.distance !== d.distance) params.set('d', formatParamNumber(state.distance))
  if (state.localOrigin !== d.localOrigin) params.set('local', state.localOrigin ? '1' : '0')
  if (state.drift !== d.drift) params.set('drift', state.drift ? '1' : '0')
  return params
}

export type PresetKey = 'presetNear' | 'preset1000' | 'preset10000' | 'presetRemedy'

export const PRESETS: readonly { label: PresetKey; state: Omit<ScaleState, 'drift'> }[] = [
  { label: 'presetNear', state: { distance: 1, localOrigin: false } },
  { label: 'preset1000', state: { distance: 1e6, localOrigin: false } },
  { label: 'preset10000', state: { distance: 1e7, localOrigin: false } },
  { label: 'presetRemedy', state: { distance: 1e7, localOrigin: true } },
]
