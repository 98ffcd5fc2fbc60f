/**
 * The quaternion lab's state and its URL codec (pure: no DOM, no three.js).
 * Angles are in degrees here because this is the UI edge; the names say so.
 */
import { ParamReader, formatParamNumbers, formatParamNumber } from '../../app/params'
import { MAX_COMPONENT, MIN_COMPONENT } from './components'

export type Part = 'algebra' | 'rotation'
const PARTS: readonly Part[] = ['algebra', 'rotation']

export interface QuaternionsState {
  part: Part
  /** The calculator's two quaternions [s, x, y, z] (never zero: both are inverted and normalized on screen). */
  qa: number[]
  qb: number[]
  /** The scalar for λ·qa. */
  lambda: number
  /** The rotation axis v̂ (unit), the angle θ in degrees and the point p. */
  axis: number[]
  thetaDegrees: number
  point: number[]
  /** The second rotation for the composition q1 then q2 (q1 is the rotation above). */
  axis2: number[]
  theta2Degrees: number
  /** View setting: draw the composition's points in 3D. */
  showComposition: boolean
}

/** The one table of limits: what the fields, the URL and the animation accept. */
export const LIMITS = {
  /** A quaternion's or an axis's component (the parser's bound). */
  component: MAX_COMPONENT,
  /** The point stays inside the view (the unit sphere is drawn; two units is the edge of the picture). */
  point: 2,
  /** θ and θ₂, in degrees, either way. */
  angleDegrees: 360,
  /** |λ| for λ·qa. */
  lambda: 1000,
  /** ← / → turn θ by this much. */
  stepDegrees: 5,
  /** Play turns θ by this much a second: a full turn in 8 s, slow enough to follow on a projector. */
  playDegreesPerSecond: 45,
} as const

export const POINT_LIMIT = LIMITS.point
export const ANGLE_LIMIT_DEGREES = LIMITS.angleDegrees
export const LAMBDA_LIMIT = LIMITS.lambda

const SQRT1_3 = 1 / Math.sqrt(3)

export function defaults(): QuaternionsState {
  return {
    part: 'algebra',
    // The slide's example: qa = [2, −2i + 3j − 4k], qb = [1, −2i + 5j − 6k].
    qa: [2, -2, 3, -4],
    qb: [1, -2, 5, -6],
    lambda: 2,
    // 120° about (1, 1, 1)/√3 takes x to y (and q⁻¹ p q takes x to z): the three axes trade places.
    axis: [SQRT1_3, SQRT1_3, SQRT1_3],
    thetaDegrees: 120,
    point: [1, 0, 0],
    axis2: [0, 0, 1],
    theta2Degrees: 60,
    showComposition: false,
  }
}

const isZero = (v: readonly number[]): boolean => v.every((c) => c === 0)
const hasTiny = (v: readonly number[]): boolean => v.some((c) => c !== 0 && Math.abs(c) < MIN_COMPONENT)

export function normalized(v: readonly number[]): number[] {
  const n = Math.hypot(...v)
  return v.map((c) => c / n)
}

/** The presets (keys 1–7), as data: a label key of strings.ts and the part of the state it sets. */
export const PRESETS: readonly { label: string; patch: Partial<QuaternionsState> }[] = [
  { label: 'presetSlide', patch: { part: 'algebra', qa: [2, -2, 3, -4], qb: [1, -2, 5, -6] } },
  { label: 'presetUnits', patch: { part: 'algebra', qa: [0, 1, 0, 0], qb: [0, 0, 1, 0] } },
  {
    label: 'presetCyclic',
    patch: { part: 'rotation', axis: normalized([1, 1, 1]), thetaDegrees: 120, point: [1, 0, 0] },
  },
  {
    label: 'presetQuarter',
    patch: { part: 'rotation', axis: [0, 0, 1], thetaDegrees: 90, point: [1, 0, 0.5] },
  },
  {
    label: 'presetHalf',
    patch: { part: 'rotation', axis: [1, 0, 0], thetaDegrees: 180, point: [0.5, 1, 0] },
  },
  {
    label: 'presetCompose',
    patch: {
      part: 'rotation',
      axis: [1, 0, 0],
      thetaDegrees: 90,
      axis2: [0, 1, 0],
      theta2Degrees: 90,
      point: [0, 0.6, 0.8],
      showComposition: true,
    },
  },
  {
    label: 'presetFullTurn',
    patch: { part: 'rotation', axis: [0, 0, 1], thetaDegrees: 360, point: [1, 0, 0] },
  },
]

