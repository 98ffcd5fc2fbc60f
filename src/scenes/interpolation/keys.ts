/** #/interpolation's own keys, one list (the frame lists them in the help and calls them), and the ← → step of t. */
import type { SceneKey } from '../../app/scene'
import type { Translate } from '../../ui/i18n'
import type { SceneState } from '../../ui/scene-state'
import { T_STEP, type InterpolationState } from './state'
import type { strings } from './strings'

/** ← / →: t moves to the next multiple of T_STEP in that direction, within [0, 1]. */
export function steppedTime(t: number, direction: 1 | -1): number {
  const next = Math.min(1, Math.max(0, Math.round((t + direction * T_STEP) / T_STEP) * T_STEP))
  return Number(next.toFixed(6))
}

export function interpolationKeys(
  t: Translate<keyof (typeof strings)['en']>,
  store: SceneState<InterpolationState>,
  setTime: (value: number) => void,
): SceneKey[] {
  const toggle = (key: 'showAxisAngle' | 'showNlerp' | 'shortest'): void =>
    void store.set({ [key]: !store.value[key] })
  return [
    {
      keys: ['o'],
      label: t('keyOverlay'),
      run: () => void store.set({ layout: store.value.layout === 'side' ? 'overlay' : 'side' }),
    },
    { keys: ['a'], label: t('keyAxis'), run: () => toggle('showAxisAngle') },
    { keys: ['n'], label: t('keyNlerp'), run: () => toggle('showNlerp') },
    { keys: ['h'], label: t('keyShortest'), run: () => toggle('shortest') },
    // Handled by the keyframe drag (./keyframe-drag.ts) on the focused view, while a keyframe is chosen.
    { keys: [], shown: '← → ↑ ↓', label: t('keyTurnKeyframe'), run: () => false },
    {
      keys: ['Home', 'End'],
      shown: 'Home / End',
      label: t('keyHome'),
      run: (event) => setTime(event.key === 'Home' ? 0 : 1),
    },
  ]
}
