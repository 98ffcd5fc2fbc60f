/**
 * build/split-strings-by-language.ts on the app's own dictionaries: each language's table module must hold
 * exactly what the source's dictionary holds for that language (the source, imported as written, is the oracle).
 */
import { existsSync, readFileSync, readdirSync } from 'node:fs'
import { join } from 'node:path'
import { parseAst, transformWithOxc } from 'vite'
import { describe, expect, it } from 'vitest'
import { splitDictionaries, splitStringsByLanguage } from '../../build/split-strings-by-language'

const ROOT = process.cwd()
const DICTIONARIES = [
  'src/app/strings.ts',
  ...readdirSync('src/scenes').flatMap((scene) =>
    ['strings.ts', 'panel-strings.ts'].map((file) => `src/scenes/${scene}/${file}`),
  ),
].filter((path) => existsSync(path))

/** What the plugin sees: the module after TypeScript is stripped. */
const asJavaScript = async (path: string): Promise<string> =>
  (await transformWithOxc(readFileSync(path, 'utf8'), join(ROOT, path))).code

const evaluate = async (module: string): Promise<Record<string, string>> =>
  (
    (await import(/* @vite-ignore */ `data:text/javascript,${encodeURIComponent(module)}`)) as {
      default: Record<string, string>
    }
  ).default

type Dictionary = { pl: Record<string, string>; en: Record<string, string> }
const isDictionary = (value: unknown): value is Dictionary =>
  typeof value === 'object' && value !== null && 'pl' in value && 'en' in value

describe('splitDictionaries on the app’s dictionaries', () => {
  it.each(DICTIONARIES)('%s: every language table loads exactly the source’s table', async (path) => {
    const id = join(ROOT, path)
    const split = splitDictionaries(await asJavaScript(path), id, parseAst)!
    expect(split, 'a dictionary on the first frame’s path is split').not.toBeNull()
    const source = Object.values(await import(/* @vite-ignore */ id)).filter(isDictionary)
    const tables = { pl: [] as Record<string, string>[], en: [] as Record<string, string>[] }
    for (const [module, table] of split.tables) {
      const lang = /\?strings=(pl|en)&n=\d+$/.exec(module)?.[1] as 'pl' | 'en'
      expect(module.startsWith(`${id}?strings=`)).toBe(true)
      tables[lang].push(await evaluate(table))
    }
    expect(tables.pl.length).toBe(tables.en.length)
    // Every split table is one of the source's dictionaries, in its language.
    for (const lang of ['pl', 'en'] as const)
      for (const table of tables[lang]) expect(source.map((d) => d[lang])).toContainEqual(table)
    expect(split.code).toMatch(/^import \{ lazyStrings as __lazyStrings \} from "([^"]+)";\n/)
    expect(existsSync(/from "([^"]+)"/.exec(split.code)![1])).toBe(true)
    expect(
      split.code.match(/__lazyStrings\(\{ pl: \(\) => import\("[^"]+"\), en: \(\) => import\("[^"]+"\) \}\)/g)
        ?.length,
    ).toBe(tables.pl.length)
  })
})

describe('splitDictionaries', () => {
  const id = '/app/src/scenes/demo/strings.ts'
  it('leaves a dictionary whose text is not plain literals, or that is not two languages', () => {
    const computed = "const n = 3\nexport const s = defineStrings({ pl: { a: 'x' + n }, en: { a: 'y' } })"
    expect(splitDictionaries(computed, id, parseAst)).toBeNull()
    const one = "export const s = defineStrings({ pl: { a: 'x' } })"
    expect(splitDictionaries(one, id, parseAst)).toBeNull()
  })
  it('joins text written as a sum of literals and templates without placeholders', async () => {
    const code = "export const s = defineStrings({ pl: { a: 'x' + `y` }, en: { a: 'z' } })"
    const tables = [...splitDictionaries(code, id, parseAst)!.tables.values()]
    expect(await Promise.all(tables.map(evaluate))).toEqual([{ a: 'xy' }, { a: 'z' }])
  })
})

describe('splitStringsByLanguage', () => {
  it('serves the tables it split under their own ids, and splits only the dictionaries on the first frame’s path', () => {
    const plugin = splitStringsByLanguage()
    const context = { parse: (code: string) => parseAst(code) }
    const hook = <K extends 'transform' | 'resolveId' | 'load'>(name: K) =>
      (plugin[name] as (this: typeof context, ...args: unknown[]) => unknown).bind(context)
    const code = "export const s = defineStrings({ pl: { a: 'tak' }, en: { a: 'yes' } })"
    expect(hook('transform')(code, '/app/src/ui/strings.ts')).toBeNull()
    const out = hook('transform')(code, '/app/src/scenes/demo/strings.ts') as { code: string }
    const [pl] = /import\("([^"]+\?strings=pl[^"]*)"\)/.exec(out.code)!.slice(1)
    expect(hook('resolveId')(pl)).toBe(pl)
    expect(hook('load')(pl)).toBe("export default { a: 'tak' };\n")
    expect(hook('resolveId')('./view')).toBeNull()
  })
})
