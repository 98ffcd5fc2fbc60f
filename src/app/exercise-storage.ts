/**
 * Where a student's work on an exercise is kept: the answers typed, how many hints are shown,
 * the checks made and the best result, per variant (`scene:exercise:seed`).
 *
 * By default it is this browser's localStorage. Inside an LMS the SCORM run-time (src/scorm/)
 * puts a store of its own here, written through to localStorage and to `cmi.suspend_data`, before
 * any exercise opens. Whoever wants to hear of each check (the host API, the SCORM run-time)
 * subscribes with onExerciseCheck.
 *
 * A store never loses what it was given within the page: when storage is full or blocked, its
 * records stay in memory, `save` answers false, and the exercise panel says so (with a download).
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
  /** When it was last changed (ms since 1970); 0 when unknown. The newer record wins a merge. */
  at?: number
}

export interface ExerciseStore {
  load(key: string): ExerciseWork | null
  /** Keeps the work; false when it could not be kept beyond this page (it is still kept in memory). */
  save(key: string, work: ExerciseWork): boolean
  /** Every variant with work in it. */
  keys(): string[]
}

export const WORK_KEY = 'animation-lab:exercise-work'
/** Bounds for what is read back: a store edited by hand or by a hostile page cannot grow the page. */
const MAX_FIELDS = 16
const MAX_ANSWER = 40
const MAX_VARIANTS = 200

export function emptyWork(): ExerciseWork {
  return { answers: {}, hints: 0, attempts: 0, fields: null, best: 0, correct: false, at: 0 }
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
    at: typeof v.at === 'number' && Number.isFinite(v.at) && v.at >= 0 ? v.at : 0,
  }
}

/**
 * Two records of one variant merged, nothing dropped: what only grows (checks, hints, best,
 * solved) takes the larger; each answer field, and the last check, comes from the newer record
 * where both have it, from whichever has it otherwise.
 */
export function mergeWork(a: ExerciseWork | null, b: ExerciseWork | null): ExerciseWork | null {
  if (!a || !b) return a ?? b
  const [older, newer] = (a.at ?? 0) <= (b.at ?? 0) ? [a, b] : [b, a]
  return {
    answers: { ...older.answers, ...newer.answers },
    hints: Math.max(a.hints, b.hints),
    attempts: Math.max(a.attempts, b.attempts),
    fields: newer.fields ?? older.fields,
    best: Math.max(a.best, b.best),
    correct: a.correct || b.correct,
    at: Math.max(a.at ?? 0, b.at ?? 0),
  }
}

export type WorkRecords = Record<string, ExerciseWork>

/** Two maps of records merged variant by variant (mergeWork). */
export function mergeRecords(a: WorkRecords, b: WorkRecords): WorkRecords {
  const result: WorkRecords = {}
  for (const key of new Set([...Object.keys(a), ...Object.keys(b)])) {
    const merged = mergeWork(a[key] ?? null, b[key] ?? null)
    if (merged) result[key] = merged
  }
  return result
}

const VARIANT_KEY = /^[a-z0-9-]{1,40}:\d{1,3}:\d{1,5}$/

/**
 * A map of records from its JSON text: null when the text is not a JSON object (it is then not
 * ours to overwrite); records that are not well formed are left out.
 */
export function parseRecords(text: string | null): WorkRecords | null {
  if (text === null || text === '') return {}
  let parsed: unknown
  try {
    parsed = JSON.parse(text)
  } catch {
    return null
  }
  if (typeof parsed !== 'object' || parsed === null || Array.isArray(parsed)) return null
  const result: WorkRecords = {}
  for (const [key, value] of Object.entries(parsed).slice(0, MAX_VARIANTS)) {
    const work = sanitizeWork(value)
    if (work && VARIANT_KEY.test(key)) result[key] = work
  }
  return result
}

/**
 * A store over a map of records kept as one JSON text (localStorage). When a write fails (full or
 * blocked storage) the records stay in memory for the rest of the page and `save` answers false.
 */
export function jsonStore(read: () => string | null, write: (text: string) => void): ExerciseStore {
  let memory: WorkRecords | null = null
  const all = (): WorkRecords => (memory ? { ...memory } : (parseRecords(read()) ?? {}))
  return {
    load: (key) => all()[key] ?? null,
    save(key, work) {
      const records = all()
      delete records[key]
      records[key] = { ...work, answers: { ...work.answers } } // the newest last, so the oldest go first
      const keys = Object.keys(records)
      for (const old of keys.slice(0, Math.max(0, keys.length - MAX_VARIANTS))) delete records[old]
      try {
        write(JSON.stringify(records))
        memory = null // written in full: storage has everything again
        return true
      } catch {
        memory = records
        return false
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
let graded = false
let toCourse = false

/**
 * Graded (an assignment): the panel offers neither the worked solution nor another variant.
 * `course`: the work goes to an LMS as well as this browser (the panel says where it is kept).
 */
export function setGraded(on: boolean, course = false): void {
  graded = on
  toCourse = course
}

export function isGraded(): boolean {
  return graded
}

export function keptInCourse(): boolean {
  return toCourse
}

/** Every record in a store, for the download offered when storage fails. */
export function exportWork(from: ExerciseStore): WorkRecords {
  const records: WorkRecords = {}
  for (const key of from.keys()) {
    const work = from.load(key)
    if (work) records[key] = work
  }
  return records
}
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
