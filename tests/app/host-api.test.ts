import { describe, expect, it } from 'vitest'
import {
  LIMITS,
  createHostBridge,
  parseHostMessage,
  parseOrigin,
  type ShellPort,
} from '../../src/app/host-api'

const msg = (fields: Record<string, unknown>): unknown => ({ target: 'animation-lab', version: 1, ...fields })

describe('host messages', () => {
  it('accepts each documented message', () => {
    expect(parseHostMessage(msg({ type: 'play' }))).toEqual({ ok: true, message: { type: 'play' } })
    expect(parseHostMessage(msg({ type: 'pause' }))).toEqual({ ok: true, message: { type: 'pause' } })
    expect(parseHostMessage(msg({ type: 'preset', index: 2 }))).toEqual({
      ok: true,
      message: { type: 'preset', index: 2 },
    })
    expect(parseHostMessage(msg({ type: 'lang', lang: 'pl' }))).toEqual({
      ok: true,
      message: { type: 'lang', lang: 'pl' },
    })
    const set = parseHostMessage(msg({ type: 'set', state: { t: '0.25', from: '0,90,0', speed: 2 } }))
    expect(set?.ok && set.message.type === 'set' && { ...set.message.state }).toEqual({
      t: '0.25',
      from: '0,90,0',
      speed: '2',
    })
  })

  it('ignores what is not addressed to the app, of another version, or of an unknown type', () => {
    for (const data of [
      null,
      undefined,
      42,
      'play',
      [],
      { type: 'play' },
      { target: 'other', version: 1, type: 'play' },
      { target: 'animation-lab', version: 2, type: 'play' },
      { target: 'animation-lab', version: '1', type: 'play' },
      msg({ type: 'explode' }),
      msg({ type: 'toString' }),
      msg({ type: '__proto__' }),
      msg({ type: 'play', extra: 1 }),
      msg({ type: 'preset', index: -1 }),
      msg({ type: 'preset', index: 1.5 }),
      msg({ type: 'preset', index: '1' }),
      msg({ type: 'preset', index: LIMITS.presetIndex + 1 }),
      msg({ type: 'lang', lang: 'de' }),
      msg({ type: 'set', state: 'a=1' }),
      msg({ type: 'set', state: ['a'] }),
      msg({ type: 'set', state: new Date() }),
      msg({ type: 'set' }),
    ])
      expect(parseHostMessage(data), JSON.stringify(data)).toBeNull()
  })

  it('names the parameters of a set that cannot be parameters', () => {
    const hostile = JSON.parse('{"__proto__": {"polluted": "1"}, "t": "0.5"}') as unknown
    expect(parseHostMessage(msg({ type: 'set', state: hostile }))).toEqual({
      ok: false,
      invalid: ['__proto__'],
    })
    expect(({} as Record<string, unknown>).polluted).toBeUndefined()
    expect(parseHostMessage(msg({ type: 'set', state: { t: { deep: { deeper: 1 } } } }))).toEqual({
      ok: false,
      invalid: ['t'],
    })
    expect(parseHostMessage(msg({ type: 'set', state: { t: 'x'.repeat(LIMITS.valueLength + 1) } }))).toEqual({
      ok: false,
      invalid: ['t'],
    })
    expect(parseHostMessage(msg({ type: 'set', state: { '<img src=x onerror=alert(1)>': '1' } }))).toEqual({
      ok: false,
      invalid: ['?img src?x onerror?alert?1??'],
    })
    // The shell's own parameters are not a scene's state.
    expect(parseHostMessage(msg({ type: 'set', state: { lang: 'en' } }))).toEqual({
      ok: false,
      invalid: ['lang'],
    })
    expect(parseHostMessage(msg({ type: 'set', state: { t: Infinity } }))).toEqual({
      ok: false,
      invalid: ['t'],
    })
  })

  it('does not walk deep or wide payloads', () => {
    let deep: Record<string, unknown> = {}
    for (let i = 0; i < 100_000; i++) deep = { a: deep }
    expect(parseHostMessage(msg({ type: 'set', state: deep }))).toEqual({ ok: false, invalid: ['a'] })
    const wide = Object.fromEntries(Array.from({ length: 10_000 }, (_, i) => [`p${i}`, '1']))
    expect(parseHostMessage(msg({ type: 'set', state: wide }))).toBeNull()
    expect(
      parseHostMessage(
        msg({ type: 'play', ...Object.fromEntries(Array.from({ length: 50 }, (_, i) => [`x${i}`, 1])) }),
      ),
    ).toBeNull()
  })
})

describe('origin parameter', () => {
  it('takes an http(s) origin as URL.origin spells it', () => {
    expect(parseOrigin(null)).toEqual({ origin: null, invalid: false })
    expect(parseOrigin('https://moodle.example.edu')).toEqual({
      origin: 'https://moodle.example.edu',
      invalid: false,
    })
    expect(parseOrigin('https://moodle.example.edu/')).toEqual({
      origin: 'https://moodle.example.edu',
      invalid: false,
    })
    expect(parseOrigin('http://127.0.0.1:8080')).toEqual({ origin: 'http://127.0.0.1:8080', invalid: false })
  })
  it('rejects paths, other schemes and junk', () => {
    for (const value of ['https://a.edu/course', 'javascript:alert(1)', 'file:///x', '*', '', 'moodle.edu'])
      expect(parseOrigin(value).invalid, value).toBe(true)
  })
})

describe('messages that came before the host API loaded', () => {
  /** A framed window: its parent is another object; listeners are recorded, not run. */
  function framedWindow(): Window {
    const parent = { postMessage: () => undefined }
    return {
      parent,
      addEventListener: () => undefined,
      removeEventListener: () => undefined,
    } as unknown as Window
  }
  const port = (calls: string[]): ShellPort => ({
    current: () => ({ scene: 'euler', state: {} }),
    check: () => [],
    apply: () => calls.push('apply'),
    setPlaying: (on) => calls.push(on ? 'play' : 'pause'),
    preset: (index) => calls.push(`preset ${index}`),
    lang: (lang) => calls.push(`lang ${lang}`),
  })
  const event = (source: unknown, data: unknown): MessageEvent =>
    ({ source, origin: 'https://moodle.example.edu', data }) as unknown as MessageEvent

  it('are read in order, as they would have been when they came', () => {
    const self = framedWindow()
    const calls: string[] = []
    createHostBridge({
      port: port(calls),
      origin: { origin: null, invalid: false },
      self,
      early: [
        event(self.parent, msg({ type: 'play' })),
        event(self.parent, msg({ type: 'preset', index: 1 })),
        event(self.parent, msg({ type: 'pause' })),
      ],
    })
    expect(calls).toEqual(['play', 'preset 1', 'pause'])
  })

  it('from another window than the parent, or another origin than origin=, are dropped', () => {
    const self = framedWindow()
    const calls: string[] = []
    createHostBridge({
      port: port(calls),
      origin: { origin: 'https://other.example.edu', invalid: false },
      self,
      early: [event({}, msg({ type: 'play' })), event(self.parent, msg({ type: 'play' }))],
    })
    expect(calls).toEqual([])
  })
})
