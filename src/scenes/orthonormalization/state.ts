/**
 * The orthonormalization scene's state and its URL codec (no DOM, no three.js: tested in node).
 *
 * Simulation settings (what M is, how it is repaired) and view settings (which arrows are drawn) are one object, but
 * only the first group triggers a recompute in the scene.
 */
import { ParamReader, formatParamNumber, formatParamNumbers } from '../../app/params'
import type { Decoded } from '../../app/scene'
import { precision } from '../../math'
import {
  rotationFromDegrees,
  type By,
  type Composition,
  type Method,
  type RecipeSettings,
  type ScaleMode,
  type Source,
} from './model'

/** The recipe's settings (model.ts) and the view's: which vectors are drawn. */
export interface OrthonormalizationState extends RecipeSettings {
  showRows: boolean
  showColumns: boolean
  showInput: boolean
}

const SOURCES: readonly Source[] = ['grid', 'moon', 'scaled']
const BYS: readonly By[] = ['rows', 'columns']
const METHODS: readonly Method[] = ['lecture', 'slide-literal', 'gram-schmidt']
const LENGTH_MODES: readonly ScaleMode[] = ['unit', 'first', 'mean']
const COMPOSITIONS: readonly Composition[] = ['RS', 'SR']

/**
 * The one table of limits, for the fields and the URL alike: beyond them nothing new is learnt, and N frames stay
 * well under 100 ms.
 */
export const LIMITS = {
  entry: { min: -1000, max: 1000 },
  frames: { min: 0, max: 100_000 },
  bits: { min: precision.MIN_BITS, max: precision.MAX_BITS },
  angle: { min: -360, max: 360 },
  scale: { min: 1e-3, max: 100 },
  noise: { min: 0, max: 0.5 },
  seed: { min: 0, max: 2 ** 31 - 1 },
  /** Steps of the recipe: 0 (M itself) … 3 (repaired). */
  step: { min: 0, max: 3 },
} as const

/** The slides' aircraft pose (10°, 45°, 90°) as the default rotation: generic entries, no zeros. */
const DEFAULT_ANGLES_DEG = [10, 45, 90]

/**
 * Rounded to 12 decimals (cos 90° = 6e-17 becomes 0, as a person would type it), then as the URL rounds, so a
 * default A survives encode → decode unchanged. Still a rotation to ~1e-12.
 */
function urlRounded(values: number[]): number[] {
  return values.map((v) => Number(formatParamNumber(Number(v.toFixed(12)) + 0)))
}

export function defaults(): OrthonormalizationState {
  return {
    source: 'grid',
    matrix: urlRounded(rotationFromDegrees(DEFAULT_ANGLES_DEG)),
    frames: 10_000,
    bits: precision.FLOAT32_BITS,
    anglesDeg: [...DEFAULT_ANGLES_DEG],
    scale: [2, 1, 0.5],
    composition: 'RS',
    noise: 0.1,
    seed: 1,
    by: 'rows',
    method: 'lecture',
    lengthMode: 'unit',
    step: 3,
    showRows: true,
    showColumns: true,
    showInput: true,
  }
}

export function decode(params: URLSearchParams): Decoded<OrthonormalizationState> {
  const d = defaults()
  const read = new ParamReader(params)
  return read.result<OrthonormalizationState>({
    source: read.choice('source', SOURCES, d.source),
    matrix: read.numbers('m', d.matrix, LIMITS.entry),
    frames: read.number('frames', d.frames, { ...LIMITS.frames, integer: true }),
    bits: read.number('bits', d.bits, { ...LIMITS.bits, integer: true }),
    anglesDeg: read.numbers('angles', d.anglesDeg, LIMITS.angle),
    scale: read.numbers('scale', d.scale, LIMITS.scale),
    composition: read.choice('order', COMPOSITIONS, d.composition),
    noise: read.number('noise', d.noise, LIMITS.noise),
    // 'seed' itself belongs to the shell (src/app/route.ts SHELL_PARAMS, the exercises' seed).
    seed: read.number('noiseseed', d.seed, { ...LIMITS.seed, integer: true }),
    by: read.choice('by', BYS, d.by),
    method: read.choice('method', METHODS, d.method),
    lengthMode: read.choice('length', LENGTH_MODES, d.lengthMode),
    step: read.number('step', d.step, { ...LIMITS.step, integer: true }),
    showRows: read.boolean('rows', d.showRows),
    showColumns: read.boolean('columns', d.showColumns),
    showInput: read.boolean('input', d.showInput),
  })
}

export function encode(state: OrthonormalizationState): URLSearchParams {
  const d = defaults()
  const params = new URLSearchParams()
  const put = (name: string, value: string, fallback: string): void => {
    if (value !== fallback) params.set(name, value)
  }
  put('source', state.source, d.source)
  put('m', formatParamNumbers(state.matrix), formatParamNumbers(d.matrix))
  put('frames', String(state.frames), String(d.frames))
  put('bits', String(state.bits), String(d.bits))
  put('angles', formatParamNumbers(state.anglesDeg), formatParamNumbers(d.anglesDeg))
  put('scale', formatParamNumbers(state.scale), formatParamNumbers(d.scale))
  put('order', state.composition, d.composition)
  put('noise', formatParamNumber(state.noise), formatParamNumber(d.noise))
  put('noiseseed', String(state.seed), String(d.seed))
  put('by', state.by, d.by)
  put('method', state.method, d.method)
  put('length', state.lengthMode, d.lengthMode)
  put('step', String(state.step), String(d.step))
  put('rows', state.showRows ? '1' : '0', d.showRows ? '1' : '0')
  put('columns', state.showColumns ? '1' : '0', d.showColumns ? '1' : '0')
  put('input', state.showInput ? '1' : '0', d.showInput ? '1' : '0')
  return params
}

export type PresetKey =
  | 'presetNoisy'
  | 'presetErratum'
  | 'presetSteps'
  | 'presetRowsColumns'
  | 'presetMoon32'
  | 'presetMoon8'
  | 'presetRS'
  | 'presetSR'
  | 'presetUniform'

/** The presets (keys 1–9): the slides' claims, each as a state. */
export const PRESETS: readonly { label: PresetKey; state: Partial<OrthonormalizationState> }[] = [
  { label: 'presetNoisy', state: {} },
  { label: 'presetErratum', state: { method: 'slide-literal' } },
  { label: 'presetSteps', state: { step: 0 } },
  { label: 'presetRowsColumns', state: { noise: 0.3, seed: 4 } },
  {
    label: 'presetMoon32',
    state: { source: 'moon', frames: 10_000, bits: precision.FLOAT32_BITS, noise: 0 },
  },
  { label: 'presetMoon8', state: { source: 'moon', frames: 1000, bits: 8, noise: 0 } },
  {
    label: 'presetRS',
    state: { source: 'scaled', composition: 'RS', noise: 0, by: 'columns', method: 'gram-schmidt' },
  },
  {
    label: 'presetSR',
    state: { source: 'scaled', composition: 'SR', noise: 0, by: 'rows', method: 'gram-schmidt' },
  },
  {
    label: 'presetUniform',
    state: {
      matrix: urlRounded(rotationFromDegrees(DEFAULT_ANGLES_DEG).map((x) => 2 * x)),
      noise: 0.05,
      lengthMode: 'mean',
    },
  },
]

export function presetState(index: number): OrthonormalizationState {
  return { ...defaults(), ...PRESETS[index].state }
}
