/** build/preload-only-what-is-missing.ts on a bundle written by hand. */
import type { Rollup } from 'vite'
import { describe, expect, it } from 'vitest'
import { missingDependencies, preloadOnlyWhatIsMissing } from '../../build/preload-only-what-is-missing'

const chunk = (imports: string[]): Rollup.OutputChunk => ({ type: 'chunk', imports }) as Rollup.OutputChunk
const asset = (): Rollup.OutputAsset => ({ type: 'asset' }) as Rollup.OutputAsset

// index → shell → math; the moon scene → shell, moon-core; moon-core → math; the panel → formats.
const bundle: Rollup.OutputBundle = {
  'index.js': chunk(['shell.js']),
  'shell.js': chunk(['math.js']),
  'math.js': chunk([]),
  'moon.js': chunk(['shell.js', 'moon-core.js']),
  'moon-core.js': chunk(['math.js']),
  'panel.js': chunk(['formats.js']),
  'formats.js': chunk([]),
  'moon.css': asset(),
}

describe('missingDependencies', () => {
  it('drops what the importing chunk loads statically, directly or through others', () => {
    const deps = ['moon.js', 'shell.js', 'moon-core.js', 'math.js', 'moon.css']
    expect(missingDependencies(bundle, 'index.js', deps)).toEqual(['moon.js', 'moon-core.js', 'moon.css'])
  })
  it('keeps everything for a host that is not a chunk (the HTML page)', () => {
    const deps = ['index.js', 'shell.js', 'math.js']
    expect(missingDependencies(bundle, 'index.html', deps)).toEqual(deps)
  })
  it('ends on an import circle', () => {
    const circle: Rollup.OutputBundle = { 'a.js': chunk(['b.js']), 'b.js': chunk(['a.js']) }
    expect(missingDependencies(circle, 'a.js', ['a.js', 'b.js', 'c.js'])).toEqual(['c.js'])
  })
})

describe('preloadOnlyWhatIsMissing', () => {
  it('answers from the bundle the plugin was given, and only once it has one', () => {
    const { plugin, resolveDependencies } = preloadOnlyWhatIsMissing()
    expect(() => resolveDependencies('moon.js', ['math.js'], { hostId: 'moon.js' })).toThrow(/not known yet/)
    const generateBundle = plugin.generateBundle as (options: unknown, output: Rollup.OutputBundle) => void
    generateBundle({}, bundle)
    expect(resolveDependencies('panel.js', ['panel.js', 'math.js'], { hostId: 'moon.js' })).toEqual([
      'panel.js',
    ])
  })
})
