/**
 * #/moon — Akumulacja błędów zaokrągleń (DIGEST §1): the moon orbiting the earth 5° a frame, computed by the
 * lecture's three methods and by (b) as WebGL code writes it, side by side, at float64, float32 or k mantissa bits.
 *
 * Wiring only: the simulation (model.ts, pure and tested in node), the four linked views (view.ts), the time
 * controls (runner.ts), the toolbar, bands, readouts and controls (panel.ts), and the plot and pseudocode
 * (notes.ts), all driven through one state store. The frame loads the panel and the notes after the first
 * frame (docs/scenes.md); the scene tells them what is not state through signals (MoonScene's events).
 */
import { translator } from '../../app/i18n'
import { defineScene } from '../../app/scene'
import { createSceneState } from '../../ui/scene-state'
import { createSignal } from '../../ui/signal'
// Not './model': it loads advance.ts, which waits for the first frame (runner.ts).
import { frameAngle } from './angles'
import type { Measurement } from './measurement'
import { createMoonMesh } from './mesh'
import { METHODS, type MethodId } from './settings'
import { MoonSimulation } from './simulation'
import type { MoonScene, PanelActions } from './panel'
import { METHOD_COLORS } from './colors'
import { describe } from './describe'
import { meta } from './meta'
import { createMoonRunner, type JobKind, type JobProgress } from './runner'
import { createProgressOverlay } from './progress-overlay'
import {
  decode,
  defaults,
  encode,
  LIMITS,
  preset,
  PRESET_IDS,
  PRESETS,
  sameSimulation,
  SIMULATION_KEYS,
  simulationSettings,
  type MoonState,
} from './state'
import { strings } from './strings'
import { createMoonViews } from './view'
import './moon.css'

const codec = { defaults, decode, encode, describe }

export default defineScene<MoonState, MoonScene>(meta, codec, (context, initial) => {
  const t = translator(strings, context.lang)
  const { bag } = context
  const events = {
    shown: createSignal(),
    progress: createSignal<[job: JobProgress | null, kind: JobKind | null]>(),
    playing: createSignal<[boolean]>(),
    cancelled: createSignal(),
    stepped: createSignal(),
    rebuilt: createSignal<[MoonState]>(),
    presetApplied: createSignal(),
    jumpAsked: createSignal(),
  }
  const mesh = createMoonMesh()
  let simState: MoonState = { ...initial }
  let sim = new MoonSimulation(simulationSettings(simState), mesh)
  let measurement: Measurement = sim.measure()

  // ----- the regions -----
  context.frame.views.classList.add('moon-views')
  context.frame.views.setAttribute('aria-label', t('views'))
  const elements = {} as Record<MethodId, HTMLElement>
  const bands = {} as Record<MethodId, HTMLElement>
  for (const method of METHODS) {
    const cell = context.frame.addView({
      label: t('view', { method: t(`method${method.toUpperCase()}` as 'methodA') }),
    })
    cell.cell.classList.add('moon-card', `moon-card-${method}`)
    elements[method] = cell.view
    bands[method] = cell.band
  }
  const views = createMoonViews(context.renderer, elements, mesh, METHOD_COLORS)
  bag.add(() => views.dispose())
  let drawn: Readonly<Record<MethodId, boolean>> | null = null

  // ----- showing the simulation -----
  const show = (): void => {
    const state = store.value
    measurement = sim.measure()
    drawn = views.show(sim, frameAngle(sim.frame, state.step), state.magnify)
    events.shown.emit()
  }
  /** The frame moved: show it and report it (the shell throttles the URL). */
  const showFrame = (): void => {
    show()
    store.set({ frame: sim.frame })
  }

  const overlay = createProgressOverlay(Object.values(elements), t, context.lang, () => runner.cancel())
  bag.add(() => overlay.dispose())
  const runner = createMoonRunner({
    simulation: () => sim,
    speed: () => store.value.speed,
    maxFrame: LIMITS.frame.max,
    show: showFrame,
    progress: (job, kind) => {
      overlay.update(job, kind)
      events.progress.emit(job, kind)
    },
    loadAdvance: () => import('./advance'),
    playing: (playing) => events.playing.emit(playing),
    cancelled: () => events.cancelled.emit(),
    stepped: () => events.stepped.emit(),
  })
  bag.add(() => runner.dispose())

  /** A new simulation from frame 0 for the state's settings. */
  const rebuild = (state: Readonly<MoonState>): void => {
    simState = { ...state }
    sim = new MoonSimulation(simulationSettings(state), mesh)
    events.rebuilt.emit(simState)
  }

  const store = createSceneState<MoonState>(initial, {
    effects: [
      {
        keys: SIMULATION_KEYS,
        run: (state) => {
          if (sameSimulation(simState, state)) return
          runner.restart()
          rebuild(state)
          show()
        },
      },
      { keys: ['magnify'], run: () => show() },
    ],
    report: context.stateChanged,
  })

  const actions: PanelActions = {
    togglePlay: () => runner.togglePlay(),
    step: (direction) => runner.step(direction),
    reset: () => runner.reset(),
    jump: (frames) => runner.jump(frames),
    cancel: () => runner.cancel(),
    change(patch) {
      const next = { ...store.value, ...patch }
      // A new simulation starts at frame 0; a view setting keeps the frame.
      store.set(sameSimulation(simState, next) ? patch : { ...patch, frame: 0 })
    },
  }

  const applyPreset = (index: number): void => {
    const id = PRESET_IDS[index]
    if (!id) return
    const { state: next, play } = preset(id)
    events.presetApplied.emit()
    runner.restart(false)
    rebuild(next)
    store.set({ ...next, frame: 0 }, { report: next.frame === 0 })
    show()
    runner.restart(play && !context.reducedMotion)
    if (next.frame > 0) runner.seek(next.frame)
  }

  // ----- start -----
  show()
  if (initial.frame > 0) runner.seek(initial.frame)

  return {
    store,
    t,
    bands,
    actions,
    runner,
    sim: () => sim,
    simState: () => simState,
    measurement: () => measurement,
    drawn: () => drawn,
    events,
    presets: PRESETS.map((p) => t(p.label)),
    applyPreset,
    togglePlay: () => runner.togglePlay(),
    get playing() {
      return runner.playing
    },
    step: (direction) => runner.step(direction),
    keys: [
      { keys: ['r'], label: t('keyReset'), run: () => runner.reset() },
      { keys: ['j'], label: t('keyJump'), run: () => events.jumpAsked.emit() },
      { keys: ['Escape'], shown: 'Esc', label: t('keyCancel'), run: () => runner.cancel() },
      { keys: [], shown: '←', label: t('keyBack'), run: () => false },
    ],
    inspect: () => ({
      state: { ...store.value, frame: sim.frame },
      frame: sim.frame,
      angleDegrees: (((sim.frame * store.value.step) % 360) + 360) % 360,
      playing: runner.playing,
      busy: runner.busy,
      roundingUnit: sim.rounding.unit,
      errors: {
        radius: measurement.radius,
        shape: measurement.shape,
        orthonormality: measurement.orthonormality,
        determinant: measurement.determinant,
      },
      overflow: { ...sim.overflow },
      periodicity: { ...sim.periodicity },
      history: { length: sim.history.length, stride: sim.history.stride },
      pointCount: mesh.pointCount,
    }),
  }
})
