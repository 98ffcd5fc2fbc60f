/**
 * #/euler's stepping animation: the progress 0…STEP_COUNT moves continuously towards a whole step at one step per
 * STEP_SECONDS, and the state takes the step when it is reached. Stopped through the scene's bag.
 */
import type { SceneContext } from '../../app/scene'
import { STEP_COUNT, STEP_SECONDS, type EulerState } from './state'

export interface StepAnimation {
  /** The animation's progress, 0…STEP_COUNT (continuous while a step animates); the state keeps whole steps. */
  progress: number
  /** The running animation, or null. */
  readonly running: { readonly target: number; readonly playing: boolean } | null
  stop(): void
  /** Moves the progress to `target` (an integer step), animated unless reduced motion or `animate` is false. */
  goTo(target: number, animate: boolean, playing?: boolean): void
}

export function createStepAnimation(
  context: SceneContext<EulerState>,
  initial: number,
  settle: (step: number) => void,
  render: () => void,
): StepAnimation {
  let animation: { stop: () => void; target: number; playing: boolean } | null = null
  const stop = (): void => {
    if (!animation) return
    animation.stop()
    animation = null
  }
  context.bag.add(stop)
  const self: StepAnimation = {
    progress: initial,
    get running() {
      return animation
    },
    stop,
    goTo(target, animate, playing = false) {
      stop()
      const clamped = Math.min(STEP_COUNT, Math.max(0, target))
      if (!animate || context.reducedMotion) {
        self.progress = clamped
        settle(clamped)
        render()
        return
      }
      const running = { stop: () => {}, target: clamped, playing }
      animation = running
      running.stop = context.renderer.animate((delta) => {
        const direction = Math.sign(running.target - self.progress)
        self.progress += (direction * delta) / STEP_SECONDS
        if (
          (direction > 0 && self.progress >= running.target) ||
          (direction < 0 && self.progress <= running.target) ||
          direction === 0
        ) {
          self.progress = running.target
          running.stop()
          if (animation === running) animation = null
          settle(running.target)
        }
        render()
      })
      render()
    },
  }
  return self
}
