/**
 * #/gimbal's DOM: the big angles, the lock banner and the demonstration's caption in the band under the view; the
 * demonstration button in the toolbar; order, kind and the three angles in the controls; the lock meter, the
 * formula, the matrix and the quaternion in the readouts; the notes on the rings, on other names of a pose and on
 * interpolating angles in the notes.
 */
import type { Lang, Translate } from '../../ui/i18n'
import type { MountedScene, SceneContext } from '../../app/scene'
import type { SceneState } from '../../ui/scene-state'
import type { Signal } from '../../ui/signal'
import type { GimbalNesting } from '../../render/gimbal-rings'
import type { SceneFrame } from '../../ui/scene-frame'
import { button, el, numberField, readout, selectField, type FieldHandle } from '../../ui/controls'
import { formatNumber, formatTuple, tupleSeparator } from '../../ui/format'
import { renderFormula } from '../../ui/formula'
import { angles as anglesCore, type AngleKind, type Order } from '../../math'
import {
  derive,
  displayNumber,
  formulaTex,
  lockCompensation,
  otherName,
  type DemoPhase,
  type Derived,
} from './model'
import { KINDS, LIMITS, ORDERS, PRESETS, type GimbalState } from './state'
import { SYMBOLS, type strings } from './strings'

type T = Translate<keyof (typeof strings)['en']>

export interface PanelHandlers {
  setAngle(index: number, value: number): void
  setOrder(order: Order): void
  setKind(kind: AngleKind): void
  /** A field got the focus: its angle is the one the arrows nudge. */
  select(index: number): void
  toggleDemo(): void
}

/** What the panel shows beyond the state. */
export interface PanelExtras {
  selectedAngle: number
  jumped: boolean
  /** The rings' nesting (outer → inner axes and angles). */
  nesting: GimbalNesting
}

export interface GimbalPanel {
  update(state: GimbalState, derived: Derived, extras: PanelExtras): void
  showSelection(selected: number): void
  /** The demonstration's button and caption: null hides the caption. */
  showDemo(running: boolean, caption: string | null): void
  readonly lockWarningVisible: boolean
  /** The formula last rendered (TeX). */
  readonly formula: string
}

/** What the panel needs of the mounted scene (index.ts). */
export interface GimbalScene extends MountedScene<GimbalPanel> {
  readonly store: SceneState<GimbalState>
  readonly t: T
  readonly band: HTMLElement
  readonly handlers: PanelHandlers
  readonly nesting: () => GimbalNesting
  /** The angle the keys change, whether a drag made the angles jump, and the demo's phase (null: none runs). */
  selectedAngle(): number
  jumped(): boolean
  demoPhase(): DemoPhase | null
  /** Emitted after every redraw of the view. */
  readonly rendered: Signal<[GimbalState, Derived]>
  readonly selected: Signal<[number]>
  /** The demo ran on (its phase), or stopped (its last phase where it ended by itself, else null). */
  readonly demo: Signal<[running: boolean, phase: DemoPhase | null]>
}

/** The band's angles and warnings, the controls and the formula, following the scene's redraws and its demo. */
export function createPanel(context: SceneContext<GimbalState>, scene: GimbalScene): GimbalPanel {
  const { t, bag } = { t: scene.t, bag: context.bag }
  const panel = buildPanel(context.frame, scene.band, t, context.lang, scene.handlers, scene.store.value)
  const [first, , third] = SYMBOLS
  const captions: Record<DemoPhase, string> = {
    toLock: t('demoToLock'),
    first: t('demoFirst', { first }),
    third: t('demoThird', { third }),
    both: t('demoBoth'),
    done: t('demoDone'),
  }
  const update = (state: GimbalState, derived: Derived): void =>
    panel.update(state, derived, {
      selectedAngle: scene.selectedAngle(),
      jumped: scene.jumped(),
      nesting: scene.nesting(),
    })
  bag.add(scene.rendered.listen(update))
  bag.add(scene.selected.listen((index) => panel.showSelection(index)))
  bag.add(scene.demo.listen((running, phase) => panel.showDemo(running, phase && captions[phase])))
  update(scene.store.value, derive(scene.store.value))
  panel.showSelection(scene.selectedAngle())
  const phase = scene.demoPhase()
  if (phase) panel.showDemo(true, captions[phase])
  return panel
}

