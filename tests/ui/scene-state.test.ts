import { describe, expect, it, vi } from 'vitest'
import { createSceneState, sameValue } from '../../src/ui/scene-state'

interface State {
  angles: number[]
  order: string
  t: number
  loop: boolean
}
const initial = (): State => ({ angles: [10, 45, 90], order: 'xyz', t: 0.5, loop: false })

describe('createSceneState: one way to change state', () => {
  it('runs exactly the effects whose keys changed, in the order declared, then reports once', () => {
    const calls: string[] = []
    const report = vi.fn()
    const store = createSceneState(initial(), {
      effects: [
        { keys: ['angles', 'order'], run: () => calls.push('recompute') },
        { keys: ['order'], run: () => calls.push('rebuild') },
        { keys: 'any', run: () => calls.push('redraw') },
      ],
      report,
    })
    store.set({ t: 0.75 })
    expect(calls).toEqual(['redraw'])
    calls.length = 0
    store.set({ order: 'zyx' })
    expect(calls).toEqual(['recompute', 'rebuild', 'redraw'])
    expect(report).toHaveBeenCalledTimes(2)
    expect(report.mock.lastCall?.[0]).toEqual({ ...initial(), t: 0.75, order: 'zyx' })
  })

  it('a patch equal to the state (arrays item by item) changes, runs and reports nothing', () => {
    const run = vi.fn()
    const report = vi.fn()
    const store = createSceneState(initial(), { effects: [{ keys: 'any', run }], report })
    const changed = store.set({ angles: [10, 45, 90], loop: false })
    expect(changed.size).toBe(0)
    expect(run).not.toHaveBeenCalled()
    expect(report).not.toHaveBeenCalled()
  })

  it('passes the changed keys, keeps the old object intact, and can skip the report', () => {
    const seen: string[][] = []
    const report = vi.fn()
    const store = createSceneState(initial(), {
      effects: [{ keys: 'any', run: (_s, changed) => seen.push([...changed].map(String)) }],
      report,
    })
    const before = store.value
    store.set({ angles: [10, 46, 90], t: 0.5 }, { report: false })
    expect(seen).toEqual([['angles']])
    expect(before.angles).toEqual([10, 45, 90])
    expect(store.value.angles).toEqual([10, 46, 90])
    expect(report).not.toHaveBeenCalled()
  })

  it('refresh runs every effect with every key', () => {
    const run = vi.fn()
    const store = createSceneState(initial(), { effects: [{ keys: ['loop'], run }] })
    store.refresh()
    expect(run).toHaveBeenCalledTimes(1)
    expect([...run.mock.calls[0][1]].sort()).toEqual(['angles', 'loop', 'order', 't'])
  })

  it('sameValue compares numbers (NaN too), arrays and plain objects by value', () => {
    expect(sameValue(NaN, NaN)).toBe(true)
    expect(sameValue([1, [2, 3]], [1, [2, 3]])).toBe(true)
    expect(sameValue([1, 2], [1, 2, 3])).toBe(false)
    expect(sameValue({ a: 1, b: [2] }, { a: 1, b: [2] })).toBe(true)
    expect(sameValue({ a: 1 }, { a: 1, b: 2 })).toBe(false)
    expect(sameValue(0, -0)).toBe(false) // −0 is a different URL value ("-0")
  })
})
