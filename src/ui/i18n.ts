/**
 * Two complete languages: Polish (the lecture's own) and English.
 *
 * Each dictionary is defined with `defineStrings`, whose type forces the Polish and the
 * English tables to have the same keys. tests/app/i18n.test.ts checks every dictionary in
 * src/ for the same keys and no empty strings at run time as well.
 */
export type Lang = 'pl' | 'en'
export const LANGS: readonly Lang[] = ['pl', 'en']

export interface Strings<K extends string> {
  pl: Record<K, string>
  en: Record<K, string>
}

export function defineStrings<K extends string>(strings: Strings<K>): Strings<K> {
  return strings
}

type TableLoader = () => Promise<{ default: Record<string, string> }>

/** Dictionaries whose languages load on demand, and how to load each language's table. */
const lazyDictionaries: {
  strings: Partial<Strings<string>>
  load: Record<Lang, TableLoader>
  /** A table on its way (asked for by `preferLanguage` or `loadLanguage`). */
  loading: Partial<Record<Lang, Promise<void>>>
}[] = []
/** The language whose table each dictionary starts to fetch as soon as its module is evaluated. */
let preferred: Lang | null = null

function fetchTable(dictionary: (typeof lazyDictionaries)[number], lang: Lang): Promise<void> {
  const { strings, load, loading } = dictionary
  if (strings[lang]) return Promise.resolve()
  return (loading[lang] ??= load[lang]().then(
    (module) => {
      strings[lang] ??= module.default
    },
    (error: unknown) => {
      delete loading[lang] // a later call tries again
      throw error
    },
  ))
}

/**
 * What `defineStrings(…)` becomes in the built app (build/split-strings-by-language.ts): a dictionary
 * whose tables arrive with `loadLanguage`. Never called from the source: only the code that plugin writes imports it.
 * @public
 */
export function lazyStrings(load: Record<Lang, TableLoader>): Strings<string> {
  const strings: Partial<Strings<string>> = {}
  const dictionary = { strings, load, loading: {} }
  lazyDictionaries.push(dictionary)
  // Its table is fetched beside the rest of the scene's code, not after it (loadLanguage awaits the same promise).
  if (preferred) fetchTable(dictionary, preferred).catch(() => undefined)
  return strings as Strings<string>
}

/**
 * Loads `lang`'s table of every dictionary that has been evaluated and not yet got it. The shell waits for it
 * before its chrome, before each scene's mount (the scene's module is evaluated by then) and before it
 * switches the language. With the source as written (dev server, unit tests, the single file) there is
 * nothing to load.
 */
export async function loadLanguage(lang: Lang): Promise<void> {
  await Promise.all(lazyDictionaries.map((dictionary) => fetchTable(dictionary, lang)))
}

/**
 * The page's language, told as early as it is known: every dictionary evaluated from now on starts to fetch its
 * table in `lang` at once, and those evaluated already start now. A language switch calls `loadLanguage` as before.
 */
export function preferLanguage(lang: Lang): void {
  preferred = lang
  for (const dictionary of lazyDictionaries) fetchTable(dictionary, lang).catch(() => undefined)
}

/**
 * A translator for one dictionary in one language. `{name}` placeholders are filled from `vars`; a number
 * is written as the language writes it (the true minus "−", Polish's decimal comma), never as JavaScript
 * prints it ("-90", "0.25"). Format a number yourself where it needs fixed decimals.
 */
export type Translate<K extends string> = (key: K, vars?: Record<string, string | number>) => string

export function translator<K extends string>(strings: Strings<K>, lang: Lang): Translate<K> {
  return (key, vars) => {
    // Looked up at each call: in the built app a table may arrive after the translator is made (loadLanguage).
    let text = strings[lang]?.[key] ?? strings.en?.[key] ?? key
    if (vars)
      for (const [name, value] of Object.entries(vars))
        text = text.split(`{${name}}`).join(typeof value === 'number' ? writeNumber(value, lang) : value)
    return text
  }
}

