/**
 * One session with a SCORM 1.2 LMS, every call checked (api.ts `checked`).
 *
 * What it promises (docs/embedding.md, README "Moodle"):
 * - nothing is written to the LMS until `cmi.suspend_data` has been read: a failed read is tried
 *   again before each write, and until one succeeds the LMS's data is left alone;
 * - suspend_data that is not a JSON object is not ours: it is never overwritten (the score still is);
 * - the score sent is never lower than the one the LMS held at launch, nor a pass turned back;
 * - a write that fails (a throw, 'false', or 'true' with an error code) is tried again after
 *   RETRY_DELAYS_MS, then at the next `write` (each check) and at `finish` (pagehide).
 */
import { NOT_IMPLEMENTED, checked, type Scorm12Api } from './api'
import { parseRecords, type WorkRecords } from '../app/exercise-storage'
import type { LessonStatus, Summary } from './assignment'

/** SCORM 1.2 allows 4096 characters of suspend_data. */
export const SUSPEND_LIMIT = 4096
/** Backoff after a failed write: three more tries, then the next check or pagehide. */
export const RETRY_DELAYS_MS = [500, 1000, 2000] as const

type ProblemKind = 'read-failed' | 'write-refused' | 'student-id' | 'suspend-garbage'
export interface Problem {
  kind: ProblemKind
  /** The LMS's error code ('405'), 'threw' or 'false'; for suspend-garbage, its length. */
  detail: string
}

/** The connection as the bar shows it beside the score. */
type Connection = { saved: true } | { saved: false; reason: 'read-failed' | 'write-refused'; detail: string }

/** The progress as suspend_data: the answers go first when it would not fit. */
export function suspendText(text: string): string {
  if (text.length <= SUSPEND_LIMIT) return text
  try {
    const records = JSON.parse(text) as Record<string, { answers?: unknown }>
    for (const record of Object.values(records)) record.answers = {}
    const compact = JSON.stringify(records)
    return compact.length <= SUSPEND_LIMIT ? compact : '{}'
  } catch {
    return '{}'
  }
}

export interface LmsOptions {
  /** Runs `run` after `ms` (setTimeout in the page). */
  later(ms: number, run: () => void): void
  /** The problems or the connection changed. */
  changed(): void
  /** The LMS's records, once suspend_data has been read (at launch, or on a later try). */
  received(records: WorkRecords): void
  /** suspend_data that is not ours, to keep a copy of. */
  keepAside(text: string): void
}

export interface LmsSession {
  /** The student id, or null when it could not be read (or is empty). */
  readonly studentId: string | null
  /** `cmi.student_preference.language` when the LMS keeps one. */
  readonly language: string | null
  problems(): Problem[]
  connection(): Connection
  /** Sends the score, status and records, and commits; retries on failure. */
  write(summary: Summary, records: WorkRecords): void
  /** The last write and LMSFinish (pagehide). */
  finish(summary: Summary, records: WorkRecords): void
}

