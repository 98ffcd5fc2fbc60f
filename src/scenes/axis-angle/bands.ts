/**
 * The text of the three views' bands (the numbers at k on each view). Apart from the panel: the views show
 * it from the first frame, and the panel loads after it (docs/scenes.md).
 */
import type { Lang } from '../../ui/i18n'
import { formatDegrees, formatTuple } from '../../ui/format'
import { DEG, type Quat } from '../../math'
import type { AxisAnglePair, Composition, EulerTurn } from './model'
import type { Translate } from './strings'
import type { BandText } from './view'

/** What the readouts and the bands show at k. */
export interface AtK {
  k: number
  lecture: AxisAnglePair & { quaternion: Quat }
  slerp: Quat
  deviation: number
}

export function bandTexts(
  turn: EulerTurn,
  composition: Composition,
  at: AtK,
  t: Translate,
  lang: Lang,
): [BandText, BandText, BandText] {
  const degrees = (radians: number): string =>
    formatDegrees(radians / DEG, lang, { digits: 2, style: 'trim', scale: 360 })
  const tuple = (values: ArrayLike<number>, digits = 3): string =>
    formatTuple(values, lang, { digits, style: 'trim' })
  return [
    {
      main: `θ = ${degrees(turn.turn.angle)} · kθ = ${degrees(at.k * turn.turn.angle)}`,
      more: [
        `${t('longitude')} ${degrees(turn.spherical.longitude)} · ${t('latitude')} ${degrees(turn.spherical.latitude)}`,
      ],
    },
    {
      main: `θₖ = ${degrees(at.lecture.angle)}`,
      more: [`Aₖ = ${tuple(at.lecture.axis, 2)}`, `${t('lectureVsSlerp')}: ${degrees(at.deviation)}`],
    },
    { main: `q₂q₁: ${degrees(composition.equivalent.angle)}`, more: [] },
  ]
}
