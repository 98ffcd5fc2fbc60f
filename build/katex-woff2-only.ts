import type { Plugin } from 'vite'

/** A font source other than woff2 in KaTeX's @font-face rules, with the comma before it. */
const NOT_WOFF2_SOURCE = /,\s*url\([^)]*\.(woff|ttf)\)\s*format\(["'](woff|truetype)["']\)/g

/**
 * KaTeX's CSS lists every font in woff2, woff and ttf. Every browser we target reads woff2,
 * so the single-file build keeps only that and inlines it (the other formats would triple
 * the file and never be fetched).
 */
export function keepOnlyWoff2(): Plugin {
  return {
    name: 'animation-lab:katex-woff2-only',
    enforce: 'pre',
    transform(code, id) {
      if (!id.includes('katex') || !id.endsWith('.css')) return null
      return code.replace(NOT_WOFF2_SOURCE, '')
    },
  }
}
