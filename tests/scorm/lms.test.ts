/**
 * The checked LMS session (src/scorm/lms.ts), the call wrapper (api.ts `checked`) and the merge of
 * records (exercise-storage.ts), against the fake LMS of fake-lms.ts in each fault mode.
 */
import { describe, expect, it } from 'vitest'
import fc from 'fast-check'
import {
  emptyWork,
  jsonStore,
  mergeRecords,
  mergeWork,
  parseRecords,
  type ExerciseWork,
} from '../../src/app/exercise-storage'
import { checked, type Scorm12Api } from '../../src/scorm/api'
import type { Summary } from '../../src/scorm/assignment'
import { openLms, RETRY_DELAYS_MS, type LmsOptions } from '../../src/scorm/lms'
import { installFakeLms, type FakeLmsOptions, type FakeRecord, type FaultMode } from './fake-lms'

function memoryStorage(): Storage {
  const map = new Map<string, string>()
  return {
    getItem: (key) => map.get(key) ?? null,
    setItem: (key, value) => void map.set(key, String(value)),
    removeItem: (key) => void map.delete(key),
    clear: () => map.clear(),
    key: (i) => [...map.keys()][i] ?? null,
    get length() {
      return map.size
    },
  }
}

/** A window holding the fake LMS; the storage is the LMS's database and lasts across sessions. */
function lmsWindow(
  storage: Storage,
  options: FakeLmsOptions,
): { api: Scorm12Api | null; record(): FakeRecord } {
  const win = { localStorage: storage } as unknown as Window & { API?: Scorm12Api }
  installFakeLms(win, options)
  return {
    api: win.API ?? null,
    record: () => JSON.parse(storage.getItem(`fake-lms:${options.student}`) ?? 'null') as FakeRecord,
  }
}

const work = (fields: Partial<ExerciseWork>): ExerciseWork => ({ ...emptyWork(), ...fields })
const summary = (raw: number, status: Summary['status'] = 'incomplete'): Summary => ({
  raw,
  done: 1,
  solved: raw === 100 ? 1 : 0,
  status,
})

interface Harness {
  options: LmsOptions
  received: Record<string, ExerciseWork>[]
  aside: string[]
  /** Runs the retries scheduled so far, in order; returns their delays. */
  runLater(): number[]
}

function harness(): Harness {
  const queue: { ms: number; run: () => void }[] = []
  const h: Harness = {
    received: [],
    aside: [],
    options: {
      later: (ms, run) => queue.push({ ms, run }),
      changed: () => {},
      received: (records) => h.received.push(records),
      keepAside: (text) => h.aside.push(text),
    },
    runLater() {
      const delays: number[] = []
      while (queue.length > 0) {
        const next = queue.shift()!
        delays.push(next.ms)
        next.run()
      }
      return delays
    },
  }
  return h
}

describe('checked LMS calls', () => {
  const api = (result: () => unknown, error = '0'): Scorm12Api =>
    ({ LMSGetLastError: () => error, LMSSetValue: result }) as unknown as Scorm12Api
  it('read the return value and then LMSGetLastError', () => {
    expect(
      checked(
        api(() => 'true'),
        (lms) => lms.LMSSetValue('a', 'b'),
      ),
    ).toEqual({ ok: true, value: 'true' })
    expect(
      checked(
        api(() => 'false'),
        (lms) => lms.LMSSetValue('a', 'b'),
      ),
    ).toEqual({ ok: false, error: 'false' })
    expect(
      checked(
        api(() => false, '101'),
        (lms) => lms.LMSSetValue('a', 'b'),
      ),
    ).toEqual({ ok: false, error: '101' })
    // 'true' is not believed when the LMS has an error to tell.
    expect(
      checked(
        api(() => 'true', '405'),
        (lms) => lms.LMSSetValue('a', 'b'),
      ),
    ).toEqual({ ok: false, error: '405' })
    expect(
      checked(
        api(() => 'true', ''),
        (lms) => lms.LMSSetValue('a', 'b'),
      ),
    ).toEqual({ ok: true, value: 'true' })
    const throwing = api(() => {
      throw new Error('down')
    })
    expect(checked(throwing, (lms) => lms.LMSSetValue('a', 'b'))).toEqual({ ok: false, error: 'threw' })
    // An LMS without LMSGetLastError, or one whose LMSGetLastError throws, is judged by the value alone.
    const bare = { LMSGetValue: () => 'x' } as unknown as Scorm12Api
    expect(checked(bare, (lms) => lms.LMSGetValue('a'))).toEqual({ ok: true, value: 'x' })
    const broken = {
      LMSGetValue: () => 'x',
      LMSGetLastError: () => {
        throw new Error('no')
      },
    } as unknown as Scorm12Api
    expect(checked(broken, (lms) => lms.LMSGetValue('a'))).toEqual({ ok: true, value: 'x' })
  })
})

