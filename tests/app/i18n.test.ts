import { describe, expect, it } from 'vitest'
import {
  chooseLang,
  defineStrings,
  formatNumber,
  parseNumber,
  writeNumber,
  type Strings,
} from '../../src/ui/i18n'
import { panelTranslator } from '../../src/app/panel-translator'

// Every dictionary in the app: the shell's, the controls', each scene's strings.ts and panel-strings.ts.
const modules = import.meta.glob<Record<string, unknown>>('../../src/**/*strings.ts', { eager: true })

function dictionaries(): [string, Strings<string>][] {
  const found: [string, Strings<string>][] = []
  for (const [file, module] of Object.entries(modules)) {
    for (const [name, value] of Object.entries(module)) {
      if (value && typeof value === 'object' && 'pl' in value && 'en' in value) {
        found.push([`${file}:${name}`, value as Strings<string>])
      }
    }
  }
  return found
}

describe('dictionaries', () => {
  it('finds the shell and control dictionaries at least', () => {
    const names = dictionaries().map(([name]) => name)
    expect(names.some((n) => n.includes('app/strings.ts:shellStrings'))).toBe(true)
    expect(names.some((n) => n.includes('ui/strings.ts:controlStrings'))).toBe(true)
  })

  it.each(dictionaries())(
    '%s has the same keys in Polish and English, and no empty strings',
    (_name, strings) => {
      expect(Object.keys(strings.pl).sort()).toEqual(Object.keys(strings.en).sort())
      for (const lang of ['pl', 'en'] as const) {
        for (const [key, text] of Object.entries(strings[lang])) {
          expect(typeof text, `${lang}.${key}`).toBe('string')
          expect((text as string).trim().length, `${lang}.${key} is empty`).toBeGreaterThan(0)
        }
      }
    },
  )

  // A scene's panel translator looks a key up in panel-strings.ts first, then in strings.ts: a key in both would
  // show the panel's text in the panel and the other in the views.
  const panels = Object.entries(modules).filter(([file]) => file.endsWith('/panel-strings.ts'))
  it('finds the panel dictionaries of the scenes that split their text', () => {
    const scenes = panels.map(([file]) => /scenes\/([^/]+)\//.exec(file)?.[1])
    expect(scenes).toEqual(expect.arrayContaining(['axis-angle', 'interpolation', 'quaternions']))
  })
  it.each(panels)('%s shares no key with the scene’s strings.ts', (file, module) => {
    const scene = modules[file.replace('panel-strings.ts', 'strings.ts')]?.strings as
      Strings<string> | undefined
    const panel = module.panelStrings as Strings<string> | undefined
    expect(scene, 'strings.ts exports strings').toBeDefined()
    expect(panel, 'panel-strings.ts exports panelStrings').toBeDefined()
    for (const lang of ['pl', 'en'] as const)
      expect(Object.keys(panel![lang]).filter((key) => key in scene![lang])).toEqual([])
  })

  it('uses the lecture’s Polish terms in the scene titles and summaries', async () => {
    const { SCENES } = await import('../../src/app/registry')
    const { cardOf } = await import('../../src/app/home')
    const polish = SCENES.map((scene) => `${scene.meta.title.pl} ${cardOf(scene.id)?.summary.pl}`).join(' ')
    for (const term of [
      'Kąty Eulera',
      'Kwaterniony',
      'Ortonormalizacja',
      'blokada przegubu',
      'Kąt i oś obrotu',
    ]) {
      expect(polish.toLowerCase()).toContain(term.toLowerCase())
    }
  })
})

describe('panel translator', () => {
  const scene = defineStrings({ pl: { play: 'Odtwarzaj', k: 'k = {k}' }, en: { play: 'Play', k: 'k = {k}' } })
  const panel = defineStrings({ pl: { start: 'Początek {n}' }, en: { start: 'Start {n}' } })
  it('reads the panel’s own keys from its table and the rest from the scene’s, in the language asked for', () => {
    const pl = panelTranslator(scene, panel, 'pl')
    expect(pl('start', { n: 1.5 })).toBe('Początek 1,5')
    expect(pl('play')).toBe('Odtwarzaj')
    expect(pl('k', { k: -0.25 })).toBe('k = −0,25')
    expect(panelTranslator(scene, panel, 'en')('start', { n: 2 })).toBe('Start 2')
  })
})

describe('language choice', () => {
  const storage = (value: string | null) => ({ getItem: () => value })
  it('prefers ?lang, then the remembered choice, then the browser', () => {
    expect(chooseLang(new URLSearchParams('lang=en'), storage('pl'), 'pl-PL')).toBe('en')
    expect(chooseLang(new URLSearchParams(''), storage('en'), 'pl-PL')).toBe('en')
    expect(chooseLang(new URLSearchParams(''), storage(null), 'pl-PL')).toBe('pl')
    expect(chooseLang(new URLSearchParams('lang=xx'), storage('garbage'), 'de')).toBe('en')
  })
  it('survives blocked storage', () => {
    const blocked = {
      getItem: () => {
        throw new Error('SecurityError')
      },
    }
    expect(chooseLang(new URLSearchParams(''), blocked, 'pl')).toBe('pl')
  })
})

describe('numbers on screen', () => {
  it('uses a decimal comma in Polish and a true minus sign', () => {
    expect(formatNumber(-22.5, 'pl', 1)).toBe('−22,5')
    expect(formatNumber(32.96, 'en', 2)).toBe('32.96')
  })
  it('never shows NaN or -0', () => {
    expect(formatNumber(NaN, 'en')).toBe('—')
    expect(formatNumber(Infinity, 'en')).toBe('∞')
    expect(formatNumber(-1e-12, 'en', 3)).not.toContain('−0.000')
    expect(formatNumber(-0, 'en', 2)).toBe('0.00')
  })
  it('switches to powers of ten for tiny and huge magnitudes', () => {
    expect(formatNumber(6.25e-5, 'en', 3)).toBe('6.25·10⁻⁵')
    expect(formatNumber(1.5e9, 'pl', 2)).toBe('1,5·10⁹')
  })
  it('groups digits in threes only from five digits on (Polish style), and reads the groups back', () => {
    expect(formatNumber(720000, 'pl', 0)).toBe('720\u202f000')
    expect(formatNumber(1000, 'pl', 0)).toBe('1000')
    expect(formatNumber(9999.5, 'pl', 1)).toBe('9999,5')
    expect(formatNumber(-12345.25, 'en', 2)).toBe('−12\u202f345.25')
    expect(writeNumber(10000, 'pl')).toBe('10\u202f000')
    expect(writeNumber(1000, 'en')).toBe('1000')
    expect(parseNumber('10 000')).toBe(10000)
    expect(parseNumber('720\u202f000,5')).toBe(720000.5)
    expect(parseNumber(formatNumber(-1234567.5, 'pl', 1))).toBe(-1234567.5)
    for (const bad of ['1 00', '10 0000', '1 000 00']) expect(parseNumber(bad)).toBeNaN()
  })
  it('parses what people type, and nothing else', () => {
    expect(parseNumber('2,5')).toBe(2.5)
    expect(parseNumber(' −3 ')).toBe(-3)
    expect(parseNumber('1e-3')).toBe(0.001)
    for (const bad of ['', 'abc', '1..2', '0x10', 'Infinity', 'NaN', '<b>1</b>', '1 2'])
      expect(parseNumber(bad)).toBeNaN()
    expect(parseNumber('1e400')).toBe(Infinity) // the fields reject it as "not a number" (not finite)
  })
})
