/**
 * #/interpolation's words for screen readers (src/app/view-descriptions.ts writes them): one text per view in the
 * frame's order (one view per method side by side, or one for all of them overlaid), each saying, at the state's t,
 * the method's fixed angles and how far its aircraft is from the two keyframes (./model.ts's Interpolation.sample).
 */
import type { Lang } from '../../ui/i18n'
import type { SceneDescription } from '../../app/scene'
import { formatDegrees, formatTuple, formatValue } from '../../ui/format'
import { Interpolation } from './model'
import { shownMethods, type InterpolationState, type Method } from './state'

const WORDS = {
  pl: {
    method: { lerp: 'interpolacja kątów', slerp: 'slerp', axisAngle: 'oś i kąt (wykład)', nlerp: 'nlerp' },
    keys: (from: string, to: string, order: string) =>
      `Od położenia ${from} do ${to} (ustalone osie ${order}), t = `,
    angles: 'kąty',
    fromStart: 'od początku',
    toEnd: 'do końca',
    summary:
      'Samolot przechodzi od jednego położenia do drugiego kilkoma metodami interpolacji naraz: kątów, slerp, osi i kąta, nlerp. Spacja odtwarza, ← → przesuwa t, Home i End skaczą na koniec, pola i przeciąganie samolotów zmieniają położenia.',
  },
  en: {
    method: {
      lerp: 'angle interpolation',
      slerp: 'slerp',
      axisAngle: 'axis–angle (lecture)',
      nlerp: 'nlerp',
    },
    keys: (from: string, to: string, order: string) =>
      `From the orientation ${from} to ${to} (fixed angles ${order}), t = `,
    angles: 'angles',
    fromStart: 'from the start',
    toEnd: 'to the end',
    summary:
      'An aircraft goes from one orientation to another by several interpolation methods at once: angles, slerp, axis–angle, nlerp. Space plays, ← → move t, Home and End jump to the ends, the fields and dragging the aircraft change the orientations.',
  },
} as const

export function describe(state: InterpolationState, lang: Lang): SceneDescription {
  const w = WORDS[lang]
  const model = new Interpolation(state.fromDegrees, state.toDegrees, state.order, state.shortest)
  const angles = (values: ArrayLike<number>): string =>
    `${formatTuple(values, lang, { digits: 1, style: 'trim', scale: 360 })}°`
  const degrees = (value: number): string =>
    formatDegrees(value, lang, { digits: 1, style: 'trim', scale: 360 })
  const methodAt = (method: Method): string => {
    const sample = model.sample(method, state.t)
    return `${w.method[method]}: ${w.angles} ${angles(sample.anglesDegrees)}, ${degrees(sample.fromStartDegrees)} ${w.fromStart}, ${degrees(sample.toEndDegrees)} ${w.toEnd}`
  }
  const head =
    w.keys(angles(state.fromDegrees), angles(state.toDegrees), state.order.split('').join('-')) +
    formatValue(state.t, lang, { digits: 2, style: 'trim' })
  const methods = shownMethods(state)
  const groups = state.layout === 'overlay' ? [methods] : methods.map((method) => [method])
  const views = groups.map((group) => `${head}; ${group.map(methodAt).join('; ')}.`)
  return {
    views,
    summary: `${w.summary} ${head}.`,
    announce: `${head}; ${methods.map(methodAt).join('; ')}.`,
  }
}
