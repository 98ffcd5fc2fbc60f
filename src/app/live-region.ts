/**
 * The frame's one polite live region (WCAG 4.1.3): what a change the person made did, said once it settled
 * (src/app/view-descriptions.ts decides when). Polite: a screen reader finishes what it is reading first.
 */
import { el } from '../ui/dom'

export interface LiveRegion {
  readonly element: HTMLElement
  /** Says the text (replacing what was said before). */
  say(text: string): void
}

export function createLiveRegion(): LiveRegion {
  const element = el('div', {
    className: 'visually-hidden scene-live',
    attrs: { role: 'status', 'aria-live': 'polite', 'aria-atomic': 'true' },
  })
  return {
    element,
    say(text) {
      element.textContent = text
    },
  }
}
