import { afterEach, beforeEach, describe, expect, it, vi } from 'vitest'
import { throttle } from '../../src/app/throttle'

describe('throttle (leading and trailing)', () => {
  beforeEach(() => vi.useFakeTimers())
  afterEach(() => vi.useRealTimers())
  const clock = () => Date.now()

  it('reports at once, merges a burst, and the last call always lands', () => {
    const report = vi.fn()
    const throttled = throttle(report, 150, clock)
    throttled()
    expect(report).toHaveBeenCalledTimes(1) // leading edge: at once
    for (let i = 0; i < 10; i++) {
      vi.advanceTimersByTime(10)
      throttled()
    }
    expect(report).toHaveBeenCalledTimes(1) // the burst waits
    vi.advanceTimersByTime(150)
    expect(report).toHaveBeenCalledTimes(2) // trailing edge: the last call lands
    vi.advanceTimersByTime(1000)
    expect(report).toHaveBeenCalledTimes(2) // and nothing more without new calls
  })

  it('keeps at most one report per interval under a steady stream', () => {
    const report = vi.fn()
    const throttled = throttle(report, 150, clock)
    for (let t = 0; t < 1500; t += 16) {
      throttled()
      vi.advanceTimersByTime(16)
    }
    vi.advanceTimersByTime(150)
    // 1.5 s of calls: one report per 150 ms, give or take the edges.
    expect(report.mock.calls.length).toBeGreaterThanOrEqual(9)
    expect(report.mock.calls.length).toBeLessThanOrEqual(12)
  })

  it('cancel drops a pending report (on dispose)', () => {
    const report = vi.fn()
    const throttled = throttle(report, 150, clock)
    throttled()
    throttled()
    throttled.cancel()
    vi.advanceTimersByTime(500)
    expect(report).toHaveBeenCalledTimes(1)
  })
})
