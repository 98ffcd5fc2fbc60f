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
import { translator } from '../../ui/i18n'
import { createSceneState } from '../../ui/scene-state'
import { createSignal } from '../../ui/signal'
import { ANGLE_JUMP_DEGREES, derive, largestAngleChange, type DemoPhase, type Derived } from './model'
import { PRESETS, decode, defaults, encode, type GimbalState } from './state'
import type { GimbalPanel, GimbalScene, PanelHandlers } from './panel'
import { meta } from './meta'
import { createGimbalView } from './view'
import { attachAircraftDrag } from './drag'
import { mountSlidePair } from './slide-pair'
import { strings } from './strings'
import { createLockDemo, createTurn } from './animation'
import { snapshot } from './inspect'
import { gimbalKeys } from './keys'
import { describe } from './describe'
import { createAngleSelection } from './selection'
import './gimbal.css'

export default defineScene<GimbalState, GimbalScene, GimbalPanel>(
  meta,
  { defaults, decode, encode, describe },
  (context, initial) => {
    const t = translator(strings, context.lang)
    let jumped = false

    // An image described from the state (./describe.ts); it takes pointer drags, and the scene's keys.
    const { view: viewElement, band } = context.frame.addView({ label: t('view'), className: 'gimbal-view' })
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
    const demo = createLockDemo(context, () => store.value, change, demoSignal)
    const stopDemo = (): void => demo.stop()
    const toggleDemo = (): void => demo.toggle()
    const angle = createAngleSelection({ state: () => store.value, change, stopDemo, selected })

    const handlers: PanelHandlers = {
      setAngle: angle.setAngle,
      setOrder: (order) => change({ order }),
      setKind: (kind) => change({ kind }),
      select: angle.choose,
      toggleDemo: () => toggleDemo(),
    }

    // The slide's two aircraft side by side, on request (in the notes: the main view's layout stays as it is).
    const pair = mountSlidePair(context)

    // ----- presets, keyboard, demo -----
    const applyPreset = (index: number): void => {
      const preset = PRESETS[index]
      if (!preset) return
      stopDemo()
      change({ ...preset.state, angles: [...preset.state.angles] })
    }

    const drag = attachAircraftDrag({
      container: context.frame.views,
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

    const turnTo = createTurn(context, () => store.value, change)

    return {
      store,
      t,
      band,
      handlers,
      nesting: () => view.rings.nesting,
      selectedAngle: () => angle.index,
      jumped: () => jumped,
      demoPhase: () => demo.phase,
      rendered,
      selected,
      demo: demoSignal,
      presets: PRESETS.map((preset) => t(preset.label)),
      applyPreset,
      setState: (next: GimbalState, options: { animate: boolean }) => {
        stopDemo()
        turnTo(next, options.animate)
      },
      togglePlay: () => toggleDemo(),
      step: (direction) => angle.nudge(direction),
      keys: gimbalKeys(t, {
        select: angle.select,
        nudge: angle.nudge,
        toggleDemo,
        reset: () => applyPreset(0),
        togglePair: () => pair.toggle(),
      }),
      inspect: (panel) =>
        snapshot({
          state: store.value,
          view,
          panel,
          selectedAngle: angle.index,
          demo: demo.phase,
          jumped,
          slidePair: pair.shown,
        }),
    }
  },
)
