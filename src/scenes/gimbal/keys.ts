/** #/gimbal's own keys, one list: the frame lists them in the help and calls them. */
import type { SceneKey } from '../../app/scene'
import type { Translate } from '../../ui/i18n'
import type { strings } from './strings'

export interface GimbalKeyActions {
  /** ↑ / ↓: the angle the keys change moves on by this much (mod 3). */
  select(by: number): void
  /** ← / →: the selected angle changes by this many degrees. */
  nudge(degrees: number): void
  toggleDemo(): void
  reset(): void
  togglePair(): void
}

export function gimbalKeys(
  t: Translate<keyof (typeof strings)['en']>,
  actions: GimbalKeyActions,
): SceneKey[] {
  return [
    { keys: ['ArrowUp'], shown: '↑', label: t('keyAngleUp'), run: () => actions.select(2) },
    { keys: ['ArrowDown'], shown: '↓', label: t('keyAngleDown'), run: () => actions.select(1) },
    {
      keys: ['ArrowLeft', 'ArrowRight'],
      shown: '← →',
      label: t('keyNudge'),
      run: (event) => actions.nudge((event.key === 'ArrowLeft' ? -1 : 1) * (event.shiftKey ? 10 : 1)),
    },
    { keys: ['g'], label: t('keyDemo'), run: actions.toggleDemo },
    { keys: ['r'], label: t('keyReset'), run: actions.reset },
    { keys: ['p'], label: t('keyPair'), run: actions.togglePair },
  ]
}
