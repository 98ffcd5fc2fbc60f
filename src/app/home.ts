/** The home page: the scenes as cards, grouped by the lecture's parts. Loaded only when it is shown. */
import type { Lang, Translate } from '../ui/i18n'
import { SCENES, type SceneEntry } from './registry'
import type { SceneCard } from './scene-meta'
import type { ShellKey } from './strings'
import { el } from '../ui/dom'

const cards = import.meta.glob<{ card: SceneCard }>('../scenes/*/card.ts', { eager: true })

/** Each scene's card by its id (the registry's test checks every scene has one). */
export function cardOf(id: string): SceneCard | undefined {
  return cards[`../scenes/${id}/card.ts`]?.card
}

export function createHome(t: Translate<ShellKey>, lang: Lang): HTMLElement {
  const part = (name: SceneEntry['part'], heading: ShellKey): HTMLElement =>
    el('section', { className: 'home-part' }, [
      el('h2', { text: t(heading) }),
      el(
        'ul',
        { className: 'scene-cards' },
        SCENES.filter((s) => s.part === name).map((scene) =>
          el('li', {}, [
            el('a', { className: 'scene-card', attrs: { href: `#/${scene.id}` } }, [
              el('img', {
                attrs: { src: cardOf(scene.id)?.thumbnail ?? '', alt: '', width: '160', height: '100' },
              }),
              el('span', { className: 'scene-card-title', text: scene.meta.title[lang] }),
              el('span', { className: 'scene-card-summary', text: cardOf(scene.id)?.summary[lang] ?? '' }),
            ]),
          ]),
        ),
      ),
    ])
  return el('div', { className: 'home' }, [
    el('h1', { text: t('appTitle') }),
    el('p', { className: 'home-subtitle', text: t('appSubtitle') }),
    part('errors', 'partErrors'),
    part('orientation', 'partOrientation'),
  ])
}
