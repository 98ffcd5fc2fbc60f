/**
 * What the quaternion lab's two panels share: the lecture's subscripts as DOM nodes, the parser's errors as
 * sentences, a number field's text, and the lab's context (strings, the state store, the field registry).
 */
import type { Lang, Translate } from '../../ui/i18n'
import { el, type FieldHandle } from '../../ui/controls'
import type { SceneState } from '../../ui/scene-state'
import { displayNumber } from './format'
import { exactNumberText, type Parsed } from './parse'
import type { QuaternionsState } from './state'
import type { panelStrings } from './panel-strings'
import type { SceneKey } from './strings'

/** The panels' keys: their own (panel-strings.ts) and the scene's (strings.ts). */
export type Key = SceneKey | keyof (typeof panelStrings)['en']

export interface Lab {
  readonly t: Translate<Key>
  readonly lang: Lang
  readonly store: SceneState<QuaternionsState>
  /** Names a field (data-field, for tests) and lists it for inspect()'s errors. */
  register<T>(name: string, field: FieldHandle<T>): FieldHandle<T>
}

/** "q_a" → q<sub>a</sub>: the lecture's subscripts, as DOM nodes (never HTML). */
export function rich(text: string): (Node | string)[] {
  const out: (Node | string)[] = []
  let last = 0
  for (const match of text.matchAll(/([a-zA-Zλ])_([a-z0-9])/g)) {
    const at = match.index ?? 0
    out.push(text.slice(last, at) + match[1], el('sub', { text: match[2] }))
    last = at + match[0].length
  }
  out.push(text.slice(last))
  return out
}

/** 1000000 → "10⁶", 0.000001 → "10⁻⁶" (the limits are powers of ten). */
function formatPower(value: number): string {
  const exponent = Math.round(Math.log10(Math.abs(value)))
  const digits = String(exponent).replace(/./g, (ch) => '⁻⁰¹²³⁴⁵⁶⁷⁸⁹'['-0123456789'.indexOf(ch)])
  return `${value < 0 ? '\u2212' : ''}10${digits}`
}

/** Turns a parser error into a sentence in the UI language (never repeating the typed text). */
export function errorMessage(
  t: Translate<Key>,
  parsed: Exclude<Parsed<unknown>, { ok: true }>,
  lang: Lang,
  number = false,
): string {
  const e = parsed.error
  const n = (v: number): string =>
    Math.abs(v) >= 1e5 || (v !== 0 && Math.abs(v) < 1e-3) ? formatPower(v) : displayNumber(v, lang)
  let message: string
  switch (e.code) {
    case 'tooLong':
      message = t('error.tooLong', { max: e.max })
      break
    case 'badCharacter':
      message = t(number ? 'error.badCharacterNumber' : 'error.badCharacter', { character: e.character })
      break
    case 'notANumber':
    case 'emptyPart':
      message = number ? t('error.notANumberSingle') : t(`error.${e.code}`, { part: e.part })
      break
    case 'tooLarge':
      message = t('error.tooLarge', { max: n(e.max) })
      break
    case 'tooSmall':
      message = t('error.tooSmall', { min: n(e.min) })
      break
    case 'wrongCount':
      message = t('error.wrongCount', { expected: e.expected, found: e.found })
      break
    case 'duplicateUnit':
      message = t('error.duplicateUnit', { unit: e.unit })
      break
    case 'missingOperator':
      message = t('error.missingOperator', { term: e.term })
      break
    case 'badTerm':
      message = t('error.badTerm', { term: e.term })
      break
    case 'outOfRange':
      message = t('error.outOfRange', { min: n(e.min), max: n(e.max) })
      break
    case 'badPairs':
      message = t('error.badPairs')
      break
    default:
      message = t('error.empty')
  }
  const hint = parsed.decimalCommaHint && lang === 'pl' && !number ? ` ${t('decimalCommaHint')}` : ''
  return `${message}${hint} ${t('keep')}`
}

/** A number field's text: exact, short, in the UI language. */
export const fieldNumber = (value: number, lang: Lang): string =>
  exactNumberText(Number(value.toPrecision(12)), lang)

/** Shows a value in a field, unless the person is typing in it (what they typed stays as they typed it). */
export function showInField<T>(field: FieldHandle<T>, value: T): void {
  if (document.activeElement !== field.input) field.set(value)
}
