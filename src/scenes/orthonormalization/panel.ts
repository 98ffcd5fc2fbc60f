/**
 * #/orthonormalization's controls: 1. the matrix (typed A, the moon's R, or a rotation with a non-uniform scale),
 * 2. the perturbation, 3. the repair (rows or columns, method, length) and what the view draws; and the step
 * buttons in the toolbar.
 */
import type { Lang, Translate } from '../../ui/i18n'
import type { MountedScene, SceneContext } from '../../app/scene'
import type { SceneFrame } from '../../ui/scene-frame'
import type { SceneState } from '../../ui/scene-state'
import type { Signal } from '../../ui/signal'
import { button, checkbox, el, numberField, parseNumberField, selectField } from '../../ui/controls'
import { formatNumber } from '../../ui/format'
import type { Mat3 } from '../../math'
import type { Derived } from './model'
import { createOrthoReadouts, type OrthoReadouts } from './readouts'
import { LIMITS, type OrthonormalizationState } from './state'
import type { strings } from './strings'

type T = Translate<keyof (typeof strings)['en']>

export interface OrthoControls {
  /** Sets every control from the state (after a preset). */
  sync(state: OrthonormalizationState): void
  /** What follows the state on every change: the grid's cells, the groups of the chosen source, the step. */
  update(state: OrthonormalizationState, a: Mat3, canRepair: boolean): void
}

export interface PanelActions {
  set(patch: Partial<OrthonormalizationState>): void
  /** A cell of the grid was typed: the new A (the source becomes 'grid'). */
  setCell(index: number, value: number): void
  /** Switching to the grid starts it from the matrix shown. */
  setSource(source: OrthonormalizationState['source']): void
  setStep(step: number): void
  newSeed(): void
  state(): OrthonormalizationState
}

/** What the panel needs of the mounted scene (index.ts). */
export interface OrthonormalizationScene extends MountedScene<OrthonormalizationPanel> {
  readonly store: SceneState<OrthonormalizationState>
  readonly band: HTMLElement
  readonly t: T
  readonly actions: PanelActions
  /** The numbers derived from the current state. */
  derived(): Derived
  /** A preset is about to be applied: every control shows its state. */
  readonly presetApplied: Signal<[OrthonormalizationState]>
}

/** What the scene's inspect() reads of the panel. */
export type OrthonormalizationPanel = Pick<OrthoReadouts, 'mirror' | 'texts'>

/** The readouts (readouts.ts) and the controls, following the scene's state. */
export function createPanel(
  context: SceneContext<OrthonormalizationState>,
  scene: OrthonormalizationScene,
): OrthonormalizationPanel {
  const { frame, lang, bag } = context
  const readouts = createOrthoReadouts(frame, scene.band, scene.t, lang)
  const controls = createOrthoControls(frame, scene.t, lang, scene.store.value, scene.actions)
  bag.add(scene.presetApplied.listen((next) => controls.sync(next)))
  bag.add(
    scene.store.watch({
      keys: 'any',
      run: (state) => {
        const derived = scene.derived()
        readouts.update(state, derived)
        controls.update(state, derived.a, derived.steps !== null)
      },
    }),
  )
  return readouts
}

