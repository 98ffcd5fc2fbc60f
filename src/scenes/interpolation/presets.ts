/** #/interpolation's presets (state.ts's PRESETS): a pair of keyframes at t = 0.5, or a random pair. */
import type { SceneState } from '../../ui/scene-state'
import { PRESETS, type InterpolationState } from './state'

export interface PresetTarget {
  readonly store: SceneState<InterpolationState>
  /** Stops playing before the keyframes change. */
  stop(): void
  /** True once the scene is left: a random pair that arrives late is dropped. */
  left(): boolean
}

/** applyPreset(index) for the scene; the random pairs come in order, one new seed each time. */
export function createPresetApplier(target: PresetTarget): (index: number) => void {
  let randomSeed = 1
  const apply = (pair: { fromDegrees: readonly number[]; toDegrees: readonly number[] }): void => {
    target.store.set({
      fromDegrees: [...pair.fromDegrees],
      toDegrees: [...pair.toDegrees],
      order: 'xyz',
      t: 0.5,
    })
  }
  return (index) => {
    const preset = PRESETS[index]
    if (!preset) return
    target.stop()
    if (preset.id !== 'random') {
      apply(preset)
      return
    }
    // The random pair's generator loads the first time it is asked for; pairs asked for in a row come in order.
    const seed = randomSeed++
    void import('./random-pair').then(({ randomPair }) => {
      if (!target.left()) apply(randomPair(seed))
    })
  }
}
