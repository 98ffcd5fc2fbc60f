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
 * Floods: `set`s coalesce (the scene is mounted again at most once per SET_APPLY_INTERVAL_MS after
 * the last mount ended, always with the newest), `lang` is debounced (LANG_DEBOUNCE_MS after the
 * last), and beyond LIMITS.perSecond messages are dropped unread, all but the last of that second,
 * which is read when the second ends (so the last `set` of a burst wins); the host then hears one
 * `error` of kind `rate-limited` naming how many were dropped.
 */
import type { Lang } from './i18n'
import { SHELL_PARAMS } from './route'

export const HOST_API_VERSION = 1

/** A scene's URL parameters, as plain strings. */
export type StateParams = Record<string, string>

export type HostMessage =
  | { type: 'set'; state: StateParams }
  | { type: 'play' }
  | { type: 'pause' }
  | { type: 'preset'; index: number }
  | { type: 'lang'; lang: Lang }

/** Bounds on what a message may hold; no real state comes near them. */
export const LIMITS = {
  /** Parameters in one `set`. */
  params: 64,
  /** Characters in one parameter value (the whole address is capped at 4000). */
  valueLength: 1000,
  /** Presets a scene could have. */
  presetIndex: 99,
  /** Messages read in one second; beyond it they are dropped unread, but for the second's last. */
  perSecond: 200,
} as const

/** A burst of `set`s mounts the scene again at most this often (a mount costs a frame or more). */
export const SET_APPLY_INTERVAL_MS = 100
/** A run of `lang` messages switches once, this long after the last (a switch mounts everything again). */
export const LANG_DEBOUNCE_MS = 150

/** A parameter name as the scenes spell them; `__proto__`, `constructor[x]` and HTML are not. */
const PARAM_NAME = /^[A-Za-z][A-Za-z0-9_-]{0,31}$/

const FIELDS: Record<HostMessage['type'], readonly string[]> = {
  set: ['state'],
  play: [],
  pause: [],
  preset: ['index'],
  lang: ['lang'],
}

/** A plain object (from JSON or structured clone), not an array, a Date, a DOM node or a class instance. */
function isPlainObject(value: unknown): value is Record<string, unknown> {
  if (typeof value !== 'object' || value === null || Array.isArray(value)) return false
  const proto: unknown = Object.getPrototypeOf(value)
  return proto === Object.prototype || proto === null
}

function hasOwn(object: object, key: string): boolean {
  return Object.prototype.hasOwnProperty.call(object, key)
}

/**
 * The outcome of reading a message: a valid one; a `set` whose state has names or values that
 * cannot be parameters (answered with an `error`); or nothing (ignored).
 */
export type Parsed = { ok: true; message: HostMessage } | { ok: false; invalid: string[] } | null

/** Checks one incoming message against its schema. Never throws, never recurses. */
export function parseHostMessage(data: unknown): Parsed {
  if (!isPlainObject(data)) return null
  const keys = Object.keys(data)
  if (keys.length > 8) return null
  if (data.target !== 'animation-lab' || data.version !== HOST_API_VERSION) return null
  const type = data.type
  if (typeof type !== 'string' || !hasOwn(FIELDS, type)) return null
  const allowed = FIELDS[type as HostMessage['type']]
  for (const key of keys) {
    if (key !== 'target' && key !== 'version' && key !== 'type' && !allowed.includes(key)) return null
  }
  switch (type) {
    case 'play':
    case 'pause':
      return { ok: true, message: { type } }
    case 'preset': {
      const index = data.index
      if (typeof index !== 'number' || !Number.isInteger(index) || index < 0 || index > LIMITS.presetIndex)
        return null
      return { ok: true, message: { type, index } }
    }
    case 'lang':
      return data.lang === 'pl' || data.lang === 'en'
        ? { ok: true, message: { type, lang: data.lang } }
        : null
    case 'set':
      return parseState(data.state)
  }
  return null
}

function parseState(value: unknown): Parsed {
  if (!isPlainObject(value)) return null
  const names = Object.keys(value)
  if (names.length > LIMITS.params) return null
  // A null-prototype object: no name, `__proto__` included, can reach Object.prototype.
  const state: StateParams = Object.create(null) as StateParams
  const invalid: string[] = []
  for (const name of names) {
    const raw = value[name]
    const text = typeof raw === 'number' && Number.isFinite(raw) ? String(raw) : raw
    const shellName = (SHELL_PARAMS as readonly string[]).includes(name)
    if (!PARAM_NAME.test(name) || shellName || typeof text !== 'string' || text.length > LIMITS.valueLength) {
      invalid.push(name)
      continue
    }
    state[name] = text
  }
  if (invalid.length > 0) return { ok: false, invalid: invalid.map(shortName) }
  return { ok: true, message: { type: 'set', state } }
}

/** A name as it is echoed back: short, and only characters that cannot be markup. */
function shortName(name: string): string {
  return name.slice(0, 40).replace(/[^A-Za-z0-9_\-[\]. ]/g, '?')
}

// The `origin=` parameter is read by the shell before this module loads (only inside a frame).
export { parseOrigin } from './route'

/** What the bridge needs from the shell: each is a small method there. */
export interface ShellPort {
  /** The mounted scene's id and its state as URL parameters (the definition's encode); null on the home page. */
  current(): { scene: string; state: StateParams } | null
  /** Decodes these parameters (a full set) for the mounted scene: the names it finds invalid. */
  check(state: StateParams): string[]
  /** Mounts the mounted scene again from these parameters (already checked). */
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

  /** Mounts the last state of a burst. */
  const applyPending = (): void => {
    scheduled = false
    const state = pending
    pending = null
    if (state) options.port.apply(state)
    // From the end of the mount: the frames between two mounts get at least the interval.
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
