import fc from 'fast-check'
import katex from 'katex'
import { describe, expect, it } from 'vitest'
import { quat } from '../../src/math'
import { productSteps } from '../../src/scenes/quaternions/model'
import {
  displayHamilton,
  displayNumber,
  displayQuaternion,
  productMatrixTex,
  productTex,
  texNumber,
} from '../../src/scenes/quaternions/format'

describe('numbers on screen', () => {
  it('shows the slide’s products exactly, with true minus signs', () => {
    expect(displayQuaternion([-41, -4, 9, -20], 'en')).toBe('[−41, −4, 9, −20]')
    expect(displayQuaternion([-41, -8, 17, -12], 'en')).toBe('[−41, −8, 17, −12]')
    expect(displayQuaternion([-41, -4, 9, -20], 'pl')).toBe('[−41; −4; 9; −20]')
    expect(displayHamilton([-41, -4, 9, -20], 'en')).toBe('−41 − 4i + 9j − 20k')
    expect(displayHamilton([0, 1, 0, -1], 'en')).toBe('i − k')
    expect(displayHamilton([0, 0, 0, 0], 'en')).toBe('0')
  })

  it('rounds other values to 4 decimals, with a decimal comma in Polish', () => {
    expect(displayNumber(2 / 33, 'en')).toBe('0.0606')
    expect(displayNumber(-2 / 33, 'pl')).toBe('−0,0606')
    expect(displayNumber(0.5, 'pl')).toBe('0,5')
    expect(displayNumber(-0, 'en')).toBe('0')
    expect(displayNumber(-0.00001, 'en')).toMatch(/^−1\.0+·10⁻⁵$/)
  })

  it('never shows the word NaN', () => {
    expect(displayNumber(NaN, 'en')).toBe('—')
    fc.assert(
      fc.property(fc.double(), fc.constantFrom('pl' as const, 'en' as const), (v, lang) => {
        expect(displayNumber(v, lang)).not.toMatch(/NaN|Infinity|undefined/)
      }),
    )
  })
})

describe('formulas', () => {
  it('works qa·qb as the slide does', () => {
    const tex = productTex(productSteps([2, -2, 3, -4], [1, -2, 5, -6]), ['a', 'b'], 'en')
    expect(tex).toContain('2\\cdot 1 - \\big((-2)(-2) + 3\\cdot 5 + (-4)(-6)\\big)')
    expect(tex).toContain('2 - 43 = -41')
    expect(tex).toContain('= 2i - 4j - 4k')
    expect(tex).toContain('[-41,\\ -4i + 9j - 20k]')
  })

  it('writes decimal commas and powers of ten for KaTeX', () => {
    expect(texNumber(0.5, 'pl')).toBe('0{,}5')
    expect(texNumber(1.5e-5, 'en')).toBe('1.500\\cdot 10^{-5}')
    expect(texNumber(-3, 'en')).toBe('-3')
  })

  it('always gives TeX that KaTeX accepts, for random quaternions in both languages', () => {
    const component = fc.oneof(
      fc.integer({ min: -50, max: 50 }),
      fc.double({ min: -1e6, max: 1e6, noNaN: true }),
    )
    const q = fc.tuple(component, component, component, component)
    fc.assert(
      fc.property(q, q, fc.constantFrom('pl' as const, 'en' as const), (a, b, lang) => {
        const steps = productSteps(a, b)
        // strict 'error': a character KaTeX has no metrics for (the digit groups' U+202F) fails, not warns.
        const render = (tex: string): string =>
          katex.renderToString(tex, { throwOnError: true, displayMode: true, strict: 'error' })
        expect(() => render(productTex(steps, ['a', 'b'], lang))).not.toThrow()
        expect(() => render(productMatrixTex(quat.productMatrix(a), b, steps.product, lang))).not.toThrow()
      }),
      { numRuns: 200 },
    )
    // 400 KaTeX renders: 0.8 s on a quiet 2-core machine, 1.1 s with a second test process running; 4.4 s at a load
    // average of 12 (issue 15), and it timed out at vitest's 5 s default once in a seed sweep with three test
    // processes on 2 cores. 30 s is over 5× the worst seen.
  }, 30_000)
})
