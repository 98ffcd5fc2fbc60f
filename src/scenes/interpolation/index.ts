/**
 * #/interpolation: the same start and end orientation, interpolated two ways (lecture, "Reprezentacja z ustalonymi
 * osiami": the (0, 90, 0) → (90, 45, 90) example; slerp, Shoemake 1985), optionally also by the lecture's axis–angle
 * interpolation and by nlerp. Side by side (one view per method, cameras in step) or overlaid as ghosts.
 *
 * Wiring only: the numbers come from model.ts (pure, unit-tested), the state from state.ts, the views from
 * view.ts, the plots from plots.ts, the DOM from panel.ts (which the frame loads after the first frame: docs/scenes.md).
 */
import { defineScene } from '../../app/scene'
import { translator } from '../../app/i18n'
import { createParameterPlayer } from '../../ui/player'
import { createSceneState } from '../../ui/scene-state'
import { createSignal } from '../../ui/signal'
import { strings } from './strings'
import { Interpolation, type MethodCurves } from './model'
import {
  KEYFRAME_KEYS,
  METHODS,
  PRESETS,
  T_STEP,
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
    let randomSeed = 1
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

    const applyPreset = (index: number): void => {
      const preset = PRESETS[index]
      if (!preset) return
      player.setPlaying(false)
      const apply = (pair: { fromDegrees: readonly number[]; toDegrees: readonly number[] }): void => {
        store.set({
          fromDegrees: [...pair.fromDegrees],
          toDegrees: [...pair.toDegrees],
          order: 'xyz',
          t: 0.5,
        })
      }
      if (preset.id !== 'random') {
        apply(preset)
        return
      }
      // The random pair's generator loads the first time it is asked for; pairs asked for in a row come in order.
      const seed = randomSeed++
      void import('./random-pair').then(({ randomPair }) => {
        if (!context.bag.disposed) apply(randomPair(seed))
      })
    }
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
      step(direction) {
        const next = Math.min(
          1,
          Math.max(0, Math.round((store.value.t + direction * T_STEP) / T_STEP) * T_STEP),
        )
        setTime(Number(next.toFixed(6)))
      },
      keys: [
        {
          keys: ['o'],
          label: t('keyOverlay'),
          run: () => void store.set({ layout: store.value.layout === 'side' ? 'overlay' : 'side' }),
        },
        {
          keys: ['a'],
          label: t('keyAxis'),
          run: () => void store.set({ showAxisAngle: !store.value.showAxisAngle }),
        },
        {
          keys: ['n'],
          label: t('keyNlerp'),
          run: () => void store.set({ showNlerp: !store.value.showNlerp }),
        },
        {
          keys: ['h'],
          label: t('keyShortest'),
          run: () => void store.set({ shortest: !store.value.shortest }),
        },
        {
          keys: ['Home', 'End'],
          shown: 'Home / End',
          label: t('keyHome'),
          run: (event) => setTime(event.key === 'Home' ? 0 : 1),
        },
      ],
      inspect: () =>
        snapshot({ state: store.value, model, curves, views: views.count, playing: player.playing }),
    }
  },
)
