/**
 * #/gimbal: fixed angles and gimbal lock (lecture, "Reprezentacja z ustalonymi osiami", "blokada przegubu").
 *
 * An aircraft in a physical gimbal (src/render/gimbal-rings.ts) for any of the 12 orders, fixed or Euler angles.
 * The state (angles in degrees, order, kind; ./state.ts) is set by the fields, the presets, the keyboard, the lock
 * demonstration and by dragging the aircraft (./drag.ts). The pure logic is in ./model.ts, the 3D view in
 * ./view.ts, the DOM in ./panel.ts (which the frame loads after the first frame: docs/scenes.md); this file
 * wires them.
 */
import { defineScene } from '../../app/scene'
import { translator } from '../../app/i18n'
import { createSceneState } from '../../ui/scene-state'
import { createSignal } from '../../ui/signal'
import {
  ANGLE_JUMP_DEGREES,
  demoAngles,
  derive,
  largestAngleChange,
  type DemoPhase,
  type Derived,
} from './model'
import { LIMITS, PRESETS, decode, defaults, encode, type GimbalState } from './state'
import type { GimbalPanel, GimbalScene, PanelHandlers } from './panel'
import { meta } from './meta'
import { createGimbalView } from './view'
import { attachAircraftDrag } from './drag'
import { createSlidePair, SLIDE_POSE } from './slide-pair'
import { strings, SYMBOLS } from './strings'
import { formatTuple } from '../../ui/format'
import './gimbal.css'

/** How long the tour's turn from one step's angles to the next takes. */
const TURN_SECONDS = 0.7

