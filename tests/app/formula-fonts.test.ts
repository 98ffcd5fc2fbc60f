/**
 * The single file keeps only KaTeX's Main, Math, Size1–4, Main-Bold and AMS fonts, cut to a set of
 * characters (build/katex-font-subset.ts). That holds only while the app's TeX asks for nothing
 * else: this reads every source file for the commands that would need a dropped font.
 */
import { readFileSync, readdirSync, statSync } from 'node:fs'
import { join } from 'node:path'
import { describe, expect, it } from 'vitest'
import { KATEX_KEPT_CHARACTERS, KATEX_UNUSED_STRETCHY } from '../../build/katex-fonts'

function sources(dir: string): string[] {
  return readdirSync(dir).flatMap((name) => {
    const path = join(dir, name)
    return statSync(path).isDirectory() ? sources(path) : /\.ts$/.test(name) ? [path] : []
  })
}

describe('the formulas need only the fonts the single file keeps', () => {
  const files = sources('src').map((path) => ({ path, text: readFileSync(path, 'utf8') }))
  it('no TeX command asks for a dropped font (calligraphic, fraktur, sans-serif, script, typewriter, italic text, bold italic)', () => {
    const dropped = /\\\\(mathcal|mathfrak|mathsf|mathscr|mathtt|texttt|textit|textsf|boldsymbol|bm|emph)\b/
    for (const { path, text } of files) expect(text, path).not.toMatch(dropped)
  })
  it('no TeX command asks for a stretchy shape or a diagram the single file leaves out (\\vec, \\widehat, arrows over, braces, {CD})', () => {
    for (const { path, text } of files) expect(text, path).not.toMatch(KATEX_UNUSED_STRETCHY)
  })
  it('keeps the characters the lecture writes in formulas', () => {
    for (const ch of '0123456789+−=()[]{}|·×′″⟨⟩‖αβγθφλω') expect(KATEX_KEPT_CHARACTERS).toContain(ch)
  })
})
