/**
 * Reading and writing quaternions as text, for the calculator (pure: no DOM, no three.js).
 *
 * Accepted forms (spaces anywhere between tokens, an optional pair of [ ] or ( ) around the whole):
 *  - the list [s, x, y, z]: four numbers, e.g. "[2, -2, 3, -4]", "2 -2 3 -4"; one number alone is the real
 *    quaternion [s, 0, 0, 0];
 *  - Hamilton's sum s + xi + yj + zk, e.g. "2 - 2i + 3j - 4k", "-i + 0.5*k", "3·j" (each of 1, i, j, k at most once,
 *    missing ones are 0, a coefficient may be written before or without "*" / "·");
 *  - the lecture's [s, v] with v written in i, j, k: "[2, -2i + 3j - 4k]".
 * The true minus sign (−) and the en dash (–) count as "-".
 *
 * Decimal comma versus separator (the comma is both in Polish):
 *  - the dot is always a decimal point, and the semicolon always separates;
 *  - in the list form a comma separates, unless the text contains a semicolon: then every comma is a decimal comma
 *    (the Polish way of writing a list, "[2,5; -2; 3; -4]", which is also how the Polish UI shows quaternions);
 *    a single number alone ("0,5") has a decimal comma, since two numbers are never a quaternion;
 *  - in the i, j, k form a comma between two digits ("2,5 - 2i") is a decimal comma, and any other comma separates s
 *    from v ("[2, -2i + 3j - 4k]"). So "[1,2i]" reads as 1,2i (= 1.2i): write "[1, 2i]" for the other reading.
 *
 * Errors are codes with small details (never the whole typed text: it may be huge, HTML, or "NaN"), so that the
 * scene can word them in both languages.
 */
// The limits of a component live in components.ts: the scene's first frame needs them (state.ts), not the parser.
import { MAX_COMPONENT, MIN_COMPONENT } from './components'

export { MAX_COMPONENT, MIN_COMPONENT }

/** No quaternion needs more; longer text is a paste accident or hostile. */
export const MAX_TEXT_LENGTH = 200

type ParseError =
  | { code: 'empty' }
  | { code: 'tooLong'; max: number }
  | { code: 'badCharacter'; character: string }
  | { code: 'notANumber'; part: number }
  | { code: 'emptyPart'; part: number }
  | { code: 'tooLarge'; max: number }
  | { code: 'tooSmall'; min: number }
  | { code: 'wrongCount'; expected: number; found: number }
  | { code: 'duplicateUnit'; unit: string }
  | { code: 'missingOperator'; term: number }
  | { code: 'badTerm'; term: number }
  | { code: 'badPairs' }
  | { code: 'outOfRange'; min: number; max: number }

export type Parsed<T> = { ok: true; value: T } | { ok: false; error: ParseError; decimalCommaHint: boolean }

const NUMBER_DOT = /^[+-]?(\d+\.?\d*|\.\d+)(e[+-]?\d+)?$/
const UNITS = ['i', 'j', 'k'] as const
const SINGLE_DECIMAL_COMMA = /^[+-]?\d+,\d+(e[+-]?\d+)?$/

function fail<T>(error: ParseError, text = ''): Parsed<T> {
  // A comma and no semicolon: the person may have meant a decimal comma; the message then says how to write one.
  return { ok: false, error, decimalCommaHint: text.includes(',') && !text.includes(';') }
}

/** Unicode minus and dashes → "-", multiplication dots → "*", lower case. */
function canonical(text: string): string {
  return text
    .replace(/[\u2212\u2013\u2012]/g, '-')
    .replace(/[\u00b7\u22c5\u2219]/g, '*')
    .toLowerCase()
}

/** Removes one pair of brackets around the whole text. */
function stripBrackets(text: string): string {
  const t = text.trim()
  if ((t.startsWith('[') && t.endsWith(']')) || (t.startsWith('(') && t.endsWith(')')))
    return t.slice(1, -1).trim()
  return t
}

function checkMagnitude(value: number, text = ''): Parsed<number> {
  if (!Number.isFinite(value) || Math.abs(value) > MAX_COMPONENT)
    return fail({ code: 'tooLarge', max: MAX_COMPONENT }, text)
  if (value !== 0 && Math.abs(value) < MIN_COMPONENT)
    return fail({ code: 'tooSmall', min: MIN_COMPONENT }, text)
  return { ok: true, value: value === 0 ? 0 : value } // no −0 on screen
}

