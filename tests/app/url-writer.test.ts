import { afterEach, beforeEach, describe, expect, it, vi } from 'vitest'
import { createUrlWriter } from '../../src/app/url-writer'

describe('the shell’s URL writer (leading and trailing edge)', () => {
  beforeEach(() => vi.useFakeTimers())
  afterEach(() => vi.useRealTimers())
  const clock = () => Date.now()

  it('writes at once, merges a burst, and the last report always lands', () => {
    const write = vi.fn()
    const writer = createUrlWriter(write, 150, clock)
    writer.schedule()
    expect(write).toHaveBeenCalledTimes(1)
    for (let i = 0; i < 10; i++) {
      vi.advanceTimersByTime(10)
      writer.schedule()
    }
    expect(write).toHaveBeenCalledTimes(1)
    vi.advanceTimersByTime(150)
    expect(write).toHaveBeenCalledTimes(2)
    vi.advanceTimersByTime(1000)
    expect(write).toHaveBeenCalledTimes(2)
  })

  it('writes at most once per interval under a report every frame', () => {
    const write = vi.fn()
    const writer = createUrlWriter(write, 150, clock)
    for (let t = 0; t < 1500; t += 16) {
      writer.schedule()
      vi.advanceTimersByTime(16)
    }
    vi.advanceTimersByTime(150)
    // 1.5 s at 60 reports a second (94 reports): one write per ≥ 150 ms, so at most ⌈1500/150⌉ + 1 = 11.
    expect(write.mock.calls.length).toBeGreaterThanOrEqual(9)
    expect(write.mock.calls.length).toBeLessThanOrEqual(11)
  })

  it('flush writes a pending report now, and only once', () => {
    const write = vi.fn()
    const writer = createUrlWriter(write, 150, clock)
    writer.schedule()
    writer.schedule()
    expect(write).toHaveBeenCalledTimes(1)
    writer.flush()
    expect(write).toHaveBeenCalledTimes(2)
    vi.advanceTimersByTime(500)
    expect(write).toHaveBeenCalledTimes(2)
    writer.flush() // nothing pending: nothing written
    expect(write).toHaveBeenCalledTimes(2)
  })

  it('cancel drops a pending report (the new address wins)', () => {
    const write = vi.fn()
    const writer = createUrlWriter(write, 150, clock)
    writer.schedule()
    writer.schedule()
    writer.cancel()
    vi.advanceTimersByTime(500)
    expect(write).toHaveBeenCalledTimes(1)
  })
})
