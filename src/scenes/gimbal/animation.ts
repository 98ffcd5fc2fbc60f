/**
 * #/gimbal's two animations: the lock demonstration (model.ts's demoAngles, key g) and the tour's turn from one
 * step's angles to the next. Both drive the scene only through `change`, and stop through the scene's bag.
 */
import type { SceneContext } from '../../app/scene'
import type { Signal } from '../../ui/signal'
import { demoAngles, type DemoPhase } from './model'
import type { GimbalState } from './state'

/** How long the tour's turn from one step's angles to the next takes. */
const TURN_SECONDS = 0.7

type Change = (patch: Partial<GimbalState>) => void

export interface LockDemo {
  /** The running demonstration's phase, or null when it is not running. */
  readonly phase: DemoPhase | null
  toggle(): void
  /** Stops it, if it runs; `finished` is the phase it ended in (null: interrupted). */
  stop(finished?: DemoPhase | null): void
}

export function createLockDemo(
  context: SceneContext<GimbalState>,
  state: () => Readonly<GimbalState>,
  change: Change,
  signal: Signal<[running: boolean, phase: DemoPhase | null]>,
): LockDemo {
  let demo: { stop: () => void; phase: DemoPhase } | null = null
  const stop = (finished: DemoPhase | null = null): void => {
    if (!demo) return
    demo.stop()
    demo = null
    signal.emit(false, finished)
  }
  context.bag.add(() => stop())
  const start = (): void => {
    const { angles: from, order, kind } = state()
    let time = 0
    const running = { phase: 'toLock' as DemoPhase, stop: () => {} }
    demo = running
    signal.emit(true, 'toLock')
    running.stop = context.renderer.animate((delta) => {
      time += delta
      const step = demoAngles([...from], order, kind, time)
      running.phase = step.phase
      signal.emit(true, step.phase)
      change({ angles: step.angles, order, kind })
      if (step.phase === 'done') stop('done')
    })
  }
  return {
    get phase() {
      return demo?.phase ?? null
    },
    toggle: () => (demo ? stop() : start()),
    stop,
  }
}

/**
 * The tour's next step of this scene (src/tour): the angles turn to their new values (smoothstep over
 * TURN_SECONDS), or jump when `animate` is false or the order or kind changes.
 */
export function createTurn(
  context: SceneContext<GimbalState>,
  state: () => Readonly<GimbalState>,
  change: Change,
): (next: GimbalState, animate: boolean) => void {
  let stopTurn: (() => void) | null = null
  const stop = (): void => {
    stopTurn?.()
    stopTurn = null
  }
  context.bag.add(stop)
  return (next, animate) => {
    stop()
    const current = state()
    if (!animate || next.order !== current.order || next.kind !== current.kind) return change(next)
    const from = [...current.angles]
    let elapsed = 0
    stopTurn = context.renderer.animate((delta) => {
      elapsed += delta
      const f = Math.min(1, elapsed / TURN_SECONDS)
      const ease = f * f * (3 - 2 * f)
      const angles = from.map((a, i) => a + (next.angles[i] - a) * ease) as [number, number, number]
      change(f < 1 ? { ...next, angles } : next)
      if (f >= 1) stop()
    })
  }
}
