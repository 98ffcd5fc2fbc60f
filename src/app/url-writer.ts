/**
 * The shell's one writer of the address.
 *
 * Scenes report their state as often as it changes (every frame of a drag or an animation). Browsers
 * throttle history.replaceState (Chromium allows about 100 calls in 10 s and then ignores them), so
 * the shell writes through this: at once on the first report (leading edge), then at most once per
 * interval while reports keep coming, and always the last one (trailing edge). `flush()` writes a
 * pending report now: on unmount and before a route change, so a reload never loses the last state.
 */
export interface UrlWriter {
  /** Asks for a write: now, or at the end of the current interval. */
  schedule(): void
  /** Writes now if a write is pending. */
  flush(): void
  /** Drops a pending write. */
  cancel(): void
}

/** 150 ms: under 7 writes a second, well inside the browser's limit, and faster than a reload. */
const URL_WRITE_INTERVAL_MS = 150

export function createUrlWriter(
  write: () => void,
  intervalMs = URL_WRITE_INTERVAL_MS,
  now: () => number = () => performance.now(),
): UrlWriter {
  let timer: ReturnType<typeof setTimeout> | undefined
  let last = -Infinity
  const fire = (): void => {
    clearTimeout(timer)
    timer = undefined
    last = now()
    write()
  }
  return {
    schedule() {
      if (timer !== undefined) return
      const wait = last + intervalMs - now()
      if (wait <= 0) fire()
      else timer = setTimeout(fire, wait)
    },
    flush() {
      if (timer !== undefined) fire()
    },
    cancel() {
      clearTimeout(timer)
      timer = undefined
    },
  }
}
