import { describe, expect, it } from 'vitest'
import { translator } from '../../src/ui/i18n'
import { MoonSimulation } from '../../src/scenes/moon/model'
import { framesText, orbitsText, statusLines } from '../../src/scenes/moon/status'
import { strings } from '../../src/scenes/moon/strings'

const pl = translator(strings, 'pl')
const en = translator(strings, 'en')

describe('the moon’s status lines (issue 14 §2, §4)', () => {
  it('writes Polish plurals: 1 klatka, 2–4 and 22–24 klatki, 5–21 klatek, fractions of orbits', () => {
    expect(framesText(1, 'pl', pl)).toBe('1 klatka')
    for (const n of [2, 4, 22, 24, 72, 792]) expect(framesText(n, 'pl', pl)).toBe(`${n} klatki`)
    for (const n of [5, 12, 21, 25]) expect(framesText(n, 'pl', pl)).toBe(`${n} klatek`)
    expect(orbitsText(792, 5, 'pl', pl)).toBe('11,0 okrążenia')
    expect(orbitsText(72, 5, 'pl', pl)).toBe('1,0 okrążenia')
    expect(framesText(1, 'en', en)).toBe('1 frame')
    expect(framesText(72, 'en', en)).toBe('72 frames')
  })

  it('says "co 72 klatki (1,0 okrążenia)" and "792 klatki (11,0 okrążenia)"', () => {
    const lines = statusLines(
      {
        frame: 720_000,
        step: 5,
        overflow: { a: null, b: null, d: null },
        periodicity: { a: 792, b: 72, d: null },
      },
      'pl',
      pl,
    )
    expect(lines[0]).toContain('792 klatki (11,0 okrążenia)')
    expect(lines[1]).toContain('co 72 klatki (1,0 okrążenia)')
    expect(lines.join(' ')).not.toMatch(/klatek|okrążeń/)
  })

  it('reports the periodicity per method as measured: float32, 10 000 orbits (the app’s preset 2)', () => {
    // DIGEST §1: (b)'s R repeats every 72 frames; (a)'s shape error and gl-matrix's (d) keep growing.
    const sim = new MoonSimulation({
      precision: 'float32',
      bits: 8,
      stepDegrees: 5,
      repairEvery: 0,
      repairBy: 'rows',
    })
    sim.advanceNow(72 * 1000, { record: false })
    const at1000 = sim.measure()
    sim.advanceNow(72 * 10_000, { record: false })
    const at10000 = sim.measure()
    expect(sim.periodicity.b).toBe(72)
    expect(at10000.shape.b).toBe(at1000.shape.b) // stopped growing
    expect(at10000.shape.a).toBeGreaterThan(5 * at1000.shape.a) // keeps growing
    expect(at10000.determinant.d).toBeGreaterThan(1.02)
    const lines = statusLines(
      { frame: sim.frame, step: 5, overflow: sim.overflow, periodicity: sim.periodicity },
      'pl',
      pl,
    )
    expect(lines).toHaveLength(3)
    expect(lines[0]).toMatch(/^\(a\): do klatki 720\u202f000 nie wszystkie punkty/)
    expect(lines[0]).toContain('błąd kształtu (a) może dalej rosnąć')
    expect(lines[1]).toBe('(b): R powtarza się co 72 klatki (1,0 okrążenia), więc błąd (b) przestał rosnąć.')
    expect(lines[2]).toMatch(
      /^\(d\): R nie powtórzyła się do klatki 720\u202f000; błąd \(d\) może dalej rosnąć/,
    )
  }, 60_000)

  it('the note says which quantity stops growing, and that (a) and (d) do not', () => {
    for (const t of [pl, en]) {
      const note = t('notePeriodic')
      expect(note).toContain('72')
      expect(note).not.toMatch(/10–133/)
      expect(note).toMatch(/\(a\)/)
      expect(note).toMatch(/\(d\)/)
    }
    expect(pl('notePeriodic')).toContain('co 72 klatki')
  })

  it('carries the slide’s full titles of the three methods', () => {
    expect(pl('methodA')).toBe('(a) Obracanie przez zastosowanie macierzy przyrostowego obrotu')
    expect(pl('methodB')).toBe('(b) Obracanie przez przyrostowe uaktualnianie macierzy przekształcenia')
    expect(pl('methodC')).toBe(
      '(c) Obracanie przy użyciu macierzy przekształcenia utworzonej osobno dla każdej klatki',
    )
  })
})