describe('merging records', () => {
  it('takes the newer answer per field, the larger count, and keeps what only one side has', () => {
    const older = work({
      answers: { a: '1', b: '2' },
      hints: 2,
      attempts: 3,
      best: 0.5,
      fields: { a: true },
      at: 10,
    })
    const newer = work({
      answers: { a: '9', c: '3' },
      hints: 1,
      attempts: 1,
      best: 0.25,
      fields: null,
      at: 20,
    })
    expect(mergeWork(older, newer)).toEqual({
      answers: { a: '9', b: '2', c: '3' },
      hints: 2,
      attempts: 3,
      fields: { a: true },
      best: 0.5,
      correct: false,
      at: 20,
    })
    expect(mergeWork(newer, older)).toEqual(mergeWork(older, newer))
    expect(mergeWork(null, older)).toBe(older)
    expect(mergeRecords({ 'moon:1:1': older }, { 'moon:2:1': newer })).toEqual({
      'moon:1:1': older,
      'moon:2:1': newer,
    })
  })

  const arbitraryWork = fc.record({
    answers: fc.dictionary(fc.constantFrom('a', 'b', 'c'), fc.string({ maxLength: 5 })),
    hints: fc.nat(5),
    attempts: fc.nat(9),
    fields: fc.option(fc.dictionary(fc.constantFrom('a', 'b'), fc.boolean()), { nil: null }),
    best: fc.double({ min: 0, max: 1, noNaN: true }),
    correct: fc.boolean(),
    at: fc.nat(1000),
  })

  it('drops nothing: every field id, the largest counts, solved if either was', () => {
    fc.assert(
      fc.property(arbitraryWork, arbitraryWork, (a, b) => {
        const merged = mergeWork(a, b)!
        expect(Object.keys(merged.answers).sort()).toEqual(
          [...new Set([...Object.keys(a.answers), ...Object.keys(b.answers)])].sort(),
        )
        expect(merged.attempts).toBe(Math.max(a.attempts, b.attempts))
        expect(merged.hints).toBe(Math.max(a.hints, b.hints))
        expect(merged.best).toBe(Math.max(a.best, b.best))
        expect(merged.correct).toBe(a.correct || b.correct)
        // Merging is symmetric where the times differ, and merging again changes nothing.
        if (a.at !== b.at) expect(mergeWork(b, a)).toEqual(merged)
        expect(mergeWork(merged, merged)).toEqual(merged)
      }),
    )
  })

  it('tells records that are not ours (not a JSON object) from an empty record', () => {
    expect(parseRecords('')).toEqual({})
    expect(parseRecords(null)).toEqual({})
    expect(parseRecords('{"moon:1:1": garbage')).toBeNull()
    expect(parseRecords('[1,2]')).toBeNull()
    expect(parseRecords('x'.repeat(1 << 20))).toBeNull()
  })
})

