/**
 * The host API: a course page that embeds a scene in an iframe talks to it over postMessage
 * (docs/embedding.md).
 *
 * App → host, to `window.parent`: `{ source: 'animation-lab', version: 1, type, … }` with type
 * `ready` (scene, state), `state` (state), `resize` (height), `exercise` (scene, exercise, seed,
 * correct, attempts, score) and `error`: kind `invalid` (request, invalid) or kind `rate-limited`
 * (dropped: how many messages of the last second were not acted on).
 *
 * Host → app: `{ target: 'animation-lab', version: 1, type, … }` with type `set` (state), `play`,
 * `pause`, `preset` (index) and `lang` (lang).
 *
 * What comes in is untrusted. Only messages whose source is `window.parent` are read; with
 * `origin=…` in the address only that origin's, and the app posts only to it. Each message is
 * checked against its schema without walking it (no recursion, bounded sizes), and a malformed or
 * unknown one is dropped without a word: no console output, no state change.
 *
 * Floods: `set`s coalesce (a state is applied, in place where the scene can take it, at most once per
 * SET_APPLY_INTERVAL_MS after the last one ended, always the newest), `lang` is debounced (LANG_DEBOUNCE_MS after the
 * last), and beyond LIMITS.perSecond messages are dropped unread, all but the last of that second,
 * which is read when the second ends (so the last `set` of a burst wins); the host then hears one
 * `error` of kind `rate-limited` naming how many were dropped.
 */
import type { Lang } from '../ui/i18n'
import {
  HOST_API_VERSION,
  LANG_DEBOUNCE_MS,
  LIMITS,
  SET_APPLY_INTERVAL_MS,
  parseHostMessage,
  shortName,
  type HostMessage,
  type Parsed,
  type StateParams,
} from './host-messages'

export {
  HOST_API_VERSION,
  LANG_DEBOUNCE_MS,
  LIMITS,
  SET_APPLY_INTERVAL_MS,
  parseHostMessage,
  type HostMessage,
  type Parsed,
  type StateParams,
} from './host-messages'

// The `origin=` parameter is read by the shell before this module loads (only inside a frame).
export { parseOrigin } from './route'

/** What the bridge needs from the shell: each is a small method there. */
export interface ShellPort {
  /** The mounted scene's id and its state as URL parameters (the definition's encode); null on the home page. */
  current(): { scene: string; state: StateParams } | null
  /** Decodes these parameters (a full set) for the mounted scene: the names it finds invalid. */
  check(state: StateParams): string[]
  /** Puts these parameters (already checked) in place in the mounted scene, or mounts it again from them. */
  apply(state: StateParams): void
  setPlaying(on: boolean): void
  preset(index: number): void
  lang(lang: Lang): void
}

export interface ExerciseReport {
  scene: string
  exercise: number
  seed: number
  correct: boolean
  attempts: number
  /** 0–1: the share of the fields answered right in this check. */
  score: number
}

export interface HostBridge {
  /** The scene has mounted and drawn (once per route). */
  ready(): void
  /** The state may have changed (called with the URL writes, so just as throttled). */
  stateChanged(): void
  exercise(report: ExerciseReport): void
  dispose(): void
}

export interface BridgeOptions {
  port: ShellPort
  /** `origin=` from the address, as parsed by parseOrigin. */
  origin: { origin: string | null; invalid: boolean }
  /** Messages that came before this module loaded (the shell holds them meanwhile): read first, in order. */
  early?: readonly MessageEvent[]
  /** The window this app runs in (tests pass a stand-in). */
  self?: Window
  now?: () => number
}