function buildPanel(
  frame: SceneFrame,
  band: HTMLElement,
  t: T,
  lang: Lang,
  handlers: PanelHandlers,
  initial: GimbalState,
): GimbalPanel {
  // ----- the band under the view: the big angles, the lock, the demonstration's caption -----
  const angleRow = el('div', { className: 'gimbal-angles', attrs: { 'aria-hidden': 'true' } })
  const angleLines = [0, 1, 2].map(() => {
    const value = el('span')
    const axis = el('span', { className: 'gimbal-angle-axis' })
    const line = el('span', { className: 'gimbal-angle-line' }, [value, axis])
    angleRow.append(line)
    return { line, value, axis }
  })
  const lockBanner = el('div', { className: 'gimbal-lock-banner', attrs: { role: 'status' } })
  const demoCaption = el('div', { className: 'gimbal-demo-caption', attrs: { 'aria-live': 'polite' } })
  demoCaption.hidden = true
  band.append(angleRow, lockBanner, demoCaption)

  // ----- the toolbar: the lock demonstration -----
  // A glyph and a label: embedded, where the toolbar is narrow, only the glyph shows (the label stays its name).
  const demoGlyph = el('span', {
    className: 'gimbal-demo-glyph',
    text: '▶',
    attrs: { 'aria-hidden': 'true' },
  })
  const demoLabel = el('span', { className: 'gimbal-demo-label', text: t('demo') })
  const demoButton = button('', handlers.toggleDemo, {
    class: 'gimbal-demo',
    'aria-pressed': 'false',
    title: t('demo'),
  })
  demoButton.append(demoGlyph, demoLabel)
  frame.toolbar.append(demoButton)

  // ----- controls -----
  const orderLabel = (order: Order): string =>
    `${order.split('').join('-')} (${anglesCore.isProper(order) ? t('orderProper') : t('orderTaitBryan')})`
  const orderSelect = selectField<Order>({
    label: t('order'),
    value: initial.order,
    options: ORDERS.map((order) => ({ value: order, label: orderLabel(order) })),
    onChange: handlers.setOrder,
  })
  const kindSelect = selectField<AngleKind>({
    label: t('kind'),
    value: initial.kind,
    options: KINDS.map((kind) => ({
      value: kind,
      label: kind === 'fixed' ? t('kindFixed') : t('kindEuler'),
    })),
    onChange: handlers.setKind,
  })
  const angleFields: FieldHandle<number>[] = [0, 1, 2].map((n) =>
    numberField({
      label: t('angle', { symbol: SYMBOLS[n], axis: initial.order[n] }),
      value: initial.angles[n],
      lang,
      ...LIMITS.angle,
      digits: 2,
      unit: '°',
      slider: { step: 0.5, ...LIMITS.slider },
      className: 'gimbal-angle',
      onChange: (value) => handlers.setAngle(n, value),
    }),
  )
  angleFields.forEach((field, n) => {
    field.element.addEventListener('focusin', () => handlers.select(n))
    // Enter commits the angle and gives the keys back to the scene (as Esc does): a digit typed next picks a preset
    // instead of being appended to the field ("30", Enter, "3" gave "303"). While the field has the focus, a digit
    // is the field's only (the shell leaves typing alone).
    field.input.addEventListener('keydown', (event) => {
      if (event.key !== 'Enter' || field.input.getAttribute('aria-invalid') === 'true') return
      frame.views.querySelector<HTMLElement>('.view')?.focus({ preventScroll: true })
    })
  })
  frame.controls.append(
    el('div', { className: 'gimbal-panel' }, [
      orderSelect.element,
      kindSelect.element,
      ...angleFields.map((field) => field.element),
    ]),
  )

  // ----- readouts -----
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
  const formulaElement = el('div', { className: 'gimbal-formula', attrs: { tabindex: '0' } })
  const matrixCells = Array.from({ length: 9 }, () => el('span', { text: '' }))
  const matrixElement = el(
    'div',
    { className: 'matrix gimbal-matrix', attrs: { role: 'group', 'aria-label': t('matrix') } },
    matrixCells,
  )
  const quaternionReadout = readout(t('quaternion'), 'gimbal-quaternion')
  frame.readouts.append(
    el('h3', { text: t('lockTitle') }),
    lockMeter,
    lockDistance,
    lockWarning,
    el('h3', { text: t('formula') }),
    formulaElement,
    el('div', { className: 'gimbal-readouts' }, [
      el('div', {}, [el('div', { className: 'readout-label', text: t('matrix') }), matrixElement]),
      quaternionReadout.element,
      el('p', { className: 'hint', text: t('quaternionNote') }),
    ]),
  )

  // ----- notes -----
  const jumpNote = el('p', { className: 'note gimbal-jump-note', text: t('jumpNote') })
  const interpNote = el('p', { className: 'note gimbal-interp-note' }, [
    el('strong', { text: t('noteLabel') }),
    t('interpNote'),
  ])
  const ringsText = el('p', { className: 'gimbal-rings-text' })
  const otherNameReadout = el('p', { className: 'gimbal-other-name' })
  frame.notes.append(
    jumpNote,
    interpNote,
    el('section', { className: 'gimbal-notes' }, [
      el('h3', { text: t('ringsTitle') }),
      ringsText,
      el('p', { className: 'hint', text: t('dragHint') }),
      otherNameReadout,
      el('details', { className: 'gimbal-names' }, [
        el('summary', { text: t('namesTitle') }),
        el('p', { text: t('namesText') }),
      ]),
    ]),
  )

  let shownFormula = ''
  const degrees = (value: number, digits = 1): string => formatNumber(value, lang, digits)
  const showSelection = (selected: number): void =>
    angleFields.forEach((field, n) => field.element.classList.toggle('selected', n === selected))

  return {
    get lockWarningVisible() {
      return !lockWarning.hidden
    },
    get formula() {
      return shownFormula
    },
    showSelection,
    showDemo(running, caption) {
      demoGlyph.textContent = running ? '‖' : '▶'
      demoLabel.textContent = running ? t('demoStop') : t('demo')
      demoButton.title = demoLabel.textContent
      demoButton.setAttribute('aria-pressed', String(running))
      demoCaption.hidden = caption === null
      if (caption !== null) demoCaption.textContent = caption
    },
    update(state, derived, extras) {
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
        `[${derived.quaternion.map((v) => displayNumber(v, lang, 4)).join(tupleSeparator(lang))}]`,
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
      const [first, , third] = SYMBOLS
      lockWarning.hidden = !lock.warning
      lockBanner.hidden = !lock.warning
      if (lock.warning) {
        // Parallel axes (compensation −1): only the sum is determined; antiparallel: only the difference.
        const compensation = lockCompensation(state.angles, state.order, state.kind)
        const combination = compensation === -1 ? `${first} + ${third}` : `${third} − ${first}`
        lockWarning.textContent =
          t('lockWarning', { first, third }) + (lock.locked ? ` ${t('lockExact', { combination })}` : '')
        lockBanner.textContent = t('lockBanner', { distance: degrees(lock.distanceDegrees, 1) })
      }

      const nesting = extras.nesting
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
      otherNameReadout.textContent = t('otherName', {
        name: formatTuple(otherName(state.angles, state.order), lang, { digits: 1 }),
      })
      interpNote.hidden = !interpolationPose
      jumpNote.hidden = !extras.jumped
      showSelection(extras.selectedAngle)
    },
  }
}

function sameAngles(a: readonly number[], b: readonly number[]): boolean {
  return Math.abs(a[0] - b[0]) < 1e-9 && Math.abs(a[1] - b[1]) < 1e-9 && Math.abs(a[2] - b[2]) < 1e-9
}
