/**
 * #/moon — Akumulacja błędów zaokrągleń (DIGEST §1): the moon orbiting the earth 5° a frame, by the lecture's three
 * methods and by (b) as WebGL code writes it, side by side, at float64, float32 or k mantissa bits. Wiring only: the
 * simulation (model.ts, pure), the four linked views (cards.ts, view.ts), the time controls (runner.ts), the panel
 * and the notes (panel.ts, notes.ts, loaded after the first frame), one state store, and signals (events.ts).
 */
import { translator } from '../../ui/i18n'
import { defineScene } from '../../app/scene'
import { createSceneState } from '../../ui/scene-state'
// Not './model': it loads advance.ts, which waits for the first frame (runner.ts).
import { frameAngle } from './angles'
import type { Measurement } from './measurement'
import { createMoonMesh } from './mesh'
import type { MethodId } from './settings'
import { MoonSimulation } from './simulation'
import type { MoonScene } from './panel'
import { createPanelActions, moonKeys } from './actions'
import { describe } from './describe'
import { meta } from './meta'
import { createMoonRunner } from './runner'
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
import { mountMoonViews } from './cards'
import { createMoonEvents } from './events'
import { snapshot } from './inspect'
import './moon.css'

const codec = { defaults, decode, encode, describe }
export default defineScene<MoonState, MoonScene>(meta, codec, (context, initial) => {
  const t = translator(strings, context.lang)
  const { bag } = context
  const events = createMoonEvents()
  const mesh = createMoonMesh()
  let simState: MoonState = { ...initial }
  let sim = new MoonSimulation(simulationSettings(simState), mesh)
  let measurement: Measurement = sim.measure()

  // ----- the regions: a card per method, its view and its caption band -----
  const { elements, bands, views } = mountMoonViews(context, t, mesh)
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

  const actions = createPanelActions(runner, store, () => simState)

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
    keys: moonKeys(t, runner, events),
    inspect: () => snapshot(store.value, sim, measurement, runner, mesh.pointCount),
  }
})
