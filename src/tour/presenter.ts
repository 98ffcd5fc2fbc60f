/**
 * The presenter's side of the tour: `#/tour/N?presenter=1`, usually in a second window (key `s` or the
 * band's button). It shows the step's speaker notes, the next step's title, a small live preview of the
 * current step (the step's scene in an iframe with embed=1), the clock and the time elapsed. On an own path
 * (src/tour/path.ts) it follows the path's order and shows the lecturer's own note above the built-in notes,
 * whether the note is for the screen too or for this window only.
 *
 * The windows keep in step over one BroadcastChannel, both ways: a window that moves on its own (a key,
 * a button, the overview) tells the others, and a window that is told moves without telling again, so
 * two windows never echo each other. With one window nothing is sent to anybody and nothing changes.
 */
import type { Lang } from '../ui/i18n'
import { translator } from '../ui/i18n'
import { MAX_HASH_LENGTH } from '../app/route'
import { button, el } from '../ui/dom'
import type { PlayedStep } from './path'
import type { TourStep } from './steps'
import { strings } from './strings'

const CHANNEL_NAME = 'animation-lab:tour'

export interface StepChannel {
  /**
   * Tells the other windows that this one moved to step n (1-based) of a path: `path` is the path's own
   * parameters (src/tour/path.ts, '' for the built-in tour), so that a window on another path changes path too.
   */
  announce(n: number, path: string): void
  close(): void
}

/**
 * A run of step messages is taken as its newest one, this long after the last: a remote held down, or a
 * flood (5000 messages took 62 s to settle when each one was a scene change).
 */
const STEP_SETTLE_MS = 80
/** …but never later than this after the first of the run, so that an endless flood still moves. */
const STEP_MAX_WAIT_MS = 500

/**
 * One channel per window; `onStep` is called when another window moved (`path` undefined when the message does
 * not say). Without BroadcastChannel, a no-op.
 */
export function createStepChannel(onStep: (n: number, path: string | undefined) => void): StepChannel {
  if (typeof BroadcastChannel === 'undefined') return { announce() {}, close() {} }
  const channel = new BroadcastChannel(CHANNEL_NAME)
  let newest: number | null = null
  let newestPath: string | undefined
  let timer: ReturnType<typeof setTimeout> | undefined
  let runStart = 0
  const settle = (): void => {
    const n = newest
    newest = null
    if (n !== null) onStep(n, newestPath)
  }
  channel.onmessage = (event: MessageEvent<unknown>) => {
    const data = event.data as { type?: unknown; n?: unknown; path?: unknown } | null
    if (data?.type !== 'step' || typeof data.n !== 'number' || !Number.isInteger(data.n)) return
    if (data.path !== undefined && (typeof data.path !== 'string' || data.path.length > MAX_HASH_LENGTH))
      return
    const time = performance.now()
    if (newest === null) runStart = time
    newest = data.n
    newestPath = data.path
    clearTimeout(timer)
    timer = setTimeout(settle, Math.min(STEP_SETTLE_MS, Math.max(0, runStart + STEP_MAX_WAIT_MS - time)))
  }
  return {
    announce: (n, path) => channel.postMessage({ type: 'step', n, path }),
    close: () => {
      clearTimeout(timer)
      channel.close()
    },
  }
}

/** The scene's own address for a step, embedded (for the preview). */
function previewAddress(step: TourStep, lang: Lang): string {
  const params = new URLSearchParams(step.params)
  params.set('embed', '1')
  params.set('lang', lang)
  return `${location.pathname}${location.search}#/${step.scene}?${params.toString().replace(/%2C/gi, ',')}`
}

export interface PresenterActions {
  go(n: number): void
}

export interface PresenterView {
  readonly element: HTMLElement
  /** Shows step n (1-based) of the steps played, in place: the preview navigates inside its frame instead of reloading. */
  show(n: number, lang: Lang, played: readonly PlayedStep[]): void
  dispose(): void
}

function two(value: number): string {
  return String(value).padStart(2, '0')
}

