/**
 * build/katex-font-subset.ts on a page with KaTeX's own fonts inlined, as the single file has them. Whether a font
 * has a glyph for a character is asked of HarfBuzz through subset-font: cut to that one character, a font with
 * the glyph comes out larger than cut to none (then only .notdef is left).
 */
import { readFileSync } from 'node:fs'
import { join } from 'node:path'
import subsetFont from 'subset-font'
import { describe, expect, it } from 'vitest'
import { subsetKatexFontsInHtml } from '../../build/katex-font-subset'

const font = (file: string): Buffer => readFileSync(join('node_modules', 'katex', 'dist', 'fonts', file))
const face = (family: string, style: string, weight: number, data: Buffer): string =>
  `@font-face{font-display:block;font-family:${family};font-style:${style};font-weight:${weight};` +
  `src:url(data:font/woff2;base64,${data.toString('base64')}) format("woff2")}`
const fontOf = (html: string, family: string): Buffer | null => {
  const data = new RegExp(`font-family:${family};[^}]*base64,([A-Za-z0-9+/=]+)`).exec(html)?.[1]
  return data ? Buffer.from(data, 'base64') : null
}
const sfntSize = async (data: Buffer, text: string): Promise<number> =>
  (await subsetFont(data, text, { targetFormat: 'sfnt' })).length
const hasGlyph = async (data: Buffer, character: string): Promise<boolean> =>
  (await sfntSize(data, character)) > (await sfntSize(data, ''))

const MAIN = font('KaTeX_Main-Regular.woff2')
const SIZE1 = font('KaTeX_Size1-Regular.woff2')
const OTHER_FACE = '@font-face{font-family:Lab;src:url(lab.woff2) format("woff2")}'
const page = `<style>${[
  face('KaTeX_Main', 'normal', 400, MAIN),
  face('KaTeX_Caligraphic', 'normal', 400, font('KaTeX_Caligraphic-Regular.woff2')),
  face('KaTeX_Math', 'italic', 700, font('KaTeX_Math-BoldItalic.woff2')),
  face('KaTeX_Main', 'italic', 400, font('KaTeX_Main-Italic.woff2')),
  face('KaTeX_Size1', 'normal', 400, SIZE1),
  OTHER_FACE,
].join('')}</style><p>ß</p>`

describe('subsetKatexFontsInHtml', { timeout: 60_000 }, () => {
  const out = subsetKatexFontsInHtml(page)
  it('drops the fonts the formulas never ask for, and leaves other fonts and the page alone', async () => {
    const html = await out
    expect(html).not.toContain('KaTeX_Caligraphic')
    expect(html).not.toMatch(/KaTeX_Math;font-style:italic;font-weight:700/)
    expect(html).not.toMatch(/KaTeX_Main;font-style:italic/)
    expect(html).toContain(OTHER_FACE)
    expect(html.endsWith('</style><p>ß</p>')).toBe(true)
  })
  it('cuts Main to the kept characters: ASCII and ℍ stay, ß goes', async () => {
    const main = fontOf(await out, 'KaTeX_Main')!
    expect(main.subarray(0, 4).toString('latin1')).toBe('wOF2')
    expect(main.length).toBeLessThan(MAIN.length)
    for (const c of 'A1+(') expect(await hasGlyph(main, c), c).toBe(true)
    expect(await hasGlyph(MAIN, 'ß')).toBe(true) // KaTeX's Main has it…
    expect(await hasGlyph(main, 'ß')).toBe(false) // …the app writes none
  })
  it('keeps every glyph of a Size font and drops only its hinting', async () => {
    const size1 = fontOf(await out, 'KaTeX_Size1')!
    for (const c of '()[]{}∑∏∫√⟨⟩') expect(await hasGlyph(size1, c), c).toBe(await hasGlyph(SIZE1, c))
    const everything = String.fromCodePoint(...Array.from({ length: 0xfff0 }, (_, i) => i + 1))
    expect(await sfntSize(size1, everything)).toBeLessThan(await sfntSize(SIZE1, everything))
  })
})
