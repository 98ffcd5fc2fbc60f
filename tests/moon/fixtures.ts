/** What the moon's simulation tests share: settings with the scene's defaults, and a small moon that runs fast. */
import { createMoonMesh, type SimulationSettings } from '../../src/scenes/moon/model'

/** float64, 8 bits (when asked for), 5° a frame, no repair: the scene's defaults, with `overrides` on top. */
export const settings = (overrides: Partial<SimulationSettings> = {}): SimulationSettings => ({
  precision: 'float64',
  bits: 8,
  stepDegrees: 5,
  repairEvery: 0,
  repairBy: 'rows',
  ...overrides,
})

/** A moon of few points (createMoonMesh's 4 and 6), on an orbit of radius 1 with a moon of radius 0.2. */
export const small = createMoonMesh(1, 0.2, 4, 6)
