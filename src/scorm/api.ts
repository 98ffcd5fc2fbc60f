/**
 * The SCORM 1.2 run-time API, found as the run-time environment says: an object `API` on this
 * window's parent chain (up to the top), then on the opener's chain. Every call goes through
 * `call`, which never throws: an LMS that throws or answers 'false' is a failed call.
 */
export interface Scorm12Api {
  LMSInitialize(arg: ''): string | boolean
  LMSFinish(arg: ''): string | boolean
  LMSGetValue(element: string): string
  LMSSetValue(element: string, value: string): string | boolean
  LMSCommit(arg: ''): string | boolean
  LMSGetLastError?(): string | number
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
