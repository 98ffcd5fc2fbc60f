/**
 * The DOM of #/euler: the captions in the views' bands, the step buttons, the controls (order, angles), the
 * readouts (both quaternions, their difference, the matrix, gimbal lock) and the notes (the lecture's derivation
 * with the current step highlighted, the names of the angles). Each part returns its elements and an update.
 */
import type { Lang, Translate } from '../../ui/i18n'
import type { MountedScene, SceneContext } from '../../app/scene'
import type { SceneState } from '../../ui/scene-state'
import type { Signal } from '../../ui/signal'
import { angles as anglesCore, DEG, quat, type Order, type Quat } from '../../math'
import { button, el, numberField, readout, scrollBox, selectField, type FieldHandle } from '../../ui/controls'
import { formatDegrees, formatQuaternion, formatValue } from '../../ui/format'
import { renderFormula } from '../../ui/formula'
import { derivationTex, reversedOrder, rotationName, sideQuaternions, stepAxes } from './model'
import { LIMITS, ORDERS, STEP_COUNT, type EulerState } from './state'
import type { strings } from './strings'

export type EulerTranslate = Translate<keyof (typeof strings)['en']>

const SYMBOLS = ['α', 'β', 'γ'] as const
const dash = (order: string): string => order.split('').join('-')

/** The step shown in the captions and the derivation: the one turning, or at rest the last one done (0: none). */
export function currentStep(progress: number): number {
  const applied = Math.floor(progress + 1e-9)
  return progress > applied + 1e-9 ? applied + 1 : applied
}

/** Each view's caption band: which representation it is, and the step (large, for the back of the hall). */
export function createCaptions(
  t: EulerTranslate,
  lang: Lang,
  localBand: HTMLElement,
  globalBand: HTMLElement,
) {
  // The whole caption on the page; the short one where room is scarce (lecture, embed, phone).
  const localCaption = el('span', { className: 'euler-caption' })
  const globalCaption = el('span', { className: 'euler-caption' })
  const localShort = el('span', { className: 'euler-caption-short' })
  const globalShort = el('span', { className: 'euler-caption-short' })
  const localStep = el('span', { className: 'euler-step-caption' })
  const globalStep = el('span', { className: 'euler-step-caption' })
  localBand.append(localCaption, localShort, ' ', localStep)
  globalBand.append(globalCaption, globalShort, ' ', globalStep)
  return {
    update(state: EulerState, progress: number): void {
      localCaption.textContent = t('localCaption', { order: dash(state.order) })
      globalCaption.textContent = t('globalCaption', { order: dash(reversedOrder(state.order)) })
      localShort.textContent = t('localShort', { order: dash(state.order) })
      globalShort.textContent = t('globalShort', { order: dash(reversedOrder(state.order)) })
      const current = currentStep(progress)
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
          value: formatValue(state.angles[done.local.angle], lang, { digits: 1 }),
          axis: `${done.local.axis}${primes}`,
        })
        globalStep.textContent = t('stepGlobal', {
          n: current,
          symbol: SYMBOLS[done.global.angle],
          value: formatValue(state.angles[done.global.angle], lang, { digits: 1 }),
          axis: done.global.axis,
        })
      }
      localStep.dataset.axis = current === 0 ? '' : stepAxes(state.order, current).local.axis
      globalStep.dataset.axis = current === 0 ? '' : stepAxes(state.order, current).global.axis
    },
  }
}

/**
 * Shows a step button's label: its arrow, and its words in a span the lecture and embed toolbars leave out
 * (the arrow is enough there; the accessible name is always the whole label).
 */
function showLabel(target: HTMLButtonElement, label: string): void {
  target.setAttribute('aria-label', label)
  target.title = label
  const leading = /^(\S+)\s+(.*)$/.exec(label)
  const trailing = /^(.*)\s+(\S+)$/.exec(label)
  if (leading && !/\p{L}/u.test(leading[1]))
    target.replaceChildren(leading[1], el('span', { className: 'euler-words', text: ` ${leading[2]}` }))
  else if (trailing && !/\p{L}/u.test(trailing[2]))
    target.replaceChildren(el('span', { className: 'euler-words', text: `${trailing[1]} ` }), trailing[2])
  else target.textContent = label
}

function stepButton(label: string, onClick: () => void, className: string): HTMLButtonElement {
  const b = button('', onClick, { class: className })
  showLabel(b, label)
  return b
}

