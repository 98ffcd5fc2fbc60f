/**
 * The moon's long runs, shown where the person looks: over each of the four views, a veil with "Computing: 14 %
 * (frame 720 000)", a progress bar and Cancel, from the moment the run starts (the tour's moon steps, an address
 * with a frame, a jump) until it ends (issue 26, defect 1: the bar in the panel sat 2000 px down, and frame 0 looked
 * like the answer). Before advance.ts has loaded, the bar has no value (indeterminate): the run is waiting, not at 0 %.
 */
import type { Lang, Translate } from '../../ui/i18n'
import { formatNumber } from '../../ui/format'
import type { JobKind, JobProgress } from './runner'
import type { strings } from './strings'

type T = Translate<keyof (typeof strings)['en']>

export interface ProgressOverlay {
  update(job: JobProgress | null, kind: JobKind | null): void
  dispose(): void
}

export function createProgressOverlay(
  views: readonly HTMLElement[],
  t: T,
  lang: Lang,
  cancel: () => void,
): ProgressOverlay {
  const veils = views.map((view) => {
    const veil = document.createElement('div')
    veil.className = 'view-overlay moon-busy'
    veil.hidden = true
    const text = document.createElement('div')
    text.className = 'moon-busy-text'
    const bar = document.createElement('progress')
    bar.max = 1
    const button = document.createElement('button')
    button.type = 'button'
    button.className = 'moon-busy-cancel'
    button.textContent = t('cancel')
    button.addEventListener('click', cancel)
    veil.append(text, bar, button)
    view.append(veil)
    return { veil, text, bar }
  })
  // One live region is enough for a screen reader: the first veil speaks, the others are for the eyes.
  veils[0]?.veil.setAttribute('role', 'status')
  veils.slice(1).forEach(({ veil }) => veil.setAttribute('aria-hidden', 'true'))

  return {
    update(job, kind) {
      const shown = job !== null && (kind === 'seek' || kind === 'jump')
      for (const { veil, text, bar } of veils) {
        veil.hidden = !shown
        if (!shown) continue
        text.textContent = t('computing', {
          percent: Math.floor(100 * job.progress),
          target: formatNumber(job.target, lang, 0),
        })
        if (job.progress > 0) bar.value = job.progress
        else bar.removeAttribute('value') // waiting for the code to arrive: indeterminate
      }
    },
    dispose() {
      for (const { veil } of veils) veil.remove()
    },
  }
}
