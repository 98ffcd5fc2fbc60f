import { readFile, writeFile } from 'node:fs/promises'
import { join } from 'node:path'
import type { Plugin } from 'vite'
import { KATEX_CHARACTERS_OF, KATEX_DROPPED_FONTS, KATEX_KEPT_CHARACTERS } from './katex-fonts'
import { katexFontName } from './katex-unused-fonts'

/** The Size fonts keep every glyph they have (their pieces are chosen at run time): only their hinting goes. */
const EVERY_BMP_CHARACTER = Array.from({ length: 0xffff }, (_, i) => String.fromCharCode(i + 1))
  .filter((c) => !/[\ud800-\udfff]/.test(c))
  .join('')

/**
 * Cuts the KaTeX fonts inlined in one HTML page (the single file's index.html) to what the app's formulas use
 * (build/katex-fonts.ts): the @font-face rules of the dropped fonts go, and each kept font is cut to its
 * characters (subset-font, HarfBuzz's hb-subset), the Size fonts to every glyph they have. A glyph outside the
 * set falls back to the page's font, never to a missing box.
 * Every kept font also loses its TrueType hinting (the instructions that snap outlines to the pixel grid at
 * small sizes: a quarter of each font's bytes). Chromium on macOS and Linux renders these fonts unhinted anyway,
 * and at formula sizes on Windows the difference is a fraction of a pixel.
 */
export async function subsetKatexFontsInHtml(html: string): Promise<string> {
  const { default: subsetFont } = await import('subset-font')
  let out = html
  const faces = [...html.matchAll(/@font-face\{[^}]*\}/g)].map((match) => match[0])
  for (const face of faces) {
    const name = katexFontName(face)
    if (!name) continue
    if (KATEX_DROPPED_FONTS.test(name)) {
      out = out.replace(face, '')
      continue
    }
    const data = /base64,([A-Za-z0-9+/=]+)/.exec(face)?.[1]
    if (!data) continue
    const characters = name.startsWith('KaTeX_Size')
      ? EVERY_BMP_CHARACTER
      : (KATEX_CHARACTERS_OF[name] ?? KATEX_KEPT_CHARACTERS)
    const subset = await subsetFont(Buffer.from(data, 'base64'), characters, {
      targetFormat: 'woff2',
      noHinting: true,
    })
    out = out.replace(face, face.replace(data, subset.toString('base64')))
  }
  return out
}

/**
 * The single file carries KaTeX's fonts inside it, and they were 40% of its weight: after the bundle is
 * written, its index.html gets the fonts cut by subsetKatexFontsInHtml.
 */
export function subsetKatexFonts(): Plugin {
  let outDir = 'dist-single'
  return {
    name: 'animation-lab:katex-font-subset',
    apply: 'build',
    enforce: 'post',
    configResolved(config) {
      outDir = config.build.outDir
    },
    async closeBundle() {
      const file = join(outDir, 'index.html')
      await writeFile(file, await subsetKatexFontsInHtml(await readFile(file, 'utf8')))
    },
  }
}
