/**
 * #/orthonormalization — "Ortonormalizacja" (lecture, DIGEST.md §2).
 *
 * One matrix three ways (its numbers, its rows and columns as arrows, the unit cube it transforms); perturb it
 * (seeded noise, or R from the moon after N frames of R = R·Rdy at k-bit precision, or a rotation with a
 * non-uniform scale); repair it with the math core's orthonormalize() — the lecture's recipe on rows and on
 * columns, Gram–Schmidt, the uniform-scale variants — and walk the recipe step by step, including the slide's
 * erratum (row1 × row3 gives det −1).
 */
import type { SceneDefinition } from '../../app/scene'
import { formatNumber, translator } from '../../app/i18n'
import { mat3 } from '../../math'
import type { Mat3 } from '../../math'
import { DisposeBag } from '../../render/dispose'
import { createStage } from '../../render/stage'
import { button, checkbox, el, numberField, parseNumberField, selectField } from '../../ui/controls'
import {
  COMPARED,
  DEG,
  frobeniusDistance,
  moonExact,
  moonMatrix,
  orthonormalityErrorScaled,
  perturb,
  recipeSteps,
  repair,
  rotationFromDegrees,
  scaledRotation,
  vectorLengths,
  type Repair,
} from './model'
import {
  MAX_ENTRY,
  MAX_FRAMES,
  MAX_NOISE,
  MAX_SCALE,
  MAX_SEED,
  PRESETS,
  decode,
  defaults,
  encode,
  presetState,
} from './state'
import type { State } from './state'
import { strings } from './strings'
import { createMatrixView } from './view'

/** A typed A counts as a rotation (and so as the "true R" for the angle column) within this orthonormality error. */
const ROTATION_TOLERANCE = 1e-6
const SUBSCRIPTS = ['₁', '₂', '₃']

/** The last moon matrix, so that changing the noise or the method does not rerun up to 100 000 frames. */
let moonCache: { frames: number; bits: number; matrix: Mat3 } | null = null
function cachedMoonMatrix(frames: number, bits: number): Mat3 {
  if (!moonCache || moonCache.frames !== frames || moonCache.bits !== bits) {
    moonCache = { frames, bits, matrix: moonMatrix(frames, bits) }
  }
  return moonCache.matrix
}

interface Derived {
  /** The source matrix A (before noise) and the rotation it should be, if known. */
  a: Mat3
  truth: Mat3 | null
  /** M = A + ε·E. */
  m: Mat3
  steps: Mat3[] | null
  shown: Mat3
  /** The length the chosen repair gives its vectors. */
  length: number
  rows: Repair | null
  columns: Repair | null
  all: (Repair | null)[]
}

function derive(state: State): Derived {
  let a: Mat3
  let truth: Mat3 | null
  if (state.source === 'moon') {
    a = cachedMoonMatrix(state.frames, state.bits)
    truth = moonExact(state.frames)
  } else if (state.source === 'scaled') {
    a = scaledRotation(state.anglesDeg, state.scale, state.composition)
    truth = rotationFromDegrees(state.anglesDeg)
  } else {
    a = [...state.matrix]
    truth = mat3.orthonormalityError(a) < ROTATION_TOLERANCE && mat3.determinant(a) > 0 ? a : null
  }
  const m = perturb(a, state.noise, state.seed)
  const tryOr = <T>(f: () => T): T | null => {
    try {
      return f()
    } catch {
      return null // a zero or degenerate row/column: shown as a message, never thrown
    }
  }
  const steps = tryOr(() => recipeSteps(m, { by: state.by, method: state.method, scale: state.lengthMode }))
  const lengths = vectorLengths(m, state.by)
  const length =
    state.lengthMode === 'unit'
      ? 1
      : state.lengthMode === 'first'
        ? lengths[0]
        : (lengths[0] + lengths[1] + lengths[2]) / 3
  return {
    a,
    truth,
    m,
    steps,
    shown: steps ? steps[state.step] : m,
    length,
    rows: tryOr(() => repair(m, 'rows', state.method, state.lengthMode, truth)),
    columns: tryOr(() => repair(m, 'columns', state.method, state.lengthMode, truth)),
    all: COMPARED.map(({ by, method }) => tryOr(() => repair(m, by, method, state.lengthMode, truth))),
  }
}

