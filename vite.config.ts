/// <reference types="vitest/config" />
import { defineConfig, type Plugin, type Rollup } from 'vite'
import { viteSingleFile } from 'vite-plugin-singlefile'
import { readFile, writeFile } from 'node:fs/promises'
import { join } from 'node:path'

/**
 * KaTeX's CSS lists every font in woff2, woff and ttf. Every browser we target reads woff2,
 * so the single-file build keeps only that and inlines it (the other formats would triple
 * the file and never be fetched).
 */
function keepOnlyWoff2(): Plugin {
  return {
    name: 'animation-lab:katex-woff2-only',
    enforce: 'pre',
    transform(code, id) {
      if (!id.includes('katex') || !id.endsWith('.css')) return null
      return code.replace(/,\s*url\([^)]*\.(woff|ttf)\)\s*format\(["'](woff|truetype)["']\)/g, '')
    },
  }
}

/**
 * The single file carries KaTeX's fonts inside it, and they were 40% of its weight. The formulas the
 * app writes use four of KaTeX's twenty fonts, and a few hundred characters of those:
 * - Main (upright text, digits, operators), Math (italic letters), Size1–4 (large delimiters: kept whole,
 *   their pieces are chosen at run time), Main-Bold (\mathbf) and AMS (blackboard letters, ℍ);
 * - the others (Caligraphic, Fraktur, SansSerif, Script, Typewriter, the italic and bold-italic Main and
 *   Math) are never asked for: the app writes no \mathcal, \mathfrak, \mathsf, \mathscr, \texttt,
 *   \textit or \boldsymbol (tests/app/formula-fonts.test.ts checks the source for them).
 * So the kept fonts are cut to the characters below (subset-font, HarfBuzz's hb-subset), the others
 * dropped; a glyph outside the set would fall back to the page's font, never to a missing box.
 * Every kept font also loses its TrueType hinting (the instructions that snap outlines to the pixel grid at
 * small sizes: a quarter of each font's bytes). Chromium on macOS and Linux renders these fonts unhinted anyway,
 * and at formula sizes on Windows the difference is a fraction of a pixel.
 */
export const KATEX_KEPT_CHARACTERS = [
  // Printable ASCII: letters, digits, punctuation, brackets.
  ...Array.from({ length: 95 }, (_, i) => String.fromCharCode(32 + i)),
  // Greek, and the variants KaTeX maps \vartheta, \varphi, \epsilon to.
  ...Array.from({ length: 0x3c9 - 0x391 + 1 }, (_, i) => String.fromCharCode(0x391 + i)),
  'ϑϕϵϱϖ',
  // Operators, relations and symbols of the lecture's formulas.
  '−±∓×÷·∘∙√∞∂∇∑∏∫≈≠≡≤≥≪≫∈∉⊂⊆∪∩∧∨¬→←↔⇒⇐⇔↦…⋯⋮⋱′″‴‖∥⟨⟩⌊⌋⌈⌉°ℍℝℕℤℚℂ∅∀∃',
  // What KaTeX writes for \cdot, \ast, \mid and ~ (not the look-alikes above).
  '⋅∗∣\u00a0',
  // Accents and the combining marks KaTeX uses for \hat, \bar, \vec, \dot.
  'ˆˇ˘˙˚˜¯\u0300\u0301\u0302\u0303\u0304\u0306\u0307\u0308\u030a\u030c\u20d7',
].join('')

/** Fonts that hold letters only: KaTeX takes nothing else from them. */
const LETTERS = 'ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz'
const KATEX_CHARACTERS_OF: Record<string, string> = {
  // \mathbf{i}, \mathbf{v}: bold letters and digits.
  'KaTeX_Main-Bold': `${LETTERS}0123456789()[],.+−=`,
  // Italic letters of formulas: Latin and lowercase Greek (KaTeX sets capital Greek upright, in Main).
  'KaTeX_Math-Italic': `${LETTERS}${Array.from({ length: 0x3c9 - 0x3b1 + 1 }, (_, i) => String.fromCharCode(0x3b1 + i)).join('')}ϑϕϵϱϖ`,
  // Blackboard capitals (\mathbb{H}) and the AMS relations the lecture might use.
  'KaTeX_AMS-Regular': `${LETTERS.slice(0, 26)}≤≥≦≧∁∴∵`,
}

/** The Size fonts keep every glyph they have (their pieces are chosen at run time): only their hinting goes. */
const EVERY_BMP_CHARACTER = Array.from({ length: 0xffff }, (_, i) => String.fromCharCode(i + 1))
  .filter((c) => !/[\ud800-\udfff]/.test(c))
  .join('')

const KATEX_DROPPED_FONTS =
  /KaTeX_(Caligraphic|Fraktur|SansSerif|Script|Typewriter)|KaTeX_Main-(Italic|BoldItalic)|KaTeX_Math-BoldItalic/

/** The fonts dropped above, as KaTeX's metrics table names them. */
const KATEX_DROPPED_METRICS = [
  'Caligraphic-Regular',
  'Fraktur-Regular',
  'Main-BoldItalic',
  'Main-Italic',
  'Math-BoldItalic',
  'SansSerif-Bold',
  'SansSerif-Italic',
  'SansSerif-Regular',
  'Script-Regular',
  'Typewriter-Regular',
]

/**
 * Stretchy SVG shapes KaTeX draws for commands the app never writes (tests/app/formula-fonts.test.ts checks
 * the source): arrows over and under (\overrightarrow, \xrightarrow, …), \vec, \widehat, \widecheck,
 * \widetilde, braces (\overbrace, \underbrace), groups, line segments and \oiint. \sqrt and tall
 * delimiters draw theirs from other code, which stays.
 */
export const KATEX_UNUSED_STRETCHY =
  /\\(vec|over[a-z]*arrow|under[a-z]*arrow|x[A-Za-z]*(arrow|harpoon[a-z]*|equal|mapsto|hook[a-z]*)|wide(hat|check|tilde)|utilde|overbrace|underbrace|overgroup|undergroup|overlinesegment|underlinesegment|oiint|oiiint)\b|\{CD\}/

/**
 * KaTeX carries every font's character metrics (a fifth of its code) and the SVG shapes of every stretchy
 * symbol. The single file cuts them to what it has glyphs for and what the app draws:
 * - the dropped fonts' metrics go: each table is left empty (asking for a font KaTeX has no table for at all
 *   throws, so the names stay);
 * - the kept fonts keep the metrics of the characters they are cut to (the Size fonts are kept whole);
 * - the stretchy shapes above go, and so do commutative diagrams and the options' command-line help.
 * A character outside them gets KaTeX's "no character metrics" warning and the page's font, as its glyph would
 * without the font.
 */
function trimKatex(): Plugin {
  const table = (name: string): RegExp => new RegExp(`(\\n  "${name}": \\{)(\\n[^]*?)(\\n  \\})`)
  return {
    name: 'animation-lab:katex-trim',
    enforce: 'pre',
    transform(code, id) {
      if (!/katex[\\/]dist[\\/]katex\.mjs$/.test(id)) return null
      const replace = (out: string, pattern: RegExp, by: (...groups: string[]) => string): string => {
        const next = out.replace(pattern, (...match: string[]) => by(...match))
        if (next === out) throw new Error(`trimKatex: ${pattern.source} was not found in KaTeX`)
        return next
      }
      let out = code
      for (const name of KATEX_DROPPED_METRICS)
        out = replace(out, table(name), (_, head, _body, tail) => `${head}${tail}`)
      const keptOf = { ...KATEX_CHARACTERS_OF, 'KaTeX_Main-Regular': KATEX_KEPT_CHARACTERS }
      for (const [name, characters] of Object.entries(keptOf)) {
        const kept = new Set([...characters, ' '].map((c) => String(c.codePointAt(0))))
        out = replace(out, table(name.replace('KaTeX_', '')), (_, head, body, tail) => {
          const lines = body.split('\n').filter((line) => kept.has(/"(\d+)"/.exec(line)?.[1] ?? ''))
          return `${head}\n${lines.map((line) => line.replace(/,$/, '')).join(',\n')}${tail}`
        })
      }
      out = replace(out, /\nvar path = \{\n[^]*?\n\};/, () => '\nvar path = {};')
      out = replace(out, /\nvar katexImagesData = \{\n[^]*?\n\};/, () => '\nvar katexImagesData = {};')
      // Accented Latin letters typed as such (á, ö, …), which KaTeX would split into a letter and an accent:
      // the app's TeX has none (formula-fonts.test.ts).
      out = replace(out, /\nvar unicodeSymbols = \{\n[^]*?\n\};/, () => '\nvar unicodeSymbols = {};')
      // The options' help texts are for KaTeX's command line, never read in a browser.
      out = replace(out, /\nvar SETTINGS_SCHEMA = \{\n[^]*?\n\};/, (schema) =>
        schema.replace(/\n\s*(description|cli|cliDescription): [^\n]*(?=\n)/g, ''),
      )
      // Commutative diagrams ({CD}), which the app never writes either.
      out = replace(
        out,
        /\nfunction parseCD\(parser\) \{\n[^]*?\n\}\n/,
        () => '\nfunction parseCD() {\n  throw new ParseError("{CD} is left out of this build");\n}\n',
      )
      return { code: out, map: null }
    },
  }
}

function subsetKatexFonts(): Plugin {
  let outDir = 'dist-single'
  return {
    name: 'animation-lab:katex-font-subset',
    apply: 'build',
    enforce: 'post',
    configResolved(config) {
      outDir = config.build.outDir
    },
    async closeBundle() {
      const { default: subsetFont } = await import('subset-font')
      const file = join(outDir, 'index.html')
      let html = await readFile(file, 'utf8')
      const faces = [...html.matchAll(/@font-face\{[^}]*\}/g)].map((match) => match[0])
      for (const face of faces) {
        const family = /font-family:\s*(KaTeX_\w+)/.exec(face)?.[1]
        if (!family) continue
        const style = /font-style:\s*(\w+)/.exec(face)?.[1] ?? 'normal'
        const weight = /font-weight:\s*(\d+)/.exec(face)?.[1] ?? '400'
        const name = `${family}-${weight === '700' ? (style === 'italic' ? 'BoldItalic' : 'Bold') : style === 'italic' ? 'Italic' : 'Regular'}`
        if (KATEX_DROPPED_FONTS.test(name) || (family === 'KaTeX_Math' && weight === '700')) {
          html = html.replace(face, '')
          continue
        }
        const data = /base64,([A-Za-z0-9+/=]+)/.exec(face)?.[1]
        if (!data) continue
        const subset = await subsetFont(
          Buffer.from(data, 'base64'),
          family.startsWith('KaTeX_Size')
            ? EVERY_BMP_CHARACTER
            : (KATEX_CHARACTERS_OF[name] ?? KATEX_KEPT_CHARACTERS),
          { targetFormat: 'woff2', noHinting: true },
        )
        html = html.replace(face, face.replace(data, subset.toString('base64')))
      }
      await writeFile(file, html)
    },
  }
}

/**
 * In the single file every module is there from the start, so what the app loads on demand elsewhere (scenes,
 * panels, dialogs, the tour) is imported statically: a dynamic import inside one file would only add a loader
 * and a lazily run wrapper around each module (about 2 kB gzip over the app). `import('…')` of the app's own
 * modules becomes a promise of the module's namespace; the order the code runs in stays as it was written,
 * as the modules have no effects at import but their CSS, which the single file has in one sheet anyway.
 */
function staticImportsInOneFile(): Plugin {
  return {
    name: 'animation-lab:static-imports-in-one-file',
    enforce: 'post',
    transform(code, id) {
      if (!/[\\/]src[\\/].*\.ts$/.test(id)) return null
      const imports: string[] = []
      const out = code.replace(/\bimport\(\s*(["'])([^"'\n]+)\1\s*\)/g, (_, _quote, source: string) => {
        const name = `__module${imports.length}`
        imports.push(`import * as ${name} from ${JSON.stringify(source)};`)
        return `Promise.resolve(${name})`
      })
      if (imports.length === 0) return null
      return { code: `${imports.join('\n')}\n${out}`, map: null }
    },
  }
}

/**
 * Before a scene's first frame only its language's text is fetched. Each dictionary on that path (the shell's,
 * src/app/strings.ts, and every scene's strings.ts) is written as `defineStrings({ pl: {…}, en: {…} })`, where
 * the type keeps both languages' keys the same; in the built app each language's table becomes a module of
 * its own, and the dictionary an object that the shell fills with `loadLanguage(lang)` (src/app/i18n.ts)
 * before the shell's chrome, before each scene's mount and before a language switch. A scene's panel-strings.ts
 * (the panel's own text, where a scene has one: src/app/panel-translator.ts) is split the same way; only the
 * panel imports it, so its table loads after the first frame, and the scene awaits `loadLanguage` for it before
 * it builds the panel. A table that is not plain text (anything but string literals) is left as it is, with
 * both languages.
 * The dev server, the unit tests and the single file keep the source as written.
 */
const SPLIT_DICTIONARY = /[\\/]src[\\/](app[\\/]|scenes[\\/][^\\/]+[\\/](panel-)?)strings\.ts$/
const SPLIT_QUERY = '?strings='

interface AstNode {
  type: string
  start: number
  end: number
  [key: string]: unknown
}

function splitStringsByLanguage(): Plugin {
  const tables = new Map<string, string>()
  const isText = (node: AstNode): boolean =>
    (node.type === 'Literal' && typeof node.value === 'string') ||
    (node.type === 'TemplateLiteral' && (node.expressions as AstNode[]).length === 0) ||
    (node.type === 'BinaryExpression' &&
      node.operator === '+' &&
      isText(node.left as AstNode) &&
      isText(node.right as AstNode))
  const table = (node: AstNode | undefined): boolean =>
    node?.type === 'ObjectExpression' &&
    (node.properties as AstNode[]).every(
      (p) => p.type === 'Property' && !p.computed && !p.method && isText(p.value as AstNode),
    )
  return {
    name: 'animation-lab:split-strings',
    apply: 'build',
    resolveId(source) {
      return source.includes(SPLIT_QUERY) ? source : null
    },
    load(id) {
      return id.includes(SPLIT_QUERY) ? `export default ${tables.get(id)};\n` : null
    },
    transform(code, id) {
      if (!SPLIT_DICTIONARY.test(id)) return null
      const calls: AstNode[] = []
      const visit = (node: unknown): void => {
        if (!node || typeof node !== 'object') return
        if (Array.isArray(node)) return node.forEach(visit)
        const n = node as AstNode
        if (
          n.type === 'CallExpression' &&
          (n.callee as AstNode).type === 'Identifier' &&
          (n.callee as { name: string }).name === 'defineStrings'
        )
          calls.push(n)
        for (const value of Object.values(n)) if (value && typeof value === 'object') visit(value)
      }
      visit(this.parse(code))
      let out = code
      let split = 0
      for (const call of calls.sort((a, b) => b.start - a.start)) {
        const [arg] = call.arguments as AstNode[]
        if (arg?.type !== 'ObjectExpression') continue
        const languages = new Map(
          (arg.properties as AstNode[]).map((p) => [(p.key as { name?: string }).name, p.value as AstNode]),
        )
        if (languages.size !== 2 || !table(languages.get('pl')) || !table(languages.get('en'))) continue
        const loaders = ['pl', 'en'].map((lang) => {
          const module = `${id}${SPLIT_QUERY}${lang}&n=${call.start}`
          const value = languages.get(lang)!
          tables.set(module, code.slice(value.start, value.end))
          return `${lang}: () => import(${JSON.stringify(module)})`
        })
        out = `${out.slice(0, call.start)}__lazyStrings({ ${loaders.join(', ')} })${out.slice(call.end)}`
        split++
      }
      if (split === 0) return null
      const i18n = join(import.meta.dirname, 'src', 'app', 'i18n.ts')
      return {
        code: `import { lazyStrings as __lazyStrings } from ${JSON.stringify(i18n)};\n${out}`,
        map: null,
      }
    },
  }
}

/**
 * A dynamic import preloads the chunks it needs (`__vite__mapDeps`, a list of file names in the importing chunk).
 * The chunks the importing chunk imports statically, directly or not, are loaded before it runs, so listing them
 * again only adds their names (a hashed name gzips badly) to a chunk fetched before the first frame: each scene
 * chunk listed the shell's chunk, the math core and the formats for its panel. This drops them from the list.
 * The HTML's own preload tags (host index.html, no chunk) are left as they are.
 */
function preloadOnlyWhatIsMissing(): {
  plugin: Plugin
  resolveDependencies: (file: string, deps: string[], context: { hostId: string }) => string[]
} {
  let bundle: Rollup.OutputBundle | null = null
  return {
    plugin: {
      name: 'animation-lab:preload-only-what-is-missing',
      apply: 'build',
      // Runs before Vite's own generateBundle (vite:build-import-analysis, a post plugin), which asks below.
      generateBundle(_options, output) {
        bundle = output
      },
    },
    resolveDependencies(_file, deps, { hostId }) {
      if (!bundle) throw new Error('preloadOnlyWhatIsMissing: the bundle is not known yet')
      const loaded = new Set<string>()
      const visit = (name: string): void => {
        const chunk = bundle?.[name]
        if (loaded.has(name) || chunk?.type !== 'chunk') return
        loaded.add(name)
        chunk.imports.forEach(visit)
      }
      visit(hostId)
      return deps.filter((dep) => !loaded.has(dep))
    },
  }
}

/**
 * The preview server (and so every browser test) serves the app under the strict policy a
 * course platform may use: scripts only from the same origin, no eval, nothing from elsewhere.
 */
export const CONTENT_SECURITY_POLICY = [
  "default-src 'self'",
  "script-src 'self'",
  // No 'unsafe-inline': style attributes are blocked, so the app styles with classes and the CSSOM.
  "style-src 'self'",
  "img-src 'self' data: blob:",
  "font-src 'self' data:",
  "connect-src 'self'",
  "object-src 'none'",
  "base-uri 'self'",
  'frame-ancestors *',
].join('; ')

export default defineConfig(({ mode }) => {
  const single = mode === 'single'
  const preload = preloadOnlyWhatIsMissing()
  return {
    // Relative paths: the build runs from any folder of a static server.
    base: './',
    build: single
      ? {
          outDir: 'dist-single',
          assetsInlineLimit: 100_000_000,
          cssCodeSplit: false,
          chunkSizeWarningLimit: 4000,
        }
      : {
          outDir: 'dist',
          chunkSizeWarningLimit: 800,
          // The home cards' pictures are files of their own: inlined they were 2 kB of every page's first script.
          assetsInlineLimit: (file: string) => (file.endsWith('.svg') ? false : undefined),
          // The browsers the app supports all preload modules themselves.
          modulePreload: { polyfill: false, resolveDependencies: preload.resolveDependencies },
          // three.js as one chunk: split in two (its core and the WebGL renderer, which every scene loads
          // together) it gzips 1.2 kB larger.
          rolldownOptions: {
            output: {
              codeSplitting: { groups: [{ name: 'three', test: /node_modules[\\/]three[\\/]build[\\/]/ }] },
            },
          },
        },
    plugins: single
      ? [
          keepOnlyWoff2(),
          trimKatex(),
          staticImportsInOneFile(),
          viteSingleFile({ removeViteModuleLoader: true }),
          subsetKatexFonts(),
        ]
      : [splitStringsByLanguage(), preload.plugin],
    server: { host: '127.0.0.1' },
    preview: {
      host: '127.0.0.1',
      port: 4173,
      strictPort: true,
      headers: { 'Content-Security-Policy': CONTENT_SECURITY_POLICY },
    },
    test: {
      include: ['tests/**/*.test.ts'],
      environment: 'node',
      setupFiles: ['tests/setup.ts'],
      // vitest's 5 s default sat too near the heaviest property tests on a loaded machine (issue 15). Measured on this
      // 2-core machine at a load average of 8–10 (722 tests, one vitest run): the slowest test without a limit of its
      // own took 1.55 s (math/basics' Into variants), the next ones 0.8–1.35 s. A load of 12–20 slows CPU-bound tests
      // up to ~4× (issue 15 saw the moon's 0.9 s tests reach ~5 s), so ~6.2 s; 20 s is over 3× that. Tests that are
      // heavier still (moon status, KaTeX format, the moon's long runs) keep their own, longer limits.
      testTimeout: 20_000,
    },
  }
})
