/**
 * Student exercises: 2–4 per scene, each with automatic checking, hints and a worked solution.
 *
 * An exercise is a function of a seed: the same `#/quaternions?exercise=2&seed=17` gives every
 * student the same numbers, so a lecturer can hand out one variant and check the answers.
 * Each scene's exercises live in src/scenes/<id>/exercises.ts (strings beside them in
 * exercise-strings.ts); the shell shows them below the scene (src/app/exercise-panel.ts).
 */
import { mulberry32 } from '../math/random'
import type { Lang } from '../ui/i18n'

interface AnswerField {
  id: string
  label: string
  /** The expected value; used by the default check. */
  expected?: number
  /** How far off an answer may be and still count (the numbers are rounded for people). */
  tolerance?: number
  /** A unit after the field, e.g. "°". */
  unit?: string
}

export interface Exercise {
  title: string
  /** The task, as plain text (lines). */
  prompt: string[]
  /** An optional formula shown with the task (TeX). */
  tex?: string
  answers: AnswerField[]
  /** Hints, revealed one at a time. */
  hints: string[]
  /** The worked solution, step by step (lines of text). */
  solution: string[]
  /**
   * Checks the answers; by default each field must be within its tolerance of its expected
   * value. Exercises with many right answers (e.g. "find angles that lock the gimbal") override it.
   */
  check?(values: Record<string, number>): Record<string, boolean>
}

export interface ExerciseDefinition {
  /** Builds the variant of this seed in this language. */
  create(seed: number, lang: Lang): Exercise
}

/**
 * One answer field for each component of a vector (x, y, z; s, x, y, z …): field `ids[i]`, named `label(ids[i])`,
 * expects `values[i]` within `tolerance`.
 */
export function componentAnswers<Id extends string>(
  ids: readonly Id[],
  label: (id: Id) => string,
  values: ArrayLike<number>,
  tolerance: number,
): AnswerField[] {
  return ids.map((id, i) => ({ id, label: label(id), expected: values[i], tolerance }))
}

/** The default check: every field within tolerance of its expected value. */
export function checkAnswers(exercise: Exercise, values: Record<string, number>): Record<string, boolean> {
  if (exercise.check) return exercise.check(values)
  const result: Record<string, boolean> = {}
  for (const field of exercise.answers) {
    const value = values[field.id]
    const expected = field.expected ?? NaN
    result[field.id] = Number.isFinite(value) && Math.abs(value - expected) <= (field.tolerance ?? 1e-6)
  }
  return result
}

/**
 * The exercises' seeded generator: mulberry32 (src/math/random.ts), with seed 0 (and any multiple of 2³²) taken
 * as 0x9e3779b9, as it always was here, so that every variant keeps its numbers.
 */
export function seededRandom(seed: number): () => number {
  return mulberry32(seed >>> 0 || 0x9e3779b9)
}

/** A whole number in [min, max] from the generator. */
export function randomInt(random: () => number, min: number, max: number): number {
  return min + Math.floor(random() * (max - min + 1))
}

/** One of the items. */
export function pick<T>(random: () => number, items: readonly T[]): T {
  return items[Math.floor(random() * items.length)]
}

/** Seeds are small positive integers, easy to read out in a lecture hall. */
export const MAX_SEED = 9999