/** Starts listening to the parent and returns the shell's side of the bridge; inert when not framed. */
export function createHostBridge(options: BridgeOptions): HostBridge {
  const win = options.self ?? window
  const now = options.now ?? (() => performance.now())
  const parent = win.parent
  const framed = parent !== win && !options.origin.invalid
  const targetOrigin = options.origin.origin ?? '*'
  let readySent = false
  let lastState = ''
  let lastHeight = -1
  let windowStart = -Infinity
  let windowCount = 0
  /** `set`s checked but not yet applied: the last of a burst wins. */
  let pending: StateParams | null = null
  let lastApply = -Infinity
  let langTimer: ReturnType<typeof setTimeout> | undefined
  let dropped = 0
  let lastDropped: MessageEvent | null = null
  let windowTimer: ReturnType<typeof setTimeout> | undefined

  const post = (type: string, fields: Record<string, unknown>): void => {
    if (!framed) return
    try {
      parent.postMessage(
        { source: 'animation-lab', version: HOST_API_VERSION, type, ...fields },
        targetOrigin,
      )
    } catch {
      // A parent that went away, or an origin that no longer matches: nothing to tell.
    }
  }

  const postState = (force: boolean): void => {
    const current = options.port.current()
    if (!current) return
    const text = JSON.stringify(current.state)
    if (!force && text === lastState) return
    lastState = text
    post(
      force ? 'ready' : 'state',
      force ? { scene: current.scene, state: { ...current.state } } : { state: { ...current.state } },
    )
  }

  let scheduled = false
  const schedule = (): void => {
    if (scheduled) return
    scheduled = true
    setTimeout(applyPending, Math.max(0, lastApply + SET_APPLY_INTERVAL_MS - now()))
  }

  /** Applies the last state of a burst. */
  const applyPending = (): void => {
    scheduled = false
    const state = pending
    pending = null
    if (state) options.port.apply(state)
    // From the end of the last apply: the frames between two get at least the interval.
    lastApply = now()
  }

  const handle = (message: HostMessage): void => {
    switch (message.type) {
      case 'set': {
        const current = options.port.current()
        if (!current) return
        const merged: StateParams = Object.assign(
          Object.create(null) as StateParams,
          current.state,
          pending,
          message.state,
        )
        const invalid = options.port.check(merged)
        if (invalid.length > 0) {
          post('error', { kind: 'invalid', request: 'set', invalid: invalid.slice(0, 10).map(shortName) })
          return
        }
        pending = merged
        schedule()
        return
      }
      case 'play':
      case 'pause':
        options.port.setPlaying(message.type === 'play')
        return
      case 'preset':
        options.port.preset(message.index)
        return
      case 'lang': {
        clearTimeout(langTimer)
        const lang = message.lang
        langTimer = setTimeout(() => options.port.lang(lang), LANG_DEBOUNCE_MS)
        return
      }
    }
  }

  /** Reads and acts on one message (within the rate). */
  const read = (data: unknown): void => {
    let parsed: Parsed
    try {
      parsed = parseHostMessage(data)
    } catch {
      return // a getter on a hostile object cannot cross postMessage, but be sure
    }
    if (parsed === null) return
    if (!parsed.ok) {
      post('error', { kind: 'invalid', request: 'set', invalid: parsed.invalid.slice(0, 10) })
      return
    }
    try {
      handle(parsed.message)
    } catch (error) {
      console.warn('host message failed', error)
    }
  }

  /**
   * The end of a second with drops: its last message is read (so the last `set` of a burst wins), and
   * the host hears how many were not. A dropped message is never read otherwise: its data is not even
   * deserialized, so a flood of megabyte messages costs nothing.
   */
  const endWindow = (): void => {
    clearTimeout(windowTimer)
    windowTimer = undefined
    const last = lastDropped
    lastDropped = null
    if (!last) return
    const count = dropped - 1
    dropped = 0
    read(last.data)
    if (count > 0) post('error', { kind: 'rate-limited', dropped: count })
  }

  const onMessage = (event: MessageEvent): void => {
    if (!framed || event.source !== parent) return
    if (options.origin.origin !== null && event.origin !== options.origin.origin) return
    const time = now()
    if (time - windowStart >= 1000) {
      endWindow() // the last second's drops first: they came before this message
      windowStart = time
      windowCount = 0
    }
    if (++windowCount > LIMITS.perSecond) {
      dropped++
      lastDropped = event
      windowTimer ??= setTimeout(endWindow, Math.max(0, windowStart + 1000 - time))
      return
    }
    read(event.data)
  }

  let observer: ResizeObserver | null = null
  let readyObserver: MutationObserver | null = null
  /**
   * Auto-height (issue 26, defect 6): the host hears the settled height, never a passing one. While the shell
   * swaps one page for another (body[data-ready] is gone from unmount until the new scene, its panel and its tools
   * are in place) the body's height means nothing (a route change measured 9279 px in between); once the page is
   * ready, the height is posted in the same frame as the layout that made it (a ResizeObserver callback runs after
   * layout, before paint), and once more when the page becomes ready.
   */
  const settled = (): boolean => win.document?.body?.dataset.ready !== undefined
  const measureIfSettled = (): void => {
    if (settled()) measure()
  }
  let readyDue = false
  const announceReady = (): void => {
    readyDue = false
    readySent = true
    postState(true)
    measure()
  }
  const measure = (): void => {
    // The body's own height, not the document's scrollHeight, which never drops below the frame's height.
    const body = win.document.body
    const style = win.getComputedStyle(body)
    const height = Math.ceil(
      body.getBoundingClientRect().height + parseFloat(style.marginTop) + parseFloat(style.marginBottom),
    )
    if (height === lastHeight) return
    lastHeight = height
    post('resize', { height })
  }
  if (framed) {
    for (const event of options.early ?? []) onMessage(event)
    win.addEventListener('message', onMessage)
    if (typeof ResizeObserver !== 'undefined') {
      observer = new ResizeObserver(measureIfSettled)
      observer.observe(win.document.body)
    }
    // The page became ready: its layout for this frame is done by the next animation frame.
    if (typeof MutationObserver !== 'undefined') {
      readyObserver = new MutationObserver(() => {
        if (!settled()) return
        win.requestAnimationFrame(() => {
          if (readyDue && settled()) announceReady()
          else measureIfSettled()
        })
      })
      readyObserver.observe(win.document.body, { attributes: true, attributeFilter: ['data-ready'] })
    }
  }

  return {
    ready() {
      // `ready` goes with the settled height: at once if the page is ready, else when it becomes so.
      if (settled()) announceReady()
      else readyDue = true
    },
    stateChanged() {
      if (readySent) postState(false)
    },
    exercise(report) {
      post('exercise', { ...report })
    },
    dispose() {
      clearTimeout(langTimer)
      clearTimeout(windowTimer)
      win.removeEventListener('message', onMessage)
      observer?.disconnect()
      readyObserver?.disconnect()
    },
  }
}
