/**
 * The status lines under the table of errors: overflow, and the periodicity of each method as the simulation
 * measured it (DIGEST §1: at 5° a frame (b)'s rounded R repeats every 72 frames, so (b)'s error stops growing; the
 * points of (a) and gl-matrix's (d) need not repeat, and their errors keep growing). Pure: no DOM.
 */
import type { Lang, Translate } from '../../ui/i18n'
import { formatCount, formatValue } from '../../ui/format'
import type { Periodicity } from './simulation'
import type { MoonKey } from './strings'

export interface StatusInput {
  frame: number
  step: number
  overflow: Readonly<Record<'a' | 'b' | 'd', number | null>>
  periodicity: Readonly<Periodicity>
}

/** "792 klatki", "5 klatek", "1 frame". */
export function framesText(frames: number, lang: Lang, t: Translate<MoonKey>): string {
  return formatCount(frames, lang, {
    one: t('frameOne'),
    few: t('frameFew'),
    many: t('frameMany'),
    other: t('frameOther'),
  })
}

/** "11,0 okrążenia", "1.0 orbits" (one decimal: a fraction in Polish takes the "other" form). */
export function orbitsText(frames: number, step: number, lang: Lang, t: Translate<MoonKey>): string {
  return formatCount(
    (frames * step) / 360,
    lang,
    { one: t('orbitOne'), few: t('orbitFew'), many: t('orbitMany'), other: t('orbitOther') },
    1,
  )
}

/** Overflow first, then one line per accumulating method, (a), (b), (d): its measured period, or that none was seen yet. */
export function statusLines(input: StatusInput, lang: Lang, t: Translate<MoonKey>): string[] {
  const lines: string[] = []
  const frameNumber = (n: number): string => formatValue(n, lang, { digits: 0 })
  for (const method of ['a', 'b', 'd'] as const) {
    const at = input.overflow[method]
    if (at !== null) lines.push(t('overflow', { method: `(${method})`, frame: frameNumber(at) }))
  }
  if (input.frame === 0) return lines
  const period = (frames: number): { frames: string; orbits: string } => ({
    frames: framesText(frames, lang, t),
    orbits: orbitsText(frames, input.step, lang, t),
  })
  const seen = frameNumber(input.frame)
  if (input.overflow.a === null) {
    const a = input.periodicity.a
    lines.push(a !== null ? t('periodicA', period(a)) : t('notPeriodicA', { frame: seen }))
  }
  for (const method of ['b', 'd'] as const) {
    if (input.overflow[method] !== null) continue
    const p = input.periodicity[method]
    lines.push(
      p !== null
        ? t('periodicMatrix', { method: `(${method})`, ...period(p) })
        : t('notPeriodicMatrix', { method: `(${method})`, frame: seen }),
    )
  }
  return lines
}
