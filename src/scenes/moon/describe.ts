/**
 * #/moon's words for screen readers (src/app/view-descriptions.ts writes them): one text per method's view, in the
 * frame's order (a, b, c, d): the frame, the angle the moon has turned through (frame × step, in whole turns and
 * degrees), the precision and the repair. The errors themselves are the simulation's, read on the panel.
 */
import type { Lang } from '../../ui/i18n'
import type { SceneDescription } from '../../app/scene'
import { formatCount, formatDegrees, formatValue } from '../../ui/format'
import { METHODS, type MethodId } from './settings'
import type { MoonState } from './state'

const WORDS = {
  pl: {
    method: {
      a: '(a) obrót punktów',
      b: '(b) przyrostowa macierz R',
      c: '(c) macierz na klatkę',
      d: '(d) gl-matrix, float32',
    },
    frame: 'klatka',
    turned: 'Księżyc obrócony o',
    turns: { one: 'pełny obrót', few: 'pełne obroty', many: 'pełnych obrotów', other: 'pełnego obrotu' },
    and: 'i',
    precision: (kind: string) => `precyzja ${kind}`,
    bits: (bits: string) => `${bits} mantysy`,
    bitForms: { one: 'bit', few: 'bity', many: 'bitów', other: 'bitu' },
    repair: (every: string) => `naprawa co ${every}`,
    frames: { one: 'klatkę', few: 'klatki', many: 'klatek', other: 'klatki' },
    noRepair: 'bez naprawy',
    fresh: 'macierz liczona od nowa w każdej klatce',
    magnified: (factor: string) => `błędy powiększone ×${factor}`,
    summary:
      'Księżyc krąży wokół Ziemi, obracany czterema metodami obok siebie, by pokazać kumulację błędów zaokrągleń. Spacja odtwarza, ← → przesuwa o klatkę, pola zmieniają precyzję, krok i naprawę.',
  },
  en: {
    method: {
      a: '(a) rotating points',
      b: '(b) incremental matrix R',
      c: '(c) matrix per frame',
      d: '(d) gl-matrix, float32',
    },
    frame: 'frame',
    turned: 'the moon has turned through',
    turns: { one: 'whole turn', other: 'whole turns' },
    and: 'and',
    precision: (kind: string) => `${kind} precision`,
    bits: (bits: string) => `${bits} of mantissa`,
    bitForms: { one: 'bit', other: 'bits' },
    repair: (every: string) => `repaired every ${every}`,
    frames: { one: 'frame', other: 'frames' },
    noRepair: 'never repaired',
    fresh: 'the matrix built afresh each frame',
    magnified: (factor: string) => `errors magnified ×${factor}`,
    summary:
      'The moon orbits the Earth, turned by four methods side by side to show rounding errors add up. Space plays, ← → move by a frame, the fields change the precision, the step and the repair.',
  },
} as const

export function describe(state: MoonState, lang: Lang): SceneDescription {
  const w = WORDS[lang]
  const total = state.frame * state.step
  const whole = Math.trunc(total / 360)
  const rest = total - whole * 360
  const angle = `${formatDegrees(total, lang, { style: 'trim', digits: 3 })} (${formatCount(whole, lang, w.turns)} ${w.and} ${formatDegrees(rest, lang, { style: 'trim', digits: 3 })})`
  const shared = `${w.frame} ${formatValue(state.frame, lang, { digits: 0 })}, ${w.turned} ${angle}`
  const precision =
    state.precision === 'bits'
      ? w.bits(formatCount(state.bits, lang, w.bitForms))
      : w.precision(state.precision)
  const repair = state.repair > 0 ? w.repair(formatCount(state.repair, lang, w.frames)) : w.noRepair
  const magnified =
    state.magnify > 1 ? `; ${w.magnified(formatValue(state.magnify, lang, { style: 'trim' }))}` : ''
  const view = (method: MethodId): string => {
    const own = method === 'd' ? w.precision('float32') : precision
    const how = method === 'c' ? w.fresh : repair
    return `${w.method[method]}: ${shared}; ${own}, ${how}${magnified}.`
  }
  return {
    views: METHODS.map(view),
    summary: `${w.summary} ${shared.charAt(0).toUpperCase()}${shared.slice(1)}.`,
    announce: `${shared.charAt(0).toUpperCase()}${shared.slice(1)}.`,
  }
}
