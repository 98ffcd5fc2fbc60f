/**
 * #/euler: Euler angles (lecture, "Kąty Eulera"), step by step and side by side.
 *
 * Left: the three rotations about the aircraft's LOCAL axes (Euler order 1-2-3), the local axes drawn with the
 * lecture's primes (x′, y″ …). Right: the same angles as fixed angles in the reverse order 3-2-1, about the
 * GLOBAL axes. Both views share the page's renderer; both end in the same orientation, and the lecture's
 * derivation is shown with the current step highlighted. The pure logic is in ./model.ts.
 */
import {
  Group,
  Mesh,
  MeshBasicMaterial,
  CylinderGeometry,
  TorusGeometry,
  ConeGeometry,
  Vector3,
  type Object3D,
} from 'three'
import type { SceneDefinition } from '../../app/scene'
import { formatNumber, translator } from '../../app/i18n'
import { createAircraft, type Aircraft } from '../../render/aircraft'
import { fromThreeQuaternion, toThreeQuaternion } from '../../render/convert'
import { DisposeBag } from '../../render/dispose'
import { AXIS_COLORS, createAxes, createStage, type Stage } from '../../render/stage'
import { button, el, numberField, readout, selectField, type FieldHandle } from '../../ui/controls'
import { renderFormula } from '../../ui/formula'
import { angles as anglesCore, quat, type Order, type Quat } from '../../math'
import {
  ANGLE_LIMIT_DEGREES,
  ORDERS,
  SLIDER_LIMIT_DEGREES,
  STEP_COUNT,
  STEP_SECONDS,
  decodeState,
  defaults,
  derivationTex,
  encodeState,
  primedAxisNames,
  reversedOrder,
  rotationName,
  sideQuaternions,
  stepAxes,
  type EulerState,
} from './model'
import { strings } from './strings'
import './euler.css'
import { throttle } from '../../app/throttle'

const SYMBOLS = ['α', 'β', 'γ'] as const
const AXIS_INDEX: Record<string, number> = { x: 0, y: 1, z: 2 }
const UNIT = [new Vector3(1, 0, 0), new Vector3(0, 1, 0), new Vector3(0, 0, 1)] as const
const Y_UP = new Vector3(0, 1, 0)

interface SideView {
  readonly stage: Stage
  readonly aircraft: Aircraft
  /** Shows the body axes labelled for `applied` steps (local side: x, x′, x″, x‴). */
  showAxes(applied: number): void
  /** The body's orientation, [s, x, y, z]. */
  orient(q: Quat): void
  /** The rotation guide (a ring about the axis of the step being turned), or hidden. */
  guide(direction: Vector3 | null, axis: string, strong: boolean, sign: number): void
  dispose(): void
}

function fadeMaterials(root: Object3D, opacity: number): void {
  root.traverse((node) => {
    const material = (node as { material?: { transparent: boolean; opacity: number } }).material
    if (material) {
      material.transparent = true
      material.opacity = opacity
    }
  })
}

function createSideView(
  context: Parameters<SceneDefinition<EulerState>['mount']>[0],
  element: HTMLElement,
  local: boolean,
): SideView {
  const stage = createStage(context.renderer, element, {
    up: [0, 0, 1],
    cameraPosition: [5.2, 3.6, 2.9],
    fov: 40,
  })
  const globalAxes = createAxes(2.5)
  fadeMaterials(globalAxes, local ? 0.35 : 0.85)
  stage.scene.add(globalAxes)
  const aircraft = createAircraft()
  stage.scene.add(aircraft.object)
  // Body axes: four labelled variants on the local side (primes after each step), one unlabelled on the global side.
  const axesVariants = local
    ? [0, 1, 2, 3].map((applied) => createAxes(1.9, primedAxisNames(applied)))
    : [createAxes(1.6, ['', '', ''])]
  if (!local) fadeMaterials(axesVariants[0], 0.5)
  for (const axes of axesVariants) aircraft.object.add(axes)

  const guide = new Group()
  const guideMaterial = new MeshBasicMaterial({ color: 0xffffff, transparent: true, opacity: 0.9 })
  const ring = new Mesh(new TorusGeometry(1.45, 0.035, 8, 72), guideMaterial)
  ring.rotation.x = Math.PI / 2 // the torus's normal (+z) onto the group's +y, the rotation axis
  const arrow = new Mesh(new ConeGeometry(0.11, 0.3, 14), guideMaterial)
  arrow.position.set(1.45, 0, 0)
  // At +x, a positive (right-handed) turn about +y heads for −z: the cone (built along +y) is turned onto −z.
  arrow.rotation.x = -Math.PI / 2
  const shaft = new Mesh(new CylinderGeometry(0.035, 0.035, 5.2, 8), guideMaterial)
  guide.add(ring, arrow, shaft)
  guide.visible = false
  stage.scene.add(guide)

  return {
    stage,
    aircraft,
    showAxes(applied) {
      axesVariants.forEach((axes, index) => (axes.visible = local ? index === applied : true))
    },
    orient(q) {
      toThreeQuaternion(q, aircraft.object.quaternion)
      aircraft.object.updateMatrixWorld(true)
    },
    guide(direction, axis, strong, sign) {
      guide.visible = direction !== null
      if (!direction) return
      arrow.scale.y = sign < 0 ? -1 : 1
      guide.quaternion.setFromUnitVectors(Y_UP, direction)
      guideMaterial.color.setHex(AXIS_COLORS[axis as 'x' | 'y' | 'z'])
      guideMaterial.opacity = strong ? 0.95 : 0.35
    },
    dispose() {
      // The stage disposes the whole scene, the aircraft with the labelled axes it carries. (Aircraft.dispose()
      // alone would free only its own meshes and detach it, leaving the label textures of its axes behind.)
      stage.dispose()
    },
  }
}

