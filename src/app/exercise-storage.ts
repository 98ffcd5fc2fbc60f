/**
 * Where a student's work on an exercise is kept: the answers typed, how many hints are shown,
 * the checks made and the best result, per variant (`scene:exercise:seed`).
 *
 * By default it is this browser's localStorage. Inside an LMS the SCORM run-time (src/scorm/)
 * puts a store of its own here, kept in `cmi.suspend_data`, before any exercise opens. Whoever
 * wants to hear of each check (the host API, the SCORM run-time) subscribes with onExerciseCheck.
 */
import type { ExerciseReport } from './host-api'

export interface ExerciseWork {
  /** The text in each answer field, by field id. */
  answers: Record<string, string>
  /** How many hints are shown. */
  hints: number
  /** Checks made. */
  attempts: number
  /** The last check, by field id; null before the first. */
  fields: Record<string, boolean> | null
  /** The best share of right fields in any check (0–1). */
  best: number
  /** Solved: every field right in some check. */
  correct: boolean
}

export interface ExerciseStore {
  load(key: string): ExerciseWork | null
  save(key: string, work: ExerciseWork): void
  /** Every variant with work in it. */
  keys(): string[]
}

export const WORK_KEY = 'animation-lab:exercise-work'
/** Bounds for what is read back: a store edited by hand or by a hostile page cannot grow the page. */
const MAX_FIELDS = 16
const MAX_ANSWER = 40
const MAX_VARIANTS = 200

export function emptyWork(): ExerciseWork {
  return { answers: {}, hints: 0, attempts: 0, fields: null, best: 0, correct: false }
}

/** Reads a stored record back, or null where it is not one; never throws. */
export function sanitizeWork(value: unknown): ExerciseWork | null {
  if (typeof value !== 'object' || value === null || Array.isArray(value)) return null
  const v = value as Record<string, unknown>
  const count = (n: unknown, max: number): number =>
    typeof n === 'number' && Number.isInteger(n) && n >= 0 ? Math.min(n, max) : 0
  const answers: Record<string, string> = {}
  if (typeof v.answers === 'object' && v.answers !== null && !Array.isArray(v.answers)) {
    for (const [id, text] of Object.entries(v.answers).slice(0, MAX_FIELDS)) {
      if (/^[A-Za-z0-9_-]{1,32}$/.test(id) && typeof text === 'string')
        answers[id] = text.slice(0, MAX_ANSWER)
    }
  }
  let fields: Record<string, boolean> | null = null
  if (typeof v.fields === 'object' && v.fields !== null && !Array.isArray(v.fields)) {
    fields = {}
    for (const [id, right] of Object.entries(v.fields).slice(0, MAX_FIELDS)) {
      if (/^[A-Za-z0-9_-]{1,32}$/.test(id) && typeof right === 'boolean') fields[id] = right
    }
  }
  const best = typeof v.best === 'number' && v.best >= 0 && v.best <= 1 ? v.best : 0
  return {
    answers,
    hints: count(v.hints, 20),
    attempts: count(v.attempts, 1_000_000),
    fields,
    best,
    correct: v.correct === true,
  }
}

/** A store over a map of records kept as one JSON text (localStorage, suspend_data). */
export function jsonStore(read: () => string | null, write: (text: string) => void): ExerciseStore {
  const all = (): Record<string, ExerciseWork> => {
    try {
      const parsed: unknown = JSON.parse(read() ?? '{}')
      if (typeof parsed !== 'object' || parsed === null || Array.isArray(parsed)) return {}
      const result: Record<string, ExerciseWork> = {}
      for (const [key, value] of Object.entries(parsed).slice(0, MAX_VARIANTS)) {
        const work = sanitizeWork(value)
        if (work && /^[a-z0-9-]{1,40}:\d{1,3}:\d{1,5}$/.test(key)) result[key] = work
      }
      return result
    } catch {
      return {}
    }
  }
  return {
    load: (key) => all()[key] ?? null,
    save(key, work) {
      const records = all()
      delete records[key]
      records[key] = work // the newest last, so the oldest go first when the store is full
      const keys = Object.keys(records)
      for (const old of keys.slice(0, Math.max(0, keys.length - MAX_VARIANTS))) delete records[old]
      try {
        write(JSON.stringify(records))
      } catch {
        // Blocked or full storage: the exercise still works, it just is not remembered.
      }
    },
    keys: () => Object.keys(all()),
  }
}

export function localExerciseStore(): ExerciseStore {
  return jsonStore(
    () => {
      try {
        return window.localStorage.getItem(WORK_KEY)
      } catch {
        return null
      }
    },
    (text) => window.localStorage.setItem(WORK_KEY, text),
  )
}

let store: ExerciseStore | null = null
const listeners = new Set<(report: ExerciseReport) => void>()

/** The store exercises use now (localStorage unless an LMS run-time set another). */
export function exerciseStore(): ExerciseStore {
  store ??= localExerciseStore()
  return store
}

export function setExerciseStore(next: ExerciseStore): void {
  store = next
}

export function onExerciseCheck(listener: (report: ExerciseReport) => void): () => void {
  listeners.add(listener)
  return () => listeners.delete(listener)
}

export function emitExerciseCheck(report: ExerciseReport): void {
  for (const listener of listeners) {
    try {
      listener(report)
    } catch (error) {
      console.warn('exercise listener failed', error)
    }
  }
}
