/**
 * #/gimbal: fixed angles and gimbal lock (lecture, "Reprezentacja z ustalonymi osiami", "blokada przegubu").
 *
 * An aircraft in a physical gimbal (src/render/gimbal-rings.ts) for any of the 12 orders, fixed or Euler angles.
 * The state (angles in degrees, order, kind) is set by the fields, the presets, the keyboard, the lock
 * demonstration and by dragging the aircraft (an arcball; the angles then come back from its quaternion via
 * angles.fromQuat). The pure logic is in ./model.ts.
 */
import { Quaternion, Raycaster, Sphere, Vector2, Vector3 } from 'three'
import type { SceneDefinition } from '../../app/scene'
import { formatNumber, translator } from '../../app/i18n'
import { createAircraft } from '../../render/aircraft'
import { createGimbalRings } from '../../render/gimbal-rings'
import { fromThreeQuaternion, toThreeQuaternion } from '../../render/convert'
import { DisposeBag } from '../../render/dispose'
import { createAxes, createStage } from '../../render/stage'
import { button, el, numberField, readout, selectField, type FieldHandle } from '../../ui/controls'
import { renderFormula } from '../../ui/formula'
import { angles as anglesCore, type AngleKind, type Order } from '../../math'
import {
  ANGLE_JUMP_DEGREES,
  ANGLE_LIMIT_DEGREES,
  KINDS,
  ORDERS,
  PRESETS,
  SLIDER_LIMIT_DEGREES,
  anglesFromQuat,
  arcballPoint,
  decodeState,
  defaults,
  demoAngles,
  displayNumber,
  derive,
  encodeState,
  formulaTex,
  largestAngleChange,
  lockCompensation,
  otherName,
  rotationBetween,
  type DemoPhase,
  type GimbalState,
} from './model'
import { strings } from './strings'
import './gimbal.css'
import { throttle } from '../../app/throttle'

const SYMBOLS = ['α', 'β', 'γ'] as const
/** The aircraft's grab sphere: a press inside it turns the aircraft, outside it turns the camera. */
const GRAB_RADIUS = 1.5
/** The arcball's radius as a share of the view's shorter side. */
const ARCBALL_SHARE = 0.42

/** How long the tour's turn from one step's angles to the next takes. */
const TURN_SECONDS = 0.7

