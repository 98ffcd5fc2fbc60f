import { describe, expect, it } from 'vitest'
import { formatQuat } from '../../src/app/exercise-format'

// The lecture writes quaternions as [s, xi + yj + zk]: zero terms are left out and a coefficient of 1 is not written.
describe('formatQuat', () => {
  it('writes the slide’s example as the slide does', () => {
    expect(formatQuat([2, -2, 3, -4], 'pl')).toBe('[2; −2i + 3j − 4k]')
    expect(formatQuat([1, -2, 5, -6], 'en')).toBe('[1, −2i + 5j − 6k]')
  })
  it('drops a coefficient of 1 and zero terms', () => {
    expect(formatQuat([1, 0, -6, -1], 'pl')).toBe('[1; −6j − k]')
    expect(formatQuat([0, 1, 0, 0], 'en')).toBe('[0, i]')
    expect(formatQuat([0.5, 0, 0, -1], 'pl')).toBe('[0,5; −k]')
    expect(formatQuat([1, 0, 0, 0], 'pl')).toBe('[1; 0]')
  })
  it('keeps a coefficient that only rounds to 1 at the digits shown as it is written', () => {
    // 0.9999 at 3 decimals is written "1": the term is then "i", as a person would write it at that precision.
    expect(formatQuat([0, 0.9999, 0, 0], 'en')).toBe('[0, i]')
  })
})
