/**
 * #/gimbal's words for screen readers (src/app/view-descriptions.ts writes them): what the aircraft in its gimbal
 * shows now, from the state: the three angles in the order's sequence, the convention, where the nose points, and
 * how far the middle angle is from gimbal lock.
 */
import type { Lang } from '../../ui/i18n'
import type { SceneDescription } from '../../app/scene'
import { formatDegrees, formatTuple } from '../../ui/format'
import { derive } from './model'
import type { GimbalState } from './state'
import { SYMBOLS } from './strings'

const WORDS = {
  pl: {
    aircraft: 'Samolot',
    order: 'kolejność',
    fixed: 'ustalone osie',
    euler: 'kąty Eulera',
    nose: 'Dziób wskazuje kierunek',
    lock: (first: string, third: string) =>
      `Blokada przegubu: obroty ${first} i ${third} działają wokół tej samej osi.`,
    distance: (degrees: string) => `Do blokady przegubu brakuje ${degrees}.`,
    summary:
      'Samolot w zawieszeniu Cardana obracany o trzy kąty wokół ustalonych osi albo osi lokalnych. Zmień kąty polami, strzałkami (↑ ↓ wybiera kąt, ← → go zmienia) albo przeciągając samolot; g pokazuje blokadę przegubu.',
  },
  en: {
    aircraft: 'Aircraft',
    order: 'order',
    fixed: 'fixed angles',
    euler: 'Euler angles',
    nose: 'The nose points along',
    lock: (first: string, third: string) =>
      `Gimbal lock: the turns ${first} and ${third} act about the same axis.`,
    distance: (degrees: string) => `${degrees} from gimbal lock.`,
    summary:
      'An aircraft in a gimbal, turned by three angles about fixed or local axes. Change the angles with the fields, the arrows (↑ ↓ choose an angle, ← → change it) or by dragging the aircraft; g shows gimbal lock.',
  },
} as const

export function describe(state: GimbalState, lang: Lang): SceneDescription {
  const w = WORDS[lang]
  const derived = derive(state)
  const angles = state.angles
    .map((degrees, i) => `${SYMBOLS[i]} = ${formatDegrees(degrees, lang, { style: 'trim' })}`)
    .join(lang === 'pl' ? '; ' : ', ')
  const convention = `${w.order} ${state.order.split('').join('-')}, ${state.kind === 'fixed' ? w.fixed : w.euler}`
  // The nose is the body's x axis: the matrix's first column (row-major Mat3, p′ = M p).
  const m = derived.matrix
  const nose = formatTuple([m[0], m[3], m[6]], lang, { digits: 2, style: 'trim' })
  const lock = derived.lock.warning
    ? w.lock(SYMBOLS[0], SYMBOLS[2])
    : w.distance(formatDegrees(derived.lock.distanceDegrees, lang, { style: 'trim' }))
  const view = `${w.aircraft}: ${angles} (${convention}). ${w.nose} ${nose}. ${lock}`
  return {
    views: [view],
    summary: `${w.summary} ${view}`,
    announce: view,
    milestone: derived.lock.warning ? w.lock(SYMBOLS[0], SYMBOLS[2]) : undefined,
  }
}
