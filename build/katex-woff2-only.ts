import type { Plugin } from 'vite'
import { isKatexStylesheet } from './katex-fonts'

/** A font source other than woff2 in KaTeX's @font-face rules, with the comma before it. */
const NOT_WOFF2_SOURCE = /,\s*url\([^)]*\.(woff|ttf)\)\s*format\(["'](woff|truetype)["']\)/g

/**
 * KaTeX's CSS lists every font in woff2, woff and ttf. Every browser we target reads woff2, and a
 * browser fetches only the first source it reads, so both builds keep only woff2: the single file
 * inlines it (the other formats would triple the file), and dist/ and the SCORM zips no longer carry
 * 40 woff and ttf files (about 0.6 MB) that nothing fetches.
 */
export function keepOnlyWoff2(): Plugin {
  return {
    name: 'animation-lab:katex-woff2-only',
    enforce: 'pre',
    transform(code, id) {
      if (!isKatexStylesheet(id)) return null
      return code.replace(NOT_WOFF2_SOURCE, '')
    },
  }
}
