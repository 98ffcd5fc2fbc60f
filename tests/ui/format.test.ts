import { describe, expect, it } from 'vitest'
import {
  denoise,
  formatCount,
  formatDegrees,
  formatFactor,
  formatQuaternion,
  formatTuple,
  formatValue,
} from '../../src/ui/format'

const MINUS = '\u2212'

describe('numbers on screen in the UI language', () => {
  it('writes tuples with semicolons in Polish (decimal comma) and commas in English', () => {
    // The lecture's naive midpoint of (0, 90, 0) and (90, 45, 90).
    expect(formatTuple([45, 67.5, 45], 'pl', { style: 'trim' })).toBe('(45; 67,5; 45)')
    expect(formatTuple([45, 67.5, 45], 'en', { style: 'trim' })).toBe('(45, 67.5, 45)')
    expect(formatTuple([0, 0, -45], 'pl', { style: 'trim', unit: '°' })).toBe(`(0; 0; ${MINUS}45)°`)
  })

  it('uses the true minus sign, never a hyphen, and no "−0"', () => {
    expect(formatValue(-0.25, 'pl', { digits: 2 })).toBe(`${MINUS}0,25`)
    expect(formatValue(-1e-20, 'en', { digits: 3, scale: 1 })).toBe('0.000')
    expect(formatValue(-0, 'en', { digits: 1, style: 'trim' })).toBe('0')
    expect(formatFactor(-20, 'pl', { style: 'trim' })).toBe(`(${MINUS}20)`)
    expect(formatFactor(20, 'pl', { style: 'trim' })).toBe('20')
  })

  it('shows floating-point noise as 0: cos 90° and a residue 10⁻¹⁶ beside ones', () => {
    expect(formatValue(Math.cos(Math.PI / 2), 'pl', { scale: 1 })).toBe('0,000') // 6.123·10⁻¹⁷, a cosine
    expect(formatTuple([1, -3.331e-16, 0.5], 'pl', { digits: 3 })).toBe('(1,000; 0,000; 0,500)')
    expect(denoise(-3.331e-16, 1)).toBe(0)
    // A genuinely small value that the app shows on purpose (the moon's drift, 10⁻¹⁵ r) stays.
    expect(denoise(2.5e-6, 1)).toBe(2.5e-6)
    expect(formatValue(2.5e-6, 'en', { digits: 3 })).toBe('2.50·10⁻⁶')
    expect(formatValue(1.1e-15, 'en', { digits: 3 })).toBe('1.10·10⁻¹⁵')
    // Relative to its neighbours: 10⁻⁵ beside 10⁸ is noise at 10⁻¹³ relative.
    expect(formatTuple([1e8, 1e-5], 'en', { digits: 1 })).toBe('(1.0·10⁸, 0.0)')
  })

  it('writes quaternions in brackets with the tuple separator', () => {
    // The lecture's qa·qb = [−41, −4, 9, −20].
    expect(formatQuaternion([-41, -4, 9, -20], 'pl', { style: 'trim' })).toBe(
      `[${MINUS}41; ${MINUS}4; 9; ${MINUS}20]`,
    )
    expect(formatQuaternion([0.5, -0.5, 0, 0], 'en', { digits: 1 })).toBe(`[0.5, ${MINUS}0.5, 0.0, 0.0]`)
  })

  it('writes degrees with one decimal by default', () => {
    expect(formatDegrees(17.1, 'pl')).toBe('17,1°')
    expect(formatDegrees(-32.96, 'en', { digits: 2 })).toBe(`${MINUS}32.96°`)
  })
})

describe('Polish plurals by Intl.PluralRules', () => {
  const frames = { one: 'klatka', few: 'klatki', many: 'klatek', other: 'klatki' }
  const orbits = { one: 'okrążenie', few: 'okrążenia', many: 'okrążeń', other: 'okrążenia' }

  it('1 takes the singular', () => {
    expect(formatCount(1, 'pl', frames)).toBe('1 klatka')
  })
  it('2–4 and 22–24 take "few"', () => {
    for (const n of [2, 3, 4, 22, 23, 24, 72, 792]) expect(formatCount(n, 'pl', frames)).toBe(`${n} klatki`)
  })
  it('5–21 (with 12–14), 25 and 111 take "many"', () => {
    for (const n of [5, 11, 12, 13, 14, 21, 25, 111]) expect(formatCount(n, 'pl', frames)).toBe(`${n} klatek`)
  })
  it('fractions take the genitive singular', () => {
    expect(formatCount(11, 'pl', orbits, 1)).toBe('11,0 okrążenia')
    expect(formatCount(1.5, 'pl', orbits, 1)).toBe('1,5 okrążenia')
    expect(formatCount(0.25, 'pl', orbits, 2)).toBe('0,25 okrążenia')
  })
  it('English has one and other', () => {
    const en = { one: 'frame', other: 'frames' }
    expect(formatCount(1, 'en', en)).toBe('1 frame')
    expect(formatCount(72, 'en', en)).toBe('72 frames')
  })
})
