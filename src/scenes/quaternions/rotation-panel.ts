/**
 * The quaternion lab's rotation part, its DOM: the readouts of q p q⁻¹ (q, p, both rotated points, the matrix,
 * the double cover), the controls (axis, angle, point, and the composition q₂q₁ with its own readouts), and the
 * legend and hint in the 3D view's caption band. The 3D view itself is ./view.ts.
 */
import {
  button,
  checkbox,
  el,
  scrollBox,
  textField,
  type FieldHandle,
  type ParseResult,
} from '../../ui/controls'
import {
  displayNumber,
  displayQuaternion,
  displayVector,
  ROTATION_MATRIX_TEX,
  sandwichMatrixTex,
} from './format'
import { renderFormula } from '../../ui/formula'
import { errorMessage, fieldNumber, rich, showInField, type Key, type Lab } from './fields'
import {
  MATRIX_PRODUCT_MULTIPLICATIONS,
  QUATERNION_PRODUCT_MULTIPLICATIONS,
  snap,
  type RotationLab,
} from './model'
import { MAX_COMPONENT, parseScalar } from './parse'
import { ANGLE_LIMIT_DEGREES, normalized, POINT_LIMIT, type QuaternionsState } from './state'

export interface RotationPanel {
  /** The readouts (for frame.readouts). */
  readonly readouts: HTMLElement
  /** The controls and the composition (for frame.controls). */
  readonly controls: HTMLElement
  /** The note with the slide's rotation matrix and the 4×4 form of q p q⁻¹ with the current numbers (frame.notes). */
  readonly notes: HTMLElement
  /** Stops a pending typeset. */
  dispose(): void
  /** Shows the state's vectors and angles in the fields and sliders (those not being typed in). */
  sync(state: QuaternionsState): void
  /** Shows the rotation's numbers (computed by index.ts from the state: model.ts, rotationLab). */
  update(state: QuaternionsState, numbers: RotationLab): void
}

type VectorName = 'axis' | 'point' | 'axis2'
type AngleName = 'thetaDegrees' | 'theta2Degrees'

