/**
 * The moon scene's state, its URL codec and its presets. Pure: no three.js, no DOM.
 *
 * Simulation settings (precision, bits, step, repair, repairBy) restart the simulation; view settings (speed,
 * magnify) only change how it is shown. `frame` is where the simulation is; mounting runs it there (in slices).
 * e.g. `#/moon?precision=bits&bits=8&step=5&repair=0`.
 */
import { ParamReader, formatParamNumber } from '../../app/params'
import type { Decoded } from '../../app/scene'
import { precision as precisionCore } from '../../math'
import type { PrecisionKind, RepairBy, SimulationSettings } from './settings'

export interface MoonState {
  precision: PrecisionKind
  /** Mantissa bits when precision = 'bits'. */
  bits: number
  /** Degrees per frame. */
  step: number
  /** Repair every N frames; 0 = never. */
  repair: number
  by: RepairBy
  /** Frames computed per displayed frame while playing. */
  speed: number
  /** Errors drawn this many times larger (1 = true to scale); labelled on the views. */
  magnify: number
  frame: number
}

const PRECISIONS: readonly PrecisionKind[] = ['float64', 'float32', 'bits']
const REPAIR_BY: readonly RepairBy[] = ['rows', 'columns']
export const MAGNIFICATIONS = [1, 10, 100, 1000, 10_000, 100_000] as const

/** Limits of the fields and the URL (one table, so both agree). */
export const LIMITS = {
  bits: { min: precisionCore.MIN_BITS, max: precisionCore.MAX_BITS, integer: true },
  /** A step below 0.001° would need 360 000 frames an orbit; above 180° it is the same as a negative one. */
  step: { min: 0.001, max: 180 },
  repair: { min: 0, max: 100_000, integer: true },
  speed: { min: 1, max: 100_000, integer: true },
  /** 10⁹ frames is where a long jump stops being a lecture demonstration. */
  frame: { min: 0, max: 1e9, integer: true },
  jump: { min: 1, max: 1e8, integer: true },
  /** The URL's bound; the picture offers MAGNIFICATIONS only. */
  magnify: { min: 1, max: 100_000, integer: true },
  /** The sliders beside the bits and step fields cover the useful part of the fields' range. */
  bitsSlider: { step: 1, min: 4, max: 30 },
  stepSlider: { step: 0.5, min: 0.5, max: 30 },
} as const

export function defaults(): MoonState {
  return { precision: 'float64', bits: 8, step: 5, repair: 0, by: 'rows', speed: 1, magnify: 1, frame: 0 }
}

export function decode(params: URLSearchParams): Decoded<MoonState> {
  const read = new ParamReader(params)
  const d = defaults()
  const magnify = read.number('magnify', d.magnify, LIMITS.magnify)
  const state: MoonState = {
    precision: read.choice('precision', PRECISIONS, d.precision),
    bits: read.number('bits', d.bits, LIMITS.bits),
    step: read.number('step', d.step, LIMITS.step),
    repair: read.number('repair', d.repair, LIMITS.repair),
    by: read.choice('by', REPAIR_BY, d.by),
    speed: read.number('speed', d.speed, LIMITS.speed),
    magnify: (MAGNIFICATIONS as readonly number[]).includes(magnify) ? magnify : d.magnify,
    frame: read.number('frame', d.frame, LIMITS.frame),
  }
  const result = read.result(state)
  if (magnify !== state.magnify && !result.invalid.includes('magnify')) result.invalid.push('magnify')
  return result
}

export function encode(state: MoonState): URLSearchParams {
  const d = defaults()
  const params = new URLSearchParams()
  params.set('precision', state.precision)
  if (state.precision === 'bits') params.set('bits', String(state.bits))
  params.set('step', formatParamNumber(state.step))
  params.set('repair', String(state.repair))
  if (state.by !== d.by) params.set('by', state.by)
  if (state.speed !== d.speed) params.set('speed', String(state.speed))
  if (state.magnify !== d.magnify) params.set('magnify', String(state.magnify))
  if (state.frame !== d.frame) params.set('frame', String(state.frame))
  return params
}

export function simulationSettings(state: MoonState): SimulationSettings {
  return {
    precision: state.precision,
    bits: state.bits,
    stepDegrees: state.step,
    repairEvery: state.repair,
    repairBy: state.by,
  }
}

/** True when the two states need different simulations (not just a different view of one). */
export function sameSimulation(a: MoonState, b: MoonState): boolean {
  return (
    a.precision === b.precision &&
    (a.precision !== 'bits' || a.bits === b.bits) &&
    a.step === b.step &&
    a.repair === b.repair &&
    (a.repair === 0 || a.by === b.by)
  )
}

export type PresetId = 'slide' | 'float32' | 'collapse' | 'repair'
export type PresetLabel = 'presetSlide' | 'presetFloat32' | 'presetCollapse' | 'presetRepair'

/**
 * The presets, as data: what they change from the defaults, their label (a key of strings.ts), and whether they
 * start playing (never with reduced motion).
 */
export const PRESETS: readonly {
  id: PresetId
  label: PresetLabel
  state: Partial<MoonState>
  play: boolean
}[] = [
  { id: 'slide', label: 'presetSlide', state: {}, play: true },
  // 10 000 orbits = 720 000 frames at 5°; the drift is ~1e-4 r, so it is drawn 1000 times larger (labelled).
  {
    id: 'float32',
    label: 'presetFloat32',
    state: { precision: 'float32', frame: 720_000, magnify: 1000, speed: 100 },
    play: false,
  },
  { id: 'collapse', label: 'presetCollapse', state: { precision: 'bits', bits: 8 }, play: true },
  { id: 'repair', label: 'presetRepair', state: { precision: 'bits', bits: 8, repair: 10 }, play: true },
]
export const PRESET_IDS: readonly PresetId[] = PRESETS.map((p) => p.id)

/** A preset's whole state (the defaults with its changes), and whether it plays. */
export function preset(id: PresetId): { state: MoonState; play: boolean } {
  const entry = PRESETS.find((p) => p.id === id)!
  return { state: { ...defaults(), ...entry.state }, play: entry.play }
}

/** The settings that need a new simulation (sameSimulation says whether they really changed it). */
export const SIMULATION_KEYS = ['precision', 'bits', 'step', 'repair', 'by'] as const
/** The settings the panel's fields show. */
export const FIELD_KEYS = [...SIMULATION_KEYS, 'speed', 'magnify'] as const
