/**
 * #/interpolation: the same start and end orientation, interpolated two ways (lecture, "Reprezentacja z ustalonymi
 * osiami": the (0, 90, 0) → (90, 45, 90) example; slerp, Shoemake 1985), optionally also by the lecture's axis–angle
 * interpolation and by nlerp. Side by side (one view per method, cameras in step) or overlaid as ghosts.
 *
 * Wiring only: the numbers come from model.ts (pure, unit-tested), the state from state.ts, the views from
 * view.ts, the plots from plots.ts, the DOM from panel.ts (which the frame loads after the first frame: docs/scenes.md).
 */
import { defineScene } from '../../app/scene'
import { translator } from '../../ui/i18n'
import { createParameterPlayer } from '../../ui/player'
import { createSceneState } from '../../ui/scene-state'
import { createSignal } from '../../ui/signal'
import { strings } from './strings'
import { Interpolation, type MethodCurves } from './model'
import {
  KEYFRAME_KEYS,
  METHODS,
  PRESETS,
  decode,
  defaults,
  encode,
  VIEW_KEYS,
  shownMethods,
  type InterpolationState,
  type Method,
} from './state'
import { NOSE_BODY, WING_BODY, createInterpolationViews, type DragTarget } from './view'
import type { InterpolationScene } from './panel'
import { snapshot } from './inspect'
import { interpolationKeys, steppedTime } from './keys'
import { createPresetApplier } from './presets'
import { describe } from './describe'
import { meta } from './meta'
import './interpolation.css'

export default defineScene<InterpolationState, InterpolationScene>(
  meta,
  { defaults, decode, encode, describe },
  (context, initial) => {
    const { lang, frame } = context
    const t = translator(strings, lang)
    let model = new Interpolation(initial.fromDegrees, initial.toDegrees, initial.order, initial.shortest)
    let curves = new Map<Method, MethodCurves>()
    let dragTarget: DragTarget = 'camera'
    let dragging = false
    const dragEnded = createSignal()

    const views = createInterpolationViews({
      renderer: context.renderer,
      frame,
      lang,
      t,
      drag: {
        target: () => dragTarget,
        start(which) {
          player.setPlaying(false)
          dragging = true
          return which === 'from' ? model.qFrom : model.qTo
        },
        move: (which, degrees) =>
          store.set(which === 'from' ? { fromDegrees: degrees } : { toDegrees: degrees }),
        end() {
          dragging = false
          dragEnded.emit()
        },
        order: () => store.value.order,
      },
    })
    context.bag.add(() => views.dispose())

    const samplesAt = (state: InterpolationState): Map<Method, ReturnType<Interpolation['sample']>> =>
      new Map(shownMethods(state).map((m) => [m, model.sample(m, state.t)]))

    const store = createSceneState<InterpolationState>(initial, {
      effects: [
        {
          keys: KEYFRAME_KEYS,
          run(state) {
            model = new Interpolation(state.fromDegrees, state.toDegrees, state.order, state.shortest)
            // Curves for all four methods are cheap (4 × 121 samples) and keep inspect() complete.
            curves = new Map(METHODS.map((m) => [m, model.curves(m, NOSE_BODY, WING_BODY)]))
          },
        },
        {
          keys: [...KEYFRAME_KEYS, ...VIEW_KEYS],
          run(state, changed) {
            if (VIEW_KEYS.some((key) => changed.has(key))) views.rebuild(state, curves)
            else views.rebuildTrails(curves)
          },
        },
        { keys: 'any', run: (state) => views.update(state, model, samplesAt(state)) },
      ],
      report: context.stateChanged,
    })

    const player = createParameterPlayer({
      renderer: context.renderer,
      labels: { play: t('play'), pause: t('pause') },
      get: () => store.value.t,
      set: (value) => store.set({ t: value }),
      rate: () => store.value.speed / 10,
      loop: () => store.value.loop,
      onStop: () => undefined,
    })
    context.bag.add(() => player.dispose())

    const applyPreset = createPresetApplier({
      store,
      stop: () => player.setPlaying(false),
      left: () => context.bag.disposed,
    })
    const setTime = (value: number): void => {
      player.setPlaying(false)
      store.set({ t: value })
    }

    store.refresh()

    return {
      store,
      player,
      views,
      actions: {
        set: (patch) => store.set(patch),
        togglePlay: () => player.toggle(),
        scrub: setTime,
        setDragTarget(target) {
          dragTarget = target
          views.setDragTarget(target)
        },
      },
      model: () => model,
      curves: () => curves,
      samplesAt,
      dragging: () => dragging,
      dragEnded,
      presets: PRESETS.map((p) => t(`preset.${p.id}`)),
      applyPreset,
      togglePlay: () => player.toggle(),
      get playing() {
        return player.playing
      },
      step: (direction) => setTime(steppedTime(store.value.t, direction)),
      keys: interpolationKeys(t, store, setTime),
      inspect: () =>
        snapshot({ state: store.value, model, curves, views: views.count, playing: player.playing }),
    }
  },
)
