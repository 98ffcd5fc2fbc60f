/** build/katex-woff2-only.ts against KaTeX's own stylesheet, the one the app imports. */
import { readFileSync } from 'node:fs'
import { describe, expect, it } from 'vitest'
import { keepOnlyWoff2 } from '../../build/katex-woff2-only'

const CSS_ID = `${process.cwd()}/node_modules/katex/dist/katex.min.css`
const css = readFileSync(CSS_ID, 'utf8')
const transform = keepOnlyWoff2().transform as (code: string, id: string) => string | null

const count = (text: string, pattern: RegExp): number => text.match(pattern)?.length ?? 0

describe('keepOnlyWoff2', () => {
  const out = transform(css, CSS_ID)!
  const faces = count(css, /@font-face\{/g)
  it('leaves each @font-face of KaTeX one source, its woff2', () => {
    expect(faces).toBeGreaterThan(0)
    expect(count(css, /\.woff\)/g)).toBe(faces) // the input has the other formats
    expect(count(out, /@font-face\{/g)).toBe(faces)
    expect(count(out, /url\(/g)).toBe(faces)
    expect(count(out, /url\([^)]*\.woff2\) format\("woff2"\)/g)).toBe(faces)
    expect(out).not.toMatch(/\.(woff|ttf)\)|"truetype"/)
  })
  it('changes nothing but the font sources', () => {
    const withoutSources = (text: string): string => text.replace(/src:[^;}]*/g, 'src:')
    expect(withoutSources(out)).toBe(withoutSources(css))
  })
  it('leaves other stylesheets and KaTeX’s scripts alone', () => {
    expect(transform(css, '/app/src/ui/fonts.css')).toBeNull()
    expect(transform('export {}', `${process.cwd()}/node_modules/katex/dist/katex.mjs`)).toBeNull()
  })
})
