/** Formatting shared by the exercises: quaternions and vectors as the lecture writes them. */
import type { Lang } from '../ui/i18n'
import { formatValue, tupleSeparator } from '../ui/format'

export { DEG } from '../math/units'

/** A number with up to `digits` decimals and no trailing zeros (−41, 0.25, 0.333). */
export function short(value: number, lang: Lang, digits = 3): string {
  return formatValue(value, lang, { digits, style: 'trim' })
}

/**
 * [s, x, y, z] as the lecture writes it: [2, −2i + 3j − 4k] (Polish: [2; −2i + 3j − 4k]). Zero terms are left
 * out and a coefficient of 1 is not written ("−6i − j", never "−6i − 1j" or "0i + 0j"); a zero vector part is "0".
 */
export function formatQuat(q: ArrayLike<number>, lang: Lang, digits = 3): string {
  let vector = ''
  for (const [index, unit] of (['i', 'j', 'k'] as const).entries()) {
    const value = q[index + 1]
    const magnitude = short(Math.abs(value), lang, digits)
    if (magnitude === '0') continue
    const term = `${magnitude === '1' ? '' : magnitude}${unit}`
    const negative = value < 0
    vector += vector === '' ? `${negative ? '−' : ''}${term}` : ` ${negative ? '−' : '+'} ${term}`
  }
  return `[${short(q[0], lang, digits)}${tupleSeparator(lang)}${vector || '0'}]`
}

/** (x, y, z). */
export function formatVec(v: ArrayLike<number>, lang: Lang, digits = 3): string {
  return `(${list(v, lang, digits)})`
}

/** The items of a tuple without its brackets: "−30; 37,5; 0" in Polish, "−30, 37.5, 0" in English. */
export function list(values: ArrayLike<number>, lang: Lang, digits = 3): string {
  return Array.from(values, (x) => short(x, lang, digits)).join(tupleSeparator(lang))
}

/** A number that follows "·" or "−" in a formula: a negative one in brackets, "(−20)". */
export function factor(value: number, lang: Lang, digits = 3): string {
  const text = short(value, lang, digits)
  return value < 0 && text !== '0' ? `(${text})` : text
}