describe('an LMS session in each fault mode', () => {
  const student = 'alice'
  const first = {
    'axis-angle:1:5': work({ attempts: 1, best: 1, correct: true, answers: { a: '1' }, at: 1 }),
  }
  const second = { ...first, 'quaternions:1:7': work({ attempts: 2, best: 1, correct: true, at: 2 }) }

  /** Session 1 in a good LMS: one exercise solved and committed. */
  function afterGoodSession(): Storage {
    const storage = memoryStorage()
    const h = harness()
    const session = openLms(lmsWindow(storage, { mode: 'good', student }).api!, h.options)
    session.write(summary(50), first)
    expect(session.connection()).toEqual({ saved: true })
    return storage
  }

  it('good: reads the id and the records, writes and commits', () => {
    const storage = afterGoodSession()
    const h = harness()
    const lms = lmsWindow(storage, { mode: 'good', student, language: 'pl-PL' })
    const session = openLms(lms.api!, h.options)
    expect(session.studentId).toBe(student)
    expect(session.language).toBe('pl-PL')
    expect(h.received).toEqual([first])
    session.write(summary(100, 'passed'), second)
    expect(lms.record()).toMatchObject({ score_raw: '100', lesson_status: 'passed' })
    expect(JSON.parse(lms.record().suspend_data)).toEqual(second)
    expect(session.problems()).toEqual([])
  })

  it('a read that throws once: nothing is written until the read succeeds, then the records arrive', () => {
    const storage = afterGoodSession()
    const h = harness()
    const lms = lmsWindow(storage, { mode: 'read-throws-once', student })
    const session = openLms(lms.api!, h.options)
    expect(session.problems()).toEqual([{ kind: 'read-failed', detail: 'threw' }])
    expect(session.connection()).toMatchObject({ saved: false, reason: 'read-failed' })
    expect(h.received).toEqual([])
    const commitsBefore = lms.record().commits
    // The first write reads again first: it succeeds, the LMS's records arrive, then the write goes.
    session.write(summary(100), second)
    expect(h.received).toEqual([first])
    expect(lms.record().commits).toBe(commitsBefore + 1)
    expect(session.problems()).toEqual([])
  })

  it('reads that always throw: the LMS keeps the earlier session untouched', () => {
    const storage = afterGoodSession()
    const lms = lmsWindow(storage, { mode: 'read-throws-always', student })
    const { finished: _, ...before } = lms.record()
    const h = harness()
    const session = openLms(lms.api!, h.options)
    expect(session.studentId).toBeNull()
    session.write(summary(0), {})
    h.runLater()
    session.finish(summary(0), {})
    expect(lms.record()).toMatchObject(before)
    expect(
      session
        .problems()
        .map((p) => p.kind)
        .sort(),
    ).toEqual(['read-failed', 'student-id'])
  })

  for (const [mode, error] of [
    ['write-false', '101'],
    ['write-throws', 'threw'],
    ['error-405', '405'],
  ] as [FaultMode, string][])
    it(`${mode}: said, retried three times with backoff, then at the next write, nothing overwritten`, () => {
      const storage = afterGoodSession()
      const before = storage.getItem(`fake-lms:${student}`)
      const h = harness()
      const session = openLms(lmsWindow(storage, { mode, student }).api!, h.options)
      session.write(summary(100), second)
      expect(session.problems()).toContainEqual({ kind: 'write-refused', detail: error })
      expect(session.connection()).toEqual({ saved: false, reason: 'write-refused', detail: error })
      expect(h.runLater()).toEqual([...RETRY_DELAYS_MS])
      expect(storage.getItem(`fake-lms:${student}`)).toBe(before)
    })

  it('a refused write that later goes through clears the notice', () => {
    const storage = afterGoodSession()
    const h = harness()
    const win = { localStorage: storage } as unknown as Window & { API?: Scorm12Api }
    installFakeLms(win, { mode: 'good', student })
    const good = win.API!
    let refuse = true
    const flaky = {
      ...good,
      LMSCommit: (arg: '') => (refuse ? 'false' : good.LMSCommit(arg)),
    } as Scorm12Api
    const session = openLms(flaky, h.options)
    session.write(summary(100), second)
    expect(session.connection().saved).toBe(false)
    refuse = false
    h.runLater()
    expect(session.connection()).toEqual({ saved: true })
    expect(session.problems()).toEqual([])
    expect(JSON.parse(JSON.parse(storage.getItem(`fake-lms:${student}`)!).suspend_data)).toEqual(second)
  })

  for (const mode of ['garbage', 'huge'] as FaultMode[])
    it(`${mode} suspend_data: kept aside, reported, never overwritten; the score still goes, never lower`, () => {
      const storage = afterGoodSession()
      const h = harness()
      const lms = lmsWindow(storage, { mode, student })
      const session = openLms(lms.api!, h.options)
      expect(session.problems()).toEqual([{ kind: 'suspend-garbage', detail: String(h.aside[0].length) }])
      expect(h.aside).toHaveLength(1)
      session.write(summary(0), {})
      expect(JSON.parse(lms.record().suspend_data)).toEqual(first)
      // Session 1 scored 50: a session that knows less does not lower it.
      expect(lms.record().score_raw).toBe('50')
    })

  it('an unreadable student id is reported; the session still works', () => {
    const storage = afterGoodSession()
    const h = harness()
    const session = openLms(lmsWindow(storage, { mode: 'no-student-id', student }).api!, h.options)
    expect(session.studentId).toBeNull()
    expect(session.problems()).toEqual([{ kind: 'student-id', detail: '101' }])
    expect(h.received).toEqual([first])
  })

  it('no API: nothing is installed', () => {
    expect(lmsWindow(memoryStorage(), { mode: 'no-api', student }).api).toBeNull()
  })
})

describe('a store over full storage', () => {
  it('keeps the work in memory, says so, and writes it all once storage takes it again', () => {
    let text: string | null = null
    let full = true
    const store = jsonStore(
      () => text,
      (next) => {
        if (full) throw new DOMException('full', 'QuotaExceededError')
        text = next
      },
    )
    const a = work({ answers: { a: '1,5' }, attempts: 1 })
    expect(store.save('moon:1:1', a)).toBe(false)
    expect(store.load('moon:1:1')).toEqual(a)
    expect(store.save('moon:2:1', work({ hints: 1 }))).toBe(false)
    expect(store.keys()).toEqual(['moon:1:1', 'moon:2:1'])
    full = false
    expect(store.save('moon:3:1', work({}))).toBe(true)
    expect(Object.keys(parseRecords(text)!)).toEqual(['moon:1:1', 'moon:2:1', 'moon:3:1'])
  })
})