/** A number in a sentence: as many decimals as it has (up to 6), the true minus, the language's decimal mark. */
export function writeNumber(value: number, lang: Lang): string {
  if (!Number.isFinite(value)) return formatNumber(value, lang)
  if (value !== 0 && (Math.abs(value) >= 1e7 || Math.abs(value) < 1e-6)) return formatNumber(value, lang, 3)
  let text = String(Number(value.toFixed(6)))
  if (text === '-0') text = '0'
  text = groupDigits(text).replace(/^-/, '\u2212')
  return lang === 'pl' ? text.replace('.', ',') : text
}

/** The space between groups of three digits: narrow and non-breaking, so "10 000" never splits across lines. */
const DIGIT_GROUP_SEPARATOR = '\u202f'

/**
 * Groups the integer digits of a plain decimal ("-720000.5") in threes from five digits on: "720 000,5", "10 000",
 * but "1000" and "9999" stay whole (Polish style, PN-EN ISO 80000-1 and the SI brochure alike; the English text of
 * the app writes the same, "1000 km", "10 000 km").
 */
export function groupDigits(text: string): string {
  const match = /^(-?)(\d+)(.*)$/.exec(text)
  if (!match || match[2].length < 5) return text
  return match[1] + match[2].replace(/\B(?=(\d{3})+$)/g, DIGIT_GROUP_SEPARATOR) + match[3]
}

export function isLang(value: unknown): value is Lang {
  return value === 'pl' || value === 'en'
}

const STORAGE_KEY = 'animation-lab:lang'

/** `?lang=` (in the page query or in the hash query) wins, then the remembered choice, then the browser. */
export function chooseLang(
  params: URLSearchParams,
  storage: Pick<Storage, 'getItem'> | null,
  browserLang: string,
): Lang {
  const fromUrl = params.get('lang')
  if (isLang(fromUrl)) return fromUrl
  try {
    const remembered = storage?.getItem(STORAGE_KEY)
    if (isLang(remembered)) return remembered
  } catch {
    // Storage can be blocked (sandboxed iframes); fall through.
  }
  return browserLang.toLowerCase().startsWith('pl') ? 'pl' : 'en'
}

export function rememberLang(lang: Lang, storage: Pick<Storage, 'setItem'> | null): void {
  try {
    storage?.setItem(STORAGE_KEY, lang)
  } catch {
    // Not remembering is harmless.
  }
}

const SUPERSCRIPT: Record<string, string> = {
  '-': '⁻',
  '0': '⁰',
  '1': '¹',
  '2': '²',
  '3': '³',
  '4': '⁴',
  '5': '⁵',
  '6': '⁶',
  '7': '⁷',
  '8': '⁸',
  '9': '⁹',
}

/**
 * Formats a number for display in the UI language: `digits` decimals, scientific notation
 * (1.23·10⁻⁵) for very small or very large magnitudes, a true minus sign, and a decimal comma
 * in Polish. NaN shows as "—" and infinities as "∞", so garbage never reads as a number.
 */
export function formatNumber(value: number, lang: Lang, digits = 3): string {
  if (Number.isNaN(value)) return '—'
  if (!Number.isFinite(value)) return value > 0 ? '∞' : '−∞'
  const magnitude = Math.abs(value)
  let text: string
  if (magnitude !== 0 && (magnitude < 10 ** -digits || magnitude >= 1e7)) {
    const [mantissa, exponent] = value.toExponential(Math.max(1, digits - 1)).split('e')
    const power = String(Number(exponent)).replace(/./g, (ch) => SUPERSCRIPT[ch] ?? ch)
    text = `${mantissa}·10${power}`
  } else {
    text = value.toFixed(digits)
    if (Number(text) === 0) text = (0).toFixed(digits) // no "-0.000"
    text = groupDigits(text)
  }
  text = text.replace(/^-/, '−')
  return lang === 'pl' ? text.replace('.', ',') : text
}

/** Parses a number typed by a person: accepts a decimal comma and a true minus sign; returns NaN otherwise. */
export function parseNumber(text: string): number {
  const cleaned = text
    .trim()
    .replace(/(?<=\d)[ \u00a0\u202f](?=\d{3}(?!\d))/g, '') // digit groups as the app writes them: "10 000"
    .replace(/\u2212/g, '-')
    .replace(',', '.')
  if (!/^[-+]?(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?$/.test(cleaned)) return NaN
  return Number(cleaned)
}