const definition: SceneDefinition<EulerState> = {
  id: 'euler',
  defaults,
  decode: decodeState,
  encode: encodeState,
  mount(context, initial) {
    const t = translator(strings, context.lang)
    const lang = context.lang
    const bag = new DisposeBag()
    let state: EulerState = { angles: [...initial.angles], order: initial.order, step: initial.step }
    /** The animation's progress, 0…3 (continuous while a step animates). */
    let progress = state.step
    let animation: { stop: () => void; target: number; playing: boolean } | null = null

    // ----- layout -----
    const localElement = el('div', {
      className: 'view euler-view',
      attrs: { tabindex: '0', role: 'img', 'aria-label': t('localView') },
    })
    const globalElement = el('div', {
      className: 'view euler-view',
      attrs: { tabindex: '0', role: 'img', 'aria-label': t('globalView') },
    })
    const localCaption = el('div', { className: 'view-overlay view-caption euler-caption' })
    const globalCaption = el('div', { className: 'view-overlay view-caption euler-caption' })
    const localStep = el('div', { className: 'view-overlay euler-step-caption' })
    const globalStep = el('div', { className: 'view-overlay euler-step-caption' })
    localElement.append(localCaption, localStep)
    globalElement.append(globalCaption, globalStep)
    const previousButton = button(t('previous'), () => step(-1), { class: 'euler-previous' })
    const playButton = button(t('play'), () => togglePlay(), { class: 'euler-play', 'aria-pressed': 'false' })
    const nextButton = button(t('next'), () => step(1), { class: 'euler-next' })
    const resetButton = button(t('reset'), () => goTo(0, false), { class: 'euler-reset' })
    const derivationTable = el('table', { className: 'euler-derivation' })
    const conclusion = el('p', { className: 'euler-conclusion' })
    const main = el('div', { className: 'euler-main' }, [
      el('div', { className: 'views euler-views' }, [localElement, globalElement]),
      el('div', { className: 'row euler-steps' }, [resetButton, previousButton, playButton, nextButton]),
      el('h2', { text: t('derivation') }),
      el(
        'div',
        {
          className: 'euler-derivation-scroll',
          attrs: { tabindex: '0', role: 'group', 'aria-label': t('derivation') },
        },
        [derivationTable],
      ),
      conclusion,
    ])
    const panel = el('div', { className: 'panel euler-panel' })
    const layout = el('div', { className: 'scene-layout' }, [main, panel])
    context.root.append(layout)
    bag.add(() => layout.remove())

    // ----- 3D -----
    const localSide = createSideView(context, localElement, true)
    const globalSide = createSideView(context, globalElement, false)
    bag.add(() => localSide.dispose())
    bag.add(() => globalSide.dispose())

    // ----- controls -----
    const orderSelect = selectField<Order>({
      label: t('order'),
      value: state.order,
      options: ORDERS.map((order) => ({
        value: order,
        label: `${order.split('').join('-')} = ${reversedOrder(order).split('').join('-')}`,
      })),
      onChange: (order) => {
        stopAnimation()
        // A new order starts from the last whole step, so the view and the URL agree.
        progress = Math.floor(progress + 1e-9)
        state = { ...state, order, step: progress }
        render()
        report()
      },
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
        slider: { step: 1, min: -SLIDER_LIMIT_DEGREES, max: SLIDER_LIMIT_DEGREES },
        className: 'euler-angle',
        onChange: (value) => {
          const next: [number, number, number] = [...state.angles]
          next[n] = value
          state = { ...state, angles: next }
          render()
          report()
        },
      }),
    )
    const localQuaternion = readout(t('quaternionLocal'), 'euler-quaternion-local')
    const globalQuaternion = readout(t('quaternionGlobal'), 'euler-quaternion-global')
    const difference = readout(t('difference'), 'euler-difference')
    const equality = el('p', { className: 'euler-equality' })
    const matrixCells = Array.from({ length: 9 }, () => el('span'))
    const matrixElement = el(
      'div',
      { className: 'matrix', attrs: { role: 'group', 'aria-label': t('matrix') } },
      matrixCells,
    )
    const lockNote = el('p', { className: 'note euler-lock-note' })
    panel.append(
      orderSelect.element,
      ...angleFields.map((field) => field.element),
      el('div', { className: 'readouts' }, [
        localQuaternion.element,
        globalQuaternion.element,
        difference.element,
      ]),
      equality,
      el('div', { className: 'readout-label', text: t('matrix') }),
      matrixElement,
      lockNote,
      el('h3', { text: t('namesTitle') }),
      el('ul', { className: 'euler-names' }, [
        el('li', { className: 'axis-x', text: t('rollFull') }),
        el('li', { className: 'axis-y', text: t('pitchFull') }),
        el('li', { className: 'axis-z', text: t('yawFull') }),
      ]),
      el('p', { className: 'euler-small', text: t('localAxesNote') }),
    )

    // ----- state → view -----
    // Report at once, then at most every REPORT_INTERVAL_MS while changes keep coming (the last one always lands).
    const report = throttle(() => context.stateChanged(state))
    bag.add(report.cancel)
    const shown = { order: '' as string, rows: [] as HTMLTableRowElement[] }
    const format = (value: number, digits: number): string =>
      formatNumber(Math.abs(value) < 0.5 * 10 ** -digits ? 0 : value, lang, digits)
    const formatQuat = (q: Quat): string => {
      const sign = q[0] < 0 ? -1 : 1
      return `[${q.map((v) => format(sign * v, 3)).join(lang === 'pl' ? '; ' : ', ')}]`
    }
    const dash = (order: string): string => order.split('').join('-')
    const axisDirection = (q: Quat | null, axis: string): Vector3 => {
      const direction = UNIT[AXIS_INDEX[axis]].clone()
      if (q) direction.applyQuaternion(toThreeQuaternion(q))
      return direction
    }

    const buildDerivation = (): void => {
      const tex = derivationTex(state.order)
      const head = el('tr', {}, [
        el('th', { text: t('stepColumn') }),
        el('th', { text: t('derivationLocal', { order: dash(state.order) }) }),
        el('th', { text: t('derivationGlobal', { order: dash(reversedOrder(state.order)) }) }),
      ])
      shown.rows = [0, 1, 2].map((n) => {
        // The formulas go in spans: the table's wrapper scrolls (and takes the keyboard) when it is too wide.
        const localFormula = el('span')
        const globalFormula = el('span')
        void renderFormula(localFormula, tex.local[n]).catch(() => {})
        void renderFormula(globalFormula, tex.global[n]).catch(() => {})
        return el('tr', {}, [
          el('th', { text: String(n + 1) }),
          el('td', { className: 'euler-formula' }, [localFormula]),
          el('td', { className: 'euler-formula' }, [globalFormula]),
        ])
      })
      derivationTable.replaceChildren(el('thead', {}, [head]), el('tbody', {}, shown.rows))
      conclusion.textContent = t('conclusion', {
        euler: dash(state.order),
        fixed: dash(reversedOrder(state.order)),
      })
      shown.order = state.order
    }

    const render = (): void => {
      if (shown.order !== state.order) buildDerivation()
      const sides = sideQuaternions(state.angles, state.order, progress)
      localSide.orient(sides.local)
      globalSide.orient(sides.global)
      const applied = Math.floor(progress + 1e-9)
      localSide.showAxes(applied)
      globalSide.showAxes(applied)
      // The step being turned; at rest, the last one done (the one the captions describe), or the first.
      const moving = progress > applied + 1e-9
      const turning = moving ? applied + 1 : Math.max(applied, 1)
      const axes = stepAxes(state.order, turning)
      const before = sideQuaternions(state.angles, state.order, turning - 1)
      const localSign = Math.sign(state.angles[axes.local.angle])
      const globalSign = Math.sign(state.angles[axes.global.angle])
      localSide.guide(axisDirection(before.local, axes.local.axis), axes.local.axis, moving, localSign)
      globalSide.guide(axisDirection(null, axes.global.axis), axes.global.axis, moving, globalSign)

      localCaption.textContent = t('localCaption', { order: dash(state.order) })
      globalCaption.textContent = t('globalCaption', { order: dash(reversedOrder(state.order)) })
      const current = moving ? turning : applied
      if (current === 0) {
        localStep.textContent = t('start')
        globalStep.textContent = t('start')
      } else {
        const done = stepAxes(state.order, current)
        const primes = ['', '′', '″'][current - 1]
        localStep.textContent = t('stepLocal', {
          n: current,
          name: t(rotationName(done.local.axis)),
          symbol: SYMBOLS[done.local.angle],
          value: formatNumber(state.angles[done.local.angle], lang, 1),
          axis: `${done.local.axis}${primes}`,
        })
        globalStep.textContent = t('stepGlobal', {
          n: current,
          symbol: SYMBOLS[done.global.angle],
          value: formatNumber(state.angles[done.global.angle], lang, 1),
          axis: done.global.axis,
        })
      }
      localStep.dataset.axis = current === 0 ? '' : stepAxes(state.order, current).local.axis
      globalStep.dataset.axis = current === 0 ? '' : stepAxes(state.order, current).global.axis
      shown.rows.forEach((row, n) => row.classList.toggle('current', n + 1 === current))

      angleFields.forEach((field, n) => {
        if (document.activeElement !== field.input) field.set(state.angles[n])
        const label = field.element.querySelector('label')
        if (label) label.textContent = t('angle', { symbol: SYMBOLS[n], axis: state.order[n] })
        field.element.dataset.axis = state.order[n]
      })
      orderSelect.set(state.order)
      localQuaternion.set(formatQuat(sides.local))
      globalQuaternion.set(formatQuat(sides.global))
      difference.set(
        `${formatNumber(quat.angleBetween(sides.local, sides.global) / (Math.PI / 180), lang, 2)}°`,
      )
      equality.textContent = applied >= STEP_COUNT ? t('equal') : t('notEqualYet')
      equality.classList.toggle('done', applied >= STEP_COUNT)
      const finalMatrix = anglesCore.toMat3(
        state.angles.map((v) => (v * Math.PI) / 180),
        state.order,
        'euler',
      )
      finalMatrix.forEach((value, i) => (matrixCells[i].textContent = format(value, 3)))
      const lock = anglesCore.gimbalLock(
        state.angles.map((v) => (v * Math.PI) / 180),
        state.order,
        'euler',
      )
      const lockDegrees = lock.distance / (Math.PI / 180)
      lockNote.hidden = lockDegrees >= 5
      lockNote.textContent = t('lockNote', { distance: formatNumber(lockDegrees, lang, 1) })
      previousButton.disabled = progress <= 0 && !animation
      nextButton.disabled = progress >= STEP_COUNT && !animation
      playButton.textContent = animation?.playing ? t('pause') : t('play')
      playButton.setAttribute('aria-pressed', String(Boolean(animation?.playing)))
      localSide.stage.requestRender()
    }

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
        state = { ...state, step: clamped }
        render()
        report()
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
          state = { ...state, step: running.target }
          report()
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
        state = { ...state, step: Math.floor(progress + 1e-9) }
        render()
        report()
        return
      }
      if (progress >= STEP_COUNT) {
        progress = 0
        state = { ...state, step: 0 }
      }
      goTo(STEP_COUNT, true, true)
    }

    bag.add(() => stopAnimation())
    render()
    context.stateChanged(state)

    return {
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
        const now = sideQuaternions(state.angles, state.order, progress)
        const final = sideQuaternions(state.angles, state.order, STEP_COUNT)
        const radians = state.angles.map((v) => (v * Math.PI) / 180)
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
          lock: { distanceDegrees: lock.distance / (Math.PI / 180), locked: lock.locked },
          aircraftQuaternions: [
            fromThreeQuaternion(localSide.aircraft.object.quaternion),
            fromThreeQuaternion(globalSide.aircraft.object.quaternion),
          ],
          currentRow: shown.rows.findIndex((row) => row.classList.contains('current')) + 1,
        }
      },
      dispose() {
        bag.dispose()
      },
    }
  },
}

export default definition
