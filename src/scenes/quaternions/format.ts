/**
 * Numbers and formulas for the quaternion lab's screen (pure: strings only, no DOM).
 * Integers show exactly (the slide's example is all integers); other values with up to 4 decimals, or in
 * scientific notation when very large or very small; a true minus sign and, in Polish, a decimal comma.
 */
import { formatNumber, type Lang } from '../../ui/i18n'
import { denoise, formatValue } from '../../ui/format'
import type { ProductSteps } from './model'

/** Beyond this an integer is shown in scientific notation, like any other large number. */
const EXACT_INTEGER_LIMIT = 1e9
const DECIMALS = 4

export function displayNumber(value: number, lang: Lang): string {
  if (!Number.isFinite(value)) return formatNumber(value, lang, DECIMALS) // "—" or "∞": never the word NaN
  const magnitude = Math.abs(value)
  if (Number.isInteger(value) && magnitude < EXACT_INTEGER_LIMIT)
    return String(value === 0 ? 0 : value).replace('-', '\u2212')
  // The shared formatter: up to 4 decimals without trailing zeros, scientific when very large or very small.
  return formatValue(value, lang, { digits: DECIMALS, style: 'trim' })
}

const separator = (lang: Lang): string => (lang === 'pl' ? '; ' : ', ')

/** [s, x, y, z] as "[−41, −4, 9, −20]" (Polish: "[−41; −4; 9; −20]"). */
export function displayQuaternion(q: ArrayLike<number>, lang: Lang): string {
  return `[${Array.from(q, (v) => displayNumber(v, lang)).join(separator(lang))}]`
}

/** A vector as "(0, 1, 0)" (Polish: "(0; 1; 0)"). */
export function displayVector(v: ArrayLike<number>, lang: Lang): string {
  return `(${Array.from(v, (c) => displayNumber(c, lang)).join(separator(lang))})`
}

/** s + xi + yj + zk as "−41 − 4i + 9j − 20k" (zero terms left out; "0" for zero). */
export function displayHamilton(q: ArrayLike<number>, lang: Lang): string {
  const names = ['', 'i', 'j', 'k']
  let out = ''
  for (let index = 0; index < 4; index++) {
    const value = q[index]
    const text = displayNumber(Math.abs(value), lang)
    if (text === '0') continue
    const coefficient = index > 0 && text === '1' ? '' : text
    const negative = value < 0
    out +=
      out === ''
        ? `${negative ? '\u2212' : ''}${coefficient}${names[index]}`
        : ` ${negative ? '\u2212' : '+'} ${coefficient}${names[index]}`
  }
  return out === '' ? '0' : out
}

// ----- TeX (KaTeX) -----

/**
 * Between the parts of [s, v]: a semicolon in Polish (the decimal comma takes the comma), a comma in English. The
 * symbolic forms take it too, so that [s; v] reads the same with letters and with numbers.
 */
function texSeparator(lang: Lang): string {
  return lang === 'pl' ? ';' : ','
}

/** A quaternion with numbers in the slide's [s, v] form: "[-41;\ -4i + 9j - 20k]" in Polish. */
export function texQuaternion(q: ArrayLike<number>, lang: Lang): string {
  return `[${texNumber(q[0], lang)}${texSeparator(lang)}\\ ${texVectorPart([q[1], q[2], q[3]], lang)}]`
}

/**
 * The slide's definition (Hamilton): q = s + ia + jb + kc with s, a, b, c ∈ ℝ and i² = j² = k² = ijk = −1; the set
 * ℍ; the equivalent notation q = [s, v], s ∈ ℝ, v ∈ ℝ³, and q = [s, xi + yj + zk]. Then qa in both notations.
 */
export function definitionTex(qa: ArrayLike<number>, lang: Lang): string {
  const sum = texHamilton(qa, lang)
  const sep = texSeparator(lang)
  return [
    '\\begin{aligned}',
    '&q = s + ia + jb + kc,\\quad s, a, b, c \\in \\mathbb{R},\\quad i^2 = j^2 = k^2 = ijk = -1,\\quad q \\in \\mathbb{H}\\\\',
    `&q = [s${sep} \\mathbf{v}],\\quad s \\in \\mathbb{R},\\ \\mathbf{v} \\in \\mathbb{R}^3;\\qquad q = [s${sep} xi + yj + zk],\\quad s, x, y, z \\in \\mathbb{R}\\\\[4pt]`,
    `&q_a = ${sum} = ${texQuaternion(qa, lang)}`,
    '\\end{aligned}',
  ].join('\n')
}

