/// <reference types="vitest/config" />
import { defineConfig } from 'vite'
import { viteSingleFile } from 'vite-plugin-singlefile'
import { CONTENT_SECURITY_POLICY } from './build/content-security-policy'
import { subsetKatexFonts } from './build/katex-font-subset'
import { trimKatex } from './build/katex-trim'
import { dropUnusedKatexFonts } from './build/katex-unused-fonts'
import { keepOnlyWoff2 } from './build/katex-woff2-only'
import { preloadOnlyWhatIsMissing } from './build/preload-only-what-is-missing'
import { splitStringsByLanguage } from './build/split-strings-by-language'
import { staticImportsInOneFile } from './build/static-imports-in-one-file'

// The build's plugins live in build/, one a file, each with its test in tests/build/.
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
          dropUnusedKatexFonts(),
          trimKatex(),
          staticImportsInOneFile(),
          viteSingleFile({ removeViteModuleLoader: true }),
          subsetKatexFonts(),
        ]
      : [keepOnlyWoff2(), dropUnusedKatexFonts(), splitStringsByLanguage(), preload.plugin],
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
