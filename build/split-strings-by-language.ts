import { join } from 'node:path'
import type { Plugin } from 'vite'

/**
 * Before a scene's first frame only its language's text is fetched. Each dictionary on that path (the shell's,
 * src/app/strings.ts, and every scene's strings.ts) is written as `defineStrings({ pl: {…}, en: {…} })`, where
 * the type keeps both languages' keys the same; in the built app each language's table becomes a module of
 * its own, and the dictionary an object that the shell fills with `loadLanguage(lang)` (src/ui/i18n.ts)
 * before the shell's chrome, before each scene's mount and before a language switch. A scene's panel-strings.ts
 * (the panel's own text, where a scene has one: src/app/panel-translator.ts) is split the same way; only the
 * panel imports it, so its table loads after the first frame, and the scene awaits `loadLanguage` for it before
 * it builds the panel. A table that is not plain text (anything but string literals) is left as it is, with
 * both languages.
 * The dev server, the unit tests and the single file keep the source as written.
 */
const SPLIT_DICTIONARY = /[\\/]src[\\/](app[\\/]|scenes[\\/][^\\/]+[\\/](panel-)?)strings\.ts$/
const SPLIT_QUERY = '?strings='
const I18N_MODULE = join(import.meta.dirname, '..', 'src', 'ui', 'i18n.ts')

interface AstNode {
  type: string
  start: number
  end: number
  [key: string]: unknown
}

const isText = (node: AstNode): boolean =>
  (node.type === 'Literal' && typeof node.value === 'string') ||
  (node.type === 'TemplateLiteral' && (node.expressions as AstNode[]).length === 0) ||
  (node.type === 'BinaryExpression' &&
    node.operator === '+' &&
    isText(node.left as AstNode) &&
    isText(node.right as AstNode))

/** An object literal of plain text only: `{ key: 'text', … }`. */
const isTextTable = (node: AstNode | undefined): boolean =>
  node?.type === 'ObjectExpression' &&
  (node.properties as AstNode[]).every(
    (p) => p.type === 'Property' && !p.computed && !p.method && isText(p.value as AstNode),
  )

function defineStringsCalls(program: unknown): AstNode[] {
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
  visit(program)
  return calls
}

/**
 * The module `id` with each `defineStrings({ pl: {…}, en: {…} })` of plain text replaced by a lazy dictionary,
 * and the modules of its tables (by id, each `export default {…}`); null when nothing is split.
 */
export function splitDictionaries(
  code: string,
  id: string,
  parse: (code: string) => unknown,
): { code: string; tables: Map<string, string> } | null {
  const tables = new Map<string, string>()
  let out = code
  for (const call of defineStringsCalls(parse(code)).sort((a, b) => b.start - a.start)) {
    const [arg] = call.arguments as AstNode[]
    if (arg?.type !== 'ObjectExpression') continue
    const languages = new Map(
      (arg.properties as AstNode[]).map((p) => [(p.key as { name?: string }).name, p.value as AstNode]),
    )
    if (languages.size !== 2 || !isTextTable(languages.get('pl')) || !isTextTable(languages.get('en')))
      continue
    const loaders = ['pl', 'en'].map((lang) => {
      const module = `${id}${SPLIT_QUERY}${lang}&n=${call.start}`
      const value = languages.get(lang)!
      tables.set(module, `export default ${code.slice(value.start, value.end)};\n`)
      return `${lang}: () => import(${JSON.stringify(module)})`
    })
    out = `${out.slice(0, call.start)}__lazyStrings({ ${loaders.join(', ')} })${out.slice(call.end)}`
  }
  if (tables.size === 0) return null
  return {
    code: `import { lazyStrings as __lazyStrings } from ${JSON.stringify(I18N_MODULE)};\n${out}`,
    tables,
  }
}

/** Splits the dictionaries on the first frame's path by language (splitDictionaries). */
export function splitStringsByLanguage(): Plugin {
  const tables = new Map<string, string>()
  return {
    name: 'animation-lab:split-strings',
    apply: 'build',
    resolveId(source) {
      return source.includes(SPLIT_QUERY) ? source : null
    },
    load(id) {
      return id.includes(SPLIT_QUERY) ? (tables.get(id) ?? null) : null
    },
    transform(code, id) {
      if (!SPLIT_DICTIONARY.test(id)) return null
      const split = splitDictionaries(code, id, (source) => this.parse(source))
      if (!split) return null
      for (const [module, table] of split.tables) tables.set(module, table)
      return { code: split.code, map: null }
    },
  }
}