/** s + xi + yj + zk in TeX: "2 - 2i + 3j - 4k" (zero terms left out). */
function texHamilton(q: ArrayLike<number>, lang: Lang): string {
  const vector = texVectorPart([q[1], q[2], q[3]], lang)
  const scalar = texNumber(q[0], lang)
  if (scalar === '0') return vector
  if (vector === '0') return scalar
  return vector.startsWith('-') ? `${scalar} - ${vector.slice(1)}` : `${scalar} + ${vector}`
}

/** The lecture's rotation matrix of a unit q = [s, x, y, z], symbolically (the slide's 3×3 form). */
export const ROTATION_MATRIX_TEX =
  'R = \\begin{bmatrix} 1 - 2(y^2 + z^2) & 2(xy - sz) & 2(xz + sy) \\\\ 2(xy + sz) & 1 - 2(x^2 + z^2) & 2(yz - sx) \\\\ 2(xz - sy) & 2(yz + sx) & 1 - 2(x^2 + y^2) \\end{bmatrix}'

/**
 * The slide's 4×4 form of q p q⁻¹ (|q| = 1, p = [0, x_p i + y_p j + z_p k]), symbolically, and the same with the
 * current numbers: the 4×4 matrix [1, 0; 0, R] times [0; p] gives [0; R p].
 */
export function sandwichMatrixTex(
  q: ArrayLike<number>,
  matrix: ArrayLike<number>,
  point: ArrayLike<number>,
  rotated: ArrayLike<number>,
  lang: Lang,
): string {
  // q and R are of unit size, R p of the size of p: what is below 10⁻¹² of that is rounding noise, shown as 0.
  const size = Math.hypot(point[0], point[1], point[2])
  const n = (v: number, scale = 1): string => texNumber(denoise(v, scale), lang)
  const unitQ = Array.from(q, (v) => denoise(v, 1))
  const symbolic = [
    '1 & 0 & 0 & 0',
    '0 & 1 - 2(y^2 + z^2) & 2(xy - sz) & 2(xz + sy)',
    '0 & 2(xy + sz) & 1 - 2(x^2 + z^2) & 2(yz - sx)',
    '0 & 2(xz - sy) & 2(yz + sx) & 1 - 2(x^2 + y^2)',
  ].join('\\\\ ')
  const numeric = [
    '1 & 0 & 0 & 0',
    ...[0, 1, 2].map((r) => `0 & ${[0, 1, 2].map((c) => n(matrix[3 * r + c])).join(' & ')}`),
  ].join('\\\\ ')
  const column = (values: string[]): string => `\\begin{bmatrix}${values.join('\\\\ ')}\\end{bmatrix}`
  return [
    '\\begin{aligned}',
    `&q = [s${texSeparator(lang)} xi + yj + zk] = ${texQuaternion(unitQ, lang)},\\quad p = [0${texSeparator(lang)} x_p i + y_p j + z_p k] = ${texQuaternion([0, point[0], point[1], point[2]], lang)}\\\\[4pt]`,
    `&qpq^{-1} = \\begin{bmatrix}${symbolic}\\end{bmatrix}${column(['0', 'x_p', 'y_p', 'z_p'])}\\\\[4pt]`,
    `&\\phantom{qpq^{-1}} = \\begin{bmatrix}${numeric}\\end{bmatrix}${column(['0', ...Array.from(point, (v) => n(v))])} = ${column(['0', ...Array.from(rotated, (v) => n(v, size))])}`,
    '\\end{aligned}',
  ].join('\n')
}

/** A number in TeX: "-2", "0{,}5" in Polish, "1.2\cdot 10^{-5}", "12\,345{,}5" (TeX's thin space between groups). */
export function texNumber(value: number, lang: Lang): string {
  const text = displayNumber(value, lang).replace(/\u2212/g, '-')
  const scientific = /^(-?[\d.,]+)·10(.*)$/.exec(text)
  const fromSuperscript = (s: string): string =>
    s.replace(/[⁻⁰¹²³⁴⁵⁶⁷⁸⁹]/g, (ch) => String('⁻⁰¹²³⁴⁵⁶⁷⁸⁹'.indexOf(ch) - 1).replace('-1', '-'))
  const body = scientific ? `${scientific[1]}\\cdot 10^{${fromSuperscript(scientific[2])}}` : text
  return body.replace(/,/g, '{,}').replace(/\u202f/g, '\\,')
}

/** A factor in a product: negative numbers in parentheses, as the slide writes them. */
function factor(value: number, lang: Lang): string {
  const t = texNumber(value, lang)
  return t.startsWith('-') ? `(${t})` : t
}

