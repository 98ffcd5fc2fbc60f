/** #/quaternions' part of the toolbar: the switch between the algebra and the rotation, and the play button. */
import { button, el } from '../../ui/dom'
import type { SceneFrame } from '../../ui/scene-frame'
import type { Translate } from '../../ui/i18n'
import type { Part } from './state'
import type { strings } from './strings'

export interface PartSwitch {
  readonly playButton: HTMLButtonElement
  /** Marks `part` as the one shown. */
  show(part: Part): void
  focus(part: Part): void
}

export function createPartSwitch(
  t: Translate<keyof (typeof strings)['en']>,
  frame: SceneFrame,
  actions: { setPart(part: Part): void; togglePlay(): void },
): PartSwitch {
  // Short names (the whole one is the title).
  const partButton = (part: Part, label: string, title: string): HTMLButtonElement =>
    button(label, () => actions.setPart(part), { 'aria-pressed': 'false', class: 'quat-tab', title })
  const partButtons: Record<Part, HTMLButtonElement> = {
    algebra: partButton('algebra', t('tabAlgebra'), t('partAlgebra')),
    rotation: partButton('rotation', t('tabRotation'), t('partRotation')),
  }
  const playButton = button(t('play'), () => actions.togglePlay(), {
    'aria-pressed': 'false',
    class: 'quat-play',
  })
  frame.toolbar.append(
    el('div', { className: 'quat-tabs', attrs: { role: 'group', 'aria-label': t('parts') } }, [
      partButtons.algebra,
      partButtons.rotation,
    ]),
    playButton,
  )
  return {
    playButton,
    show(part) {
      for (const name of ['algebra', 'rotation'] as const)
        partButtons[name].setAttribute('aria-pressed', String(part === name))
    },
    focus: (part) => partButtons[part].focus(),
  }
}
