/**
 * What the views show, for screen readers, written once for every scene (issue 24; WCAG 1.1.1, 4.1.3).
 *
 * A scene supplies only its words: `describe(state, lang)` (src/app/scene.ts, the scene's describe.ts) returns one
 * text per 3D view and a screen summary. The frame
 * - makes every view of the frame an image (role `img`) with the scene's name for it and, as its description
 *   (aria-describedby), what it shows now: rewritten on every state change, at most every DESCRIBE_INTERVAL_MS;
 * - puts the screen summary first in the scene's frame (visually hidden), kept up to date the same way;
 * - says, in the frame's one polite live region (src/app/live-region.ts), what a change the person made did, once
 *   the change has settled, and never while the scene plays: on pause, and at a milestone the scene names
 *   (said at once while it plays).
 */
import type { Lang } from '../ui/i18n'
import { createLiveRegion, type LiveRegion } from './live-region'
import type { SceneDescription } from './scene'
import { el } from '../ui/dom'

/**
 * At most four rewrites a second: a screen reader reads the description when it comes to the view, so a text that
 * is at most a quarter of a second behind what is drawn is current, and a playing scene does not rebuild the
 * accessibility tree sixty times a second.
 */
const DESCRIBE_INTERVAL_MS = 250

/**
 * A change is announced once nothing has changed for this long: a slider dragged or a key held down is one change,
 * said once, with its end value (a screen reader reads one message comfortably in about a second).
 */
const SETTLE_MS = 700

/** How often a playing scene is asked whether it still plays (to announce the state on pause). */
const PLAY_POLL_MS = 250

export interface ViewDescriber {
  /** The scene reported a new state. */
  changed(state: unknown): void
  /** The scene is mounted: the first description, without announcing it. */
  mounted(playing: () => boolean): void
  /** Stops the timers and removes the summary and the live region. */
  dispose(): void
}

export function createViewDescriber(options: {
  describe: ((state: unknown, lang: Lang) => SceneDescription) | undefined
  frame: { element: HTMLElement; views: HTMLElement }
  lang: Lang
  sceneId: string
  initial: unknown
}): ViewDescriber {
  const { describe, frame, lang, sceneId } = options
  let state = options.initial
  let written: SceneDescription | null = null
  let isPlaying: () => boolean = () => false
  let ready = false
  let disposed = false
  let lastWrite = 0
  let writeTimer: ReturnType<typeof setTimeout> | undefined
  let settleTimer: ReturnType<typeof setTimeout> | undefined
  let playPoll: ReturnType<typeof setInterval> | undefined
  /** Something the person did changed the state and has not been said yet. */
  let unsaid = false
  let lastMilestone: string | undefined
  let lastSaid = ''

  const summary = el('p', {
    className: 'visually-hidden scene-summary',
    attrs: { id: `${sceneId}-summary` },
  })
  const live: LiveRegion = createLiveRegion()
  if (describe) frame.element.prepend(summary)
  frame.element.append(live.element)

  const compute = (): SceneDescription | null => {
    if (!describe) return null
    try {
      return describe(state, lang)
    } catch (error) {
      console.warn('scene description failed', error)
      return null
    }
  }

  /** Every view of the frame, in its order: an image with its description beside it. */
  const write = (): void => {
    writeTimer = undefined
    lastWrite = performance.now()
    const description = compute()
    if (!description) return
    written = description
    if (summary.textContent !== description.summary) summary.textContent = description.summary
    const views = [...frame.views.querySelectorAll<HTMLElement>('.view')]
    views.forEach((view, index) => {
      view.setAttribute('role', 'img')
      const text = description.views[index] ?? ''
      const id = `${sceneId}-view-${index}-description`
      let holder = view.parentElement?.querySelector<HTMLElement>(`#${CSS.escape(id)}`) ?? null
      if (!holder) {
        holder = el('div', { className: 'view-description', attrs: { id, hidden: '' } })
        view.after(holder)
      }
      if (holder.textContent !== text) holder.textContent = text
      if (view.getAttribute('aria-describedby') !== id) view.setAttribute('aria-describedby', id)
    })
    const milestone = description.milestone
    if (ready && milestone && milestone !== lastMilestone && playing()) say(milestone)
    lastMilestone = milestone
  }

  const scheduleWrite = (): void => {
    if (writeTimer !== undefined || disposed) return
    const wait = Math.max(0, DESCRIBE_INTERVAL_MS - (performance.now() - lastWrite))
    if (wait === 0) write()
    else writeTimer = setTimeout(write, wait)
  }

  /** Whether the scene plays; a scene that cannot tell (its inspect threw) counts as still. */
  const playing = (): boolean => {
    try {
      return isPlaying()
    } catch {
      return false
    }
  }

  const say = (text: string): void => {
    if (!text || text === lastSaid) return
    lastSaid = text
    live.say(text)
  }

  /** The change has settled: say what the view shows now, unless the scene is playing (it is said on pause). */
  const settle = (): void => {
    settleTimer = undefined
    if (disposed || !unsaid) return
    if (playing()) {
      watchPlaying()
      return
    }
    if (writeTimer !== undefined) {
      clearTimeout(writeTimer)
      write()
    }
    unsaid = false
    if (written) say(written.announce ?? written.views[0] ?? written.summary)
  }

  const watchPlaying = (): void => {
    if (playPoll !== undefined) return
    playPoll = setInterval(() => {
      if (playing()) return
      clearInterval(playPoll)
      playPoll = undefined
      settle()
    }, PLAY_POLL_MS)
  }

  return {
    changed(next) {
      state = next
      scheduleWrite()
      if (!ready) return
      unsaid = true
      if (settleTimer !== undefined) clearTimeout(settleTimer)
      settleTimer = setTimeout(settle, SETTLE_MS)
    },
    mounted(playing) {
      isPlaying = playing
      if (writeTimer !== undefined) clearTimeout(writeTimer)
      write()
      ready = true
      // Started playing by itself (not under prefers-reduced-motion): said when it stops.
      if (playing()) {
        unsaid = true
        watchPlaying()
      }
    },
    dispose() {
      disposed = true
      clearTimeout(writeTimer)
      clearTimeout(settleTimer)
      clearInterval(playPoll)
      summary.remove()
      live.element.remove()
    },
  }
}
