/**
 * A fake SCORM 1.2 LMS with fault modes, for the unit tests (a stand-in window) and the browser
 * tests (the same function, serialized into the LMS page with `String(installFakeLms)`, so it must
 * not reach anything outside its own body).
 *
 * It keeps one record per student in `win.localStorage` (`fake-lms:<student>`), as an LMS keeps
 * its database: LMSSetValue stages a value, LMSCommit writes the staged values to the record.
 * A fault changes what the API does, never what is stored: a garbage read returns garbage, but
 * the record keeps what was committed.
 */
export type FaultMode =
  | 'good'
  | 'read-throws-once'
  | 'read-throws-always'
  | 'write-false'
  | 'write-throws'
  | 'error-405'
  | 'no-api'
  | 'opener'
  | 'garbage'
  | 'huge'
  | 'no-student-id'

export interface FakeLmsOptions {
  mode: FaultMode
  student: string
  /** cmi.student_preference.language; '' when the LMS keeps none. */
  language?: string
}

export interface FakeRecord {
  suspend_data: string
  lesson_status: string
  score_raw: string
  commits: number
  finished: number
}

/** Installs `API` on `win` (for 'no-api' nothing, for 'opener' too: the page opens the package). */
export function installFakeLms(win: Window, options: FakeLmsOptions): void {
  if (options.mode === 'no-api') return
  const storeKey = `fake-lms:${options.student}`
  const read = (): FakeRecord => {
    const text = win.localStorage.getItem(storeKey)
    const base: FakeRecord = {
      suspend_data: '',
      lesson_status: 'not attempted',
      score_raw: '',
      commits: 0,
      finished: 0,
    }
    return text ? { ...base, ...(JSON.parse(text) as Partial<FakeRecord>) } : base
  }
  const staged: Record<string, string> = {}
  let error = '0'
  let suspendReads = 0
  const mode = options.mode
  const writeFault = (): string | null => {
    if (mode === 'write-throws') throw new Error('LMS down')
    if (mode === 'write-false') {
      error = '101'
      return 'false'
    }
    if (mode === 'error-405') {
      error = '405'
      return 'true'
    }
    return null
  }
  const api = {
    LMSInitialize: () => {
      error = '0'
      return 'true'
    },
    LMSFinish: () => {
      error = '0'
      const record = read()
      record.finished += 1
      win.localStorage.setItem(storeKey, JSON.stringify(record))
      return 'true'
    },
    LMSGetValue: (element: string): string => {
      error = '0'
      if (mode === 'read-throws-always') throw new Error('LMS down')
      if (element === 'cmi.suspend_data' && mode === 'read-throws-once' && suspendReads++ === 0)
        throw new Error('LMS busy')
      const record = read()
      switch (element) {
        case 'cmi.core.student_id':
          if (mode === 'no-student-id') {
            error = '101'
            return ''
          }
          return options.student
        case 'cmi.core.student_name':
          return options.student
        case 'cmi.student_preference.language':
          return options.language ?? ''
        case 'cmi.suspend_data':
          if (mode === 'garbage') return '{"moon:1:1": garbage, not JSON'
          if (mode === 'huge') return 'x'.repeat(1 << 20)
          return staged['cmi.suspend_data'] ?? record.suspend_data
        case 'cmi.core.lesson_status':
          return staged['cmi.core.lesson_status'] ?? record.lesson_status
        case 'cmi.core.score.raw':
          return staged['cmi.core.score.raw'] ?? record.score_raw
        default:
          error = '401'
          return ''
      }
    },
    LMSSetValue: (element: string, value: string): string => {
      error = '0'
      const fault = writeFault()
      if (fault !== null) return fault
      staged[element] = String(value)
      return 'true'
    },
    LMSCommit: (): string => {
      error = '0'
      const fault = writeFault()
      if (fault !== null) return fault
      const record = read()
      if ('cmi.suspend_data' in staged) record.suspend_data = staged['cmi.suspend_data']
      if ('cmi.core.lesson_status' in staged) record.lesson_status = staged['cmi.core.lesson_status']
      if ('cmi.core.score.raw' in staged) record.score_raw = staged['cmi.core.score.raw']
      record.commits += 1
      win.localStorage.setItem(storeKey, JSON.stringify(record))
      return 'true'
    },
    LMSGetLastError: () => error,
    LMSGetErrorString: (code: string) => `error ${code}`,
    LMSGetDiagnostic: (code: string) => `error ${code}`,
  }
  ;(win as unknown as { API: unknown }).API = api
}
