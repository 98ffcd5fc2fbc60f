/**
 * #/euler: Euler angles (lecture, "Kąty Eulera"), step by step and side by side.
 *
 * Left: the three rotations about the aircraft's LOCAL axes (Euler order 1-2-3). Right: the same angles as fixed
 * angles in the reverse order 3-2-1, about the GLOBAL axes. Both end in the same orientation; the notes show the
 * lecture's derivation with the current step highlighted. This file wires the parts together: the state and its
 * codec (state.ts), the pure logic (model.ts), the 3D views (view.ts) and the DOM (panel.ts, which the frame
 * loads after the first frame: docs/scenes.md).
 */
import { defineScene } from '../../app/scene'
import { translator } from '../../ui/i18n'
import { createSceneState } from '../../ui/scene-state'
import { createSignal } from '../../ui/signal'
import type { EulerPanel, EulerScene } from './panel'
import { describe } from './describe'
import { meta } from './meta'
import { PRESETS, STEP_COUNT, decode, defaults, encode, type EulerState } from './state'
import { strings } from './strings'
import { createEulerViews } from './view'
import { createStepAnimation } from './animation'
import { snapshot } from './inspect'
import './euler.css'

export default defineScene<EulerState, EulerScene, EulerPanel>(
  meta,
  { defaults, decode, encode, describe },
  (context, initial) => {
    const t = translator(strings, context.lang)

    // ----- layout: two views with their captions, the step buttons, the panel, the notes -----
    const local = context.frame.addView({ label: t('localView'), className: 'euler-view' })
    const global = context.frame.addView({ label: t('globalView'), className: 'euler-view' })
    local.band.classList.add('euler-band')
    global.band.classList.add('euler-band')
    const views = createEulerViews(context.renderer, local.view, global.view)
    context.bag.add(() => views.dispose())
    const rendered = createSignal()

    // ----- state → screen -----
    const render = (): void => {
      const state = store.value
      views.update(state.angles, state.order, stepper.progress)
      rendered.emit()
    }
    const store = createSceneState<EulerState>(
      { angles: [...initial.angles], order: initial.order, step: initial.step },
      { effects: [{ keys: 'any', run: render }], report: context.stateChanged },
    )

    // ----- stepping and playing -----
    const stepper = createStepAnimation(context, initial.step, (step) => store.set({ step }), render)
    const stopAnimation = (): void => stepper.stop()
    const goTo = (target: number, animate: boolean, playing = false): void =>
      stepper.goTo(target, animate, playing)

    function step(direction: 1 | -1): void {
      const from = stepper.running ? stepper.running.target : stepper.progress
      const base = direction > 0 ? Math.floor(from + 1e-9) : Math.ceil(from - 1e-9)
      goTo(base + direction, true)
    }

    function togglePlay(): void {
      if (stepper.running?.playing) {
        // Pause: stop where it is; the state keeps the steps completed.
        stopAnimation()
        store.set({ step: Math.floor(stepper.progress + 1e-9) })
        render()
        return
      }
      if (stepper.progress >= STEP_COUNT) {
        stepper.progress = 0
        store.set({ step: 0 })
      }
      goTo(STEP_COUNT, true, true)
    }

    store.refresh()

    return {
      store,
      t,
      bands: { local: local.band, global: global.band },
      progress: () => stepper.progress,
      animation: () => ({ running: stepper.running !== null, playing: Boolean(stepper.running?.playing) }),
      rendered,
      showProgress(progress) {
        stopAnimation()
        stepper.progress = progress
        render()
      },
      actions: {
        reset: () => goTo(0, false),
        step,
        togglePlay,
        setOrder(order) {
          stopAnimation()
          // A new order starts from the last whole step, so the view and the URL agree.
          stepper.progress = Math.floor(stepper.progress + 1e-9)
          store.set({ order, step: stepper.progress })
        },
        setAngle(index, value) {
          const next: [number, number, number] = [...store.value.angles]
          next[index] = value
          store.set({ angles: next })
        },
      },
      presets: PRESETS.map((preset) => t(preset.label)),
      applyPreset(index) {
        const preset = PRESETS[index]
        if (!preset) return
        stopAnimation()
        stepper.progress = preset.state.step
        store.set({ angles: [...preset.state.angles], order: preset.state.order, step: preset.state.step })
        render()
      },
      togglePlay,
      step,
      keys: [{ keys: ['r'], label: t('keyReset'), run: () => goTo(0, false) }],
      inspect: (panel) =>
        snapshot({
          state: store.value,
          progress: stepper.progress,
          playing: Boolean(stepper.running),
          views,
          panel,
        }),
    }
  },
)