function createOrthoControls(
  frame: SceneFrame,
  t: T,
  lang: Lang,
  initial: OrthonormalizationState,
  handlers: PanelActions,
): OrthoControls {
  const { set } = handlers
  /** A cell's text: five decimals without trailing zeros ("0", "0,5", "−0,98481"), noise (8.7·10⁻¹⁷) as 0. */
  const cellText = (value: number): string =>
    formatNumber(Math.abs(value) < 0.5e-5 ? 0 : value, lang, 5)
      .replace(/([.,]\d*?)0+$/, '$1')
      .replace(/[.,]$/, '')

  // ----- 1. the matrix -----
  const sourceSelect = selectField({
    label: t('source'),
    value: initial.source,
    options: [
      { value: 'grid', label: t('sourceGrid') },
      { value: 'moon', label: t('sourceMoon') },
      { value: 'scaled', label: t('sourceScaled') },
    ],
    onChange: handlers.setSource,
  })
  const gridError = el('span', { className: 'field-error', attrs: { role: 'alert', 'aria-live': 'polite' } })
  const gridInputs = Array.from({ length: 9 }, (_, i) => {
    const input = el('input', {
      className: 'ortho-cell',
      attrs: {
        type: 'text',
        inputmode: 'decimal',
        autocomplete: 'off',
        spellcheck: 'false',
        'aria-label': t('cell', { row: Math.floor(i / 3) + 1, column: (i % 3) + 1 }),
      },
    })
    const commitCell = (): void => {
      const result = parseNumberField(input.value, LIMITS.entry, lang)
      if (!result.ok) {
        gridError.textContent = result.message
        input.setAttribute('aria-invalid', 'true')
        return
      }
      gridError.textContent = ''
      input.removeAttribute('aria-invalid')
      handlers.setCell(i, result.value)
    }
    input.addEventListener('change', commitCell)
    input.addEventListener('keydown', (event) => {
      if (event.key === 'Enter') commitCell()
    })
    return input
  })
  const grid = el(
    'div',
    { className: 'ortho-grid', attrs: { role: 'group', 'aria-label': t('gridLabel') } },
    gridInputs,
  )
  const framesField = numberField({
    label: t('frames'),
    value: initial.frames,
    lang,
    ...LIMITS.frames,
    integer: true,
    onChange: (frames) => set({ source: 'moon', frames }),
  })
  const bitsField = numberField({
    label: t('bits'),
    value: initial.bits,
    lang,
    ...LIMITS.bits,
    integer: true,
    slider: { step: 1 },
    onChange: (bits) => set({ source: 'moon', bits }),
  })
  const moonGroup = el('div', { className: 'ortho-moon' }, [
    framesField.element,
    bitsField.element,
    el('div', { className: 'ortho-hint', text: `${t('bitsHint')}. ${t('moonHint')}` }),
  ])
  const angleFields = (['alpha', 'beta', 'gamma'] as const).map((key, i) =>
    numberField({
      label: t(key),
      value: initial.anglesDeg[i],
      lang,
      ...LIMITS.angle,
      unit: '°',
      onChange: (value) => {
        const anglesDeg = [...handlers.state().anglesDeg]
        anglesDeg[i] = value
        set({ anglesDeg })
      },
    }),
  )
  const scaleFields = ['sx', 'sy', 'sz'].map((label, i) =>
    numberField({
      label,
      value: initial.scale[i],
      lang,
      ...LIMITS.scale,
      onChange: (value) => {
        const scale = [...handlers.state().scale]
        scale[i] = value
        set({ scale })
      },
    }),
  )
  const compositionSelect = selectField({
    label: t('composition'),
    value: initial.composition,
    options: [
      { value: 'RS', label: t('compositionRS') },
      { value: 'SR', label: t('compositionSR') },
    ],
    onChange: (composition) => set({ composition }),
  })
  const scaledGroup = el('div', { className: 'ortho-scaled' }, [
    el('div', { className: 'ortho-subheading', text: t('angles') }),
    ...angleFields.map((f) => f.element),
    el('div', { className: 'ortho-subheading', text: t('scaleFactors') }),
    ...scaleFields.map((f) => f.element),
    compositionSelect.element,
  ])

  // ----- 2. perturb -----
  const noiseField = numberField({
    label: t('noise'),
    value: initial.noise,
    lang,
    ...LIMITS.noise,
    digits: 4,
    slider: { step: 0.005 },
    onChange: (noise) => set({ noise }),
  })
  const seedField = numberField({
    label: t('seed'),
    value: initial.seed,
    lang,
    ...LIMITS.seed,
    integer: true,
    onChange: (seed) => set({ seed }),
  })
  const seedRow = el('div', { className: 'row' }, [seedField.element, button(t('newSeed'), handlers.newSeed)])

  // ----- 3. repair -----
  const bySelect = selectField({
    label: t('by'),
    value: initial.by,
    options: [
      { value: 'rows', label: t('byRows') },
      { value: 'columns', label: t('byColumns') },
    ],
    onChange: (by) => set({ by }),
  })
  const methodSelect = selectField({
    label: t('method'),
    value: initial.method,
    options: [
      { value: 'lecture', label: t('methodLecture') },
      { value: 'slide-literal', label: t('methodSlide') },
      { value: 'gram-schmidt', label: t('methodGramSchmidt') },
    ],
    onChange: (method) => set({ method }),
  })
  const lengthSelect = selectField({
    label: t('scale'),
    value: initial.lengthMode,
    options: [
      { value: 'unit', label: t('scaleUnit') },
      { value: 'first', label: t('scaleFirst') },
      { value: 'mean', label: t('scaleMean') },
    ],
    onChange: (lengthMode) => set({ lengthMode }),
  })
  const rowsBox = checkbox(t('showRows'), initial.showRows, (showRows) => set({ showRows }))
  const columnsBox = checkbox(t('showColumns'), initial.showColumns, (showColumns) => set({ showColumns }))
  const inputBox = checkbox(t('showInput'), initial.showInput, (showInput) => set({ showInput }))
  const repairError = el('p', { className: 'field-error', attrs: { role: 'alert' } })

  // ----- the toolbar: the recipe one step at a time -----
  // Each button: its label, and a glyph that stands in for it where the toolbar is one short line (lecture, embed,
  // phone: .compact-only, src/styles.css); the label stays the button's name.
  const stepButton = (glyph: string, label: string, className: string, onClick: () => void): HTMLElement => {
    const b = button('', onClick, { class: `ortho-step ${className}`, title: label })
    b.append(
      el('span', { className: 'compact-only', text: glyph, attrs: { 'aria-hidden': 'true' } }),
      el('span', { className: 'ortho-step-text', text: label }),
    )
    return b
  }
  const stepLabel = el('span', { className: 'mono ortho-step-label', attrs: { 'aria-live': 'polite' } })
  frame.toolbar.append(
    el('div', { className: 'row ortho-steps' }, [
      stepButton('|◀', t('stepReset'), 'step-reset', () => handlers.setStep(0)),
      stepButton('◀', t('stepBack'), 'step-back', () => handlers.setStep(handlers.state().step - 1)),
      stepButton('▶', t('stepForward'), 'step-forward', () => handlers.setStep(handlers.state().step + 1)),
      stepButton('▶|', t('stepAll'), 'step-all', () => handlers.setStep(LIMITS.step.max)),
      stepLabel,
    ]),
  )

  const heading = (text: string): HTMLElement => el('h2', { text })
  frame.controls.append(
    el('div', { className: 'ortho-panel' }, [
      heading(t('matrixHeading')),
      sourceSelect.element,
      el('div', { className: 'ortho-subheading', text: t('gridLabel') }),
      grid,
      gridError,
      el('div', { className: 'ortho-hint ortho-grid-hint', text: t('gridHint') }),
      moonGroup,
      scaledGroup,
      heading(t('perturbHeading')),
      el('div', { className: 'ortho-formula-line', text: t('perturbFormula') }),
      noiseField.element,
      seedRow,
      heading(t('repairHeading')),
      bySelect.element,
      methodSelect.element,
      lengthSelect.element,
      repairError,
      el('div', { className: 'row' }, [columnsBox.element, rowsBox.element, inputBox.element]),
    ]),
  )

  return {
    sync(state) {
      sourceSelect.set(state.source)
      framesField.set(state.frames)
      bitsField.set(state.bits)
      angleFields.forEach((f, i) => f.set(state.anglesDeg[i]))
      scaleFields.forEach((f, i) => f.set(state.scale[i]))
      compositionSelect.set(state.composition)
      noiseField.set(state.noise)
      seedField.set(state.seed)
      bySelect.set(state.by)
      methodSelect.set(state.method)
      lengthSelect.set(state.lengthMode)
      rowsBox.input.checked = state.showRows
      columnsBox.input.checked = state.showColumns
      inputBox.input.checked = state.showInput
    },
    update(state, a, canRepair) {
      gridInputs.forEach((input, i) => {
        // A cell with rejected text keeps it (and its message) until it is corrected.
        if (input.getAttribute('aria-invalid') !== 'true') input.value = cellText(a[i])
      })
      sourceSelect.set(state.source)
      moonGroup.hidden = state.source !== 'moon'
      scaledGroup.hidden = state.source !== 'scaled'
      stepLabel.textContent = t('stepOf', { step: state.step })
      repairError.textContent = canRepair ? '' : t('cannotRepair')
    },
  }
}
