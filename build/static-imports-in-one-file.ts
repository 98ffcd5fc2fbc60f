import type { Plugin } from 'vite'

/** The app's own TypeScript modules (not node_modules): the only ones whose dynamic imports become static. */
const APP_MODULE = /[\\/]src[\\/].*\.ts$/

/** `import('…')` with a literal specifier. */
const DYNAMIC_IMPORT = /\bimport\(\s*(["'])([^"'\n]+)\1\s*\)/g

/** Rewrites every `import('x')` in `code` as a promise of a namespace imported statically; null when none. */
export function staticImports(code: string): string | null {
  const imports: string[] = []
  const out = code.replace(DYNAMIC_IMPORT, (_, _quote, source: string) => {
    const name = `__module${imports.length}`
    imports.push(`import * as ${name} from ${JSON.stringify(source)};`)
    return `Promise.resolve(${name})`
  })
  return imports.length === 0 ? null : `${imports.join('\n')}\n${out}`
}

/**
 * In the single file every module is there from the start, so what the app loads on demand elsewhere (scenes,
 * panels, dialogs, the tour) is imported statically: a dynamic import inside one file would only add a loader
 * and a lazily run wrapper around each module (about 2 kB gzip over the app). `import('…')` of the app's own
 * modules becomes a promise of the module's namespace; the order the code runs in stays as it was written,
 * as the modules have no effects at import but their CSS, which the single file has in one sheet anyway.
 */
export function staticImportsInOneFile(): Plugin {
  return {
    name: 'animation-lab:static-imports-in-one-file',
    enforce: 'post',
    transform(code, id) {
      if (!APP_MODULE.test(id)) return null
      const out = staticImports(code)
      return out === null ? null : { code: out, map: null }
    },
  }
}
