/**
 * Issue 28, floods: 5000 `set`s end on the last one sent, 1000 alternating `lang`s switch once, and
 * what is dropped beyond the rate is answered with one `error` of kind `rate-limited` naming how many.
 */
import { afterEach, beforeEach, describe, expect, it, vi } from 'vitest'
import {
  LANG_DEBOUNCE_MS,
  LIMITS,
  SET_APPLY_INTERVAL_MS,
  createHostBridge,
  type ShellPort,
  type StateParams,
} from '../../src/app/host-api'

const msg = (fields: Record<string, unknown>): unknown => ({ target: 'animation-lab', version: 1, ...fields })

interface Rig {
  send(data: unknown): void
  posted: Record<string, unknown>[]
  applied: StateParams[]
  langs: string[]
  playing: boolean[]
}

function rig(): Rig {
  let listener: ((event: MessageEvent) => void) | null = null
  const posted: Record<string, unknown>[] = []
  const parent = { postMessage: (data: Record<string, unknown>) => posted.push(data) }
  const self = {
    parent,
    addEventListener: (_: string, run: (event: MessageEvent) => void) => (listener = run),
    removeEventListener: () => undefined,
  } as unknown as Window
  const applied: StateParams[] = []
  const langs: string[] = []
  const playing: boolean[] = []
  let state: StateParams = { t: '0' }
  const port: ShellPort = {
    current: () => ({ scene: 'interpolation', state }),
    check: (next) => (Number.isFinite(Number(next.t)) ? [] : ['t']),
    apply: (next) => {
      state = { ...next }
      applied.push(state)
    },
    setPlaying: (on) => playing.push(on),
    preset: () => undefined,
    lang: (lang) => langs.push(lang),
  }
  createHostBridge({ port, origin: { origin: null, invalid: false }, self, now: () => Date.now() })
  return {
    send: (data) =>
      listener?.({ source: parent, origin: 'https://course.example.edu', data } as unknown as MessageEvent),
    posted,
    applied,
    langs,
    playing,
  }
}

describe('host message floods', () => {
  beforeEach(() => {
    vi.useFakeTimers()
  })
  afterEach(() => {
    vi.useRealTimers()
  })

  it('5000 sets in one second mount at most once per interval and end on the last one sent', () => {
    const host = rig()
    const count = 5000
    for (let i = 1; i <= count; i++) {
      host.send(msg({ type: 'set', state: { t: String(i / count) } }))
      vi.advanceTimersByTime(0.2) // 5000 a second
    }
    vi.advanceTimersByTime(1000 + SET_APPLY_INTERVAL_MS)
    expect(host.applied.at(-1)).toEqual({ t: '1' })
    // The 200 read came in the first 40 ms: one mount for them at most per interval, then the last.
    expect(host.applied.length).toBeLessThanOrEqual(3)
    // Beyond 200 a second, dropped unread but for the second's last (t = 1): the host hears 4799.
    expect(host.posted.filter((m) => m.type === 'error')).toEqual([
      {
        source: 'animation-lab',
        version: 1,
        type: 'error',
        kind: 'rate-limited',
        dropped: count - LIMITS.perSecond - 1,
      },
    ])
  })

  it('1000 alternating lang messages switch at most twice, ending on the last', () => {
    const host = rig()
    // 100 within the rate, 1 ms apart: one switch, LANG_DEBOUNCE_MS after the last.
    for (let i = 0; i < 100; i++) {
      host.send(msg({ type: 'lang', lang: i % 2 === 0 ? 'en' : 'pl' }))
      vi.advanceTimersByTime(1)
    }
    expect(host.langs).toEqual([])
    vi.advanceTimersByTime(LANG_DEBOUNCE_MS)
    expect(host.langs).toEqual(['pl'])
    // 900 more within the same second: 100 read (one debounced switch), the rest dropped but for the last.
    for (let i = 100; i < 1000; i++) host.send(msg({ type: 'lang', lang: i % 2 === 0 ? 'en' : 'pl' }))
    vi.advanceTimersByTime(1000 + LANG_DEBOUNCE_MS)
    expect(host.langs.length).toBeLessThanOrEqual(3)
    expect(host.langs.at(-1)).toBe('pl')
  })

  it('beyond the rate the rest is dropped and counted, and the host hears the count once', () => {
    const host = rig()
    const sent = 1000
    for (let i = 0; i < sent; i++) host.send(msg({ type: i % 2 === 0 ? 'play' : 'pause' }))
    expect(host.playing).toHaveLength(LIMITS.perSecond)
    vi.advanceTimersByTime(1000)
    // The second's last message (a pause) is read when it ends; the rest is counted.
    expect(host.playing).toHaveLength(LIMITS.perSecond + 1)
    expect(host.playing.at(-1)).toBe(false)
    expect(host.posted.filter((m) => m.type === 'error')).toEqual([
      {
        source: 'animation-lab',
        version: 1,
        type: 'error',
        kind: 'rate-limited',
        dropped: sent - LIMITS.perSecond - 1,
      },
    ])
    // The next second starts afresh.
    host.send(msg({ type: 'play' }))
    expect(host.playing).toHaveLength(LIMITS.perSecond + 2)
  })

  it('an invalid set is still answered, with kind invalid', () => {
    const host = rig()
    host.send(msg({ type: 'set', state: { t: 'abc' } }))
    expect(host.posted).toContainEqual({
      source: 'animation-lab',
      version: 1,
      type: 'error',
      kind: 'invalid',
      request: 'set',
      invalid: ['t'],
    })
    vi.advanceTimersByTime(SET_APPLY_INTERVAL_MS)
    expect(host.applied).toEqual([])
  })
})
