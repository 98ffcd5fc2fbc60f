/**
 * A leading-and-trailing throttle for a scene's state reports.
 *
 * Browsers throttle history.replaceState, and a drag or an animation changes the state every
 * frame. `throttle(report, ms)` calls `report` at once, then at most once per `ms` while calls
 * keep coming; the last call always lands. `cancel()` drops a pending call (on dispose).
 */
export interface Throttled {
  (): void
  cancel(): void
}

/** Browsers allow about 100 replaceState calls in 10 s; a report every 150 ms stays well inside that. */
export const REPORT_INTERVAL_MS = 150

export function throttle(
  report: () => void,
  intervalMs = REPORT_INTERVAL_MS,
  now: () => number = () => performance.now(),
): Throttled {
  let timer: ReturnType<typeof setTimeout> | undefined
  let last = -Infinity
  const fire = (): void => {
    timer = undefined
    last = now()
    report()
  }
  const throttled = (): void => {
    if (timer !== undefined) return
    const wait = last + intervalMs - now()
    if (wait <= 0) fire()
    else timer = setTimeout(fire, wait)
  }
  throttled.cancel = (): void => {
    clearTimeout(timer)
    timer = undefined
  }
  return throttled
}
