/**
 * #/scale — "Problemy skalowania" (lecture, DIGEST.md §3).
 *
 * An airport with centimetre detail at a distance D (1 m … 10 000 km) from the world origin, the camera a few metres
 * from a person. With world coordinates in the float32 vertex buffers the picture snaps and jitters; the lecture's
 * remedy, a local data set with its own origin, makes it exact again (view.ts says how).
 *
 * This file is wiring only: the state (state.ts) through one store, the view (view.ts), the panel (panel.ts,
 * loaded after the first frame and built from the state as it is then: docs/scenes.md).
 */
import type { SceneDefinition } from '../../app/scene'
import { translator } from '../../app/i18n'
import { DisposeBag } from '../../render/dispose'
import { createSceneState } from '../../ui/scene-state'
import { float32Spacing, sliderFromDistance } from './model'
import type { ScalePanel, ScalePanelActions } from './panel'
import { afterFirstFrame } from '../../ui/after-first-frame'
import { LIMITS, PRESETS, decode, defaults, encode, type State } from './state'
import { strings } from './strings'
import { createScaleView } from './view'
import './scale.css'

/** Readouts follow the drift at most this often (ms): numbers that change 60 times a second cannot be read. */
const READOUT_INTERVAL_MS = 150

const definition: SceneDefinition<State> = {
  id: 'scale',
  defaults,
  decode,
  encode,
  mount(context, initial) {
    const t = translator(strings, context.lang)
    const bag = new DisposeBag()
    const { view: viewElement, band } = context.frame.addView({ label: t('view'), className: 'scale-view' })
    const view = createScaleView(context.renderer, viewElement)
    bag.add(() => view.dispose())

    const setDistance = (distance: number): void => {
      store.set({ distance: Math.min(LIMITS.distance.max, Math.max(LIMITS.distance.min, distance)) })
    }
    const toggleRemedy = (): void => void store.set({ localOrigin: !store.value.localOrigin })
    const togglePlay = (): void => void store.set({ drift: !store.value.drift })
    const actions: ScalePanelActions = {
      setDistance,
      toggleRemedy,
      togglePlay,
      resetCamera: () => view.resetCamera(),
    }
    /** The panel, once it has loaded (after the first frame); until then the effects skip it. */
    let panel: ScalePanel | null = null
    let disposed = false
    bag.add(() => (disposed = true))

    // ----- animation: the camera drift -----
    let stopAnimation: (() => void) | null = null
    const syncAnimation = (drift: boolean): void => {
      if (drift && !stopAnimation) stopAnimation = context.renderer.animate((delta) => view.drift(delta))
      if (!drift && stopAnimation) {
        stopAnimation()
        stopAnimation = null
      }
    }
    bag.add(() => stopAnimation?.())

    // The error is measured on the matrices of each draw; while drifting the readout follows at a readable pace.
    let lastReadout = 0
    // The measurement runs only for a readout that is shown (it walks the person's vertex buffer).
    view.onBeforeRender(() => {
      if (!panel) return
      const now = performance.now()
      if (now - lastReadout > READOUT_INTERVAL_MS || !stopAnimation) {
        lastReadout = now
        panel.showError(view.measure())
      }
    })

    const store = createSceneState<State>(
      { ...initial, drift: initial.drift && !context.reducedMotion },
      {
        effects: [
          { keys: ['distance', 'localOrigin'], run: (s) => view.update(s) },
          { keys: ['drift'], run: (s) => syncAnimation(s.drift) },
          {
            keys: 'any',
            run: (s) => {
              panel?.show(s, view.largestBufferCoordinate())
              panel?.showError(view.measure())
            },
          },
        ],
        report: context.stateChanged,
      },
    )
    store.refresh()

    const loaded = afterFirstFrame()
      .then(() => import('./panel'))
      .then(({ createScalePanel }) => {
        if (disposed) return
        panel = createScalePanel(context.frame, band, t, context.lang, actions)
        panel.show(store.value, view.largestBufferCoordinate())
        panel.showError(view.measure())
      })

    return {
      presets: PRESETS.map((p) => t(p.label)),
      applyPreset: (index) => void store.set(PRESETS[index].state),
      togglePlay,
      get playing() {
        return store.value.drift
      },
      step: (direction) =>
        setDistance(10 ** (Math.round(sliderFromDistance(store.value.distance)) + direction)),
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
        state: store.value,
        spacing: float32Spacing(store.value.distance),
        vertexError: view.measure(),
        largestBufferCoordinate: view.largestBufferCoordinate(),
        cameraDistanceToMarker: view.cameraDistanceToMarker(),
        readouts: panel?.readouts() ?? null,
      }),
      loaded,
      dispose: () => bag.dispose(),
    }
  },
}

export default definition
