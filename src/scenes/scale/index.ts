/**
 * #/scale — "Problemy skalowania" (lecture, DIGEST.md §3).
 *
 * An airport with centimetre detail at a distance D (1 m … 10 000 km) from the world origin, the camera a few
 * metres from a person. THE FAULT is real: the world coordinates are written into the Float32Array vertex buffers,
 * as a flight-sim database stores them, and the camera sits at world position D + ε, so the float32 model-view
 * matrix carries a large translation too; the GPU then works on numbers ~D in float32 and the picture snaps and
 * jitters. THE REMEDY is the lecture's local data set with its own origin: the buffers hold airport-relative
 * coordinates and the offset D is applied in float64 on the CPU (three.js's model-view product).
 */
import { Matrix4, Vector3 } from 'three'
import type { SceneDefinition } from '../../app/scene'
import { translator } from '../../app/i18n'
import { DisposeBag } from '../../render/dispose'
import { createStage } from '../../render/stage'
import { button, el, numberField } from '../../ui/controls'
import {
  MAX_DISTANCE,
  MIN_DISTANCE,
  distanceFromSlider,
  float32Spacing,
  formatLength,
  largestCoordinate,
  sliderFromDistance,
  vertexError,
} from './model'
import { PRESETS, decode, defaults, encode, type State } from './state'
import { strings } from './strings'
import { LAYOUT, createAirport } from './world'

const SKY = 0xbcd7ef
/** Drift: a slow sideways sway of the camera (metres, radians per second): ~20 cm/s, well below a walk. */
const DRIFT_AMPLITUDE = 0.4
const DRIFT_RATE = 0.5
/** Readouts follow the drift at most this often (ms): numbers that change 60 times a second cannot be read. */
const READOUT_INTERVAL_MS = 150

const _modelView = new Matrix4()

