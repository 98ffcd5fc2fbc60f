/**
 * Plays a parameter in [0, 1] (the t of an interpolation, the k of the axis–angle blend) on the
 * shared renderer's frame loop. Playing from the end starts again from 0; at 1 it wraps when
 * `loop()` is on and stops otherwise. The button shows Play or Pause, with aria-pressed.
 */
import type { SharedRenderer } from '../render/renderer'
import { button, el } from './dom'

/** One frame's step: the next value, and whether playing ends there (at 1, without looping). */
export function advance(value: number, step: number, loop: boolean): { value: number; ended: boolean } {
  const next = value + step
  if (next < 1) return { value: next, ended: false }
  if (loop) return { value: next - Math.floor(next), ended: false }
  return { value: 1, ended: true }
}

export interface ParameterPlayerOptions {
  renderer: Pick<SharedRenderer, 'animate'>
  /** The play button; a scene whose panel loads after the first frame gives it later (setButton). */
  button?: HTMLButtonElement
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
  /** The play button, once it exists: it shows the current state from then on. */
  setButton(button: HTMLButtonElement): void
  /** Stops the frame loop (on dispose), without reporting. */
  dispose(): void
}

export function createParameterPlayer(options: ParameterPlayerOptions): ParameterPlayer {
  let stop: (() => void) | null = null
  let playButton = options.button
  const showButton = (on: boolean): void => {
    if (!playButton) return
    playButton.textContent = on ? options.labels.pause : options.labels.play
    playButton.setAttribute('aria-pressed', String(on))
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
    setButton(button) {
      playButton = button
      showButton(stop !== null)
    },
    dispose() {
      stop?.()
      stop = null
    },
  }
}

export interface TimeBarOptions {
  /** The parameter's name ("t", "k"): the label "t =" and the classes t-slider, t-value, t-label. */
  name: string
  /** The slider's step. */
  step: number
  /** The slider's accessible name. */
  sliderLabel: string
  playLabel: string
  /** The scene's own verbs: the button toggles play, the slider scrubs. */
  actions: { togglePlay(): void; scrub(value: number): void }
}

export interface TimeBar {
  readonly element: HTMLElement
  readonly playButton: HTMLButtonElement
  readonly slider: HTMLInputElement
  readonly value: HTMLOutputElement
}

/**
 * The toolbar's play button and the slider of a parameter in [0, 1], with its value, as #/interpolation (t)
 * and #/axis-angle (k) show them, appended to the scene's toolbar. The value is not a live region: while playing it changes every frame.
 */
export function createTimeBar(toolbar: HTMLElement, options: TimeBarOptions): TimeBar {
  const playButton = button(options.playLabel, () => options.actions.togglePlay(), {
    'aria-pressed': 'false',
    class: 'play-button',
  })
  const slider = el('input', {
    className: `${options.name}-slider`,
    attrs: {
      type: 'range',
      min: '0',
      max: '1',
      step: String(options.step),
      'aria-label': options.sliderLabel,
    },
  })
  slider.addEventListener('input', () => options.actions.scrub(Number(slider.value)))
  const value = el('output', { className: `${options.name}-value`, attrs: { 'aria-live': 'off' } })
  const element = el('div', { className: 'time-bar' }, [
    playButton,
    el('span', { className: `${options.name}-label`, text: `${options.name} =` }),
    value,
    slider,
  ])
  toolbar.append(element)
  return { element, playButton, slider, value }
}
