/**
 * #/moon — Akumulacja błędów zaokrągleń (DIGEST §1): the moon orbiting the earth 5° a frame, computed by the
 * lecture's three methods and by (b) as WebGL code writes it, side by side, at float64, float32 or k mantissa bits.
 *
 * Wiring only: the simulation (model.ts, pure and tested in node), the four linked views (view.ts), the time
 * controls (runner.ts), the toolbar, bands, readouts and controls (panel.ts), and the plot and pseudocode
 * (notes.ts), all driven through one state store. The panel and the notes load after the first frame
 * (docs/scenes.md): until they are there, what they would show is skipped, and they start from the state as it
 * is when they arrive.
 */
import { translator } from '../../app/i18n'
import type { SceneDefinition } from '../../app/scene'
import { DisposeBag } from '../../render/dispose'
import { createSceneState } from '../../ui/scene-state'
// Not './model': it loads advance.ts, which waits for the first frame (runner.ts).
import { frameAngle } from './angles'
import type { Measurement } from './measurement'
import { createMoonMesh } from './mesh'
import { METHODS, type MethodId } from './settings'
import { MoonSimulation } from './simulation'
import type { MoonNotes } from './notes'
import type { MoonPanel, PanelActions } from './panel'
import { afterFirstFrame } from '../../ui/after-first-frame'
import { METHOD_COLORS } from './colors'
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
  simulationSettings,
  type MoonState,
} from './state'
import { strings } from './strings'
import { createMoonViews } from './view'
import './moon.css'

/** The settings that need a new simulation (sameSimulation says whether they really changed it). */
const SIMULATION_KEYS = ['precision', 'bits', 'step', 'repair', 'by'] as const
const FIELD_KEYS = [...SIMULATION_KEYS, 'speed', 'magnify'] as const

const definition: SceneDefinition<MoonState> = {
  id: 'moon',
  defaults,
  decode,
  encode,
  mount(context, initial) {
    const t = translator(strings, context.lang)
    const bag = new DisposeBag()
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
    /** The panel and the notes, once they have loaded (after the first frame). */
    let panel: MoonPanel | null = null
    let notes: MoonNotes | null = null
    let disposed = false
    bag.add(() => {
      disposed = true
      notes?.dispose()
    })
    let drawn: Parameters<MoonPanel['show']>[3] | null = null

    // ----- showing the simulation -----
    const show = (): void => {
      const state = store.value
      measurement = sim.measure()
      drawn = views.show(sim, frameAngle(sim.frame, state.step), state.magnify)
      panel?.show(sim, state, measurement, drawn)
      notes?.updatePlot(sim.history, runner.playing)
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
        panel?.progress(job, kind)
      },
      loadAdvance: () => import('./advance'),
      playing: (playing) => {
        notes?.stopHighlight()
        panel?.playing(playing)
      },
      cancelled: () => panel?.cancelled(),
      stepped: () => notes?.animateLines(store.value),
    })
    bag.add(() => runner.dispose())

    /** A new simulation from frame 0 for the state's settings. */
    const rebuild = (state: Readonly<MoonState>): void => {
      simState = { ...state }
      sim = new MoonSimulation(simulationSettings(state), mesh)
      notes?.renderCode(state)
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
        { keys: FIELD_KEYS, run: (state) => panel?.sync(state) },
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
      notes?.stopHighlight()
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

    const loaded = afterFirstFrame()
      .then(() => Promise.all([import('./panel'), import('./notes'), import('./advance')]))
      .then(([{ createMoonPanel }, { createMoonNotes }]) => {
        if (disposed) return
        const state = store.value
        panel = createMoonPanel(context.frame, bands, t, context.lang, actions, context.embed)
        panel.sync(state)
        panel.playing(runner.playing)
        if (drawn) panel.show(sim, state, measurement, drawn)
        notes = createMoonNotes(context.frame.notes, t, context.lang, context)
        notes.renderCode(simState)
        notes.updatePlot(sim.history, runner.playing)
      })

    return {
      presets: PRESETS.map((p) => t(p.label)),
      applyPreset,
      togglePlay: () => runner.togglePlay(),
      get playing() {
        return runner.playing
      },
      step: (direction) => runner.step(direction),
      shortcuts: [
        { key: 'r', label: t('keyReset') },
        { key: 'j', label: t('keyJump') },
        { key: 'Esc', label: t('keyCancel') },
        { key: '←', label: t('keyBack') },
      ],
      onKey(event) {
        if (event.key === 'r') runner.reset()
        else if (event.key === 'j') {
          if (panel) runner.jump(panel.jumpFrames())
        } else if (event.key !== 'Escape' || !runner.cancel()) return false
        return true
      },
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
      loaded,
      dispose: () => bag.dispose(),
    }
  },
}

export default definition
