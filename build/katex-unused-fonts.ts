import type { Plugin } from 'vite'
import { isKatexStylesheet, KATEX_DROPPED_FONTS } from './katex-fonts'

/** One @font-face rule of KaTeX's stylesheet. */
const FONT_FACE = /@font-face\{[^}]*\}/g

/** KaTeX's file name for the font of one @font-face rule: `KaTeX_Main-Bold`, `KaTeX_Math-Italic`, … */
export function katexFontName(face: string): string | null {
  const family = /font-family:\s*"?(KaTeX_\w+)/.exec(face)?.[1] // quoted for SansSerif
  if (!family) return null
  const italic = /font-style:\s*italic/.test(face)
  const bold = /font-weight:\s*700/.test(face)
  return `${family}-${bold ? (italic ? 'BoldItalic' : 'Bold') : italic ? 'Italic' : 'Regular'}`
}

/**
 * The @font-face rules of the KaTeX fonts the app's formulas never ask for (build/katex-fonts.ts:
 * Caligraphic, Fraktur, SansSerif, Script, Typewriter, Main's italics and Math's bold italic) go from KaTeX's
 * stylesheet, and with them their files: dist/ and every SCORM zip carried 11 woff2 files (about 0.15 MB) that
 * no page fetched. A glyph KaTeX would take from one of them falls back to the page's font, never to a missing
 * box; tests/app/formula-fonts.test.ts checks the source for the commands that would ask for them.
 */
export function dropUnusedKatexFonts(): Plugin {
  return {
    name: 'animation-lab:katex-unused-fonts',
    enforce: 'pre',
    transform(code, id) {
      if (!isKatexStylesheet(id)) return null
      return code.replace(FONT_FACE, (face) => {
        const name = katexFontName(face)
        return name && KATEX_DROPPED_FONTS.test(name) ? '' : face
      })
    },
  }
}
