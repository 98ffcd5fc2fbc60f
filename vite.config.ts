/// <reference types="vitest/config" />
import { defineConfig, type Plugin } from 'vite'
import { viteSingleFile } from 'vite-plugin-singlefile'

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
      : { outDir: 'dist', chunkSizeWarningLimit: 800 },
    plugins: single ? [keepOnlyWoff2(), viteSingleFile({ removeViteModuleLoader: true })] : [],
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
    },
  }
})