export default defineScene<GimbalState, GimbalScene, GimbalPanel>(
  meta,
  { defaults, decode, encode },
  (context, initial) => {
    const t = translator(strings, context.lang)
    const frame = context.frame
    let selectedAngle = 0
    let demo: { stop: () => void; phase: DemoPhase } | null = null
    let jumped = false

    // An application: the view takes pointer drags and keys itself.
    const { view: viewElement, band } = frame.addView({
      label: t('view'),
      className: 'gimbal-view',
      role: 'application',
    })
    const view = createGimbalView(context.renderer, viewElement, initial)
    context.bag.add(() => view.dispose())
    const rendered = createSignal<[GimbalState, Derived]>()
    const selected = createSignal<[number]>()
    const demoSignal = createSignal<[running: boolean, phase: DemoPhase | null]>()

    const render = (state: Readonly<GimbalState>): void => {
      const derived = derive(state)
      view.update(state, derived)
      viewElement.classList.toggle('locked', derived.lock.warning)
      rendered.emit(state, derived)
    }
    const store = createSceneState<GimbalState>(
      { angles: [...initial.angles], order: initial.order, kind: initial.kind },
      { effects: [{ keys: 'any', run: render }], report: context.stateChanged },
    )
    /** Every change but a drag's clears the "angles jumped" note. */
    const change = (patch: Partial<GimbalState>, options: { keepJump?: boolean } = {}): void => {
      const cleared = !options.keepJump && jumped
      if (cleared) jumped = false
      if (store.set(patch).size === 0 && cleared) render(store.value)
    }
    const withAngle = (index: number, value: number): [number, number, number] => {
      const next: [number, number, number] = [...store.value.angles]
      next[index] = value
      return next
    }

    const handlers: PanelHandlers = {
      setAngle(index, value) {
        selectedAngle = index
        stopDemo()
        change({ angles: withAngle(index, value) })
      },
      setOrder: (order) => change({ order }),
      setKind: (kind) => change({ kind }),
      select(index) {
        selectedAngle = index
        selected.emit(index)
      },
      toggleDemo: () => toggleDemo(),
    }

    // The slide's two aircraft side by side, on request (in the notes: the main view's layout stays as it is).
    const tuple = (values: readonly number[]): string =>
      formatTuple(values, context.lang, { digits: 0, unit: '°' })
    const pair = createSlidePair(context.renderer, {
      show: t('pairShow'),
      hide: t('pairHide'),
      title: t('pairTitle', { pose: tuple(SLIDE_POSE) }),
      initial: t('pairInitial', { pose: tuple([0, 0, 0]) }),
      pose: t('pairPose', { pose: tuple(SLIDE_POSE) }),
    })
    frame.notes.prepend(pair.element)
    context.bag.add(() => pair.dispose())

    // ----- presets, keyboard, demo -----
    const applyPreset = (index: number): void => {
      const preset = PRESETS[index]
      if (!preset) return
      stopDemo()
      change({ ...preset.state, angles: [...preset.state.angles] })
    }

    /** ↑ and ↓: the angle the keys change, the one before or after. */
    const select = (by: number): void => {
      selectedAngle = (selectedAngle + by) % 3
      selected.emit(selectedAngle)
    }

    const nudge = (amount: number): void => {
      stopDemo()
      const value = store.value.angles[selectedAngle] + amount
      const limited = Math.min(LIMITS.angle.max, Math.max(LIMITS.angle.min, Math.round(value * 1e9) / 1e9))
      change({ angles: withAngle(selectedAngle, limited) })
    }

    function stopDemo(finished: DemoPhase | null = null): void {
      if (!demo) return
      demo.stop()
      demo = null
      demoSignal.emit(false, finished)
    }
    context.bag.add(() => stopDemo())

    function toggleDemo(): void {
      if (demo) {
        stopDemo()
        return
      }
      const { angles: start, order, kind } = store.value
      let time = 0
      const running = { phase: 'toLock' as DemoPhase, stop: () => {} }
      demo = running
      demoSignal.emit(true, 'toLock')
      running.stop = context.renderer.animate((delta) => {
        time += delta
        const step = demoAngles([...start], order, kind, time)
        running.phase = step.phase
        demoSignal.emit(true, step.phase)
        change({ angles: step.angles, order, kind })
        if (step.phase === 'done') stopDemo('done')
      })
    }

    const drag = attachAircraftDrag({
      container: frame.views,
      element: viewElement,
      view,
      state: () => store.value,
      start: () => stopDemo(),
      move(angles) {
        if (largestAngleChange(store.value.angles, angles) > ANGLE_JUMP_DEGREES) jumped = true
        change({ angles }, { keepJump: true })
      },
    })
    context.bag.add(() => drag.dispose())

    store.refresh()

    // The tour's next step of this scene (src/tour): the angles turn to their new values, or jump.
    let stopTurn: (() => void) | null = null
    const turnTo = (next: GimbalState, animate: boolean): void => {
      stopDemo()
      stopTurn?.()
      stopTurn = null
      const current = store.value
      if (!animate || next.order !== current.order || next.kind !== current.kind) return change(next)
      const from = [...current.angles]
      let elapsed = 0
      stopTurn = context.renderer.animate((delta) => {
        elapsed += delta
        const f = Math.min(1, elapsed / TURN_SECONDS)
        const ease = f * f * (3 - 2 * f)
        const angles = from.map((a, i) => a + (next.angles[i] - a) * ease) as [number, number, number]
        change(f < 1 ? { ...next, angles } : next)
        if (f >= 1) {
          stopTurn?.()
          stopTurn = null
        }
      })
    }
    context.bag.add(() => stopTurn?.())

    return {
      store,
      t,
      band,
      handlers,
      nesting: () => view.rings.nesting,
      selectedAngle: () => selectedAngle,
      jumped: () => jumped,
      demoPhase: () => demo?.phase ?? null,
      rendered,
      selected,
      demo: demoSignal,
      presets: PRESETS.map((preset) => t(preset.label)),
      applyPreset,
      setState: (next: GimbalState, options: { animate: boolean }) => turnTo(next, options.animate),
      togglePlay: () => toggleDemo(),
      step: (direction) => nudge(direction),
      keys: [
        { keys: ['ArrowUp'], shown: '↑', label: t('keyAngleUp'), run: () => select(2) },
        { keys: ['ArrowDown'], shown: '↓', label: t('keyAngleDown'), run: () => select(1) },
        {
          keys: ['ArrowLeft', 'ArrowRight'],
          shown: '← →',
          label: t('keyNudge'),
          run: (event) => nudge((event.key === 'ArrowLeft' ? -1 : 1) * (event.shiftKey ? 10 : 1)),
        },
        { keys: ['g'], label: t('keyDemo'), run: toggleDemo },
        { keys: ['r'], label: t('keyReset'), run: () => applyPreset(0) },
        { keys: ['p'], label: t('keyPair'), run: () => pair.toggle() },
      ],
      inspect(panel) {
        const state = store.value
        const derived = derive(state)
        return {
          state: { ...state, angles: [...state.angles] },
          angles: [...state.angles],
          order: state.order,
          kind: state.kind,
          quaternion: derived.quaternion,
          matrix: derived.matrix,
          aircraftQuaternion: view.aircraftQuaternion(),
          lock: { ...derived.lock, warningVisible: panel?.lockWarningVisible ?? null },
          rings: view.rings.nesting.axes.map((axis) => 'xyz'[axis]),
          ringAngles: view.rings.nesting.angleIndex.map((index) => SYMBOLS[index]),
          selectedAngle,
          demo: demo ? demo.phase : null,
          jumped,
          formula: panel?.formula ?? null,
          probe: view.probe(),
          slidePair: pair.shown,
        }
      },
    }
  },
)
