/**
 * The SCORM 1.2 run-time API, found as the run-time environment says: an object `API` on this
 * window's parent chain (up to the top), then on the opener's chain.
 *
 * Every call goes through `checked`, which never throws and believes neither a bare 'true' nor a
 * bare value: a call failed when it threw, answered 'false', or left `LMSGetLastError` other than 0
 * (an LMS may answer 'true' and set 405, "incorrect data type").
 */
export interface Scorm12Api {
  LMSInitialize(arg: ''): string | boolean
  LMSFinish(arg: ''): string | boolean
  LMSGetValue(element: string): string
  LMSSetValue(element: string, value: string): string | boolean
  LMSCommit(arg: ''): string | boolean
  LMSGetLastError?(): string | number
  LMSGetErrorString?(code: string): string
}

/** ADL's search gives up after 7 levels of frames; more than any LMS nests. */
const MAX_DEPTH = 10

function apiOf(win: Window): Scorm12Api | null {
  try {
    const api = (win as unknown as { API?: unknown }).API
    if (api && typeof (api as Scorm12Api).LMSInitialize === 'function') return api as Scorm12Api
  } catch {
    // A window of another origin: not ours to read.
  }
  return null
}

function searchChain(start: Window | null): Scorm12Api | null {
  let win = start
  for (let depth = 0; win && depth < MAX_DEPTH; depth++) {
    const api = apiOf(win)
    if (api) return api
    let parent: Window | null = null
    try {
      parent = win.parent
    } catch {
      return null
    }
    if (!parent || parent === win) return null
    win = parent
  }
  return null
}

export function findApi(win: Window): Scorm12Api | null {
  const found = searchChain(win)
  if (found) return found
  try {
    const top = win.top ?? win
    return searchChain((top.opener as Window | null) ?? null)
  } catch {
    return null
  }
}

/** A call's result: the string the LMS answered, or null when it threw or said 'false'. */
export function call<T>(run: () => T): T | null {
  try {
    const result = run()
    if (result === false || result === 'false') return null
    return result
  } catch {
    return null
  }
}

/** What one checked call gave: its value, or why it failed (the LMS's error code, or 'threw', 'false'). */
export type Checked = { ok: true; value: string } | { ok: false; error: string }

/** SCORM 1.2's "not implemented" (401): an optional element this LMS does not keep. */
export const NOT_IMPLEMENTED = '401'

/** The LMS's last error code as a string; '0' when it has none or cannot say. */
function lastError(api: Scorm12Api): string {
  try {
    const code = api.LMSGetLastError?.()
    const text = String(code ?? '0').trim()
    return text === '' ? '0' : text.slice(0, 10)
  } catch {
    return '0'
  }
}

/** Runs one LMS call and checks it: its return value, then LMSGetLastError. Never throws. */
export function checked(api: Scorm12Api, run: (api: Scorm12Api) => unknown): Checked {
  let result: unknown
  try {
    result = run(api)
  } catch {
    return { ok: false, error: 'threw' }
  }
  const code = lastError(api)
  if (result === false || result === 'false') return { ok: false, error: code !== '0' ? code : 'false' }
  if (code !== '0') return { ok: false, error: code }
  return { ok: true, value: typeof result === 'string' ? result : String(result ?? '') }
}
