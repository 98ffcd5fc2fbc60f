/**
 * #/gimbal's selected angle: the one the keys ← → change and ↑ ↓ move between, and the panel's fields set. Every
 * change through it stops the lock demonstration first.
 */
import type { Signal } from '../../ui/signal'
import { LIMITS, type GimbalState } from './state'

export interface AngleSelection {
  readonly index: number
  /** The field `index` was used: it becomes the selected one. */
  choose(index: number): void
  /** ↑ and ↓: the angle the keys change, the one before or after. */
  select(by: number): void
  /** ← / →: the selected angle by `amount` degrees, within LIMITS.angle. */
  nudge(amount: number): void
  setAngle(index: number, value: number): void
}

export function createAngleSelection(options: {
  state: () => Readonly<GimbalState>
  change: (patch: Partial<GimbalState>) => void
  stopDemo: () => void
  selected: Signal<[number]>
}): AngleSelection {
  const { state, change, stopDemo, selected } = options
  let index = 0
  const withAngle = (at: number, value: number): [number, number, number] => {
    const next: [number, number, number] = [...state().angles]
    next[at] = value
    return next
  }
  return {
    get index() {
      return index
    },
    choose(at) {
      index = at
      selected.emit(at)
    },
    select(by) {
      index = (index + by) % 3
      selected.emit(index)
    },
    nudge(amount) {
      stopDemo()
      const value = state().angles[index] + amount
      const limited = Math.min(LIMITS.angle.max, Math.max(LIMITS.angle.min, Math.round(value * 1e9) / 1e9))
      change({ angles: withAngle(index, limited) })
    },
    setAngle(at, value) {
      index = at
      stopDemo()
      change({ angles: withAngle(at, value) })
    },
  }
}
