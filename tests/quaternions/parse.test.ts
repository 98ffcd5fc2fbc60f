import fc from 'fast-check'
import { describe, expect, it } from 'vitest'
import {
  formatHamilton,
  formatList,
  MAX_COMPONENT,
  MAX_TEXT_LENGTH,
  MIN_COMPONENT,
  parseQuaternion,
  parseScalar,
  type Parsed,
} from '../../src/scenes/quaternions/parse'

const value = (parsed: Parsed<number[]>): number[] => {
  if (!parsed.ok) throw new Error(`expected a quaternion, got ${JSON.stringify(parsed.error)}`)
  return parsed.value
}
const code = (parsed: Parsed<unknown>): string => (parsed.ok ? 'ok' : parsed.error.code)

/** A component the calculator accepts: 0, or 10⁻⁶ … 10⁶ in size. */
const component = fc.oneof(
  fc.constant(0),
  fc.integer({ min: -1000, max: 1000 }),
  fc
    .double({ min: -MAX_COMPONENT, max: MAX_COMPONENT, noNaN: true, noDefaultInfinity: true })
    .filter((v) => v === 0 || Math.abs(v) >= MIN_COMPONENT),
)
const quaternion = fc
  .tuple(component, component, component, component)
  .map((q) => q.map((v) => (v === 0 ? 0 : v)))

describe('parseQuaternion reads the lecture’s notations', () => {
  it.each([
    ['2 - 2i + 3j - 4k', [2, -2, 3, -4]],
    ['2 − 2i + 3j − 4k', [2, -2, 3, -4]], // true minus signs, as the UI shows them
    ['[2, −2i + 3j − 4k]', [2, -2, 3, -4]], // the slide's [s, v]
    ['[1, -2i + 5j - 6k]', [1, -2, 5, -6]],
    ['[2, -2, 3, -4]', [2, -2, 3, -4]],
    ['  2  -2   3 -4 ', [2, -2, 3, -4]],
    ['(2; -2; 3; -4)', [2, -2, 3, -4]],
    ['[2,5; −2; 3; −4]', [2.5, -2, 3, -4]], // Polish list: semicolons, decimal commas
    ['2,5 − i', [2.5, -1, 0, 0]], // Polish Hamilton form: a comma between digits is decimal
    ['[1,2i]', [0, 1.2, 0, 0]], // …so this is 1,2i (documented)
    ['[1, 2i]', [1, 2, 0, 0]],
    ['i', [0, 1, 0, 0]],
    ['-k', [0, 0, 0, -1]],
    ['3·j', [0, 0, 3, 0]],
    ['3 * j', [0, 0, 3, 0]],
    ['0.5i + 2', [2, 0.5, 0, 0]],
    ['K - J + I', [0, 1, -1, 1]],
    ['7', [7, 0, 0, 0]],
    ['1e3i', [0, 1000, 0, 0]],
    ['2 + -3i', [2, -3, 0, 0]],
    ['0 + 0i + 0j + 1k', [0, 0, 0, 1]],
    ['.5', [0.5, 0, 0, 0]],
    ['0,5', [0.5, 0, 0, 0]],
    ['2,5, 1, 0', [2, 5, 1, 0]], // no semicolon: commas separate
  ])('%s', (text, expected) => {
    expect(value(parseQuaternion(text))).toEqual(expected)
  })
})

describe('parseQuaternion rejects bad input with a reason', () => {
  it.each([
    ['', 'empty'],
    ['   ', 'empty'],
    ['[]', 'empty'],
    ['NaN', 'badCharacter'],
    ['Infinity', 'badCharacter'],
    ['-Infinity', 'badCharacter'],
    ['1e400', 'tooLarge'],
    ['1e400i', 'tooLarge'],
    ['2000000', 'tooLarge'],
    ['1e-9', 'tooSmall'],
    ['<img src=x onerror=alert(1)>', 'badCharacter'],
    ['abc', 'badCharacter'],
    ['i + i', 'duplicateUnit'],
    ['2 + 3', 'notANumber'], // a list: '+' is its second part
    ['2 + 3i + 4', 'duplicateUnit'],
    ['2 3i', 'missingOperator'],
    ['i2', 'missingOperator'],
    ['1, 2, 3', 'wrongCount'],
    ['1 2', 'wrongCount'],
    ['1,,2,3', 'emptyPart'],
    ['1, 2, 3, x', 'badCharacter'],
    ['[2, 3, -2i]', 'badPairs'],
    ['[i, 2]', 'badPairs'],
    ['[2, 3 + i]', 'duplicateUnit'],
    ['2e', 'notANumber'],
    ['2e + i', 'badTerm'],
    ['+', 'notANumber'],
    ['*i', 'badTerm'],
    ['[[1, 2, 3, 4]]', 'badCharacter'],
    ['1 . 2', 'notANumber'],
  ])('%s → %s', (text, expected) => {
    expect(code(parseQuaternion(text))).toBe(expected)
  })

  it('refuses text longer than MAX_TEXT_LENGTH without scanning it', () => {
    expect(code(parseQuaternion('1'.repeat(MAX_TEXT_LENGTH + 1)))).toBe('tooLong')
    expect(code(parseQuaternion('<'.repeat(100_000)))).toBe('tooLong')
  })

  it('hints at semicolons when a comma may have been meant as a decimal comma', () => {
    const parsed = parseQuaternion('2,5, 1')
    expect(parsed.ok).toBe(false)
    expect(!parsed.ok && parsed.decimalCommaHint).toBe(true)
  })
})

