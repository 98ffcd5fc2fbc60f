/**
 * #/scale's words for screen readers (src/app/view-descriptions.ts writes them): the airport's distance from the world
 * origin, where its vertices are stored, and the float32 grid they snap to there (./model.ts, float32Spacing).
 */
import type { Lang } from '../../ui/i18n'
import type { SceneDescription } from '../../app/scene'
import { float32Spacing, formatLength } from './model'
import type { ScaleState } from './state'

const WORDS = {
  pl: {
    airport: (distance: string) => `Lotnisko w odległości D = ${distance} od początku układu świata.`,
    world: (spacing: string) =>
      `Wierzchołki zapisane we współrzędnych świata (float32): siatka liczb co ${spacing}, więc lotnisko drga.`,
    local: (spacing: string) =>
      `Lekarstwo włączone: wierzchołki względem własnego początku lotniska; siatka co ${spacing} przy D byłaby widoczna, teraz obraz jest stabilny.`,
    drift: 'Kamera powoli dryfuje.',
    summary:
      'Lotnisko daleko od początku układu, zapisane w liczbach float32. Strzałki ← → zmieniają odległość dziesięciokrotnie, o włącza lokalny początek układu, spacja dryf kamery.',
  },
  en: {
    airport: (distance: string) => `An airport at distance D = ${distance} from the world origin.`,
    world: (spacing: string) =>
      `Vertices stored in world coordinates (float32): the number grid is ${spacing} apart, so the airport jitters.`,
    local: (spacing: string) =>
      `Remedy on: vertices relative to the airport's own origin; the ${spacing} grid at D would show, the picture is steady now.`,
    drift: 'The camera drifts slowly.',
    summary:
      'An airport far from the world origin, stored in float32 numbers. The arrows ← → change the distance tenfold, o turns on a local origin, space the camera drift.',
  },
} as const

export function describe(state: ScaleState, lang: Lang): SceneDescription {
  const w = WORDS[lang]
  const spacing = formatLength(float32Spacing(state.distance), lang)
  const view = [
    w.airport(formatLength(state.distance, lang)),
    state.localOrigin ? w.local(spacing) : w.world(spacing),
    state.drift ? w.drift : '',
  ]
    .filter(Boolean)
    .join(' ')
  return { views: [view], summary: `${w.summary} ${view}` }
}