const definition: SceneDefinition<GimbalState> = {
  id: 'gimbal',
  defaults,
  decode: decodeState,
  encode: encodeState,
  mount(context, initial) {
    const t = translator(strings, context.lang)
    const lang = context.lang
    const bag = new DisposeBag()
    let state: GimbalState = { angles: [...initial.angles], order: initial.order, kind: initial.kind }
    let selectedAngle = 0
    let demo: { stop: () => void; phase: DemoPhase } | null = null
    let jumped = false

    // ----- layout -----
    const viewElement = el('div', {
      className: 'view gimbal-view',
      // An application: it takes pointer drags and keys itself.
      attrs: { tabindex: '0', role: 'application', 'aria-label': t('view') },
    })
    const angleOverlay = el('div', {
      className: 'view-overlay gimbal-angles',
      attrs: { 'aria-hidden': 'true' },
    })
    const lockBanner = el('div', { className: 'view-overlay gimbal-lock-banner', attrs: { role: 'status' } })
    const demoCaption = el('div', {
      className: 'view-overlay gimbal-demo-caption',
      attrs: { 'aria-live': 'polite' },
    })
    // The big angle readout: three lines made once, their text updated on every change.
    const angleLines = [0, 1, 2].map(() => {
      const value = el('span')
      const axis = el('span', { className: 'gimbal-angle-axis' })
      const line = el('div', { className: 'gimbal-angle-line' }, [value, axis])
      angleOverlay.append(line)
      return { line, value, axis }
    })
    viewElement.append(angleOverlay, lockBanner, demoCaption)
    const panel = el('div', { className: 'panel gimbal-panel' })
    const layout = el('div', { className: 'scene-layout' }, [
      el('div', { className: 'gimbal-main' }, [viewElement]),
      panel,
    ])
    context.root.append(layout)
    bag.add(() => layout.remove())

    // ----- 3D -----
    const stage = createStage(context.renderer, viewElement, {
      up: [0, 0, 1],
      cameraPosition: [6.4, 4.6, 3.6],
      fov: 42,
    })
    bag.add(() => stage.dispose())
    const rings = createGimbalRings(state.order, state.kind)
    stage.scene.add(rings.object)
    const aircraft = createAircraft()
    rings.mount.add(aircraft.object)
    rings.mount.add(createAxes(1.75, ['x′', 'y′', 'z′']))
    const globalAxes = createAxes(3.1)
    globalAxes.traverse((node) => {
      const material = (node as { material?: { transparent: boolean; opacity: number } }).material
      if (material) {
        material.transparent = true
        material.opacity = 0.45
      }
    })
    stage.scene.add(globalAxes)

    // ----- controls -----
    const presetButtons = PRESETS.map((preset, index) =>
      button(`${index + 1}. ${t(preset.label)}`, () => applyPreset(index), { class: 'gimbal-preset' }),
    )
    const orderLabel = (order: Order): string =>
      `${order.split('').join('-')} (${anglesCore.isProper(order) ? t('orderProper') : t('orderTaitBryan')})`
    const orderSelect = selectField<Order>({
      label: t('order'),
      value: state.order,
      options: ORDERS.map((order) => ({ value: order, label: orderLabel(order) })),
      onChange: (order) => setState({ ...state, order }),
    })
    const kindSelect = selectField<AngleKind>({
      label: t('kind'),
      value: state.kind,
      options: KINDS.map((kind) => ({
        value: kind,
        label: kind === 'fixed' ? t('kindFixed') : t('kindEuler'),
      })),
      onChange: (kind) => setState({ ...state, kind }),
    })
    const angleFields: FieldHandle<number>[] = [0, 1, 2].map((n) =>
      numberField({
        label: t('angle', { symbol: SYMBOLS[n], axis: state.order[n] }),
        value: state.angles[n],
        lang,
        min: -ANGLE_LIMIT_DEGREES,
        max: ANGLE_LIMIT_DEGREES,
        digits: 2,
        unit: '°',
        slider: { step: 0.5, min: -SLIDER_LIMIT_DEGREES, max: SLIDER_LIMIT_DEGREES },
        className: 'gimbal-angle',
        onChange: (value) => {
          selectedAngle = n
          const next: [number, number, number] = [...state.angles]
          next[n] = value
          stopDemo()
          setState({ ...state, angles: next })
        },
      }),
    )
    angleFields.forEach((field, n) =>
      bag.listen(field.element, 'focusin', () => {
        selectedAngle = n
        showSelection()
      }),
    )
    const formulaElement = el('div', { className: 'gimbal-formula', attrs: { tabindex: '0' } })
    const matrixCells = Array.from({ length: 9 }, () => el('span', { text: '' }))
    const matrixElement = el(
      'div',
      { className: 'matrix gimbal-matrix', attrs: { role: 'group', 'aria-label': t('matrix') } },
      matrixCells,
    )
    const quaternionReadout = readout(t('quaternion'), 'gimbal-quaternion')
    const lockMeter = el('meter', {
      className: 'gimbal-lock-meter',
      attrs: {
        min: '0',
        max: '1',
        low: String(1 - 20 / 90),
        high: String(1 - 5 / 90),
        optimum: '0',
        'aria-label': t('lockMeter'),
      },
    })
    const lockDistance = el('p', { className: 'gimbal-lock-distance' })
    const lockWarning = el('p', { className: 'gimbal-lock-warning', attrs: { role: 'alert' } })
    const demoButton = button(t('demo'), () => toggleDemo(), {
      class: 'gimbal-demo',
      'aria-pressed': 'false',
    })
    const ringsText = el('p', { className: 'gimbal-rings-text' })
    const interpNote = el('p', { className: 'note gimbal-interp-note' }, [
      el('strong', { text: t('noteLabel') }),
      t('interpNote'),
    ])
    const otherNameReadout = el('p', { className: 'gimbal-other-name' })
    const jumpNote = el('p', { className: 'note gimbal-jump-note', text: t('jumpNote') })

    panel.append(
      el('h2', { text: t('presets') }),
      el('div', { className: 'row gimbal-presets' }, presetButtons),
      orderSelect.element,
      kindSelect.element,
      ...angleFields.map((field) => field.element),
      el('h3', { text: t('lockTitle') }),
      lockMeter,
      lockDistance,
      lockWarning,
      demoButton,
      jumpNote,
      interpNote,
      el('h3', { text: t('formula') }),
      formulaElement,
      el('div', { className: 'gimbal-readouts' }, [
        el('div', {}, [el('div', { className: 'readout-label', text: t('matrix') }), matrixElement]),
        quaternionReadout.element,
        el('p', { className: 'gimbal-small', text: t('quaternionNote') }),
      ]),
      el('h3', { text: t('ringsTitle') }),
      ringsText,
      el('p', { className: 'gimbal-small', text: t('dragHint') }),
      otherNameReadout,
      el('details', { className: 'gimbal-names' }, [
        el('summary', { text: t('namesTitle') }),
        el('p', { text: t('namesText') }),
      ]),
    )

    // ----- state → view -----
    let shownNesting = `${state.order}:${state.kind}`
    let shownFormula = ''
    // Report at once, then at most every REPORT_INTERVAL_MS while changes keep coming (the last one always lands).
    const report = throttle(() => context.stateChanged(state))
    bag.add(report.cancel)

    const degrees = (value: number, digits = 1): string => formatNumber(value, lang, digits)

    const showSelection = (): void => {
      angleFields.forEach((field, n) => field.element.classList.toggle('selected', n === selectedAngle))
    }

    const render = (): void => {
      const derived = derive(state)
      const nestingKey = `${state.order}:${state.kind}`
      if (nestingKey !== shownNesting) {
        rings.setNesting(state.order, state.kind)
        shownNesting = nestingKey
      }
      rings.setAngles(derived.radians)
      rings.setLockHighlight(derived.lock.glow)

      angleFields.forEach((field, n) => {
        if (field.get() !== state.angles[n] || document.activeElement !== field.input)
          field.set(state.angles[n])
        const label = field.element.querySelector('label')
        if (label) label.textContent = t('angle', { symbol: SYMBOLS[n], axis: state.order[n] })
        field.element.dataset.axis = state.order[n]
      })
      orderSelect.set(state.order)
      kindSelect.set(state.kind)
      angleLines.forEach(({ line, value, axis }, n) => {
        line.className = `gimbal-angle-line axis-${state.order[n]}`
        value.textContent = `${SYMBOLS[n]} = ${degrees(state.angles[n])}°`
        axis.textContent = ` (${state.order[n]})`
      })

      derived.matrix.forEach((value, i) => (matrixCells[i].textContent = displayNumber(value, lang, 3)))
      quaternionReadout.set(
        `[${derived.quaternion.map((v) => displayNumber(v, lang, 4)).join(lang === 'pl' ? '; ' : ', ')}]`,
      )
      const tex = formulaTex(state, lang)
      if (tex !== shownFormula) {
        shownFormula = tex
        void renderFormula(formulaElement, tex, true).catch(() => {})
      }

      const lock = derived.lock
      lockMeter.setAttribute('value', String(Math.max(0, 1 - lock.distanceDegrees / 90)))
      lockDistance.textContent = t('lockDistance', {
        distance: degrees(lock.distanceDegrees, 2),
        middle: degrees(state.angles[1], 2),
        nearest: degrees(lock.nearestDegrees, 0),
      })
      const first = `${SYMBOLS[0]}`
      const third = `${SYMBOLS[2]}`
      lockWarning.hidden = !lock.warning
      lockBanner.hidden = !lock.warning
      if (lock.warning) {
        // Parallel axes (compensation −1): only the sum is determined; antiparallel: only the difference.
        const compensation = lockCompensation(state.angles, state.order, state.kind)
        const combination = compensation === -1 ? `${first} + ${third}` : `${third} − ${first}`
        const text =
          t('lockWarning', { first, third }) + (lock.locked ? ` ${t('lockExact', { combination })}` : '')
        lockWarning.textContent = text
        lockBanner.textContent = `${t('lockTitle')}: ${degrees(lock.distanceDegrees, 1)}°`
      }
      viewElement.classList.toggle('locked', lock.warning)

      const nesting = rings.nesting
      const axisName = (ring: number): string => 'xyz'[nesting.axes[ring]]
      const angleName = (ring: number): string => SYMBOLS[nesting.angleIndex[ring]]
      ringsText.textContent = `${t('ringsText', {
        outer: axisName(0),
        outerAngle: angleName(0),
        middle: axisName(1),
        middleAngle: angleName(1),
        inner: axisName(2),
        innerAngle: angleName(2),
      })} ${state.kind === 'fixed' ? t('ringsWhyFixed', { outer: axisName(0) }) : t('ringsWhyEuler')}`

      const interpolationPose =
        state.order === 'xyz' &&
        state.kind === 'fixed' &&
        (sameAngles(state.angles, PRESETS[3].state.angles) ||
          sameAngles(state.angles, PRESETS[4].state.angles))
      const other = otherName(state.angles, state.order)
      otherNameReadout.textContent = t('otherName', {
        name: `(${other.map((v) => degrees(v, 1)).join(lang === 'pl' ? '; ' : ', ')})`,
      })
      interpNote.hidden = !interpolationPose
      jumpNote.hidden = !jumped
      showSelection()
      stage.requestRender()
    }

    const setState = (next: GimbalState, options: { keepJump?: boolean } = {}): void => {
      state = { angles: [...next.angles], order: next.order, kind: next.kind }
      if (!options.keepJump) jumped = false
      render()
      report()
    }

    // ----- presets, keyboard, demo -----
    const applyPreset = (index: number): void => {
      const preset = PRESETS[index]
      if (!preset) return
      stopDemo()
      setState(preset.state)
    }

    const nudge = (amount: number): void => {
      stopDemo()
      const next: [number, number, number] = [...state.angles]
      const limit = ANGLE_LIMIT_DEGREES
      next[selectedAngle] = Math.min(
        limit,
        Math.max(-limit, Math.round((next[selectedAngle] + amount) * 1e9) / 1e9),
      )
      setState({ ...state, angles: next })
    }

    const captionFor = (phase: DemoPhase): string => {
      const first = SYMBOLS[0]
      const third = SYMBOLS[2]
      switch (phase) {
        case 'toLock':
          return t('demoToLock')
        case 'first':
          return t('demoFirst', { first })
        case 'third':
          return t('demoThird', { third })
        case 'both':
          return t('demoBoth')
        case 'done':
          return t('demoDone')
      }
    }

    function stopDemo(): void {
      if (!demo) return
      demo.stop()
      demo = null
      demoButton.textContent = t('demo')
      demoButton.setAttribute('aria-pressed', 'false')
      demoCaption.hidden = true
    }

    function toggleDemo(): void {
      if (demo) {
        stopDemo()
        return
      }
      const start: [number, number, number] = [...state.angles]
      const { order, kind } = state
      let time = 0
      demoButton.textContent = t('demoStop')
      demoButton.setAttribute('aria-pressed', 'true')
      demoCaption.hidden = false
      const running = { phase: 'toLock' as DemoPhase, stop: () => {} }
      demo = running
      running.stop = context.renderer.animate((delta) => {
        time += delta
        const frame = demoAngles(start, order, kind, time)
        running.phase = frame.phase
        demoCaption.textContent = captionFor(frame.phase)
        setState({ angles: frame.angles, order, kind })
        if (frame.phase === 'done') {
          stopDemo()
          demoCaption.hidden = false
          demoCaption.textContent = t('demoDone')
        }
      })
    }
    bag.add(() => stopDemo())
    demoCaption.hidden = true

    // ----- dragging the aircraft (arcball) -----
    const raycaster = new Raycaster()
    const pointer = new Vector2()
    const grabSphere = new Sphere(new Vector3(), GRAB_RADIUS)
    const hit = new Vector3()
    const startQuaternion = new Quaternion()
    const cameraQuaternion = new Quaternion()
    const dragRotation = new Quaternion()
    const current = new Quaternion()
    const origin = new Vector3()
    let drag: {
      pointerId: number
      from: [number, number, number]
      centreX: number
      centreY: number
      radius: number
    } | null = null

    const ballPoint = (event: PointerEvent): [number, number, number] => {
      const d = drag!
      return arcballPoint((event.clientX - d.centreX) / d.radius, -(event.clientY - d.centreY) / d.radius)
    }

    const onPointerDown = (event: PointerEvent): void => {
      if (!viewElement.contains(event.target as Node) || event.button > 0 || drag) return
      const rect = viewElement.getBoundingClientRect()
      pointer.set(
        ((event.clientX - rect.left) / rect.width) * 2 - 1,
        -((event.clientY - rect.top) / rect.height) * 2 + 1,
      )
      raycaster.setFromCamera(pointer, stage.camera)
      if (!raycaster.ray.intersectSphere(grabSphere, hit)) return // the camera's orbit controls take it
      event.stopPropagation()
      event.preventDefault()
      stopDemo()
      origin.set(0, 0, 0).project(stage.camera)
      drag = {
        pointerId: event.pointerId,
        from: [0, 0, 1],
        centreX: rect.left + ((origin.x + 1) / 2) * rect.width,
        centreY: rect.top + ((1 - origin.y) / 2) * rect.height,
        radius: Math.max(40, ARCBALL_SHARE * Math.min(rect.width, rect.height)),
      }
      drag.from = ballPoint(event)
      toThreeQuaternion(anglesCore.toQuat(derive(state).radians, state.order, state.kind), startQuaternion)
      viewElement.setPointerCapture?.(event.pointerId)
      viewElement.classList.add('dragging')
    }

    const onPointerMove = (event: PointerEvent): void => {
      if (!drag || event.pointerId !== drag.pointerId) return
      event.stopPropagation()
      const rotationInCamera = rotationBetween(drag.from, ballPoint(event))
      // A rotation about an axis given in camera coordinates, C·q·C⁻¹ in world coordinates, applied after the start.
      cameraQuaternion.copy(stage.camera.quaternion)
      toThreeQuaternion(rotationInCamera, dragRotation)
      dragRotation.premultiply(cameraQuaternion).multiply(cameraQuaternion.invert())
      current.copy(startQuaternion).premultiply(dragRotation)
      const next = anglesFromQuat(fromThreeQuaternion(current), state.order, state.kind)
      if (largestAngleChange(state.angles, next) > ANGLE_JUMP_DEGREES) jumped = true
      setState({ ...state, angles: next }, { keepJump: true })
    }

    const endDrag = (event: PointerEvent): void => {
      if (!drag || event.pointerId !== drag.pointerId) return
      if (viewElement.hasPointerCapture?.(event.pointerId)) viewElement.releasePointerCapture(event.pointerId)
      drag = null
      viewElement.classList.remove('dragging')
    }

    // Capture phase on the layout: runs before the orbit controls' own listener on the view.
    bag.listen(layout, 'pointerdown', onPointerDown as (event: Event) => void, { capture: true })
    bag.listen(viewElement, 'pointermove', onPointerMove as (event: Event) => void)
    bag.listen(viewElement, 'pointerup', endDrag as (event: Event) => void)
    bag.listen(viewElement, 'pointercancel', endDrag as (event: Event) => void)

    render()
    context.stateChanged(state)

    // The tour's next step of this scene (src/tour): the angles turn to their new values, or jump.
    let stopTurn: (() => void) | null = null
    bag.add(() => stopTurn?.())
    const turnTo = (next: GimbalState, animate: boolean): void => {
      stopDemo()
      stopTurn?.()
      stopTurn = null
      if (!animate || next.order !== state.order || next.kind !== state.kind) return setState(next)
      const from = [...state.angles]
      let elapsed = 0
      stopTurn = context.renderer.animate((delta) => {
        elapsed += delta
        const f = Math.min(1, elapsed / TURN_SECONDS)
        const ease = f * f * (3 - 2 * f)
        const angles = from.map((a, i) => a + (next.angles[i] - a) * ease) as [number, number, number]
        setState(f < 1 ? { ...next, angles } : next)
        if (f >= 1) {
          stopTurn?.()
          stopTurn = null
        }
      })
    }

    return {
      presets: PRESETS.map((preset) => t(preset.label)),
      applyPreset,
      setState: (next: GimbalState, options: { animate: boolean }) => turnTo(next, options.animate),
      togglePlay: () => toggleDemo(),
      step: (direction) => nudge(direction),
      shortcuts: [
        { key: '↑', label: t('keyAngleUp') },
        { key: '↓', label: t('keyAngleDown') },
        { key: '← →', label: t('keyNudge') },
        { key: 'g', label: t('keyDemo') },
        { key: 'r', label: t('keyReset') },
      ],
      onKey(event) {
        switch (event.key) {
          case 'ArrowUp':
            selectedAngle = (selectedAngle + 2) % 3
            showSelection()
            return true
          case 'ArrowDown':
            selectedAngle = (selectedAngle + 1) % 3
            showSelection()
            return true
          case 'ArrowLeft':
          case 'ArrowRight':
            nudge((event.key === 'ArrowLeft' ? -1 : 1) * (event.shiftKey ? 10 : 1))
            return true
          case 'g':
            toggleDemo()
            return true
          case 'r':
            applyPreset(0)
            return true
          default:
            return false
        }
      },
      inspect() {
        const derived = derive(state)
        const world = new Quaternion()
        aircraft.object.getWorldQuaternion(world)
        return {
          state: { ...state, angles: [...state.angles] },
          angles: [...state.angles],
          order: state.order,
          kind: state.kind,
          quaternion: derived.quaternion,
          matrix: derived.matrix,
          aircraftQuaternion: fromThreeQuaternion(world),
          lock: { ...derived.lock, warningVisible: !lockWarning.hidden },
          rings: rings.nesting.axes.map((axis) => 'xyz'[axis]),
          ringAngles: rings.nesting.angleIndex.map((index) => SYMBOLS[index]),
          selectedAngle,
          demo: demo ? demo.phase : null,
          jumped,
          formula: shownFormula,
        }
      },
      dispose() {
        drag = null
        bag.dispose()
        rings.dispose()
        aircraft.dispose()
      },
    }
  },
}

function sameAngles(a: readonly number[], b: readonly number[]): boolean {
  return Math.abs(a[0] - b[0]) < 1e-9 && Math.abs(a[1] - b[1]) < 1e-9 && Math.abs(a[2] - b[2]) < 1e-9
}

export default definition
