/**
 * mulberry32 (Tommy Ettinger, public domain): a tiny seeded 32-bit generator. The same seed gives the same
 * numbers in every browser, so a "random" preset, a noise matrix or an exercise variant can be shared by its
 * seed. Not for anything secret. Returns a function giving numbers uniform in [0, 1), in steps of 2⁻³².
 */
export function mulberry32(seed: number): () => number {
  let state = seed >>> 0
  return () => {
    state = (state + 0x6d2b79f5) >>> 0
    let t = state
    t = Math.imul(t ^ (t >>> 15), t | 1)
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61)
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296
  }
}
