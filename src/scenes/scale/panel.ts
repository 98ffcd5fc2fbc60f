/**
 * The scale scene's DOM: the caption band, the big readouts, the distance controls and the remedy switch, the
 * toolbar's drift and camera buttons, and the notes. No three.js here.
 */
import type { Translate } from '../../ui/i18n'
import type { MountedScene, SceneContext } from '../../app/scene'
import type { SceneState } from '../../ui/scene-state'
import { button, el, numberField, readout } from '../../ui/controls'
import { MAX_DISTANCE, distanceFromSlider, float32Spacing, formatLength, sliderFromDistance } from './model'
import { LIMITS, type ScaleState } from './state'
import type { ScaleView } from './view'
import type { ScaleKey } from './strings'

/** An error above this (metres) is shown in the error colour: the person visibly deforms. */
const VISIBLE_ERROR = 0.005

/** Readouts follow the drift at most this often (ms): numbers that change 60 times a second cannot be read. */
const READOUT_INTERVAL_MS = 150

export interface ScalePanelActions {
  setDistance(distance: number): void
  toggleRemedy(): void
  togglePlay(): void
  resetCamera(): void
}

/** What the panel (panel.ts) needs of the mounted scene. */
export interface ScaleScene extends MountedScene<ScalePanel> {
  readonly store: SceneState<ScaleState>
  readonly view: ScaleView
  readonly band: HTMLElement
  readonly t: Translate<ScaleKey>
  readonly actions: ScalePanelActions
  /** True while the camera drifts (the readouts then follow at a readable pace). */
  animating(): boolean
}

export interface ScalePanel {
  readouts(): { distance: string; spacing: string; error: string; largest: string }
}

export function createPanel(context: SceneContext<ScaleState>, scene: ScaleScene): ScalePanel {
  const { frame, lang } = context
  const { band, t, actions, view } = scene
  const length = (metres: number, significant = 3, zeros: 'trim' | 'keep' = 'trim'): string =>
    formatLength(metres, lang, significant, zeros)

  // ----- readouts -----
  const readDistance = readout(t('readDistance'), 'scale-distance', { large: true })
  const readSpacing = readout(t('readSpacing'), 'scale-spacing', { large: true })
  const readError = readout(t('readError'), 'scale-error', { large: true })
  const readLargest = readout(t('readLargest'), 'scale-largest', { large: true })
  frame.readouts.append(
    el('div', { className: 'scale-readouts big-readouts' }, [
      readDistance.element,
      readSpacing.element,
      readError.element,
      readLargest.element,
    ]),
  )

  // ----- toolbar: the drift (the camera's reset is a control, so the toolbar fits one row in lecture) -----
  const playButton = button('', () => actions.togglePlay(), { class: 'scale-play' })
  const resetButton = button(t('resetCamera'), () => actions.resetCamera(), { class: 'scale-reset' })
  frame.toolbar.append(playButton)

  // ----- controls -----
  const slider = el('input', {
    className: 'scale-slider',
    attrs: {
      type: 'range',
      min: '0',
      max: String(Math.log10(MAX_DISTANCE)),
      step: '0.01',
      'aria-label': t('distanceSlider'),
    },
  })
  slider.addEventListener('input', () =>
    actions.setDistance(Number(distanceFromSlider(Number(slider.value)).toPrecision(3))),
  )
  const kmField = numberField({
    label: `${t('distanceKm')} (km)`,
    value: 0,
    lang,
    min: LIMITS.distance.min / 1000,
    max: LIMITS.distance.max / 1000,
    digits: 3,
    onChange: (km) => actions.setDistance(km * 1000),
  })
  const quick = el(
    'div',
    { className: 'row' },
    [1, 1e3, 1e6, 1e7].map((d) => button(length(d), () => actions.setDistance(d), { class: 'scale-quick' })),
  )
  const remedyButton = button('', () => actions.toggleRemedy(), {
    class: 'scale-remedy',
    'aria-describedby': 'scale-remedy-label',
  })
  frame.controls.append(
    el('div', { className: 'panel scale-panel' }, [
      el('h2', { text: t('distance') }),
      slider,
      kmField.element,
      quick,
      el('div', {
        className: 'scale-remedy-label',
        text: t('remedyLabel'),
        attrs: { id: 'scale-remedy-label' },
      }),
      remedyButton,
      el('p', { className: 'scale-remedy-note', text: t('remedyExplain') }),
      el('div', { className: 'row' }, [resetButton]),
    ]),
  )

  // ----- notes -----
  frame.notes.append(
    el('p', { className: 'note scale-explain' }, [
      el('strong', { text: t('explainTitle') }),
      ` ${t('explain')}`,
    ]),
    el('p', { className: 'hint', text: t('errorHint') }),
  )

  const update = (state: Readonly<ScaleState>, largest: number): void => {
    const distanceText = length(state.distance)
    band.textContent = t(state.localOrigin ? 'captionLocal' : 'captionWorld', { distance: distanceText })
    slider.value = String(sliderFromDistance(state.distance))
    kmField.set(state.distance / 1000)
    readDistance.set(distanceText)
    readSpacing.set(length(float32Spacing(state.distance)))
    readLargest.set(length(largest, 4))
    remedyButton.textContent = state.localOrigin ? t('remedyOn') : t('remedyOff')
    remedyButton.setAttribute('aria-pressed', String(state.localOrigin))
    // "▶ Camera drift": the glyph, and the words (which a small embed hides; the name stays whole).
    const label = state.drift ? t('pause') : t('play')
    const space = label.indexOf(' ')
    playButton.replaceChildren(
      el('span', { className: 'tool-glyph', text: label.slice(0, space) }),
      el('span', { className: 'tool-text', text: label.slice(space) }),
    )
    playButton.setAttribute('aria-label', label)
    playButton.setAttribute('aria-pressed', String(state.drift))
  }
  const updateError = (error: number): void => {
    // Two significant digits, zeros kept: the same quantity reads with the same digits in the scene and the tour.
    readError.set(length(error, 2, 'keep'))
    readError.value.classList.toggle('scale-error-visible', error > VISIBLE_ERROR)
  }
  context.bag.add(
    scene.store.watch({
      keys: 'any',
      run: (state) => {
        update(state, view.largestBufferCoordinate())
        updateError(view.measure())
      },
    }),
  )
  // The error is measured on the matrices of each draw; while drifting the readout follows at a readable pace.
  let lastReadout = 0
  view.onBeforeRender(() => {
    const now = performance.now()
    if (now - lastReadout > READOUT_INTERVAL_MS || !scene.animating()) {
      lastReadout = now
      updateError(view.measure())
    }
  })

  return {
    readouts: () => ({
      distance: readDistance.value.textContent ?? '',
      spacing: readSpacing.value.textContent ?? '',
      error: readError.value.textContent ?? '',
      largest: readLargest.value.textContent ?? '',
    }),
  }
}
