/**
 * #/scale — "Problemy skalowania" (lecture, DIGEST.md §3).
 *
 * An airport with centimetre detail at a distance D (1 m … 10 000 km) from the world origin, the camera a few metres
 * from a person. With world coordinates in the float32 vertex buffers the picture snaps and jitters; the lecture's
 * remedy, a local data set with its own origin, makes it exact again (view.ts says how).
 *
 * This file is wiring only: the state (state.ts) through one store, the view (view.ts), the panel (panel.ts,
 * which the frame loads after the first frame: docs/scenes.md).
 */
import { defineScene } from '../../app/scene'
import { translator } from '../../ui/i18n'
import { createSceneState } from '../../ui/scene-state'
import { float32Spacing, sliderFromDistance } from './model'
import type { ScalePanel, ScaleScene } from './panel'
import { LIMITS, PRESETS, decode, defaults, encode, type ScaleState } from './state'
import { describe } from './describe'
import { meta } from './meta'
import { strings } from './strings'
import { createScaleView } from './view'
import './scale.css'

export default defineScene<ScaleState, ScaleScene, ScalePanel>(
  meta,
  { defaults, decode, encode, describe },
  (context, initial) => {
    const t = translator(strings, context.lang)
    const { bag } = context
    const { view: viewElement, band } = context.frame.addView({ label: t('view'), className: 'scale-view' })
    const view = createScaleView(context.renderer, viewElement)
    bag.add(() => view.dispose())

    const setDistance = (distance: number): void => {
      store.set({ distance: Math.min(LIMITS.distance.max, Math.max(LIMITS.distance.min, distance)) })
    }
    const toggleRemedy = (): void => void store.set({ localOrigin: !store.value.localOrigin })
    const togglePlay = (): void => void store.set({ drift: !store.value.drift })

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

    const store = createSceneState<ScaleState>(
      { ...initial, drift: initial.drift && !context.reducedMotion },
      {
        effects: [
          { keys: ['distance', 'localOrigin'], run: (s) => view.update(s) },
          { keys: ['drift'], run: (s) => syncAnimation(s.drift) },
        ],
        report: context.stateChanged,
      },
    )
    store.refresh()

    return {
      store,
      view,
      band,
      t,
      actions: { setDistance, toggleRemedy, togglePlay, resetCamera: () => view.resetCamera() },
      animating: () => stopAnimation !== null,
      presets: PRESETS.map((p) => t(p.label)),
      applyPreset: (index) => void store.set(PRESETS[index].state),
      togglePlay,
      get playing() {
        return store.value.drift
      },
      step: (direction) =>
        setDistance(10 ** (Math.round(sliderFromDistance(store.value.distance)) + direction)),
      keys: [
        { keys: ['o'], label: t('keyRemedy'), run: toggleRemedy },
        { keys: [], shown: '← →', label: t('keyDistance'), run: () => false },
      ],
      inspect: (panel) => ({
        state: store.value,
        spacing: float32Spacing(store.value.distance),
        vertexError: view.measure(),
        largestBufferCoordinate: view.largestBufferCoordinate(),
        cameraDistanceToMarker: view.cameraDistanceToMarker(),
        readouts: panel?.readouts() ?? null,
      }),
    }
  },
)