export function createRotationPanel(lab: Lab): RotationPanel {
  const { t, lang, store, register } = lab
  const q = (v: ArrayLike<number>): string => displayQuaternion(v, lang)
  const vector = (v: ArrayLike<number>): string => displayVector(snap(v), lang)

  const readoutLine = (label: string, className = ''): { element: HTMLElement; value: HTMLElement } => {
    const value = el('output', { className: 'quat-readout-value mono' })
    return {
      element: el('div', { className: `quat-readout ${className}`.trim() }, [
        el('span', { className: 'quat-readout-label' }, rich(label)),
        value,
      ]),
      value,
    }
  }

  // ----- fields -----
  const vectorFields = (
    name: VectorName,
    componentLabel: Key,
    options: { min: number; max: number; direction: boolean },
  ): FieldHandle<number>[] =>
    ['x', 'y', 'z'].map((component, index) =>
      register(
        `${name}.${component}`,
        textField<number>({
          label: component,
          value: store.value[name][index],
          format: (value) => (options.direction ? displayNumber(value, lang) : fieldNumber(value, lang)),
          parse: (input): ParseResult<number> => {
            const parsed = parseScalar(input, {
              min: options.min,
              max: options.max,
              allowTiny: !options.direction,
            })
            if (!parsed.ok) return { ok: false, message: errorMessage(t, parsed, lang, true) }
            if (options.direction) {
              const next = [...store.value[name]]
              next[index] = parsed.value
              if (Math.hypot(...next) < 1e-6) return { ok: false, message: t('zeroAxis') }
            }
            return { ok: true, value: parsed.value }
          },
          onChange: (value) => {
            const next = [...store.value[name]]
            next[index] = value
            store.set({ [name]: options.direction ? normalized(next) : next })
            // A direction is shown normalized, the component just typed included.
            if (options.direction) fields[name].forEach((field, i) => field.set(store.value[name][i]))
          },
          className: 'quat-component',
          inputAttrs: {
            inputmode: 'decimal',
            size: '6',
            'aria-label': t(componentLabel, { name: component }),
          },
        }),
      ),
    )
  const fields: Record<VectorName, FieldHandle<number>[]> = {
    axis: vectorFields('axis', 'axisComponent', { min: -MAX_COMPONENT, max: MAX_COMPONENT, direction: true }),
    point: vectorFields('point', 'pointComponent', { min: -POINT_LIMIT, max: POINT_LIMIT, direction: false }),
    axis2: vectorFields('axis2', 'axisComponent', {
      min: -MAX_COMPONENT,
      max: MAX_COMPONENT,
      direction: true,
    }),
  }

  const angleInput = (
    name: AngleName,
    label: string,
  ): { field: FieldHandle<number>; slider: HTMLInputElement; element: HTMLElement } => {
    const slider = el('input', {
      attrs: {
        type: 'range',
        min: String(-ANGLE_LIMIT_DEGREES),
        max: String(ANGLE_LIMIT_DEGREES),
        step: '1',
        'aria-label': t('angleSlider'),
      },
    })
    slider.value = String(store.value[name])
    const field = register(
      name === 'thetaDegrees' ? 'theta' : 'theta2',
      textField<number>({
        label,
        value: store.value[name],
        format: (value) => fieldNumber(value, lang),
        parse: (input) => {
          const parsed = parseScalar(input, {
            min: -ANGLE_LIMIT_DEGREES,
            max: ANGLE_LIMIT_DEGREES,
            allowTiny: true,
          })
          return parsed.ok ? parsed : { ok: false, message: errorMessage(t, parsed, lang, true) }
        },
        onChange: (value) => store.set({ [name]: value }),
        className: 'quat-angle',
        inputAttrs: { inputmode: 'decimal', size: '6' },
      }),
    )
    field.input.after(el('span', { className: 'unit', text: '°' }))
    // Every input event is a state change; the shell writes the URL at its own pace.
    slider.addEventListener('input', () => store.set({ [name]: Number(slider.value) }))
    field.element.append(slider)
    return { field, slider, element: field.element }
  }
  const angles: Record<AngleName, ReturnType<typeof angleInput>> = {
    thetaDegrees: angleInput('thetaDegrees', t('angle')),
    theta2Degrees: angleInput('theta2Degrees', t('angle2')),
  }

  const axisPresetRow = (target: 'axis' | 'axis2'): HTMLElement => {
    const preset = (label: string, axis: number[]): HTMLButtonElement =>
      button(label, () => store.set({ [target]: normalized(axis) }))
    return el('div', { className: 'row quat-axis-presets' }, [
      el('span', { text: t('axisPresets') }),
      preset('x', [1, 0, 0]),
      preset('y', [0, 1, 0]),
      preset('z', [0, 0, 1]),
      preset('(1, 1, 1)', [1, 1, 1]),
    ])
  }
  const fieldRow = (label: string, list: FieldHandle<number>[]): HTMLElement =>
    el('fieldset', { className: 'quat-vector' }, [
      el('legend', {}, rich(label)),
      el(
        'div',
        { className: 'row' },
        list.map((f) => f.element),
      ),
    ])

  // ----- readouts -----
  const rq = readoutLine(t('rotationQuaternion'), 'big')
  const rp = readoutLine(t('pureQuaternion'))
  const rRotated = readoutLine(t('rotated'), 'big rotated')
  const rInverse = readoutLine(t('rotatedInverse'), 'big inverse')
  const matrixGrid = el('div', {
    className: 'matrix quat-rotation-matrix',
    attrs: { role: 'group', 'aria-label': t('matrix') },
  })
  const rMatrixPoint = readoutLine(t('matrixTimesPoint'))
  const rNegative = readoutLine(t('negativeQ'))
  const rNegativeRotated = readoutLine(t('rotatedByNegative'))
  const rQ2 = readoutLine(t('q2'))
  const rComposed = readoutLine(t('composed'))
  const rInTurn = readoutLine(t('inTurn'))
  const rInOneGo = readoutLine(t('inOneGo'), 'composed')
  const rMatrices = readoutLine(t('throughMatrices'))
  const rComposedOther = readoutLine(t('composedOtherOrder'))
  const rOtherOrder = readoutLine(t('otherOrder'), 'other-order')
  const orderVerdict = el('p', { className: 'quat-order' })
  const compositionToggle = checkbox(t('showComposition'), store.value.showComposition, (checked) =>
    store.set({ showComposition: checked }),
  )

  const readouts = el('div', { className: 'quat-part quat-rotation quat-panel' }, [
    el('div', { className: 'quat-readouts' }, [rq.element, rp.element, rRotated.element, rInverse.element]),
    el('h3', { text: t('matrix') }),
    matrixGrid,
    rMatrixPoint.element,
    el('h3', { text: t('doubleCover') }),
    el('div', { className: 'quat-readouts' }, [rNegative.element, rNegativeRotated.element]),
  ])
  const controls = el(
    'section',
    { className: 'quat-part quat-rotation', attrs: { 'aria-label': t('partRotation') } },
    [
      el('h2', { text: t('rotation') }),
      fieldRow(t('axis'), fields.axis),
      axisPresetRow('axis'),
      angles.thetaDegrees.element,
      fieldRow(t('point'), fields.point),
      el('div', { className: 'quat-composition' }, [
        el('h2', {}, rich(t('composition'))),
        el('p', { className: 'quat-q1', text: t('q1IsQ') }),
        fieldRow(t('axis2'), fields.axis2),
        axisPresetRow('axis2'),
        angles.theta2Degrees.element,
        rQ2.element,
        el('div', { className: 'quat-orders' }, [
          el('div', { className: 'quat-readouts quat-order-group composed' }, [
            el('h3', {}, rich(t('legendComposed'))),
            rComposed.element,
            rInTurn.element,
            rInOneGo.element,
            rMatrices.element,
          ]),
          el('div', { className: 'quat-readouts quat-order-group other-order' }, [
            el('h3', {}, rich(t('legendOtherOrder'))),
            rComposedOther.element,
            rOtherOrder.element,
          ]),
        ]),
        orderVerdict,
        el('p', {
          className: 'quat-cost',
          text: t('cost', {
            quaternion: QUATERNION_PRODUCT_MULTIPLICATIONS,
            matrix: MATRIX_PRODUCT_MULTIPLICATIONS,
          }),
        }),
        compositionToggle.element,
      ]),
    ],
  )

  // ----- the note: R symbolically, then q p q⁻¹ as the slide's 4×4 form and with today's numbers -----
  const symbolicMatrix = el('div', { className: 'quat-matrix-symbolic' })
  void renderFormula(symbolicMatrix, ROTATION_MATRIX_TEX, true).catch(() => {})
  const sandwichFormula = el('div', { className: 'quat-sandwich-matrix' })
  const notes = el('section', { className: 'quat-rotation-matrix-note' }, [
    el('h3', { text: t('rotationMatrixTitle') }),
    symbolicMatrix,
    el('p', { text: t('rotationMatrixText') }),
    scrollBox('quat-scroll', t('rotationMatrixTitle'), [sandwichFormula]),
  ])
  // θ plays at 45°/s: the typeset numbers follow at most every 150 ms (KaTeX is not needed at 60 frames a second).
  let shownTex = ''
  let wantedTex = ''
  let timer: ReturnType<typeof setTimeout> | null = null
  const typeset = (): void => {
    timer = null
    if (wantedTex === shownTex) return
    shownTex = wantedTex
    const tex = wantedTex
    renderFormula(sandwichFormula, tex, true).catch(() => {
      sandwichFormula.textContent = tex
    })
  }
  const showSandwich = (tex: string): void => {
    wantedTex = tex
    if (shownTex === '') typeset()
    else timer ??= setTimeout(typeset, 150)
  }

  return {
    readouts,
    controls,
    notes,
    dispose() {
      if (timer !== null) clearTimeout(timer)
      timer = null
    },
    sync(state) {
      for (const name of ['axis', 'point', 'axis2'] as const)
        fields[name].forEach((field, i) => showInField(field, state[name][i]))
      for (const name of ['thetaDegrees', 'theta2Degrees'] as const) {
        showInField(angles[name].field, state[name])
        angles[name].slider.value = String(state[name])
      }
      compositionToggle.input.checked = state.showComposition
    },
    update(state, { rotation: r, composition: c, orderMatters }) {
      rq.value.textContent = q(snap(r.q))
      rp.value.textContent = q(r.pure)
      rRotated.value.textContent = q([0, ...snap(r.rotated)])
      rInverse.value.textContent = q([0, ...snap(r.rotatedInverse)])
      matrixGrid.replaceChildren(...snap(r.matrix).map((v) => el('span', { text: displayNumber(v, lang) })))
      rMatrixPoint.value.textContent = vector(r.matrixTimesPoint)
      showSandwich(sandwichMatrixTex(r.q, r.matrix, state.point, r.rotated, lang))
      rNegative.value.textContent = q(snap(r.negativeQ))
      rNegativeRotated.value.textContent = q([0, ...snap(r.rotatedByNegative)])
      rQ2.value.textContent = q(snap(c.q2))
      rComposed.value.textContent = q(snap(c.composed))
      rInTurn.value.textContent = vector(c.inTurn)
      rInOneGo.value.textContent = vector(c.inOneGo)
      rMatrices.value.textContent = vector(c.throughMatrices)
      rComposedOther.value.textContent = q(snap(c.composedOtherOrder))
      rOtherOrder.value.textContent = vector(c.otherOrder)
      orderVerdict.textContent = orderMatters ? t('orderMatters') : t('orderSame')
    },
  }
}
