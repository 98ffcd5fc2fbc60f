/**
 * An assignment: a list of exercises walked through in turn, given in the address
 * (`assignment=moon:1,gimbal:2,interpolation:1`) or by a SCORM package (scorm.config.json).
 * Pure: the parsing, the seeds and the score, tested in Node.
 */
import { MAX_SEED } from '../app/exercise'
import type { ExerciseWork } from '../app/exercise-storage'

export interface AssignmentItem {
  scene: string
  /** 1-based, as in `exercise=`. */
  exercise: number
}

/** More would not fit SCORM 1.2's 4096 characters of suspend_data with the answers. */
const MAX_ITEMS = 20

/** `moon:1,gimbal:2` → items; null when any part is malformed (the shell then shows its notice). */
export function parseAssignment(text: string | null): AssignmentItem[] | null {
  if (!text) return null
  const parts = text.split(',')
  if (parts.length > MAX_ITEMS) return null
  const items: AssignmentItem[] = []
  for (const part of parts) {
    const match = /^([a-z][a-z0-9-]{0,39}):([1-9]\d?)$/.exec(part.trim())
    if (!match) return null
    items.push({ scene: match[1], exercise: Number(match[2]) })
  }
  return items
}

export function formatAssignment(items: readonly AssignmentItem[]): string {
  return items.map((item) => `${item.scene}:${item.exercise}`).join(',')
}

/**
 * The seed of an exercise for a student: FNV-1a (32 bits) of `student|scene|exercise`, folded
 * into 1…MAX_SEED. The same student gets the same variant every time; different students
 * almost always different ones (1 in 9999 share one). Not a secret: the seed is on screen.
 */
export function seedFor(studentId: string, item: AssignmentItem): number {
  const text = `${studentId}|${item.scene}|${item.exercise}`
  let hash = 0x811c9dc5
  for (let i = 0; i < text.length; i++) {
    hash ^= text.charCodeAt(i)
    hash = Math.imul(hash, 0x01000193) >>> 0
  }
  return 1 + (hash % MAX_SEED)
}

export function workKey(item: AssignmentItem, seed: number): string {
  return `${item.scene}:${item.exercise}:${seed}`
}

export type LessonStatus = 'incomplete' | 'passed' | 'failed'

export interface Summary {
  /** 0–100: the mean over the items of each one's best share of right fields. */
  raw: number
  /** Items checked at least once. */
  done: number
  solved: number
  status: LessonStatus
}

/** The score and status of an assignment from its items' work; `mastery` is 0–100. */
export function summarize(works: readonly (ExerciseWork | null)[], mastery: number): Summary {
  const count = works.length
  const best = works.reduce((sum, work) => sum + (work?.correct ? 1 : (work?.best ?? 0)), 0)
  const raw = count === 0 ? 0 : Math.round((100 * best) / count)
  const done = works.filter((work) => (work?.attempts ?? 0) > 0).length
  const solved = works.filter((work) => work?.correct).length
  const status: LessonStatus = done < count ? 'incomplete' : raw >= mastery ? 'passed' : 'failed'
  return { raw, done, solved, status }
}