/** One number with a decimal point (commas already turned into points where they are decimal). */
function numberToken(token: string, part: number): Parsed<number> {
  if (token === '') return fail({ code: 'emptyPart', part })
  if (!NUMBER_DOT.test(token)) return fail({ code: 'notANumber', part })
  return checkMagnitude(Number(token))
}

/**
 * A single number typed by a person (one field): decimal point or comma, true minus, spaces around, an exponent.
 * Limited to [min, max]; non-zero values at least MIN_COMPONENT in size unless `allowTiny`.
 */
export function parseScalar(
  text: string,
  range: { min: number; max: number; allowTiny?: boolean } = { min: -MAX_COMPONENT, max: MAX_COMPONENT },
): Parsed<number> {
  if (text.length > 40) return fail({ code: 'tooLong', max: 40 })
  const t = canonical(text).trim()
  if (t === '') return fail({ code: 'empty' })
  const token = t.replace(',', '.')
  const bad = /[^0-9.+\-e]/.exec(token)
  if (bad) return fail({ code: 'badCharacter', character: bad[0] === ' ' ? '␣' : bad[0] })
  if (!NUMBER_DOT.test(token)) return fail({ code: 'notANumber', part: 1 })
  const value = Number(token)
  if (!Number.isFinite(value)) return fail({ code: 'tooLarge', max: range.max })
  if (value < range.min || value > range.max)
    return fail({ code: 'outOfRange', min: range.min, max: range.max })
  if (!range.allowTiny && value !== 0 && Math.abs(value) < MIN_COMPONENT)
    return fail({ code: 'tooSmall', min: MIN_COMPONENT })
  return { ok: true, value: value === 0 ? 0 : value }
}

function firstBadCharacter(t: string): string | null {
  const bad = /[^0-9.,;+\-e ijk*\s[\]()]/.exec(t)
  if (bad) return bad[0]
  return null
}

function parseList(body: string, original: string): Parsed<number[]> {
  let parts: string[]
  // One number alone with a comma ("0,5") can only be a decimal comma: two numbers are never a quaternion.
  if (SINGLE_DECIMAL_COMMA.test(body)) return parseList(body.replace(',', '.'), original)
  if (body.includes(';')) parts = body.split(';').map((p) => p.trim().replace(/,/g, '.'))
  else if (body.includes(',')) parts = body.split(',').map((p) => p.trim())
  else parts = body.split(/\s+/)
  if (parts.length === 1 && parts[0] === '') return fail({ code: 'empty' })
  const values: number[] = []
  for (let i = 0; i < parts.length; i++) {
    const part = parts[i].trim()
    if (/\s/.test(part)) return fail({ code: 'notANumber', part: i + 1 }, original)
    const parsed = numberToken(part, i + 1)
    if (!parsed.ok) return { ...parsed, decimalCommaHint: original.includes(',') && !original.includes(';') }
    values.push(parsed.value)
  }
  if (values.length === 1) return { ok: true, value: [values[0], 0, 0, 0] }
  if (values.length !== 4) return fail({ code: 'wrongCount', expected: 4, found: values.length }, original)
  return { ok: true, value: values }
}

/** Terms like "2", "-2i", "+ 3 * j", "- k" in a sum; returns the coefficients by unit index (0 = real). */
function parseSum(
  body: string,
  decimalComma: 'all' | 'betweenDigits',
  into: (number | null)[],
  firstTerm: number,
  original: string,
): Parsed<number> {
  let text = body
  text = decimalComma === 'all' ? text.replace(/,/g, '.') : text.replace(/(\d),(\d)/g, '$1.$2')
  if (text.includes(',') || text.includes(';')) return fail({ code: 'badPairs' }, original)
  const term = /\s*([+-]?)\s*([+-]?)\s*((?:\d+\.?\d*|\.\d+)(?:e[+-]?\d+)?)?\s*(\*?)\s*([ijk]?)\s*/y
  let position = 0
  let count = 0
  while (position < text.length) {
    term.lastIndex = position
    const match = term.exec(text)
    const termNumber = firstTerm + count
    if (!match || match[0].length === 0) return fail({ code: 'badTerm', term: termNumber }, original)
    const [whole, op, sign, digits, star, unit] = match
    if (!digits && !unit) return fail({ code: 'badTerm', term: termNumber }, original)
    if (star && (!digits || !unit)) return fail({ code: 'badTerm', term: termNumber }, original)
    if (count > 0 && !op) return fail({ code: 'missingOperator', term: termNumber }, original)
    if (sign && !op) return fail({ code: 'badTerm', term: termNumber }, original)
    let value = digits ? Number(digits) : 1
    if (digits) {
      const checked = checkMagnitude(value, original)
      if (!checked.ok) return checked
    }
    if (op === '-') value = -value
    if (sign === '-') value = -value
    const index = unit ? UNITS.indexOf(unit as 'i' | 'j' | 'k') + 1 : 0
    if (into[index] !== null) return fail({ code: 'duplicateUnit', unit: index === 0 ? '1' : unit }, original)
    into[index] = value === 0 ? 0 : value
    position += whole.length
    count++
  }
  if (count === 0) return fail({ code: 'empty' }, original)
  return { ok: true, value: count }
}

