/**
 * build/katex-trim.ts against the KaTeX the app uses: the trimmed module still renders the lecture's formulas
 * exactly as KaTeX whole does (the oracle), and what it drops is gone.
 */
import { mkdtempSync, readFileSync, writeFileSync } from 'node:fs'
import { tmpdir } from 'node:os'
import { join } from 'node:path'
import { pathToFileURL } from 'node:url'
import katex from 'katex'
import { describe, expect, it } from 'vitest'
import { KATEX_DROPPED_METRICS } from '../../build/katex-fonts'
import { trimKatex, trimKatexSource } from '../../build/katex-trim'

const KATEX_ID = join(process.cwd(), 'node_modules', 'katex', 'dist', 'katex.mjs')
const source = readFileSync(KATEX_ID, 'utf8')
const trimmed = trimKatexSource(source)

async function importTrimmed(): Promise<typeof katex> {
  const file = join(mkdtempSync(join(tmpdir(), 'katex-trim-')), 'katex.mjs')
  writeFileSync(file, trimmed)
  return ((await import(/* @vite-ignore */ pathToFileURL(file).href)) as { default: typeof katex }).default
}

/**
 * Formulas of the kind the scenes write, with the commands src/ uses (quaternions, matrices, norms, angles,
 * products, ℍ); formula-fonts.test.ts keeps src/ from asking for what the trim drops.
 */
const FORMULAS = [
  String.raw`q = [s, \mathbf{v}] \in \mathbb{H}`,
  String.raw`\lVert q \rVert = \sqrt{s^2 + x^2 + y^2 + z^2}`,
  String.raw`R = \begin{bmatrix} \cos\theta & -\sin\theta \\ \sin\theta & \cos\theta \end{bmatrix}`,
  String.raw`\left( \frac{\varepsilon}{2} \right)^{n} \approx 1{,}19 \cdot 10^{-7}`,
  String.raw`q^{-1} = \frac{q^{*}}{\lVert q \rVert^2}, \quad \alpha, \beta, \gamma, \varphi, \Omega`,
  String.raw`\theta = 2 \arccos s \Rightarrow \big\langle a, b \big\rangle \to \operatorname{rot}(q \circ p) \times \phantom{0}`,
  String.raw`\bigl( \cos\tfrac{\theta}{2}, \sin\tfrac{\theta}{2}\, \mathbf{n} \bigr) \qquad 0{,}5 \pm 10^{-16}`,
]

describe('trimKatexSource', () => {
  it('renders the lecture’s kind of formulas exactly as KaTeX whole does', { timeout: 60_000 }, async () => {
    const trimmedKatex = await importTrimmed()
    for (const tex of FORMULAS) expect(trimmedKatex.renderToString(tex), tex).toBe(katex.renderToString(tex))
  })
  it('says what it left out instead of drawing it wrong', { timeout: 60_000 }, async () => {
    const trimmedKatex = await importTrimmed()
    const cd = String.raw`\begin{CD} A @>>> B \end{CD}`
    const display = { displayMode: true }
    expect(() => katex.renderToString(cd, display)).not.toThrow()
    expect(() => trimmedKatex.renderToString(cd, display)).toThrow(/left out of this build/)
  })
  it('empties the dropped fonts’ metrics and keeps the names', () => {
    for (const name of KATEX_DROPPED_METRICS) {
      expect(source).toMatch(new RegExp(`\\n  "${name}": \\{\\n    "\\d+"`))
      expect(trimmed).toContain(`\n  "${name}": {\n  }`)
    }
  })
  it('keeps the kept characters’ metrics in Main-Regular and drops the others', () => {
    const mainRegular = (code: string): string => /\n {2}"Main-Regular": \{\n([^]*?)\n {2}\}/.exec(code)![1]
    const A = '\n    "65": ' // kept: printable ASCII
    const sharpS = '\n    "223": ' // ß: in KaTeX's Main, not in the kept set
    expect(mainRegular(source)).toContain(sharpS)
    expect(`\n${mainRegular(trimmed)}`).toContain(A)
    expect(`\n${mainRegular(trimmed)}`).not.toContain(sharpS)
  })
  it('fails on a KaTeX laid out otherwise, rather than ship it untrimmed', () => {
    expect(() => trimKatexSource('export default {}')).toThrow(/was not found in KaTeX/)
  })
})

describe('trimKatex', () => {
  const transform = trimKatex().transform as (code: string, id: string) => { code: string } | null
  it('rewrites KaTeX’s module and nothing else', () => {
    expect(transform(source, KATEX_ID)?.code).toBe(trimmed)
    expect(
      transform('export {}', join(process.cwd(), 'node_modules', 'katex', 'dist', 'katex.js')),
    ).toBeNull()
    expect(transform('export {}', '/app/src/ui/formula.ts')).toBeNull()
  })
})
