/**
 * #/quaternions' words for screen readers (src/app/view-descriptions.ts writes them): the rotation view (when the
 * rotation part is shown; the algebra part has no 3D view): the axis, the angle, the quaternion q, where the point p
 * goes under q p q⁻¹ and q⁻¹ p q, and the composition with the second rotation when it is drawn (./rotation-model.ts).
 */
import type { Lang } from '../../ui/i18n'
import type { SceneDescription } from '../../app/scene'
import { DEG } from '../../math'
import { formatDegrees, formatQuaternion, formatTuple } from '../../ui/format'
import { rotationLab } from './rotation-model'
import type { QuaternionsState } from './state'

const WORDS = {
  pl: {
    turn: 'Obrót o',
    about: 'wokół osi',
    point: 'punkt p',
    goesTo: 'przechodzi w',
    inverse: 'a obrót odwrotny q⁻¹pq daje',
    composed: (theta: string, axis: string) =>
      `Potem drugi obrót o ${theta} wokół ${axis}: złożenie q₂q₁ daje`,
    otherOrder: 'w odwrotnej kolejności q₁q₂',
    algebra: 'Algebra kwaternionów: iloczyny, działania i tabela i, j, k.',
    summary:
      'Kwaterniony: algebra (iloczyn Hamiltona, sprzężenie, odwrotność) i obrót punktu p wzorem q p q⁻¹. Pola zmieniają kwaterniony, oś, kąt i punkt; spacja obraca kąt θ.',
  },
  en: {
    turn: 'A turn through',
    about: 'about the axis',
    point: 'the point p',
    goesTo: 'goes to',
    inverse: 'and the inverse turn q⁻¹pq gives',
    composed: (theta: string, axis: string) =>
      `Then a second turn through ${theta} about ${axis}: the composition q₂q₁ gives`,
    otherOrder: 'in the other order q₁q₂',
    algebra: 'Quaternion algebra: products, operations and the i, j, k table.',
    summary:
      'Quaternions: the algebra (the Hamilton product, the conjugate, the inverse) and turning a point p by q p q⁻¹. The fields change the quaternions, the axis, the angle and the point; space turns the angle θ.',
  },
} as const

export function describe(state: QuaternionsState, lang: Lang): SceneDescription {
  const w = WORDS[lang]
  const tuple = (values: ArrayLike<number>): string => formatTuple(values, lang, { digits: 3, style: 'trim' })
  const lab = rotationLab({
    axis: state.axis,
    thetaRadians: state.thetaDegrees * DEG,
    point: state.point,
    axis2: state.axis2,
    theta2Radians: state.theta2Degrees * DEG,
  })
  const { rotation, composition } = lab
  let view =
    `${w.turn} θ = ${formatDegrees(state.thetaDegrees, lang, { style: 'trim' })} ${w.about} v̂ = ${tuple(rotation.axis)}: ` +
    `q = ${formatQuaternion(rotation.q, lang, { digits: 3, style: 'trim' })}; ${w.point} ${tuple(state.point)} ` +
    `${w.goesTo} qpq⁻¹ = ${tuple(rotation.rotated)}, ${w.inverse} ${tuple(rotation.rotatedInverse)}.`
  if (state.showComposition)
    view +=
      ` ${w.composed(formatDegrees(state.theta2Degrees, lang, { style: 'trim' }), tuple(state.axis2))} ` +
      `${tuple(composition.inOneGo)}, ${w.otherOrder} ${tuple(composition.otherOrder)}.`
  return {
    views: state.part === 'rotation' ? [view] : [],
    summary: `${w.summary} ${state.part === 'rotation' ? view : w.algebra}`,
    announce: state.part === 'rotation' ? view : w.algebra,
  }
}
