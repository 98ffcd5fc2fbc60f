/**
 * The interpolation scene's state: its type, defaults, URL codec, presets (as data) and the one table
 * of limits. No three.js, no DOM (tests/interpolation).
 *
 * Angles are in degrees in the state (the UI edge) and radians everywhere else; the names say which.
 */
import { angles, type Order } from '../../math'
import { ParamReader, formatParamNumber, formatParamNumbers } from '../../app/params'
import type { Decoded } from '../../app/scene'

export type Method = 'lerp' | 'slerp' | 'axisAngle' | 'nlerp'
/** Always shown first: the two methods the lecture compares. */
export const METHODS: readonly Method[] = ['lerp', 'slerp', 'axisAngle', 'nlerp']

type Layout = 'side' | 'overlay'

export interface InterpolationState {
  /** Start orientation as fixed angles in degrees, about the axes of `order`, in the order written. */
  fromDegrees: number[]
  /** End orientation, likewise. */
  toDegrees: number[]
  order: Order
  /** The interpolation parameter, in [0, 1]. */
  t: number
  /** Show the lecture's axis–angle interpolation as a third method. */
  showAxisAngle: boolean
  /** Show nlerp as a further method. */
  showNlerp: boolean
  /** slerp (and nlerp) take the shorter arc: replace q₂ by −q₂ when q₁·q₂ < 0. */
  shortest: boolean
  layout: Layout
  trails: boolean
  /** Playback speed, in passes of t from 0 to 1 per ten seconds. */
  speed: number
  loop: boolean
}

/** The one table of limits. */
export const LIMITS = {
  /** Angles a person types or a URL carries stay within two turns either way; more is surely a typo. */
  angleDegrees: 720,
  speed: { min: 0.5, max: 20 },
  /** ← / → move t by this much: 20 steps from start to end, so t = 0.5 is reachable. */
  tStep: 0.05,
  /** The t slider's step. */
  tSlider: 0.005,
} as const

const ANGLE_LIMIT_DEGREES = LIMITS.angleDegrees
const SPEED_RANGE = LIMITS.speed
export const T_STEP = LIMITS.tStep

export const ORDER_CHOICES: readonly Order[] = angles.ORDERS

/** The slide's example (lecture, "Reprezentacja z ustalonymi osiami"): (0, 90, 0) → (90, 45, 90), order x-y-z. */
export const SLIDE_FROM = [0, 90, 0]
export const SLIDE_TO = [90, 45, 90]

export function defaults(): InterpolationState {
  return {
    fromDegrees: [...SLIDE_FROM],
    toDegrees: [...SLIDE_TO],
    order: 'xyz',
    t: 0.5,
    showAxisAngle: false,
    showNlerp: false,
    shortest: true,
    layout: 'side',
    trails: true,
    speed: 2.5,
    loop: true,
  }
}

export function decode(params: URLSearchParams): Decoded<InterpolationState> {
  const read = new ParamReader(params)
  const base = defaults()
  const angleRange = { min: -ANGLE_LIMIT_DEGREES, max: ANGLE_LIMIT_DEGREES }
  const shown = read.has('show') ? parseShown(params.get('show') ?? '') : null
  if (shown === null && read.has('show')) read.invalid.push('show')
  return read.result({
    fromDegrees: read.numbers('from', base.fromDegrees, angleRange),
    toDegrees: read.numbers('to', base.toDegrees, angleRange),
    order: read.choice('order', ORDER_CHOICES, base.order),
    t: read.number('t', base.t, { min: 0, max: 1 }),
    showAxisAngle: shown ? shown.includes('axisAngle') : base.showAxisAngle,
    showNlerp: shown ? shown.includes('nlerp') : base.showNlerp,
    shortest: read.boolean('shortest', base.shortest),
    layout: read.choice('layout', ['side', 'overlay'] as const, base.layout),
    trails: read.boolean('trails', base.trails),
    speed: read.number('speed', base.speed, SPEED_RANGE),
    loop: read.boolean('loop', base.loop),
  })
}

/** `show=axisAngle,nlerp` (the two always-present methods may be listed too); null if empty or a name is unknown. */
function parseShown(text: string): Method[] | null {
  if (text === '' || text.length > 60) return null
  const names = text.split(',')
  return names.every((name) => (METHODS as readonly string[]).includes(name)) ? (names as Method[]) : null
}

export function encode(state: InterpolationState): URLSearchParams {
  const params = new URLSearchParams()
  const base = defaults()
  // The keyframes and t always appear, so a copied link says what it shows.
  params.set('from', formatParamNumbers(state.fromDegrees))
  params.set('to', formatParamNumbers(state.toDegrees))
  params.set('t', formatParamNumber(state.t))
  if (state.order !== base.order) params.set('order', state.order)
  const extra = [state.showAxisAngle ? 'axisAngle' : '', state.showNlerp ? 'nlerp' : ''].filter(Boolean)
  if (extra.length > 0) params.set('show', extra.join(','))
  if (state.shortest !== base.shortest) params.set('shortest', state.shortest ? '1' : '0')
  if (state.layout !== base.layout) params.set('layout', state.layout)
  if (state.trails !== base.trails) params.set('trails', state.trails ? '1' : '0')
  if (state.speed !== base.speed) params.set('speed', formatParamNumber(state.speed))
  if (state.loop !== base.loop) params.set('loop', state.loop ? '1' : '0')
  return params
}

/** The methods on screen, in their fixed order. */
export function shownMethods(state: Pick<InterpolationState, 'showAxisAngle' | 'showNlerp'>): Method[] {
  return METHODS.filter(
    (m) => m === 'lerp' || m === 'slerp' || (m === 'axisAngle' ? state.showAxisAngle : state.showNlerp),
  )
}

// ----- presets -----

export interface Preset {
  readonly id: 'slide' | 'renamed' | 'nearLock' | 'wrap' | 'random'
  readonly fromDegrees: number[]
  readonly toDegrees: number[]
}

export const PRESETS: readonly Preset[] = [
  { id: 'slide', fromDegrees: SLIDE_FROM, toDegrees: SLIDE_TO },
  // At β = 90°, Rz(γ)·Ry(90°)·Rx(α) = Rz(γ − α)·Ry(90°): (90, 90, 90) names the same start as (0, 90, 0) (DIGEST §4).
  { id: 'renamed', fromDegrees: [90, 90, 90], toDegrees: SLIDE_TO },
  // β = 80° is near the lock: these orientations are 20° apart, yet α and γ each sweep 180°.
  { id: 'nearLock', fromDegrees: [-90, 80, 90], toDegrees: [90, 80, -90] },
  // 340° apart as numbers, 20° apart as orientations (a 20° turn about x).
  { id: 'wrap', fromDegrees: [170, 0, 0], toDegrees: [-170, 0, 0] },
  { id: 'random', fromDegrees: [0, 0, 0], toDegrees: [0, 0, 0] },
]

/** The keys that change the two keyframes (and so every curve). */
export const KEYFRAME_KEYS = ['fromDegrees', 'toDegrees', 'order', 'shortest'] as const
/** The keys that change which views there are. */
export const VIEW_KEYS = ['showAxisAngle', 'showNlerp', 'layout'] as const
