/**
 * The "coming soon" card a route shows until its scene exists: never a broken page.
 */
import { translator } from './i18n'
import type { SceneDefinition } from './scene'
import { shellStrings } from './strings'
import { el } from '../ui/dom'

export function comingSoon(id: string): SceneDefinition<Record<string, never>> {
  return {
    id,
    defaults: () => ({}),
    decode: () => ({ state: {}, invalid: [] }),
    encode: () => new URLSearchParams(),
    mount(context) {
      const t = translator(shellStrings, context.lang)
      context.root.append(
        el('div', { className: 'message-card coming-soon' }, [
          el('h2', { text: t('comingSoon') }),
          el('p', { text: t('comingSoonText') }),
          el('a', { text: t('backHome'), attrs: { href: '#/' } }),
        ]),
      )
      return { inspect: () => ({ placeholder: true }), dispose: () => context.root.replaceChildren() }
    },
  }
}
