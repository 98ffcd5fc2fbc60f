/**
 * Plays a parameter in [0, 1] (the t of an interpolation, the k of the axis–angle blend) on the
 * shared renderer's frame loop. Playing from the end starts again from 0; at 1 it wraps when
 * `loop()` is on and stops otherwise. The button shows Play or Pause, with aria-pressed.
 */
import type { SharedRenderer } from '../app/renderer'

/** One frame's step: the next value, and whether playing ends there (at 1, without looping). */
export function advance(value: number, step: number, loop: boolean): { value: number; ended: boolean } {
  const next = value + step
  if (next < 1) return { value: next, ended: false }
  if (loop) return { value: next - Math.floor(next), ended: false }
  return { value: 1, ended: true }
}

export interface ParameterPlayerOptions {
  renderer: Pick<SharedRenderer, 'animate'>
  button: HTMLButtonElement
  labels: { play: string; pause: string }
  get(): number
  /** Shows a new value while playing (without reporting it to the URL every frame). */
  set(value: number): void
  /** How far the value moves per second. */
  rate(): number
  loop(): boolean
  /** Called when playing stops: report the state then. */
  onStop(): void
}

export interface ParameterPlayer {
  readonly playing: boolean
  setPlaying(on: boolean): void
  toggle(): void
  /** Stops the frame loop (on dispose), without reporting. */
  dispose(): void
}

export function createParameterPlayer(options: ParameterPlayerOptions): ParameterPlayer {
  let stop: (() => void) | null = null
  const showButton = (on: boolean): void => {
    options.button.textContent = on ? options.labels.pause : options.labels.play
    options.button.setAttribute('aria-pressed', String(on))
  }
  const setPlaying = (on: boolean): void => {
    if (on === (stop !== null)) return
    if (on) {
      if (options.get() >= 1) options.set(0)
      stop = options.renderer.animate((delta) => {
        const { value, ended } = advance(options.get(), delta * options.rate(), options.loop())
        options.set(value)
        if (ended) setPlaying(false)
      })
    } else {
      stop?.()
      stop = null
      options.onStop()
    }
    showButton(on)
  }
  return {
    get playing() {
      return stop !== null
    },
    setPlaying,
    toggle: () => setPlaying(stop === null),
    dispose() {
      stop?.()
      stop = null
    },
  }
}
