/** Formatting shared by the exercises: quaternions and vectors as the lecture writes them. */
import type { Lang } from './i18n'
import { formatValue, tupleSeparator } from '../ui/format'

export { DEG } from '../math/units'

/** A number with up to `digits` decimals and no trailing zeros (−41, 0.25, 0.333). */
export function short(value: number, lang: Lang, digits = 3): string {
  return formatValue(value, lang, { digits, style: 'trim' })
}

/** [s, x, y, z] as the lecture writes it: [2, −2i + 3j − 4k]. */
export function formatQuat(q: ArrayLike<number>, lang: Lang, digits = 3): string {
  const part = (value: number, unit: string, first: boolean): string => {
    const magnitude = short(Math.abs(value), lang, digits)
    const sign = value < 0 ? '−' : first ? '' : '+'
    return first ? `${sign}${magnitude}${unit}` : ` ${sign} ${magnitude}${unit}`
  }
  return `[${short(q[0], lang, digits)}${tupleSeparator(lang)}${part(q[1], 'i', true)}${part(q[2], 'j', false)}${part(q[3], 'k', false)}]`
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