describe('parseQuaternion properties', () => {
  it('reads back what formatHamilton and formatList write, exactly, in both languages', () => {
    fc.assert(
      fc.property(quaternion, fc.constantFrom('pl' as const, 'en' as const), (q, lang) => {
        expect(value(parseQuaternion(formatHamilton(q, lang)))).toEqual(q)
        expect(value(parseQuaternion(formatList(q, lang)))).toEqual(q)
      }),
      { numRuns: 3000 },
    )
  })

  it('never throws, and whatever it accepts is four finite numbers within the limits', () => {
    const hostile = fc.oneof(
      fc.string(),
      fc.string({ unit: 'grapheme' }),
      fc.stringMatching(/^[0-9ijke.,;+\-\s[\]()*·−]{0,30}$/),
      fc.constantFrom(
        'NaN',
        'Infinity',
        '-Infinity',
        '1e400',
        '1e-400',
        '0x10',
        '1_000',
        '<b>1</b>',
        '\u0000',
        '٣',
      ),
    )
    fc.assert(
      fc.property(hostile, (text) => {
        const parsed = parseQuaternion(text)
        if (parsed.ok) {
          expect(parsed.value).toHaveLength(4)
          for (const v of parsed.value) {
            expect(Number.isFinite(v)).toBe(true)
            expect(Math.abs(v)).toBeLessThanOrEqual(MAX_COMPONENT)
            expect(v === 0 || Math.abs(v) >= MIN_COMPONENT).toBe(true)
            expect(Object.is(v, -0)).toBe(false)
          }
        }
      }),
      { numRuns: 5000 },
    )
  })

  it('a sum of terms in any order gives the same quaternion', () => {
    fc.assert(
      fc.property(
        quaternion,
        fc.shuffledSubarray([0, 1, 2, 3], { minLength: 4, maxLength: 4 }),
        (q, order) => {
          const units = ['', 'i', 'j', 'k']
          const text = order
            .map((index) => `+ ${q[index]}${units[index] ? `*${units[index]}` : ''}`)
            .join(' ')
          expect(value(parseQuaternion(text))).toEqual(q)
        },
      ),
      { numRuns: 1000 },
    )
  })
})

describe('parseScalar', () => {
  it('accepts a decimal point or comma, a true minus and an exponent', () => {
    expect(parseScalar(' −2,5 ')).toEqual({ ok: true, value: -2.5 })
    expect(parseScalar('1.5e2')).toEqual({ ok: true, value: 150 })
    expect(parseScalar('-0')).toEqual({ ok: true, value: 0 })
  })

  it.each([
    ['', 'empty'],
    ['NaN', 'badCharacter'],
    ['Infinity', 'badCharacter'],
    ['1e400', 'tooLarge'],
    ['2 3', 'badCharacter'],
    ['1,5,5', 'badCharacter'],
    ['--1', 'notANumber'],
    ['x'.repeat(41), 'tooLong'],
  ])('%s → %s', (text, expected) => {
    expect(code(parseScalar(text))).toBe(expected)
  })

  it('enforces the range and the smallest non-zero size', () => {
    expect(code(parseScalar('361', { min: -360, max: 360 }))).toBe('outOfRange')
    expect(code(parseScalar('1e-7'))).toBe('tooSmall')
    expect(parseScalar('1e-7', { min: -1, max: 1, allowTiny: true })).toEqual({ ok: true, value: 1e-7 })
  })
})
