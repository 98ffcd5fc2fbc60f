/**
 * #/orthonormalization's words for screen readers (src/app/view-descriptions.ts writes them): the matrix the view
 * draws now (M, or the recipe after 1, 2 or 3 steps; ./model.ts's derive), its rows, its orthonormality error
 * ‖MᵀM − I‖_F and its determinant.
 */
import type { Lang } from '../../ui/i18n'
import type { SceneDescription } from '../../app/scene'
import { mat3 } from '../../math'
import { formatTuple, formatValue } from '../../ui/format'
import { derive } from './model'
import type { OrthonormalizationState } from './state'

const WORDS = {
  pl: {
    input: 'Macierz M przed naprawą',
    after: (step: number) => `Macierz po kroku ${step} z 3`,
    by: { rows: 'na wierszach', columns: 'na kolumnach' },
    method: {
      lecture: 'przepis z wykładu',
      'slide-literal': 'przepis dosłownie ze slajdu',
      'gram-schmidt': 'Gram–Schmidt',
    },
    rows: 'wiersze',
    error: 'błąd ortonormalności ‖MᵀM − I‖',
    determinant: 'wyznacznik',
    failed: 'Przepis się nie udał: wektor zerowy albo dwa (prawie) równoległe.',
    mirror: 'Wyznacznik ujemny: to odbicie, nie obrót.',
    summary:
      'Macierz obrotu zepsuta błędami zaokrągleń, pokazana jako strzałki wierszy i kolumn i przekształcony sześcian, naprawiana krok po kroku. Strzałki ← → i spacja wykonują kroki przepisu, pola zmieniają macierz i metodę.',
  },
  en: {
    input: 'The matrix M before the repair',
    after: (step: number) => `The matrix after step ${step} of 3`,
    by: { rows: 'on the rows', columns: 'on the columns' },
    method: {
      lecture: "the lecture's recipe",
      'slide-literal': 'the recipe as the slide prints it',
      'gram-schmidt': 'Gram–Schmidt',
    },
    rows: 'rows',
    error: 'orthonormality error ‖MᵀM − I‖',
    determinant: 'determinant',
    failed: 'The recipe failed: a zero vector, or two (nearly) parallel ones.',
    mirror: 'Negative determinant: a reflection, not a rotation.',
    summary:
      'A rotation matrix spoilt by rounding errors, drawn as arrows of its rows and columns and a transformed cube, repaired step by step. The arrows ← → and space make the recipe’s steps, the fields change the matrix and the method.',
  },
} as const

export function describe(state: OrthonormalizationState, lang: Lang): SceneDescription {
  const w = WORDS[lang]
  const derived = derive(state)
  const m = derived.shown
  const head =
    state.step === 0 ? w.input : `${w.after(state.step)} (${w.method[state.method]}, ${w.by[state.by]})`
  const rows = [0, 1, 2].map((r) => formatTuple(m.slice(3 * r, 3 * r + 3), lang, { digits: 3 })).join(' ')
  const error = mat3.orthonormalityError(m)
  const determinant = mat3.determinant(m)
  let view = `${head}: ${w.rows} ${rows}; ${w.error} = ${formatValue(error, lang, { digits: 2 })}, ${w.determinant} ${formatValue(determinant, lang, { digits: 3 })}.`
  if (!derived.steps && state.step > 0) view += ` ${w.failed}`
  if (determinant < 0) view += ` ${w.mirror}`
  return { views: [view], summary: `${w.summary} ${head}.` }
}