function parseHamilton(body: string, original: string): Parsed<number[]> {
  const coefficients: (number | null)[] = [null, null, null, null]
  const semicolon = body.includes(';')
  // [s, v]: split at the separator (a semicolon, or a comma not between two digits).
  const separators = semicolon ? [...body.matchAll(/;/g)] : [...body.matchAll(/(?<!\d),|,(?!\d)/g)]
  if (separators.length > 1) return fail({ code: 'badPairs' }, original)
  const mode = semicolon ? 'all' : 'betweenDigits'
  if (separators.length === 1) {
    const at = separators[0].index ?? 0
    const scalarText = body.slice(0, at)
    const vectorText = body.slice(at + 1)
    const scalar = parseSum(scalarText, mode, coefficients, 1, original)
    if (!scalar.ok) return scalar
    if (
      coefficients[1] !== null ||
      coefficients[2] !== null ||
      coefficients[3] !== null ||
      scalar.value !== 1
    ) {
      return fail({ code: 'badPairs' }, original)
    }
    // A real term in v repeats s: parseSum reports it as a duplicate.
    const vector = parseSum(vectorText, mode, coefficients, 2, original)
    if (!vector.ok) return vector
  } else {
    const sum = parseSum(body, mode, coefficients, 1, original)
    if (!sum.ok) return sum
  }
  return { ok: true, value: coefficients.map((c) => c ?? 0) }
}

/** Parses a quaternion [s, x, y, z] from any of the forms in the module doc. */
export function parseQuaternion(text: string): Parsed<number[]> {
  if (text.length > MAX_TEXT_LENGTH) return fail({ code: 'tooLong', max: MAX_TEXT_LENGTH })
  const t = canonical(text)
  if (t.trim() === '') return fail({ code: 'empty' })
  const bad = firstBadCharacter(t)
  if (bad) return fail({ code: 'badCharacter', character: bad }, text)
  const body = stripBrackets(t)
  if (/[[\]()]/.test(body)) return fail({ code: 'badCharacter', character: /[[\]()]/.exec(body)![0] }, text)
  if (body === '') return fail({ code: 'empty' })
  // "e" is the exponent; i, j, k mark the Hamilton form.
  return /[ijk]/.test(body) ? parseHamilton(body, text) : parseList(body, text)
}

/** A finite number as the shortest text that reads back exactly, with a true minus and the UI's decimal mark. */
export function exactNumberText(value: number, lang: 'pl' | 'en'): string {
  const text = String(value === 0 ? 0 : value).replace('e+', 'e')
  const signed = text.replace(/^-/, '\u2212')
  return lang === 'pl' ? signed.replace('.', ',') : signed
}

/**
 * The Hamilton form "2 − 2i + 3j − 4k" (zero terms left out, 1 and −1 written as "i", "−i"), exact, in the UI
 * language. parseQuaternion reads it back to the same numbers.
 */
export function formatHamilton(q: ArrayLike<number>, lang: 'pl' | 'en'): string {
  let out = ''
  for (let index = 0; index < 4; index++) {
    const value = q[index]
    if (value === 0 && !(index === 3 && out === '')) continue
    const unit = index === 0 ? '' : UNITS[index - 1]
    const magnitude = Math.abs(value)
    const coefficient = unit && magnitude === 1 ? '' : exactNumberText(magnitude, lang)
    const sign = value < 0 ? '\u2212' : '+'
    if (out === '') out = `${value < 0 ? '\u2212' : ''}${coefficient}${unit}`
    else out += ` ${sign} ${coefficient}${unit}`
  }
  return out === '0k' ? '0' : out
}

/** The list form "[2, −2, 3, −4]" (English) or "[2; −2; 3; −4]" (Polish), exact; parseQuaternion reads it back. */
export function formatList(q: ArrayLike<number>, lang: 'pl' | 'en'): string {
  const parts = Array.from(q, (v) => exactNumberText(v, lang))
  return `[${parts.join(lang === 'pl' ? '; ' : ', ')}]`
}
