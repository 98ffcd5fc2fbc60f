import { describe, expect, it } from 'vitest'
import { mulberry32 } from '../../src/math/random'
import { seededRandom as exerciseRandom } from '../../src/app/exercise'

/**
 * The oracle: Tommy Ettinger's C reference of mulberry32, transcribed with BigInt and explicit reduction mod 2³²,
 * so it shares none of the implementation's Math.imul / >>> tricks:
 *   uint32_t t = *a += 0x6D2B79F5; t = (t ^ t >> 15) * (t | 1); t ^= t + (t ^ t >> 7) * (t | 61); return t ^ t >> 14;
 */
function referenceMulberry32(seed: number): () => number {
  const M = 1n << 32n
  let a = BigInt(seed) % M
  if (a < 0n) a += M
  return () => {
    a = (a + 0x6d2b79f5n) % M
    let t = a
    t = ((t ^ (t >> 15n)) * (t | 1n)) % M
    t = t ^ ((t + (t ^ (t >> 7n)) * (t | 61n)) % M)
    return Number(t ^ (t >> 14n)) / 2 ** 32
  }
}

describe('mulberry32 (src/math/random.ts)', () => {
  it('gives exactly the C reference’s numbers, for seeds across the 32-bit range and negative ones', () => {
    for (const seed of [0, 1, 2, 42, 20261215, 0x7fffffff, 0x80000000, 0xffffffff, -1, -123456789]) {
      const ours = mulberry32(seed)
      const reference = referenceMulberry32(seed)
      for (let i = 0; i < 2000; i++) expect(ours(), `seed ${seed}, draw ${i}`).toBe(reference())
    }
  })

  it('the exercises take seed 0 as 0x9e3779b9 (as they always did), and any other seed as it is', () => {
    const zero = exerciseRandom(0)
    const golden = referenceMulberry32(0x9e3779b9)
    const seven = exerciseRandom(7)
    const reference7 = referenceMulberry32(7)
    for (let i = 0; i < 100; i++) {
      expect(zero()).toBe(golden())
      expect(seven()).toBe(reference7())
    }
  })
})
