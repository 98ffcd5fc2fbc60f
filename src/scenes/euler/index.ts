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
import { translator } from '../../app/i18n'
import { angles as anglesCore, DEG } from '../../math'
import { createSceneState } from '../../ui/scene-state'
import { createSignal } from '../../ui/signal'
import { reversedOrder, sideQuaternions } from './model'
import type { EulerPanel, EulerScene } from './panel'
import { meta } from './meta'
import { PRESETS, STEP_COUNT, STEP_SECONDS, decode, defaults, encode, type EulerState } from './state'
import { strings } from './strings'
import { createEulerViews } from './view'
import './euler.css'

export default defineScene<EulerState, EulerScene, EulerPanel>(
  meta,
  { defaults, decode, encode },
  (context, initial) => {
    const t = translator(strings, context.lang)
    const frame = context.frame
    /** The animation's progress, 0…3 (continuous while a step animates); the state keeps whole steps. */
    let progress = initial.step
    let animation: { stop: () => void; target: number; playing: boolean } | null = null

    // ----- layout: two views with their captions, the step buttons, the panel, the notes -----
    const local = frame.addView({ label: t('localView'), className: 'euler-view' })
    const global = frame.addView({ label: t('globalView'), className: 'euler-view' })
    local.band.classList.add('euler-band')
    global.band.classList.add('euler-band')
    const views = createEulerViews(context.renderer, local.view, global.view)
    context.bag.add(() => views.dispose())
    context.bag.add(() => stopAnimation())
    const rendered = createSignal()

    // ----- state → screen -----
    const render = (): void => {
      const state = store.value
      views.update(state.angles, state.order, progress)
      rendered.emit()
    }
    const store = createSceneState<EulerState>(
      { angles: [...initial.angles], order: initial.order, step: initial.step },
      { effects: [{ keys: 'any', run: render }], report: context.stateChanged },
    )

    // ----- stepping and playing -----
    function stopAnimation(): void {
      if (!animation) return
      animation.stop()
      animation = null
    }

    /** Moves the progress to `target` (an integer step), animated unless reduced motion or `animate` is false. */
    function goTo(target: number, animate: boolean, playing = false): void {
      stopAnimation()
      const clamped = Math.min(STEP_COUNT, Math.max(0, target))
      if (!animate || context.reducedMotion) {
        progress = clamped
        store.set({ step: clamped })
        render()
        return
      }
      const running = { stop: () => {}, target: clamped, playing }
      animation = running
      running.stop = context.renderer.animate((delta) => {
        const direction = Math.sign(running.target - progress)
        progress += (direction * delta) / STEP_SECONDS
        if (
          (direction > 0 && progress >= running.target) ||
          (direction < 0 && progress <= running.target) ||
          direction === 0
        ) {
          progress = running.target
          running.stop()
          if (animation === running) animation = null
          store.set({ step: running.target })
        }
        render()
      })
      render()
    }

    function step(direction: 1 | -1): void {
      const from = animation ? animation.target : progress
      const base = direction > 0 ? Math.floor(from + 1e-9) : Math.ceil(from - 1e-9)
      goTo(base + direction, true)
    }

    function togglePlay(): void {
      if (animation?.playing) {
        // Pause: stop where it is; the state keeps the steps completed.
        stopAnimation()
        store.set({ step: Math.floor(progress + 1e-9) })
        render()
        return
      }
      if (progress >= STEP_COUNT) {
        progress = 0
        store.set({ step: 0 })
      }
      goTo(STEP_COUNT, true, true)
    }

    store.refresh()

    return {
      store,
      t,
      bands: { local: local.band, global: global.band },
      progress: () => progress,
      animation: () => ({ running: animation !== null, playing: Boolean(animation?.playing) }),
      rendered,
      actions: {
        reset: () => goTo(0, false),
        step,
        togglePlay,
        setOrder(order) {
          stopAnimation()
          // A new order starts from the last whole step, so the view and the URL agree.
          progress = Math.floor(progress + 1e-9)
          store.set({ order, step: progress })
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
        progress = preset.state.step
        store.set({ angles: [...preset.state.angles], order: preset.state.order, step: preset.state.step })
        render()
      },
      togglePlay,
      step,
      keys: [{ keys: ['r'], label: t('keyReset'), run: () => goTo(0, false) }],
      inspect(panel) {
        const state = store.value
        const now = sideQuaternions(state.angles, state.order, progress)
        const final = sideQuaternions(state.angles, state.order, STEP_COUNT)
        const radians = state.angles.map((v) => v * DEG)
        const lock = anglesCore.gimbalLock(radians, state.order, 'euler')
        return {
          state: { ...state, angles: [...state.angles] },
          angles: [...state.angles],
          order: state.order,
          kind: 'euler',
          fixedOrder: reversedOrder(state.order),
          step: state.step,
          progress,
          playing: Boolean(animation),
          localQuaternion: now.local,
          globalQuaternion: now.global,
          finalLocalQuaternion: final.local,
          finalGlobalQuaternion: final.global,
          quaternion: anglesCore.toQuat(radians, state.order, 'euler'),
          matrix: anglesCore.toMat3(radians, state.order, 'euler'),
          lock: { distanceDegrees: lock.distance / DEG, locked: lock.locked },
          aircraftQuaternions: views.aircraftQuaternions(),
          currentRow: panel?.currentRow() ?? null,
        }
      },
    }
  },
)
