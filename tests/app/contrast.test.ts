/**
 * Non-text contrast (WCAG 1.4.11): a control's outline (--control-border, src/styles.css) against the page and the
 * panel behind it, in the page's colours and in the lecture's, at least 3:1. The ratio is WCAG's own formula
 * ((L1 + 0.05) / (L2 + 0.05) of the relative luminances), computed here from the hex values the stylesheet gives.
 */
import { readFileSync } from 'node:fs'
import { describe, expect, it } from 'vitest'

const css = readFileSync(new URL('../../src/styles.css', import.meta.url), 'utf8')

/** The custom properties of the first rule whose selector is `selector`. */
function variables(selector: string): Record<string, string> {
  const start = css.indexOf(`${selector} {`)
  const body = css.slice(start, css.indexOf('}', start))
  return Object.fromEntries([...body.matchAll(/(--[\w-]+):\s*(#[0-9a-f]{6})/gi)].map((m) => [m[1], m[2]]))
}

function luminance(hex: string): number {
  const [r, g, b] = [1, 3, 5].map((i) => {
    const c = parseInt(hex.slice(i, i + 2), 16) / 255
    return c <= 0.03928 ? c / 12.92 : ((c + 0.055) / 1.055) ** 2.4
  })
  return 0.2126 * r + 0.7152 * g + 0.0722 * b
}

function contrast(a: string, b: string): number {
  const [hi, lo] = [luminance(a), luminance(b)].sort((x, y) => y - x)
  return (hi + 0.05) / (lo + 0.05)
}

describe('a control’s outline has at least 3:1 against what is behind it', () => {
  it('the formula: black on white is 21:1, a colour on itself 1:1', () => {
    expect(contrast('#000000', '#ffffff')).toBeCloseTo(21, 12)
    expect(contrast('#767f8c', '#767f8c')).toBe(1)
  })
  for (const selector of [':root', 'html.lecture']) {
    it(selector, () => {
      const own = variables(selector)
      const page = { ...variables(':root'), ...own }
      expect(page['--control-border'], 'declared').toMatch(/^#/)
      for (const behind of ['--bg', '--panel'])
        expect(contrast(page['--control-border'], page[behind]), behind).toBeGreaterThanOrEqual(3)
    })
  }
})
