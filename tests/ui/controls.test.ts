import { describe, expect, it } from 'vitest'
import { parseNumberField } from '../../src/ui/controls'

const message = (text: string, rules = { min: -360, max: 360 }, lang: 'pl' | 'en' = 'en'): string => {
  const result = parseNumberField(text, rules, lang)
  return result.ok ? `ok ${result.value}` : result.message
}

describe('number fields say what is wrong', () => {
  it('a value too large for float64 names the largest allowed value, not "Not a number"', () => {
    expect(message('1e400')).toMatch(/largest allowed value is 360/)
    expect(message('9'.repeat(3000))).toMatch(/largest allowed value is 360/)
    expect(message('-1e400')).toMatch(/smallest allowed value is −360/)
    expect(message('1e400', {} as never)).toMatch(/too large to compute/)
  })
  it('writes the limits in the UI notation: the true minus and the Polish decimal comma', () => {
    expect(message('-400', { min: -360, max: 360 }, 'pl')).toContain('−360')
    expect(message('2', { min: 0, max: 0.5 } as never, 'pl')).toContain('0,5')
  })
  it('a letter is not a number; a decimal comma and a true minus are', () => {
    expect(message('abc')).toMatch(/Not a number/)
    expect(message('−12,5')).toBe('ok -12.5')
  })
})
