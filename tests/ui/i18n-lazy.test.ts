/**
 * Dictionaries whose tables load on demand (src/ui/i18n.ts: lazyStrings, loadLanguage, preferLanguage), as the built
 * app has them (build/split-strings-by-language.ts). Each test gets a fresh copy of the module: its list of
 * dictionaries and its preferred language are the module's own state.
 */
import { beforeEach, describe, expect, it, vi } from 'vitest'

type I18n = typeof import('../../src/ui/i18n')
let i18n: I18n

beforeEach(async () => {
  vi.resetModules()
  i18n = await import('../../src/ui/i18n')
})

/** A table loader that counts its calls and resolves when the test says so. */
function loader(table: Record<string, string>) {
  let release: () => void = () => undefined
  const gate = new Promise<void>((resolve) => (release = resolve))
  const load = vi.fn(async () => {
    await gate
    return { default: table }
  })
  return { load, release }
}

describe('lazy dictionaries', () => {
  it('fetch nothing until a language is asked for, then that language only', async () => {
    const pl = loader({ hello: 'cześć' })
    const en = loader({ hello: 'hello' })
    const strings = i18n.lazyStrings({ pl: pl.load, en: en.load })
    expect(pl.load).not.toHaveBeenCalled()
    expect(en.load).not.toHaveBeenCalled()
    pl.release()
    await i18n.loadLanguage('pl')
    expect(i18n.translator(strings, 'pl')('hello' as never)).toBe('cześć')
    expect(en.load).not.toHaveBeenCalled()
  })

  it('start to fetch the preferred language as soon as they are evaluated, and loadLanguage waits for that fetch', async () => {
    i18n.preferLanguage('en')
    const pl = loader({ hello: 'cześć' })
    const en = loader({ hello: 'hello' })
    const strings = i18n.lazyStrings({ pl: pl.load, en: en.load })
    // Asked for at evaluation, before anyone awaited it: the fetch runs beside the rest of the scene's code.
    expect(en.load).toHaveBeenCalledTimes(1)
    expect(pl.load).not.toHaveBeenCalled()
    let loaded = false
    const waiting = i18n.loadLanguage('en').then(() => (loaded = true))
    await Promise.resolve()
    expect(loaded).toBe(false) // the table has not arrived yet
    en.release()
    await waiting
    expect(en.load).toHaveBeenCalledTimes(1) // the same fetch, not a second one
    expect(i18n.translator(strings, 'en')('hello' as never)).toBe('hello')
  })

  it('evaluated before the language was known start to fetch it when it is told', () => {
    const en = loader({ hello: 'hello' })
    i18n.lazyStrings({ pl: loader({}).load, en: en.load })
    expect(en.load).not.toHaveBeenCalled()
    i18n.preferLanguage('en')
    expect(en.load).toHaveBeenCalledTimes(1)
  })

  it('fetch a table again after a failed fetch, and report the failure to whoever waits', async () => {
    let calls = 0
    const load = vi.fn(async () => {
      if (++calls === 1) throw new Error('offline')
      return { default: { hello: 'hello' } }
    })
    const strings = i18n.lazyStrings({ pl: load, en: load })
    await expect(i18n.loadLanguage('en')).rejects.toThrow('offline')
    await i18n.loadLanguage('en')
    expect(load).toHaveBeenCalledTimes(2)
    expect(i18n.translator(strings, 'en')('hello' as never)).toBe('hello')
  })

  it('a preferred fetch that fails is retried by loadLanguage, and its failure is not left unhandled', async () => {
    const unhandled = vi.fn()
    process.on('unhandledRejection', unhandled)
    let calls = 0
    const load = vi.fn(async () => {
      if (++calls === 1) throw new Error('offline')
      return { default: { hello: 'hello' } }
    })
    i18n.preferLanguage('pl')
    i18n.lazyStrings({ pl: load, en: load })
    await new Promise((resolve) => setImmediate(resolve)) // the failed fetch settles
    await i18n.loadLanguage('pl')
    expect(load).toHaveBeenCalledTimes(2)
    await new Promise((resolve) => setImmediate(resolve))
    process.off('unhandledRejection', unhandled)
    expect(unhandled).not.toHaveBeenCalled()
  })
})