/** xi + yj + zk in TeX, zero terms left out. */
function texVectorPart(v: ArrayLike<number>, lang: Lang): string {
  const names = ['i', 'j', 'k']
  let out = ''
  for (let index = 0; index < 3; index++) {
    const text = texNumber(Math.abs(v[index]), lang)
    if (text === '0') continue
    const coefficient = text === '1' ? '' : text
    const negative = v[index] < 0
    out +=
      out === ''
        ? `${negative ? '-' : ''}${coefficient}${names[index]}`
        : ` ${negative ? '-' : '+'} ${coefficient}${names[index]}`
  }
  return out === '' ? '0' : out
}

/** The names in a product "first · second", e.g. ['a', 'b'] for qa·qb, ['b', 'a'] for qb·qa. */
export type FactorNames = readonly [string, string]

/**
 * The product worked as the slide works it (lecture, "Kwaterniony", the qa qb example):
 * s = s_a s_b − a·b with the numbers, a × b in its determinant form, then v = s_a b + s_b a + a × b.
 */
export function productTex(steps: ProductSteps, names: FactorNames, lang: Lang): string {
  const [p, q] = names
  const [sa, ax, ay, az] = steps.a
  const [sb, bx, by, bz] = steps.b
  const f = (v: number): string => factor(v, lang)
  const n = (v: number): string => texNumber(v, lang)
  const bold = (name: string): string => `\\mathbf{${name}}`
  // Juxtaposition for parenthesized factors, as the slide writes (−2)(−2); a dot between two plain numbers.
  const times = (x: number, y: number): string => {
    const left = f(x)
    const right = f(y)
    return left.endsWith(')') || right.startsWith('(') ? `${left}${right}` : `${left}\\cdot ${right}`
  }
  const dotSum = `${times(ax, bx)} + ${times(ay, by)} + ${times(az, bz)}`
  const group = (v: ArrayLike<number>): string => `(${texVectorPart(v, lang)})`
  const P = bold(p)
  const Q = bold(q)
  // One step or one term a line, so that the steps fit a cell beside the other product (and a phone).
  return [
    '\\begin{aligned}',
    `s &= s_${p} s_${q} - ${P}\\cdot ${Q}\\\\`,
    `&= ${times(sa, sb)} - \\big(${dotSum}\\big)\\\\`,
    `&= ${n(steps.scalarProduct)} - ${f(steps.dot)} = ${n(steps.scalar)}\\\\[4pt]`,
    `${P}\\times ${Q} &= \\big(${times(ay, bz)} - ${times(az, by)}\\big)i\\\\`,
    `&\\quad - \\big(${times(ax, bz)} - ${times(az, bx)}\\big)j\\\\`,
    `&\\quad + \\big(${times(ax, by)} - ${times(ay, bx)}\\big)k\\\\`,
    `&= ${texVectorPart(steps.cross, lang)}\\\\[4pt]`,
    `${bold('v')} &= s_${p}${Q} + s_${q}${P} + ${P}\\times ${Q}\\\\`,
    `&= ${f(sa)}(${texVectorPart(steps.b.slice(1), lang)}) + ${f(sb)}(${texVectorPart(steps.a.slice(1), lang)})\\\\`,
    `&\\quad + ${group(steps.cross)}\\\\`,
    `&= ${group(steps.saB)} + ${group(steps.sbA)}\\\\`,
    `&\\quad + ${group(steps.cross)}\\\\`,
    `&= ${texVectorPart(steps.vector, lang)}\\\\[4pt]`,
    `q_${p} q_${q} &= [${n(steps.scalar)}${texSeparator(lang)}\\ ${texVectorPart(steps.vector, lang)}]`,
    '\\end{aligned}',
  ].join('\n')
}

/** The lecture's matrix form: productMatrix(first) · second = first·second, with the numbers. */
export function productMatrixTex(
  matrix: readonly number[],
  second: ArrayLike<number>,
  product: ArrayLike<number>,
  lang: Lang,
): string {
  const n = (v: number): string => texNumber(v, lang)
  const rows = [0, 1, 2, 3]
    .map((r) =>
      matrix
        .slice(4 * r, 4 * r + 4)
        .map(n)
        .join(' & '),
    )
    .join('\\\\ ')
  const column = (v: ArrayLike<number>): string =>
    `\\begin{bmatrix}${Array.from(v, n).join('\\\\ ')}\\end{bmatrix}`
  return `\\begin{bmatrix}${rows}\\end{bmatrix}${column(second)} = ${column(product)}`
}
