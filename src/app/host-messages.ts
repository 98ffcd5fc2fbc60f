/**
 * The host API's messages (src/app/host-api.ts, docs/embedding.md): their version, their bounds and the parser
 * that checks what a course page sends against its schema, without walking it (no recursion, bounded sizes).
 */
import type { Lang } from '../ui/i18n'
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
export function shortName(name: string): string {
  return name.slice(0, 40).replace(/[^A-Za-z0-9_\-[\]. ]/g, '?')
}