/** The toolbar's step buttons: from the start, previous, play / pause, next. */
export function createStepButtons(
  t: EulerTranslate,
  actions: { reset(): void; previous(): void; togglePlay(): void; next(): void },
) {
  const resetButton = stepButton(t('reset'), actions.reset, 'euler-reset')
  const previousButton = stepButton(t('previous'), actions.previous, 'euler-previous')
  const playButton = stepButton(t('play'), actions.togglePlay, 'euler-play')
  playButton.setAttribute('aria-pressed', 'false')
  const nextButton = stepButton(t('next'), actions.next, 'euler-next')
  return {
    elements: [resetButton, previousButton, playButton, nextButton],
    update(progress: number, animating: boolean, playing: boolean): void {
      previousButton.disabled = progress <= 0 && !animating
      nextButton.disabled = progress >= STEP_COUNT && !animating
      showLabel(playButton, playing ? t('pause') : t('play'))
      playButton.setAttribute('aria-pressed', String(playing))
    },
  }
}

/** The order and the three angles (a field and a slider each). */
export function createControls(
  t: EulerTranslate,
  lang: Lang,
  initial: EulerState,
  onChange: { order(order: Order): void; angle(index: number, degrees: number): void },
) {
  const orderSelect = selectField<Order>({
    label: t('order'),
    value: initial.order,
    options: ORDERS.map((order) => ({
      value: order,
      label: `${dash(order)} = ${dash(reversedOrder(order))}`,
    })),
    onChange: onChange.order,
  })
  const angleFields: FieldHandle<number>[] = [0, 1, 2].map((n) =>
    numberField({
      label: t('angle', { symbol: SYMBOLS[n], axis: initial.order[n] }),
      value: initial.angles[n],
      lang,
      min: -LIMITS.angleDegrees,
      max: LIMITS.angleDegrees,
      digits: 2,
      unit: '°',
      slider: { step: 1, min: -LIMITS.sliderDegrees, max: LIMITS.sliderDegrees },
      className: 'euler-angle',
      onChange: (value) => onChange.angle(n, value),
    }),
  )
  return {
    elements: [orderSelect.element, ...angleFields.map((field) => field.element)],
    update(state: EulerState): void {
      angleFields.forEach((field, n) => {
        if (document.activeElement !== field.input) field.set(state.angles[n])
        const label = field.element.querySelector('label')
        if (label) label.textContent = t('angle', { symbol: SYMBOLS[n], axis: state.order[n] })
        field.element.dataset.axis = state.order[n]
      })
      orderSelect.set(state.order)
    },
  }
}

/** The readouts: both sides' quaternions now, the angle between them, the final matrix, gimbal lock. */
export function createReadouts(t: EulerTranslate, lang: Lang) {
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
  // The sign of a quaternion is free (q and −q are one rotation): shown with s ≥ 0, as the lecture writes it.
  const formatQuat = (q: Quat): string =>
    formatQuaternion(
      q.map((v) => (q[0] < 0 ? -v : v)),
      lang,
      { digits: 3 },
    )
  return {
    elements: [
      localQuaternion.element,
      globalQuaternion.element,
      difference.element,
      equality,
      el('div', { className: 'readout-label', text: t('matrix') }),
      matrixElement,
      lockNote,
    ],
    update(state: EulerState, progress: number): void {
      const sides = sideQuaternions(state.angles, state.order, progress)
      const applied = Math.floor(progress + 1e-9)
      localQuaternion.set(formatQuat(sides.local))
      globalQuaternion.set(formatQuat(sides.global))
      difference.set(formatDegrees(quat.angleBetween(sides.local, sides.global) / DEG, lang, { digits: 2 }))
      equality.textContent = applied >= STEP_COUNT ? t('equal') : t('notEqualYet')
      equality.classList.toggle('done', applied >= STEP_COUNT)
      const radians = state.angles.map((v) => v * DEG)
      const finalMatrix = anglesCore.toMat3(radians, state.order, 'euler')
      finalMatrix.forEach(
        (value, i) => (matrixCells[i].textContent = formatValue(value, lang, { digits: 3, scale: 1 })),
      )
      const lockDegrees = anglesCore.gimbalLock(radians, state.order, 'euler').distance / DEG
      lockNote.hidden = lockDegrees >= 5
      lockNote.textContent = t('lockNote', { distance: formatValue(lockDegrees, lang, { digits: 1 }) })
    },
  }
}