export function decode(params: URLSearchParams): { state: QuaternionsState; invalid: string[] } {
  const read = new ParamReader(params)
  const d = defaults()
  const quaternion = (name: string, fallback: number[]): number[] => {
    const q = read.numbers(name, fallback, { min: -MAX_COMPONENT, max: MAX_COMPONENT })
    if (isZero(q) || hasTiny(q)) {
      read.invalid.push(name)
      return [...fallback]
    }
    return q
  }
  const direction = (name: string, fallback: number[]): number[] => {
    const v = read.numbers(name, fallback, { min: -MAX_COMPONENT, max: MAX_COMPONENT })
    if (Math.hypot(...v) < MIN_COMPONENT) {
      read.invalid.push(name)
      return [...fallback]
    }
    return normalized(v)
  }
  const angle = { min: -ANGLE_LIMIT_DEGREES, max: ANGLE_LIMIT_DEGREES }
  return read.result({
    part: read.choice('part', PARTS, d.part),
    qa: quaternion('qa', d.qa),
    qb: quaternion('qb', d.qb),
    lambda: read.number('lambda', d.lambda, { min: -LAMBDA_LIMIT, max: LAMBDA_LIMIT }),
    axis: direction('axis', d.axis),
    thetaDegrees: read.number('thetaDeg', d.thetaDegrees, angle),
    point: read.numbers('p', d.point, { min: -POINT_LIMIT, max: POINT_LIMIT }),
    axis2: direction('axis2', d.axis2),
    theta2Degrees: read.number('theta2Deg', d.theta2Degrees, angle),
    showComposition: read.boolean('compose', d.showComposition),
  })
}

const sameNumbers = (a: readonly number[], b: readonly number[]): boolean =>
  a.length === b.length && a.every((v, i) => formatParamNumber(v) === formatParamNumber(b[i]))

/** Only what differs from the defaults. Axes are written with 10 digits, enough to read back within 1e-9. */
export function encode(state: QuaternionsState): URLSearchParams {
  const d = defaults()
  const params = new URLSearchParams()
  if (state.part !== d.part) params.set('part', state.part)
  // The quaternions are written exactly (they are what the student typed).
  if (!sameNumbers(state.qa, d.qa)) params.set('qa', state.qa.map(String).join(','))
  if (!sameNumbers(state.qb, d.qb)) params.set('qb', state.qb.map(String).join(','))
  if (state.lambda !== d.lambda) params.set('lambda', String(state.lambda))
  if (!sameNumbers(state.axis, d.axis)) params.set('axis', formatParamNumbers(state.axis))
  if (state.thetaDegrees !== d.thetaDegrees) params.set('thetaDeg', formatParamNumber(state.thetaDegrees))
  if (!sameNumbers(state.point, d.point)) params.set('p', formatParamNumbers(state.point))
  if (!sameNumbers(state.axis2, d.axis2)) params.set('axis2', formatParamNumbers(state.axis2))
  if (state.theta2Degrees !== d.theta2Degrees) params.set('theta2Deg', formatParamNumber(state.theta2Degrees))
  if (state.showComposition !== d.showComposition) params.set('compose', state.showComposition ? '1' : '0')
  return params
}

/** The keys of the rotation part (its numbers, its view and its fields). */
export const ROTATION_KEYS = [
  'axis',
  'thetaDegrees',
  'point',
  'axis2',
  'theta2Degrees',
  'showComposition',
] as const
