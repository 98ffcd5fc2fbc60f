/**
 * The interpolation scene's "random" preset: a reproducible random pair of keyframes. A module of its own, loaded
 * the first time the preset is chosen, because the first frame never needs it (no three.js, no DOM).
 */
import { mulberry32 } from '../../math/random'

/** A random pair of keyframes in whole degrees: outer angles in [−180, 180), middle angle in [−90, 90]. */
export function randomPair(seed: number): { fromDegrees: number[]; toDegrees: number[] } {
  const next = mulberry32(seed) // seeded, so a "random" case is reproducible
  const one = (): number[] => [
    Math.floor(next() * 360) - 180,
    Math.floor(next() * 181) - 90,
    Math.floor(next() * 360) - 180,
  ]
  return { fromDegrees: one(), toDegrees: one() }
}
