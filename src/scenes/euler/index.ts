/**
 * #/euler: Euler angles (lecture, "Kąty Eulera"), step by step and side by side.
 *
 * Left: the three rotations about the aircraft's LOCAL axes (Euler order 1-2-3). Right: the same angles as fixed
 * angles in the reverse order 3-2-1, about the GLOBAL axes. Both end in the same orientation; the notes show the
 * lecture's derivation with the current step highlighted. This file wires the parts together: the state and its
 * codec (state.ts), the pure logic (model.ts), the 3D views (view.ts) and the DOM (panel.ts, loaded after the
 * first frame and built from the state as it is then: docs/scenes.md).
 */
import type { SceneDefinition } from '../../app/scene'
import { translator } from '../../app/i18n'
import { angles as anglesCore, DEG } from '../../math'
import { createSceneState } from '../../ui/scene-state'
import { reversedOrder, sideQuaternions } from './model'
import { afterFirstFrame } from '../../ui/after-first-frame'
import {
  PRESETS,
  STEP_COUNT,
  STEP_SECONDS,
  decodeState,
  defaults,
  encodeState,
  type EulerState,
} from './state'
import { strings } from './strings'
import { createEulerViews } from './view'
import './euler.css'

const definition: SceneDefinition<EulerState> = {
  id: 'euler',
  defaults,
  decode: decodeState,
  encode: encodeState,
  mount(context, initial) {
    const t = translator(strings, context.lang)
    const lang = context.lang
    const frame = context.frame
    /** The animation's progress, 0…3 (continuous while a step animates); the state keeps whole steps. */
    let progress = initial.step
    let animation: { stop: () => void; target: number; playing: boolean } | null = null

    // ----- layout: two views with their captions, the step buttons, the panel, the notes -----
    const local = frame.addView({ label: t('localView'), className: 'euler-view' })
    const global = frame.addView({ label: t('globalView'), className: 'euler-view' })
    local.band.classList.add('euler-band')
    global.band.classList.add('euler-band')
    /** The panel's parts, once panel.ts has loaded (after the first frame); until then render() skips them. */
    let panel: ReturnType<typeof buildPanel> | null = null
    let disposed = false
    const views = createEulerViews(context.renderer, local.view, global.view)

    // ----- state → screen -----
    const render = (): void => {
      const state = store.value
      views.update(state.angles, state.order, progress)
      if (!panel) return
      panel.captions.update(state, progress)
      panel.notes.update(state.order, progress)
      panel.controls.update(state)
      panel.readouts.update(state, progress)
      panel.buttons.update(progress, animation !== null, Boolean(animation?.playing))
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

    const buildPanel = (panelModule: typeof import('./panel')) => {
      const captions = panelModule.createCaptions(t, lang, local.band, global.band)
      const buttons = panelModule.createStepButtons(t, {
        reset: () => goTo(0, false),
        previous: () => step(-1),
        togglePlay: () => togglePlay(),
        next: () => step(1),
      })
      frame.toolbar.append(...buttons.elements)
      const readouts = panelModule.createReadouts(t, lang)
      frame.readouts.append(...readouts.elements)
      const controls = panelModule.createControls(t, lang, store.value, {
        order: (order) => {
          stopAnimation()
          // A new order starts from the last whole step, so the view and the URL agree.
          progress = Math.floor(progress + 1e-9)
          store.set({ order, step: progress })
        },
        angle: (index, value) => {
          const next: [number, number, number] = [...store.value.angles]
          next[index] = value
          store.set({ angles: next })
        },
      })
      frame.controls.append(...controls.elements)
      const notes = panelModule.createNotes(t)
      frame.notes.append(...notes.elements)
      return { captions, buttons, readouts, controls, notes }
    }
    const loaded = afterFirstFrame()
      .then(() => import('./panel'))
      .then((panelModule) => {
        if (disposed) return
        panel = buildPanel(panelModule)
        render()
      })

    return {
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
      shortcuts: [{ key: 'r', label: t('keyReset') }],
      onKey(event) {
        if (event.key === 'r') {
          goTo(0, false)
          return true
        }
        return false
      },
      inspect() {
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
          currentRow: panel?.notes.currentRow() ?? null,
        }
      },
      loaded,
      dispose() {
        disposed = true
        stopAnimation()
        views.dispose()
      },
    }
  },
}

export default definition