export function createPresenterView(actions: PresenterActions): PresenterView {
  let lang: Lang = 'en'
  let current = 1
  const startedAt = { time: Date.now() }
  const counter = el('span', { className: 'tour-presenter-counter' })
  const clock = el('span', { className: 'tour-clock', attrs: { 'aria-live': 'off' } })
  const elapsed = el('span', { className: 'tour-elapsed' })
  const clockLabel = el('span', { className: 'tour-clock-label' })
  const elapsedLabel = el('span', { className: 'tour-clock-label' })
  const previousButton = button('‹', () => actions.go(current - 1), { class: 'tour-previous' })
  const nextButton = button('›', () => actions.go(current + 1), { class: 'tour-next' })
  const resetButton = button('', () => {
    startedAt.time = Date.now()
    tick()
  })
  const title = el('h2', { className: 'tour-presenter-title' })
  const sentences = el('p', { className: 'tour-presenter-sentences' })
  const erratum = el('p', { className: 'tour-erratum' })
  const ownNoteHeading = el('h3', {})
  const ownNote = el('p', { className: 'tour-presenter-own-note' })
  const notesHeading = el('h3', {})
  const notes = el('p', { className: 'tour-presenter-notes-text' })
  const nextHeading = el('h3', {})
  const nextTitle = el('p', { className: 'tour-presenter-next' })
  const frame = el('iframe', { className: 'tour-preview', attrs: { tabindex: '-1' } })
  const element = el('div', { className: 'tour-presenter' }, [
    el('div', { className: 'tour-presenter-bar' }, [
      previousButton,
      counter,
      nextButton,
      el('span', { className: 'tour-presenter-time' }, [
        clockLabel,
        clock,
        elapsedLabel,
        elapsed,
        resetButton,
      ]),
    ]),
    el('section', { className: 'tour-presenter-main' }, [
      title,
      sentences,
      erratum,
      ownNoteHeading,
      ownNote,
      notesHeading,
      notes,
    ]),
    el('aside', { className: 'tour-presenter-side' }, [frame, nextHeading, nextTitle]),
  ])

  function tick(): void {
    const now = new Date()
    clock.textContent = `${two(now.getHours())}:${two(now.getMinutes())}:${two(now.getSeconds())}`
    const seconds = Math.max(0, Math.floor((Date.now() - startedAt.time) / 1000))
    elapsed.textContent = `${Math.floor(seconds / 60)}:${two(seconds % 60)}`
  }
  tick()
  const timer = setInterval(tick, 1000)

  return {
    element,
    show(n, nextLang, played) {
      lang = nextLang
      current = n
      const t = translator(strings, lang)
      const { step, note } = played[n - 1]
      const following = played[n] as PlayedStep | undefined
      const total = played.length
      counter.textContent = `${n} / ${total}`
      counter.setAttribute('aria-label', t('counter', { n, total }))
      previousButton.setAttribute('aria-label', t('previous'))
      previousButton.disabled = n <= 1
      nextButton.setAttribute('aria-label', t('next'))
      nextButton.disabled = n >= total
      clockLabel.textContent = t('clock')
      elapsedLabel.textContent = t('elapsed')
      resetButton.textContent = t('resetTimer')
      title.textContent = step.title[lang]
      sentences.textContent = step.text[lang].join(' ')
      erratum.hidden = !step.erratum
      if (step.erratum) erratum.replaceChildren(...erratumParts(step, lang))
      ownNoteHeading.hidden = ownNote.hidden = !note
      ownNoteHeading.textContent = t('ownNoteHeading')
      ownNote.textContent = note?.text ?? ''
      notesHeading.textContent = t('notes')
      notes.textContent = step.notes[lang]
      nextHeading.textContent = t('nextStep')
      nextTitle.textContent = following ? `${n + 1}. ${following.step.title[lang]}` : t('lastStep')
      frame.setAttribute('title', t('preview'))
      const address = previewAddress(step, lang)
      // A new hash in the same document: the preview's shell changes scene without reloading the page.
      if (frame.getAttribute('src') !== address) frame.setAttribute('src', address)
    },
    dispose() {
      clearInterval(timer)
      element.remove()
    },
  }
}

/** "Slide: … · Correct: …" for an erratum step, in the band and in the presenter view. */
export function erratumParts(step: TourStep, lang: Lang): HTMLElement[] {
  if (!step.erratum) return []
  const t = translator(strings, lang)
  return [
    el('span', { className: 'tour-erratum-label', text: `${t('erratumLabel')}:` }),
    el('span', { className: 'tour-erratum-slide' }, [
      el('span', { text: `${t('erratumSlide')}: ` }),
      el('s', { text: step.erratum.slide[lang] }),
    ]),
    el('span', { className: 'tour-erratum-correct' }, [
      el('span', { text: `${t('erratumCorrect')}: ` }),
      el('strong', { text: step.erratum.correct[lang] }),
    ]),
  ]
}
