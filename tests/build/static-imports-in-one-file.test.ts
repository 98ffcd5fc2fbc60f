/** build/static-imports-in-one-file.ts: each dynamic import of the app's modules becomes a static one. */
import { describe, expect, it } from 'vitest'
import { staticImports, staticImportsInOneFile } from '../../build/static-imports-in-one-file'

const transform = staticImportsInOneFile().transform as (code: string, id: string) => { code: string } | null

describe('staticImports', () => {
  it('hoists each import(…) to a namespace import and resolves it at once, in order', () => {
    const code = [
      "const panel = () => import('./panel')",
      'const strings = await import( "../app/strings" )',
    ].join('\n')
    expect(staticImports(code)).toBe(
      [
        'import * as __module0 from "./panel";',
        'import * as __module1 from "../app/strings";',
        'const panel = () => Promise.resolve(__module0)',
        'const strings = await Promise.resolve(__module1)',
      ].join('\n'),
    )
  })
  it('returns null for a module without a dynamic import, and keeps a computed one as it is', () => {
    expect(staticImports("import { a } from './a'\nexport const b = a")).toBeNull()
    expect(staticImports('const m = import(name)')).toBeNull()
  })
  it('what it writes runs: the promise gives the module namespace', async () => {
    const code = staticImports("export const load = () => import('node:path')")!
    const url = `data:text/javascript,${encodeURIComponent(code)}`
    const { load } = (await import(/* @vite-ignore */ url)) as { load: () => Promise<{ sep: string }> }
    const path = await import('node:path')
    expect((await load()).sep).toBe(path.sep)
  })
})

describe('staticImportsInOneFile', () => {
  it('rewrites the app’s TypeScript modules only', () => {
    const code = "export const f = () => import('./x')"
    expect(transform(code, '/app/src/scenes/moon/index.ts')?.code).toContain('Promise.resolve(__module0)')
    expect(transform(code, '/app/node_modules/three/build/three.module.js')).toBeNull()
    expect(transform(code, '/app/src/ui/style.css')).toBeNull()
  })
})
