/** What #/moon's panel and keys do: the runner's time controls, a change of setting, and the scene's own keys. */
import type { SceneKey } from '../../app/scene'
import type { Translate } from '../../ui/i18n'
import type { SceneState } from '../../ui/scene-state'
import type { MoonEvents } from './events'
import type { PanelActions } from './panel'
import type { MoonRunner } from './runner'
import { sameSimulation, type MoonState } from './state'
import type { MoonKey } from './strings'

/** `simState`: the settings of the simulation that runs now. */
export function createPanelActions(
  runner: MoonRunner,
  store: SceneState<MoonState>,
  simState: () => Readonly<MoonState>,
): PanelActions {
  return {
    togglePlay: () => runner.togglePlay(),
    step: (direction) => runner.step(direction),
    reset: () => runner.reset(),
    jump: (frames) => runner.jump(frames),
    cancel: () => runner.cancel(),
    change(patch) {
      const next = { ...store.value, ...patch }
      // A new simulation starts at frame 0; a view setting keeps the frame.
      store.set(sameSimulation(simState(), next) ? patch : { ...patch, frame: 0 })
    },
  }
}

export function moonKeys(t: Translate<MoonKey>, runner: MoonRunner, events: MoonEvents): SceneKey[] {
  return [
    { keys: ['r'], label: t('keyReset'), run: () => runner.reset() },
    { keys: ['j'], label: t('keyJump'), run: () => events.jumpAsked.emit() },
    { keys: ['Escape'], shown: 'Esc', label: t('keyCancel'), run: () => runner.cancel() },
    { keys: [], shown: '←', label: t('keyBack'), run: () => false },
  ]
}