/** The notes: the lecture's derivation for the order (the current step highlighted) and the names of the angles. */
export function createNotes(t: EulerTranslate) {
  const table = el('table', { className: 'euler-derivation' })
  const conclusion = el('p', { className: 'euler-conclusion' })
  let rows: HTMLTableRowElement[] = []
  let shownOrder = ''
  const build = (order: Order): void => {
    const tex = derivationTex(order)
    const localHead = t('derivationLocal', { order: dash(order) })
    const globalHead = t('derivationGlobal', { order: dash(reversedOrder(order)) })
    const head = el('tr', {}, [
      el('th', { text: t('stepColumn') }),
      el('th', { text: localHead }),
      el('th', { text: globalHead }),
    ])
    rows = [0, 1, 2].map((n) => {
      // The formulas go in spans: the table's wrapper scrolls (and takes the keyboard) when it is too wide.
      const localFormula = el('span')
      const globalFormula = el('span')
      void renderFormula(localFormula, tex.local[n]).catch(() => {})
      void renderFormula(globalFormula, tex.global[n]).catch(() => {})
      return el('tr', {}, [
        el('th', { text: String(n + 1), attrs: { 'data-label': t('stepColumn') } }),
        // data-label: the column's name, shown above each formula where the table stacks (the lecture's panel).
        el('td', { className: 'euler-formula', attrs: { 'data-label': localHead } }, [localFormula]),
        el('td', { className: 'euler-formula', attrs: { 'data-label': globalHead } }, [globalFormula]),
      ])
    })
    table.replaceChildren(el('thead', {}, [head]), el('tbody', {}, rows))
    conclusion.textContent = t('conclusion', { euler: dash(order), fixed: dash(reversedOrder(order)) })
    shownOrder = order
  }
  return {
    elements: [
      el('h2', { text: t('derivation') }),
      scrollBox('euler-derivation-scroll', t('derivation'), [table]),
      conclusion,
      el('h3', { text: t('namesTitle') }),
      el('ul', { className: 'euler-names' }, [
        el('li', { className: 'axis-x', text: t('rollFull') }),
        el('li', { className: 'axis-y', text: t('pitchFull') }),
        el('li', { className: 'axis-z', text: t('yawFull') }),
      ]),
      el('p', { className: 'hint', text: t('localAxesNote') }),
    ],
    update(order: Order, progress: number): void {
      if (order !== shownOrder) build(order)
      const current = currentStep(progress)
      rows.forEach((row, n) => row.classList.toggle('current', n + 1 === current))
    },
    /** The highlighted row, 1…3, or 0. */
    currentRow: (): number => rows.findIndex((row) => row.classList.contains('current')) + 1,
  }
}

/** What the panel needs of the mounted scene (index.ts). */
export interface EulerScene extends MountedScene<EulerPanel> {
  readonly store: SceneState<EulerState>
  readonly t: EulerTranslate
  readonly bands: { local: HTMLElement; global: HTMLElement }
  /** The animation's progress (0…3) and whether a step animates or plays. */
  progress(): number
  animation(): { running: boolean; playing: boolean }
  /** Shows the build at `progress` (0…3, between steps too) without changing the state: the export's clip. */
  showProgress(progress: number): void
  /** Emitted after every redraw of the views (a change of the state or of the progress). */
  readonly rendered: Signal<[]>
  readonly actions: {
    reset(): void
    step(direction: 1 | -1): void
    togglePlay(): void
    setOrder(order: Order): void
    setAngle(index: number, value: number): void
  }
}

export interface EulerPanel {
  /** The derivation's row of the current step. */
  currentRow(): number
}

/** The captions, the step buttons, the readouts, the controls and the notes, following every redraw. */
export function createPanel(context: SceneContext<EulerState>, scene: EulerScene): EulerPanel {
  const { frame, lang } = context
  const { t, actions, store } = scene
  const captions = createCaptions(t, lang, scene.bands.local, scene.bands.global)
  const buttons = createStepButtons(t, {
    reset: () => actions.reset(),
    previous: () => actions.step(-1),
    togglePlay: () => actions.togglePlay(),
    next: () => actions.step(1),
  })
  frame.toolbar.append(...buttons.elements)
  const readouts = createReadouts(t, lang)
  frame.readouts.append(...readouts.elements)
  const controls = createControls(t, lang, store.value, { order: actions.setOrder, angle: actions.setAngle })
  frame.controls.append(...controls.elements)
  const notes = createNotes(t)
  frame.notes.append(...notes.elements)
  const update = (): void => {
    const state = store.value
    const progress = scene.progress()
    const animation = scene.animation()
    captions.update(state, progress)
    notes.update(state.order, progress)
    controls.update(state)
    readouts.update(state, progress)
    buttons.update(progress, animation.running, animation.playing)
  }
  context.bag.add(scene.rendered.listen(update))
  update()
  return { currentRow: () => notes.currentRow() }
}
