/**
 * #/axis-angle's words for screen readers (src/app/view-descriptions.ts writes them), one text per view in the
 * frame's order: the single turn (Euler's theorem) and how far along it is at k; the lecture's axis–angle
 * interpolation at k against slerp; the composition of the two rotations (./model.ts).
 */
import type { Lang } from '../../ui/i18n'
import type { SceneDescription } from '../../app/scene'
import { DEG, quat } from '../../math'
import { formatDegrees, formatTuple, formatValue } from '../../ui/format'
import { EulerTurn, compose } from './model'
import type { AxisAngleState } from './state'

const WORDS = {
  pl: {
    turn: (from: string, to: string, order: string) =>
      `Jeden obrót od położenia ${from} do ${to} (ustalone osie ${order})`,
    axis: 'oś',
    angle: 'kąt',
    atK: (k: string) => `przy k = ${k}`,
    turned: 'obrócono o',
    lecture: (k: string) => `Interpolacja osi i kąta z wykładu przy k = ${k}`,
    vsSlerp: 'różnica względem slerp',
    compose: (first: string, second: string) => `Złożenie: najpierw obrót o ${first}, potem o ${second}`,
    about: 'wokół',
    equals: 'razem q₂q₁ to jeden obrót o',
    otherOrder: 'w odwrotnej kolejności q₁q₂ o',
    summary:
      'Twierdzenie Eulera: każde dwa położenia łączy jeden obrót wokół osi; trzy widoki pokazują ten obrót, interpolację osi i kąta z wykładu obok slerp i złożenie dwóch obrotów. Spacja odtwarza k od 0 do 1, ← → zmienia k, pola zmieniają położenia i obroty.',
  },
  en: {
    turn: (from: string, to: string, order: string) =>
      `One turn from the orientation ${from} to ${to} (fixed angles ${order})`,
    axis: 'axis',
    angle: 'angle',
    atK: (k: string) => `at k = ${k}`,
    turned: 'turned through',
    lecture: (k: string) => `The lecture's axis–angle interpolation at k = ${k}`,
    vsSlerp: 'away from slerp by',
    compose: (first: string, second: string) =>
      `Composition: first a turn through ${first}, then through ${second}`,
    about: 'about',
    equals: 'together q₂q₁ is one turn through',
    otherOrder: 'in the other order q₁q₂ through',
    summary:
      "Euler's theorem: any two orientations are joined by one turn about an axis; three views show that turn, the lecture's axis–angle interpolation beside slerp, and the composition of two rotations. Space plays k from 0 to 1, ← → change k, the fields change the orientations and the rotations.",
  },
} as const

export function describe(state: AxisAngleState, lang: Lang): SceneDescription {
  const w = WORDS[lang]
  const degrees = (radians: number): string =>
    formatDegrees(radians / DEG, lang, { digits: 1, style: 'trim', scale: 360 })
  const tuple = (values: ArrayLike<number>, digits = 2): string =>
    formatTuple(values, lang, { digits, style: 'trim' })
  const k = formatValue(state.k, lang, { digits: 2, style: 'trim' })
  const turn = new EulerTurn(state.fromDegrees, state.toDegrees, state.order)
  const angles = (values: readonly number[]): string => tuple(values, 1).replace(/\)$/, ')°')
  const one =
    `${w.turn(angles(state.fromDegrees), angles(state.toDegrees), state.order.split('').join('-'))}: ` +
    `${w.axis} ${tuple(turn.turn.axis)}, ${w.angle} θ = ${degrees(turn.turn.angle)}; ` +
    `${w.atK(k)} ${w.turned} kθ = ${degrees(state.k * turn.turn.angle)}.`
  const lecture = turn.lectureAt(state.k)
  const deviation = quat.angleBetween(lecture.quaternion, turn.slerpAt(state.k))
  const interpolation =
    `${w.lecture(k)}: ${w.axis} Aₖ = ${tuple(lecture.axis)}, ${w.angle} θₖ = ${degrees(lecture.angle)}; ` +
    `${w.vsSlerp} ${degrees(deviation)}.`
  const composition = compose(
    state.firstAxis,
    state.firstAngleDegrees * DEG,
    state.secondAxis,
    state.secondAngleDegrees * DEG,
  )
  const rotation = (angleDegrees: number, axis: readonly number[]): string =>
    `${formatDegrees(angleDegrees, lang, { style: 'trim' })} ${w.about} ${tuple(axis)}`
  const composed =
    `${w.compose(rotation(state.firstAngleDegrees, state.firstAxis), rotation(state.secondAngleDegrees, state.secondAxis))}; ` +
    `${w.equals} ${degrees(composition.equivalent.angle)} ${w.about} ${tuple(composition.equivalent.axis)}; ` +
    `${w.otherOrder} ${degrees(composition.otherOrder.angle)} ${w.about} ${tuple(composition.otherOrder.axis)}.`
  return {
    views: [one, interpolation, composed],
    summary: `${w.summary} ${one}`,
    announce: `${one} ${interpolation}`,
  }
}
