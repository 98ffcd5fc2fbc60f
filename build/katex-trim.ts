import type { Plugin } from 'vite'
import { KATEX_CHARACTERS_OF, KATEX_DROPPED_METRICS, KATEX_KEPT_CHARACTERS } from './katex-fonts'

/** KaTeX's build that the app imports (katex/dist/katex.mjs): the only module this plugin rewrites. */
const KATEX_MODULE = /katex[\\/]dist[\\/]katex\.mjs$/

/** One font's table in KaTeX's `fontMetricsData`: its head, its body (one character a line) and its tail. */
const metricsTable = (name: string): RegExp => new RegExp(`(\\n  "${name}": \\{)(\\n[^]*?)(\\n  \\})`)

/**
 * Replaces what `pattern` finds in `code`, and throws if it finds nothing: the patterns follow the
 * layout of one KaTeX version (package.json pins it), and a new layout must fail the build, not ship KaTeX whole.
 */
function replaceOrThrow(code: string, pattern: RegExp, by: (...groups: string[]) => string): string {
  const next = code.replace(pattern, (...match: string[]) => by(...match))
  if (next === code) throw new Error(`trimKatex: ${pattern.source} was not found in KaTeX`)
  return next
}

/**
 * KaTeX carries every font's character metrics (a fifth of its code) and the SVG shapes of every stretchy
 * symbol. The single file cuts them to what it has glyphs for and what the app draws:
 * - the dropped fonts' metrics go: each table is left empty (asking for a font KaTeX has no table for at all
 *   throws, so the names stay);
 * - the kept fonts keep the metrics of the characters they are cut to (the Size fonts are kept whole);
 * - the stretchy shapes (build/katex-fonts.ts, KATEX_UNUSED_STRETCHY) go, and so do commutative diagrams and
 *   the options' command-line help.
 * A character outside them gets KaTeX's "no character metrics" warning and the page's font, as its glyph would
 * without the font.
 */
export function trimKatexSource(code: string): string {
  let out = code
  for (const name of KATEX_DROPPED_METRICS)
    out = replaceOrThrow(out, metricsTable(name), (_, head, _body, tail) => `${head}${tail}`)
  const keptOf = { ...KATEX_CHARACTERS_OF, 'KaTeX_Main-Regular': KATEX_KEPT_CHARACTERS }
  for (const [name, characters] of Object.entries(keptOf)) {
    const kept = new Set([...characters, ' '].map((c) => String(c.codePointAt(0))))
    out = replaceOrThrow(out, metricsTable(name.replace('KaTeX_', '')), (_, head, body, tail) => {
      const lines = body.split('\n').filter((line) => kept.has(/"(\d+)"/.exec(line)?.[1] ?? ''))
      return `${head}\n${lines.map((line) => line.replace(/,$/, '')).join(',\n')}${tail}`
    })
  }
  out = replaceOrThrow(out, /\nvar path = \{\n[^]*?\n\};/, () => '\nvar path = {};')
  out = replaceOrThrow(out, /\nvar katexImagesData = \{\n[^]*?\n\};/, () => '\nvar katexImagesData = {};')
  // Accented Latin letters typed as such (á, ö, …), which KaTeX would split into a letter and an accent:
  // the app's TeX has none (formula-fonts.test.ts).
  out = replaceOrThrow(out, /\nvar unicodeSymbols = \{\n[^]*?\n\};/, () => '\nvar unicodeSymbols = {};')
  // The options' help texts are for KaTeX's command line, never read in a browser.
  out = replaceOrThrow(out, /\nvar SETTINGS_SCHEMA = \{\n[^]*?\n\};/, (schema) =>
    schema.replace(/\n\s*(description|cli|cliDescription): [^\n]*(?=\n)/g, ''),
  )
  // Commutative diagrams ({CD}), which the app never writes either.
  return replaceOrThrow(
    out,
    /\nfunction parseCD\(parser\) \{\n[^]*?\n\}\n/,
    () => '\nfunction parseCD() {\n  throw new ParseError("{CD} is left out of this build");\n}\n',
  )
}

/** The single file's KaTeX, trimmed by trimKatexSource. */
export function trimKatex(): Plugin {
  return {
    name: 'animation-lab:katex-trim',
    enforce: 'pre',
    transform(code, id) {
      if (!KATEX_MODULE.test(id)) return null
      return { code: trimKatexSource(code), map: null }
    },
  }
}