const definition: SceneDefinition<State> = {
  id: 'orthonormalization',
  defaults,
  decode,
  encode,
  mount(context, initial) {
    const t = translator(strings, context.lang)
    const lang = context.lang
    const bag = new DisposeBag()
    let state: State = structuredClone(initial)
    let derived = derive(state)
    const num = (value: number, digits = 4): string => formatNumber(value, lang, digits)
    /** Matrix entries in fixed notation: 8.7·10⁻¹⁷ (cos 90° in float64) reads as 0.0000, and columns stay aligned. */
    const entry = (value: number, digits = 4): string =>
      formatNumber(Math.abs(value) < 0.5 * 10 ** -digits ? 0 : value, lang, digits)
    /** A cell's text: five decimals without trailing zeros ("0", "0,5", "−0,98481"). */
    const cellText = (value: number): string =>
      entry(value, 5)
        .replace(/([.,]\d*?)0+$/, '$1')
        .replace(/[.,]$/, '')

    // ----- the view -----
    const viewElement = el('div', { className: 'view', attrs: { tabindex: '0', 'aria-label': t('view') } })
    const caption = el('div', { className: 'view-overlay view-caption' })
    const mirrorBanner = el('div', {
      className: 'view-overlay ortho-mirror',
      text: t('mirror'),
      attrs: {
        role: 'status',
        style: 'bottom:0.4rem;left:0.4rem;right:0.4rem;color:#b3261e;font-weight:700;',
      },
    })
    viewElement.append(caption, mirrorBanner)
    const stage = createStage(context.renderer, viewElement, {
      // The cube of any rotation lies in the sphere of radius √3 about the origin: frame that sphere.
      cameraPosition: [2.5, 2.2, 3.25],
      target: [0, 0.3, 0],
    })
    bag.add(() => stage.dispose())
    const rowSymbol = t('rowSymbol')
    const columnSymbol = t('columnSymbol')
    const matrixView = createMatrixView(
      stage,
      SUBSCRIPTS.map((s) => rowSymbol + s),
      SUBSCRIPTS.map((s) => columnSymbol + s),
    )
    bag.add(() => matrixView.dispose())

    // ----- big numbers beside the picture -----
    const big = (label: string): { element: HTMLElement; label: HTMLElement; value: HTMLElement } => {
      const labelElement = el('div', {
        text: label,
        attrs: { style: 'font-size:0.85rem;color:var(--muted)' },
      })
      const value = el('output', {
        className: 'mono',
        attrs: { style: 'font-size:1.6rem;font-weight:700;display:block' },
      })
      return { element: el('div', {}, [labelElement, value]), label: labelElement, value }
    }
    const bigBefore = big(t('bigBefore'))
    const bigAfter = big(t('bigAfter', { step: 3 }))
    const bigDet = big(t('bigDet'))
    const bigRow = el(
      'div',
      {
        className: 'ortho-big',
        attrs: {
          style: 'display:flex;flex-wrap:wrap;gap:0.5rem 2rem;margin:0.5rem 0',
          'aria-live': 'polite',
        },
      },
      [bigBefore.element, bigAfter.element, bigDet.element],
    )

    // ----- rows vs columns, side by side -----
    const matrixCell = (): { element: HTMLElement; cells: HTMLElement[] } => {
      const cells = Array.from({ length: 9 }, () => el('span'))
      return { element: el('div', { className: 'matrix' }, cells), cells }
    }
    const sideBySide = [matrixCell(), matrixCell(), matrixCell()]
    const numberCells = (): HTMLElement[] => [
      el('td', { className: 'mono' }),
      el('td', { className: 'mono' }),
      el('td', { className: 'mono' }),
    ]
    const errorCells = numberCells()
    const detCells = numberCells()
    const angleCells = numberCells()
    const differenceCell = el('td', {
      className: 'mono',
      attrs: { colspan: '3', style: 'text-align:center;font-weight:700' },
    })
    const th = (text: string): HTMLElement => el('th', { text, attrs: { scope: 'col' } })
    const rowHeader = (text: string): HTMLElement =>
      el('th', { text, attrs: { scope: 'row', style: 'text-align:left' } })
    const compareTable = el('table', { className: 'data ortho-compare' }, [
      el('thead', {}, [el('tr', {}, [el('td'), th(t('colInput')), th(t('colRows')), th(t('colColumns'))])]),
      el('tbody', {}, [
        el('tr', {}, [el('td'), ...sideBySide.map((s) => el('td', {}, [s.element]))]),
        el('tr', {}, [rowHeader(t('rowError')), ...errorCells]),
        el('tr', {}, [rowHeader(t('rowDet')), ...detCells]),
        el('tr', {}, [rowHeader(t('rowAngle')), ...angleCells]),
        el('tr', {}, [rowHeader(t('rowsMinusColumns')), differenceCell]),
      ]),
    ])
    const allLabels = [t('lectureRows'), t('lectureColumns'), t('gsRows'), t('gsColumns')]
    const allCells = COMPARED.map(() => numberCells())
    const allTable = el('table', { className: 'data ortho-all' }, [
      el('thead', {}, [
        el('tr', {}, [th(t('colMethod')), th(t('rowError')), th(t('rowDet')), th(t('rowAngle'))]),
      ]),
      el(
        'tbody',
        {},
        allCells.map((cells, i) => el('tr', {}, [rowHeader(allLabels[i]), ...cells])),
      ),
    ])
    const truthLine = el('p', { attrs: { style: 'margin:0.3rem 0;font-size:0.9rem' } })
    const results = el('div', { className: 'ortho-results', attrs: { style: 'overflow-x:auto' } }, [
      el('h2', { text: t('tableHeading'), attrs: { style: 'font-size:1.05rem;margin:0.5rem 0 0.3rem' } }),
      compareTable,
      el('h2', { text: t('allHeading'), attrs: { style: 'font-size:1.05rem;margin:0.75rem 0 0.3rem' } }),
      allTable,
      truthLine,
    ])

    // ----- the panel: 1. the matrix -----
    const commit = (next: Partial<State>): void => {
      state = { ...state, ...next }
      update()
    }
    const sourceSelect = selectField({
      label: t('source'),
      value: state.source,
      options: [
        { value: 'grid', label: t('sourceGrid') },
        { value: 'moon', label: t('sourceMoon') },
        { value: 'scaled', label: t('sourceScaled') },
      ],
      onChange: (source) => commit({ source, matrix: source === 'grid' ? [...derived.a] : state.matrix }),
    })
    const gridError = el('span', {
      className: 'field-error',
      attrs: { role: 'alert', 'aria-live': 'polite' },
    })
    const gridInputs = Array.from({ length: 9 }, (_, i) => {
      const input = el('input', {
        attrs: {
          type: 'text',
          inputmode: 'decimal',
          autocomplete: 'off',
          spellcheck: 'false',
          'aria-label': t('cell', { row: Math.floor(i / 3) + 1, column: (i % 3) + 1 }),
          style:
            'width:100%;min-width:0;padding:0.2em 0.3em;border:1px solid var(--border);border-radius:4px;font-family:var(--mono);text-align:right',
        },
      })
      const commitCell = (): void => {
        const result = parseNumberField(input.value, { min: -MAX_ENTRY, max: MAX_ENTRY }, lang)
        if (!result.ok) {
          gridError.textContent = result.message
          input.setAttribute('aria-invalid', 'true')
          return
        }
        gridError.textContent = ''
        input.removeAttribute('aria-invalid')
        const matrix = [...derived.a]
        matrix[i] = result.value
        commit({ source: 'grid', matrix })
      }
      bag.listen(input, 'change', commitCell)
      bag.listen(input, 'keydown', (event) => {
        if (event.key === 'Enter') commitCell()
      })
      return input
    })
    const grid = el(
      'div',
      {
        className: 'ortho-grid',
        attrs: {
          role: 'group',
          'aria-label': t('gridLabel'),
          style:
            'display:grid;grid-template-columns:repeat(3,minmax(0,1fr));gap:0.25rem;padding:0 0.4rem;border-left:2px solid var(--fg);border-right:2px solid var(--fg)',
        },
      },
      gridInputs,
    )
    const framesField = numberField({
      label: t('frames'),
      value: state.frames,
      lang,
      min: 0,
      max: MAX_FRAMES,
      integer: true,
      onChange: (frames) => commit({ source: 'moon', frames }),
    })
    const bitsField = numberField({
      label: t('bits'),
      value: state.bits,
      lang,
      min: 4,
      max: 52,
      integer: true,
      slider: { step: 1 },
      onChange: (bits) => commit({ source: 'moon', bits }),
    })
    const moonGroup = el('div', { className: 'ortho-moon' }, [
      framesField.element,
      bitsField.element,
      el('div', {
        text: `${t('bitsHint')}. ${t('moonHint')}`,
        attrs: { style: 'font-size:0.85rem;color:var(--muted)' },
      }),
    ])
    const angleFields = (['alpha', 'beta', 'gamma'] as const).map((key, i) =>
      numberField({
        label: t(key),
        value: state.anglesDeg[i],
        lang,
        min: -360,
        max: 360,
        unit: '°',
        onChange: (value) => {
          const anglesDeg = [...state.anglesDeg]
          anglesDeg[i] = value
          commit({ anglesDeg })
        },
      }),
    )
    const scaleFields = ['sx', 'sy', 'sz'].map((label, i) =>
      numberField({
        label,
        value: state.scale[i],
        lang,
        min: 1e-3,
        max: MAX_SCALE,
        onChange: (value) => {
          const scale = [...state.scale]
          scale[i] = value
          commit({ scale })
        },
      }),
    )
    const compositionSelect = selectField({
      label: t('composition'),
      value: state.composition,
      options: [
        { value: 'RS', label: t('compositionRS') },
        { value: 'SR', label: t('compositionSR') },
      ],
      onChange: (composition) => commit({ composition }),
    })
    const scaledGroup = el('div', { className: 'ortho-scaled' }, [
      el('div', { text: t('angles'), attrs: { style: 'font-weight:600' } }),
      ...angleFields.map((f) => f.element),
      el('div', { text: t('scaleFactors'), attrs: { style: 'font-weight:600' } }),
      ...scaleFields.map((f) => f.element),
      compositionSelect.element,
    ])

    // ----- 2. perturb -----
    const noiseField = numberField({
      label: t('noise'),
      value: state.noise,
      lang,
      min: 0,
      max: MAX_NOISE,
      digits: 4,
      slider: { step: 0.005 },
      onChange: (noise) => commit({ noise }),
    })
    const seedField = numberField({
      label: t('seed'),
      value: state.seed,
      lang,
      min: 0,
      max: MAX_SEED,
      integer: true,
      onChange: (seed) => commit({ seed }),
    })
    const newSeed = (): void => commit({ seed: (state.seed + 1) % (MAX_SEED + 1) })
    const seedRow = el('div', { className: 'row' }, [seedField.element, button(t('newSeed'), newSeed)])

    // ----- 3. repair -----
    const bySelect = selectField({
      label: t('by'),
      value: state.by,
      options: [
        { value: 'rows', label: t('byRows') },
        { value: 'columns', label: t('byColumns') },
      ],
      onChange: (by) => commit({ by }),
    })
    const methodSelect = selectField({
      label: t('method'),
      value: state.method,
      options: [
        { value: 'lecture', label: t('methodLecture') },
        { value: 'slide-literal', label: t('methodSlide') },
        { value: 'gram-schmidt', label: t('methodGramSchmidt') },
      ],
      onChange: (method) => commit({ method }),
    })
    const lengthSelect = selectField({
      label: t('scale'),
      value: state.lengthMode,
      options: [
        { value: 'unit', label: t('scaleUnit') },
        { value: 'first', label: t('scaleFirst') },
        { value: 'mean', label: t('scaleMean') },
      ],
      onChange: (lengthMode) => commit({ lengthMode }),
    })
    const setStep = (step: number): void => commit({ step: Math.max(0, Math.min(3, step)) })
    const stepLabel = el('span', {
      className: 'mono',
      attrs: { 'aria-live': 'polite', style: 'font-weight:700' },
    })
    const stepRow = el('div', { className: 'row ortho-steps' }, [
      button(t('stepReset'), () => setStep(0), { class: 'step-reset' }),
      button(t('stepBack'), () => setStep(state.step - 1), { class: 'step-back' }),
      button(t('stepForward'), () => setStep(state.step + 1), { class: 'step-forward' }),
      button(t('stepAll'), () => setStep(3), { class: 'step-all' }),
      stepLabel,
    ])
    const pseudocode = el('pre', { className: 'pseudocode', attrs: { 'aria-label': t('repairHeading') } })
    const rowsBox = checkbox(t('showRows'), state.showRows, (showRows) => commit({ showRows }))
    const columnsBox = checkbox(t('showColumns'), state.showColumns, (showColumns) => commit({ showColumns }))
    const inputBox = checkbox(t('showInput'), state.showInput, (showInput) => commit({ showInput }))
    const repairError = el('p', { className: 'field-error', attrs: { role: 'alert' } })

    const note = (text: string, className: string): HTMLElement =>
      el('p', { className: `note ${className}` }, [el('strong', { text: t('noteTitle') }), text])
    const erratumNote = note(t('noteErratum'), 'ortho-erratum')
    const shearNote = note(t('noteShear'), 'ortho-shear')

    const presetSelect = selectField({
      label: t('presetsHeading'),
      value: '' as string,
      options: [
        { value: '', label: '—' },
        ...PRESETS.map((p, i) => ({ value: String(i), label: `${i + 1}. ${t(p.label)}` })),
      ],
      onChange: (value) => {
        if (value !== '') applyPreset(Number(value))
      },
    })

    const heading = (text: string): HTMLElement => el('h2', { text })
    const panel = el('div', { className: 'panel' }, [
      presetSelect.element,
      heading(t('matrixHeading')),
      sourceSelect.element,
      el('div', { text: t('gridLabel'), attrs: { style: 'font-weight:600' } }),
      grid,
      gridError,
      el('div', { text: t('gridHint'), attrs: { style: 'font-size:0.8rem;color:var(--muted)' } }),
      moonGroup,
      scaledGroup,
      heading(t('perturbHeading')),
      el('div', { text: t('perturbFormula'), attrs: { style: 'font-size:0.85rem' } }),
      noiseField.element,
      seedRow,
      heading(t('repairHeading')),
      bySelect.element,
      methodSelect.element,
      lengthSelect.element,
      pseudocode,
      stepRow,
      repairError,
      el('div', { className: 'row' }, [columnsBox.element, rowsBox.element, inputBox.element]),
      erratumNote,
      shearNote,
    ])
    const left = el('div', { className: 'ortho-main', attrs: { style: 'min-width:0' } }, [
      viewElement,
      bigRow,
      results,
    ])
    context.root.append(el('div', { className: 'scene-layout' }, [left, panel]))

    // ----- redraw from the state -----
    const showMatrix = (target: { cells: HTMLElement[] }, m: ArrayLike<number> | null): void => {
      target.cells.forEach((cell, i) => (cell.textContent = m ? entry(m[i]) : '—'))
    }
    const degrees = (angle: number): string => (Number.isNaN(angle) ? '—' : `${num(angle / DEG, 4)}°`)
    const detText = (det: number): string => num(det, 6)
    const updatePseudocode = (): void => {
      const v = state.by === 'rows' ? rowSymbol : columnSymbol
      const lengthLine =
        state.lengthMode === 'unit'
          ? t('pseudoLength1')
          : state.lengthMode === 'first'
            ? t('pseudoLengthFirst', { v })
            : t('pseudoLengthMean', { v })
      const lines =
        state.method === 'gram-schmidt'
          ? [lengthLine, t('pseudoStep1', { v }), t('pseudoGs2', { v }), t('pseudoGs3', { v })]
          : [
              lengthLine,
              t('pseudoStep1', { v }),
              t('pseudoLecture2', { v }),
              state.method === 'lecture' ? t('pseudoLecture3', { v }) : t('pseudoSlide3', { v }),
            ]
      pseudocode.replaceChildren(
        ...lines.map((text, i) =>
          el('span', {
            className: i === state.step && i > 0 ? 'line current' : 'line',
            text,
            attrs: i === state.step && i > 0 ? { 'aria-current': 'step' } : {},
          }),
        ),
      )
    }
    const syncControls = (): void => {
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
    }
    const update = (): void => {
      derived = derive(state)
      const d = derived
      gridInputs.forEach((input, i) => {
        // A cell with rejected text keeps it (and its message) until it is corrected.
        if (input.getAttribute('aria-invalid') !== 'true') input.value = cellText(d.a[i])
      })
      moonGroup.hidden = state.source !== 'moon'
      scaledGroup.hidden = state.source !== 'scaled'
      shearNote.hidden = state.source !== 'scaled'
      matrixView.update(d.shown, d.m, {
        rows: state.showRows,
        columns: state.showColumns,
        input: state.showInput,
      })
      const detShown = mat3.determinant(d.shown)
      mirrorBanner.hidden = !(detShown < 0)
      caption.textContent = t('caption', { step: state.step })
      stepLabel.textContent = t('stepOf', { step: state.step })
      bigBefore.value.textContent = num(mat3.orthonormalityError(d.m), 3)
      bigAfter.label.textContent = t('bigAfter', { step: state.step })
      bigAfter.value.textContent = num(orthonormalityErrorScaled(d.shown, d.length), 3)
      bigDet.value.textContent = detText(detShown)
      bigDet.value.style.color = detShown < 0 ? 'var(--error)' : ''
      repairError.textContent = d.steps ? '' : t('cannotRepair')
      showMatrix(sideBySide[0], d.m)
      showMatrix(sideBySide[1], d.rows?.matrix ?? null)
      showMatrix(sideBySide[2], d.columns?.matrix ?? null)
      const inputRow = {
        orthonormalityError: mat3.orthonormalityError(d.m),
        determinant: mat3.determinant(d.m),
      }
      const cellsFor = [inputRow, d.rows, d.columns]
      cellsFor.forEach((r, i) => {
        errorCells[i].textContent = r ? num(r.orthonormalityError, 3) : '—'
        detCells[i].textContent = r ? detText(r.determinant) : '—'
      })
      angleCells[0].textContent = '—'
      angleCells[1].textContent = degrees(d.rows?.angleToTrue ?? NaN)
      angleCells[2].textContent = degrees(d.columns?.angleToTrue ?? NaN)
      differenceCell.textContent =
        d.rows && d.columns ? num(frobeniusDistance(d.rows.matrix, d.columns.matrix), 3) : '—'
      d.all.forEach((r, i) => {
        allCells[i][0].textContent = r ? num(r.orthonormalityError, 3) : '—'
        allCells[i][1].textContent = r ? detText(r.determinant) : '—'
        allCells[i][2].textContent = degrees(r?.angleToTrue ?? NaN)
      })
      truthLine.textContent =
        state.source === 'moon'
          ? t('truthMoon')
          : state.source === 'scaled'
            ? t('truthScaled')
            : d.truth
              ? t('truthGrid')
              : t('truthNone')
      updatePseudocode()
      stage.requestRender()
      context.stateChanged(state)
    }

    const applyPreset = (index: number): void => {
      state = presetState(index)
      syncControls()
      update()
      presetSelect.set('')
    }

    for (const select of context.root.querySelectorAll('select')) select.style.maxWidth = '100%'
    syncControls()
    update()

    const summary = (r: Repair | null): unknown =>
      r && {
        matrix: r.matrix,
        orthonormalityError: r.orthonormalityError,
        determinant: r.determinant,
        angleToTrue: r.angleToTrue,
      }
    return {
      presets: PRESETS.map((p) => t(p.label)),
      applyPreset,
      step: (direction) => setStep(state.step + direction),
      shortcuts: [{ key: 'n', label: t('keyNewSeed') }],
      onKey(event) {
        if (event.key !== 'n') return false
        newSeed()
        return true
      },
      inspect: () => ({
        state,
        source: derived.a,
        input: {
          matrix: derived.m,
          orthonormalityError: mat3.orthonormalityError(derived.m),
          determinant: mat3.determinant(derived.m),
        },
        shown: {
          step: state.step,
          matrix: derived.shown,
          orthonormalityError: orthonormalityErrorScaled(derived.shown, derived.length),
          determinant: mat3.determinant(derived.shown),
        },
        rows: summary(derived.rows),
        columns: summary(derived.columns),
        rowsMinusColumns:
          derived.rows && derived.columns
            ? frobeniusDistance(derived.rows.matrix, derived.columns.matrix)
            : null,
        repairs: derived.all.map((r, i) => ({ ...COMPARED[i], ...(summary(r) as object) })),
        mirror: !mirrorBanner.hidden,
        readouts: {
          before: bigBefore.value.textContent,
          after: bigAfter.value.textContent,
          det: bigDet.value.textContent,
        },
      }),
      dispose: () => {
        bag.dispose()
        context.root.replaceChildren()
      },
    }
  },
}

export default definition
