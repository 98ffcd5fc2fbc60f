import type { Plugin, Rollup } from 'vite'

type ResolveDependencies = (file: string, deps: string[], context: { hostId: string }) => string[]

/**
 * The chunks that `deps` lists and that are not already loaded with `hostId`: those it imports statically,
 * directly or not, are fetched before it runs.
 */
export function missingDependencies(bundle: Rollup.OutputBundle, hostId: string, deps: string[]): string[] {
  const loaded = new Set<string>()
  const visit = (name: string): void => {
    const chunk = bundle[name]
    if (loaded.has(name) || chunk?.type !== 'chunk') return
    loaded.add(name)
    chunk.imports.forEach(visit)
  }
  visit(hostId)
  return deps.filter((dep) => !loaded.has(dep))
}

/**
 * A dynamic import preloads the chunks it needs (`__vite__mapDeps`, a list of file names in the importing chunk).
 * The chunks the importing chunk imports statically, directly or not, are loaded before it runs, so listing them
 * again only adds their names (a hashed name gzips badly) to a chunk fetched before the first frame: each scene
 * chunk listed the shell's chunk, the math core and the formats for its panel. This drops them from the list.
 * The HTML's own preload tags (host index.html, no chunk) are left as they are.
 * The plugin learns the bundle; `resolveDependencies` goes to `build.modulePreload`.
 */
export function preloadOnlyWhatIsMissing(): { plugin: Plugin; resolveDependencies: ResolveDependencies } {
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
      return missingDependencies(bundle, hostId, deps)
    },
  }
}
