/** build/katex-unused-fonts.ts against KaTeX's own stylesheet, the one the app imports. */
import { readFileSync } from 'node:fs'
import { describe, expect, it } from 'vitest'
import { dropUnusedKatexFonts, katexFontName } from '../../build/katex-unused-fonts'

const CSS_ID = `${process.cwd()}/node_modules/katex/dist/katex.min.css`
const css = readFileSync(CSS_ID, 'utf8')
const transform = dropUnusedKatexFonts().transform as (code: string, id: string) => string | null
const faces = (text: string): string[] => text.match(/@font-face\{[^}]*\}/g) ?? []
/** The font files a stylesheet's @font-face rules name, by their file names (as KaTeX ships them). */
const files = (text: string): string[] =>
  faces(text)
    .flatMap((face) => [...face.matchAll(/fonts\/(KaTeX_[\w-]+)\.woff2/g)].map((match) => match[1]))
    .sort()

// The fonts the app's formulas use, as build/katex-fonts.ts's head lists them (Main, Math italic, Main bold, AMS,
// Size1–4), written out here by hand rather than derived from the plugin's pattern.
const USED = [
  'KaTeX_AMS-Regular',
  'KaTeX_Main-Bold',
  'KaTeX_Main-Regular',
  'KaTeX_Math-Italic',
  'KaTeX_Size1-Regular',
  'KaTeX_Size2-Regular',
  'KaTeX_Size3-Regular',
  'KaTeX_Size4-Regular',
]

describe('dropUnusedKatexFonts', () => {
  const out = transform(css, CSS_ID)!

  it('keeps the @font-face of every font the formulas use, and no other', () => {
    expect(files(css).length).toBeGreaterThan(USED.length) // KaTeX ships more than the app uses
    expect(files(out)).toEqual(USED)
  })

  it('names each rule’s font as its file is named', () => {
    for (const face of faces(css)) {
      const file = /fonts\/(KaTeX_[\w-]+)\.woff2/.exec(face)?.[1]
      expect(katexFontName(face)).toBe(file)
    }
  })

  it('changes nothing but the @font-face rules it drops', () => {
    const withoutFaces = (text: string): string => text.replace(/@font-face\{[^}]*\}/g, '')
    expect(withoutFaces(out)).toBe(withoutFaces(css))
    for (const face of faces(out)) expect(css).toContain(face)
  })

  it('leaves other stylesheets and KaTeX’s scripts alone', () => {
    expect(transform(css, '/app/src/ui/fonts.css')).toBeNull()
    expect(transform('export {}', `${process.cwd()}/node_modules/katex/dist/katex.mjs`)).toBeNull()
  })
})
