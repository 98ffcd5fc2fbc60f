/**
 * Numbers on screen, in the UI language: one place for every scene.
 *
 * - A true minus sign "−" (U+2212), never the hyphen "-".
 * - Polish writes a decimal comma, so the items of a tuple are separated by semicolons:
 *   "(45; 67,5; 45)"; English writes "(45, 67.5, 45)".
 * - Floating-point noise is shown as 0: a component smaller than NOISE_RELATIVE of the largest
 *   magnitude shown beside it (or of the `scale` a lone value is given) is rounding residue, such as
 *   cos(90°) = 6.123·10⁻¹⁷, not a value the lecture would write.
 * - NaN shows as "—" and infinities as "∞", so garbage never reads as a number.
 */
import { formatNumber, type Lang } from './i18n'

export { formatNumber }

/**
 * Relative noise floor. A float64 result that went through a few dozen roundings carries an error
 * of about 10…100 ulps of its largest neighbour (u = 2⁻⁵³ ≈ 1.1·10⁻¹⁶, so 10⁻¹⁴…10⁻¹⁴·⁵); 10⁻¹² leaves
 * two more digits of room and is still 10⁶ times below the smallest value the app displays on purpose
 * (its precision readouts go down to about 10⁻⁶ r).
 */
const NOISE_RELATIVE = 1e-12

/**
 * The value, or 0 where it is floating-point noise against `scale`: the largest magnitude shown beside
 * it (a tuple's, a matrix's), or for a lone value the size of the quantity (1 for a cosine or a unit
 * quaternion's component). A lone value with no scale is never cleaned: an error of 10⁻¹⁵ r is the
 * moon scene's message, not noise.
 */
export function denoise(value: number, scale: number): number {
  if (!Number.isFinite(value) || !(scale > 0)) return value
  return Math.abs(value) < NOISE_RELATIVE * scale ? 0 : value
}

/** The separator between the items of a tuple: "; " in Polish (decimal comma), ", " in English. */
export function tupleSeparator(lang: Lang): string {
  return lang === 'pl' ? '; ' : ', '
}

export interface NumberFormat {
  /** Decimals (default 3). */
  digits?: number
  /**
   * 'fixed' (default): always `digits` decimals. 'trim': drop trailing zeros ("67,5", "45"), the way
   * the slides write angles and the quaternion lab writes its exact integers.
   */
  style?: 'fixed' | 'trim'
  /** The largest magnitude shown beside this value, or the quantity's size, for the noise floor (default: none). */
  scale?: number
}

/** A number for the screen: the UI's decimal mark, a true minus, noise as 0. */
export function formatValue(value: number, lang: Lang, options: NumberFormat = {}): string {
  const digits = options.digits ?? 3
  const clean = options.scale === undefined ? value : denoise(value, options.scale)
  let text = formatNumber(clean, lang, digits)
  if (options.style === 'trim' && !text.includes('·') && /[.,]/.test(text)) {
    text = text.replace(/[.,]?0+$/, '')
    if (text === '−0' || text === '') text = '0'
  }
  return text
}

/** The largest finite magnitude of a list (0 for an empty or all-NaN list). */
function largestMagnitude(values: ArrayLike<number>): number {
  let largest = 0
  for (let i = 0; i < values.length; i++) {
    const magnitude = Math.abs(values[i])
    if (Number.isFinite(magnitude) && magnitude > largest) largest = magnitude
  }
  return largest
}

/** A tuple: "(45; 67,5; 45)" in Polish, "(45, 67.5, 45)" in English; noise relative to the largest item. */
export function formatTuple(
  values: ArrayLike<number>,
  lang: Lang,
  options: NumberFormat & { open?: string; close?: string; unit?: string } = {},
): string {
  const scale = options.scale ?? largestMagnitude(values)
  const items = Array.from(values, (v) => formatValue(v, lang, { ...options, scale }))
  return `${options.open ?? '('}${items.join(tupleSeparator(lang))}${options.close ?? ')'}${options.unit ?? ''}`
}

/** A quaternion [s, x, y, z] as "[s; x; y; z]" (Polish) or "[s, x, y, z]" (English). */
export function formatQuaternion(q: ArrayLike<number>, lang: Lang, options: NumberFormat = {}): string {
  return formatTuple(q, lang, { ...options, open: '[', close: ']' })
}

/** Degrees with the degree sign: "67,5°". */
export function formatDegrees(degrees: number, lang: Lang, options: NumberFormat = {}): string {
  return `${formatValue(degrees, lang, { digits: 1, ...options })}°`
}

/** A signed term inside a formula: a negative factor gets brackets, "(−20)", so "·(−20)" never reads "·−20". */
export function formatFactor(value: number, lang: Lang, options: NumberFormat = {}): string {
  const text = formatValue(value, lang, options)
  return text.startsWith('−') ? `(${text})` : text
}

/**
 * A count with its Polish or English plural form, chosen by Intl.PluralRules: Polish has
 * one (1), few (2–4, 22–24 …), many (5–21, 25 …) and other (fractions): "1 klatka", "2 klatki",
 * "5 klatek", "1,5 klatki".
 */
export function formatCount(
  count: number,
  lang: Lang,
  forms: Partial<Record<Intl.LDMLPluralRule, string>> & { other: string },
  digits = 0,
): string {
  const rules = new Intl.PluralRules(lang, { minimumFractionDigits: digits, maximumFractionDigits: digits })
  const form = forms[rules.select(count)] ?? forms.other
  return `${formatValue(count, lang, { digits })} ${form}`
}