/** Opens the session: LMSInitialize and the reads (an LMS that will not initialize is a failed read). */
export function openLms(api: Scorm12Api, options: LmsOptions): LmsSession {
  const problems = new Map<ProblemKind, string>()
  const problem = (kind: ProblemKind, detail: string | null): void => {
    if (detail === null) problems.delete(kind)
    else problems.set(kind, detail)
  }
  const get = (element: string) => checked(api, (lms) => lms.LMSGetValue(element))
  const set = (element: string, value: string) => checked(api, (lms) => lms.LMSSetValue(element, value))

  let initialized = checked(api, (lms) => lms.LMSInitialize('')).ok
  let studentId: string | null = null
  let language: string | null = null
  let launchRaw = 0
  let launchStatus = ''
  /** suspend_data read: writes may go. */
  let readOk = false
  /** suspend_data is ours (JSON records or empty): it may be overwritten. */
  let suspendOurs = true
  let lastError: { reason: 'read-failed' | 'write-refused'; detail: string } | null = null
  let finished = false
  let retry = 0
  /** Each write starts a new round of retries; a retry of an older round does nothing. */
  let round = 0
  let latest: { summary: Summary; records: WorkRecords } | null = null

  const readSuspend = (): boolean => {
    if (!initialized) initialized = checked(api, (lms) => lms.LMSInitialize('')).ok
    const read = initialized ? get('cmi.suspend_data') : { ok: false as const, error: 'init' }
    if (!read.ok) {
      problem('read-failed', read.error)
      lastError = { reason: 'read-failed', detail: read.error }
      return false
    }
    problem('read-failed', null)
    readOk = true
    const records = parseRecords(read.value)
    if (records === null) {
      suspendOurs = false
      problem('suspend-garbage', String(read.value.length))
      options.keepAside(read.value)
    } else options.received(records)
    const raw = get('cmi.core.score.raw')
    launchRaw = raw.ok && Number.isFinite(Number(raw.value)) ? Number(raw.value) : 0
    const status = get('cmi.core.lesson_status')
    launchStatus = status.ok ? status.value : ''
    return true
  }

  // An LMS that will not initialize is one failed read (its notice says the work stays here), not two notices.
  if (initialized) {
    const id = get('cmi.core.student_id')
    studentId = id.ok && id.value.trim() !== '' ? id.value.trim().slice(0, 255) : null
    if (studentId === null) problem('student-id', id.ok ? 'empty' : id.error)
    const preference = get('cmi.student_preference.language')
    language = preference.ok && preference.value.trim() !== '' ? preference.value.trim().slice(0, 20) : null
    if (!preference.ok && preference.error !== NOT_IMPLEMENTED) language = null
  }
  if (readSuspend() && (launchStatus === '' || launchStatus === 'not attempted')) {
    const started = set('cmi.core.lesson_status', 'incomplete')
    if (!started.ok) problem('write-refused', started.error)
  }

  /** One try at the whole write: true when every set and the commit went through. */
  const attempt = (summary: Summary, records: WorkRecords): boolean => {
    if (!readOk && !readSuspend()) return false
    // Never lower the grade the LMS held at launch, nor turn a pass back.
    const raw = Math.max(summary.raw, launchRaw)
    const status: LessonStatus | string =
      launchStatus === 'passed' && summary.status !== 'passed' ? 'passed' : summary.status
    const results = [
      set('cmi.core.score.min', '0'),
      set('cmi.core.score.max', '100'),
      set('cmi.core.score.raw', String(raw)),
      set('cmi.core.lesson_status', status),
      ...(suspendOurs ? [set('cmi.suspend_data', suspendText(JSON.stringify(records)))] : []),
      // Suspend, not a new attempt: the next launch continues from suspend_data.
      set('cmi.core.exit', 'suspend'),
      checked(api, (lms) => lms.LMSCommit('')),
    ]
    const failed = results.find((result) => !result.ok)
    if (failed && !failed.ok) {
      problem('write-refused', failed.error)
      lastError = { reason: 'write-refused', detail: failed.error }
      return false
    }
    problem('write-refused', null)
    lastError = null
    return true
  }

  const tryNow = (ofRound: number): void => {
    if (!latest || finished || ofRound !== round) return
    const ok = attempt(latest.summary, latest.records)
    if (ok) retry = 0
    else if (retry < RETRY_DELAYS_MS.length) options.later(RETRY_DELAYS_MS[retry++], () => tryNow(ofRound))
    options.changed()
  }

  return {
    studentId,
    language,
    problems: () => [...problems].map(([kind, detail]) => ({ kind, detail })),
    connection: () => (lastError ? { saved: false, ...lastError } : { saved: true }),
    write(summary, records) {
      latest = { summary, records }
      retry = 0
      tryNow(++round)
    },
    finish(summary, records) {
      if (finished) return
      latest = { summary, records }
      attempt(summary, records)
      finished = true
      checked(api, (lms) => lms.LMSFinish(''))
    },
  }
}