const definition: SceneDefinition<State> = {
  id: 'scale',
  defaults,
  decode,
  encode,
  mount(context, initial) {
    const t = translator(strings, context.lang)
    const lang = context.lang
    const bag = new DisposeBag()
    let state: State = { ...initial, drift: initial.drift && !context.reducedMotion }
    const length = (metres: number, significant = 3): string => formatLength(metres, lang, significant)

    // ----- the view -----
    const viewElement = el('div', { className: 'view', attrs: { tabindex: '0', 'aria-label': t('view') } })
    const caption = el('div', { className: 'view-overlay view-caption' })
    viewElement.append(caption)
    const stage = createStage(context.renderer, viewElement, { background: SKY, fov: 50 })
    bag.add(() => stage.dispose())
    const camera = stage.camera
    camera.near = 0.1 // depth precision for 1 cm decals at 150 m
    camera.far = 6000
    camera.updateProjectionMatrix()
    const airport = createAirport()
    stage.scene.add(airport.group)
    bag.add(() => airport.dispose())

    const origin = new Vector3(Number.NaN, 0, 0)
    /** The same origin as numbers, for the measurement (no array per frame). */
    const originArray = new Float64Array(3)
    const drift = new Vector3()
    const nextDrift = new Vector3()
    let driftTime = 0
    const placeCamera = (): void => {
      camera.position.set(...LAYOUT.camera).add(origin)
      stage.controls?.target.set(...LAYOUT.target).add(origin)
      drift.set(0, 0, 0)
      stage.controls?.update()
    }
    /** Rewrites the vertex buffers for the current D and mode; the camera keeps its place relative to the airport. */
    const placeWorld = (): void => {
      const previous = origin.clone()
      origin.set(state.distance, 0, 0)
      origin.toArray(originArray)
      if (Number.isNaN(previous.x)) placeCamera()
      else {
        camera.position.sub(previous).add(origin)
        stage.controls?.target.sub(previous).add(origin)
        stage.controls?.update()
      }
      airport.place(origin, state.localOrigin)
    }

    // ----- the measurement, on the matrices three.js is about to upload -----
    let error = 0
    let lastReadout = 0
    const measure = (): number => {
      camera.updateMatrixWorld()
      const marker = airport.marker.mesh
      marker.updateMatrixWorld()
      _modelView.multiplyMatrices(camera.matrixWorldInverse, marker.matrixWorld)
      const buffer = marker.geometry.getAttribute('position').array as Float32Array
      return vertexError(
        buffer,
        airport.marker.local,
        originArray,
        _modelView.elements,
        camera.matrixWorldInverse.elements,
      )
    }

    // ----- readouts beside the picture -----
    const big = (label: string): { element: HTMLElement; value: HTMLElement } => {
      const value = el('output', {
        className: 'mono',
        attrs: { style: 'font-size:1.6rem;font-weight:700;display:block' },
      })
      return {
        element: el('div', {}, [
          el('div', { text: label, attrs: { style: 'font-size:0.85rem;color:var(--muted)' } }),
          value,
        ]),
        value,
      }
    }
    const readDistance = big(t('readDistance'))
    const readSpacing = big(t('readSpacing'))
    const readError = big(t('readError'))
    const readLargest = big(t('readLargest'))
    const readouts = el(
      'div',
      {
        className: 'scale-readouts',
        attrs: { style: 'display:flex;flex-wrap:wrap;gap:0.5rem 2rem;margin:0.5rem 0' },
      },
      [readDistance.element, readSpacing.element, readError.element, readLargest.element],
    )
    const showError = (): void => {
      readError.value.textContent = length(error, 2)
      readError.value.style.color = error > 0.005 ? 'var(--error)' : ''
    }

    // ----- controls -----
    const slider = el('input', {
      attrs: {
        type: 'range',
        min: '0',
        max: String(Math.log10(MAX_DISTANCE)),
        step: '0.01',
        'aria-label': t('distanceSlider'),
        style: 'width:100%',
      },
    })
    const setDistance = (distance: number): void => {
      state = { ...state, distance: Math.min(MAX_DISTANCE, Math.max(MIN_DISTANCE, distance)) }
      update()
    }
    bag.listen(slider, 'input', () =>
      setDistance(Number(distanceFromSlider(Number(slider.value)).toPrecision(3))),
    )
    const kmField = numberField({
      label: `${t('distanceKm')} (km)`,
      value: state.distance / 1000,
      lang,
      min: MIN_DISTANCE / 1000,
      max: MAX_DISTANCE / 1000,
      digits: 3,
      onChange: (km) => setDistance(km * 1000),
    })
    const quick = el(
      'div',
      { className: 'row' },
      [1, 1e3, 1e6, 1e7].map((d) => button(length(d), () => setDistance(d), { class: 'scale-quick' })),
    )
    const remedyButton = button('', () => toggleRemedy(), {
      class: 'scale-remedy',
      'aria-describedby': 'scale-remedy-label',
    })
    remedyButton.style.fontSize = '1.05rem'
    remedyButton.style.fontWeight = '700'
    const toggleRemedy = (): void => {
      state = { ...state, localOrigin: !state.localOrigin }
      update()
    }
    const playButton = button('', () => togglePlay(), { class: 'scale-play' })
    const resetButton = button(t('resetCamera'), () => {
      placeCamera()
      stage.requestRender()
    })
    const presetButtons = PRESETS.map((p, i) => button(`${i + 1}. ${t(p.label)}`, () => applyPreset(i)))
    const note = el('p', { className: 'note scale-explain' }, [
      el('strong', { text: t('explainTitle') }),
      ` ${t('explain')}`,
    ])
    const remedyNote = el('p', { attrs: { style: 'font-size:0.9rem;margin:0' } }, [t('remedyExplain')])
    const panel = el('div', { className: 'panel' }, [
      el('h2', { text: t('distance') }),
      slider,
      kmField.element,
      quick,
      el('div', { text: t('remedyLabel'), attrs: { id: 'scale-remedy-label', style: 'font-weight:600' } }),
      remedyButton,
      remedyNote,
      el('div', { className: 'row' }, [playButton, resetButton]),
      el('h2', { text: t('presetsHeading') }),
      el(
        'div',
        { className: 'row', attrs: { style: 'flex-direction:column;align-items:stretch' } },
        presetButtons,
      ),
      note,
      el('p', { text: t('errorHint'), attrs: { style: 'font-size:0.8rem;color:var(--muted);margin:0' } }),
    ])
    const left = el('div', { attrs: { style: 'min-width:0' } }, [viewElement, readouts])
    context.root.append(el('div', { className: 'scene-layout' }, [left, panel]))

    // ----- animation: the camera drift -----
    let stopAnimation: (() => void) | null = null
    const frame = (delta: number): void => {
      driftTime += delta
      nextDrift.set(
        DRIFT_AMPLITUDE * Math.sin(DRIFT_RATE * driftTime),
        0.05 * Math.sin(0.8 * DRIFT_RATE * driftTime),
        0,
      )
      camera.position.sub(drift).add(nextDrift)
      stage.controls?.target.sub(drift).add(nextDrift)
      drift.copy(nextDrift)
    }
    const syncAnimation = (): void => {
      if (state.drift && !stopAnimation) stopAnimation = context.renderer.animate(frame)
      if (!state.drift && stopAnimation) {
        stopAnimation()
        stopAnimation = null
      }
      playButton.textContent = state.drift ? t('pause') : t('play')
      playButton.setAttribute('aria-pressed', String(state.drift))
    }
    bag.add(() => stopAnimation?.())
    const togglePlay = (): void => {
      state = { ...state, drift: !state.drift }
      syncAnimation()
      context.stateChanged(state)
    }

    stage.view.beforeRender = () => {
      error = measure()
      const now = performance.now()
      if (now - lastReadout > READOUT_INTERVAL_MS || !stopAnimation) {
        lastReadout = now
        showError()
      }
    }

    const update = (): void => {
      placeWorld()
      slider.value = String(sliderFromDistance(state.distance))
      kmField.set(state.distance / 1000)
      const distanceText = length(state.distance)
      caption.textContent = t(state.localOrigin ? 'captionLocal' : 'captionWorld', { distance: distanceText })
      readDistance.value.textContent = distanceText
      readSpacing.value.textContent = length(float32Spacing(state.distance))
      const buffer = airport.marker.mesh.geometry.getAttribute('position').array as Float32Array
      readLargest.value.textContent = length(largestCoordinate(buffer), 4)
      remedyButton.textContent = state.localOrigin ? t('remedyOn') : t('remedyOff')
      remedyButton.setAttribute('aria-pressed', String(state.localOrigin))
      error = measure()
      showError()
      syncAnimation()
      stage.requestRender()
      context.stateChanged(state)
    }
    const applyPreset = (index: number): void => {
      state = { ...state, ...PRESETS[index].state }
      update()
    }

    update()

    return {
      presets: PRESETS.map((p) => t(p.label)),
      applyPreset,
      togglePlay,
      step: (direction) => setDistance(10 ** (Math.round(sliderFromDistance(state.distance)) + direction)),
      shortcuts: [
        { key: 'o', label: t('keyRemedy') },
        { key: '← →', label: t('keyDistance') },
      ],
      onKey(event) {
        if (event.key !== 'o') return false
        toggleRemedy()
        return true
      },
      inspect: () => ({
        state,
        spacing: float32Spacing(state.distance),
        vertexError: measure(),
        largestBufferCoordinate: largestCoordinate(
          airport.marker.mesh.geometry.getAttribute('position').array,
        ),
        cameraDistanceToMarker: camera.position.distanceTo(origin),
        readouts: {
          distance: readDistance.value.textContent,
          spacing: readSpacing.value.textContent,
          error: readError.value.textContent,
          largest: readLargest.value.textContent,
        },
      }),
      dispose: () => {
        bag.dispose()
        context.root.replaceChildren()
      },
    }
  },
}

export default definition
