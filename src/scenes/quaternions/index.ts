/**
 * #/quaternions: the quaternion lab (lecture, "Kwaterniony"; DIGEST.md §7).
 *
 * Two parts, one state: the algebra (a calculator for qa and qb with the product worked step by step as the slide
 * does it, its matrix form, the other operations and the i, j, k table) and the rotation q p q⁻¹ in 3D (axis,
 * angle, point, the lecture's matrix, the double cover and composition). Pure logic lives in parse.ts (text ↔
 * quaternion), algebra.ts (the derived numbers), format.ts (numbers and TeX) and state.ts (the URL codec).
 */
import type { SceneDefinition, SceneInstance } from '../../app/scene'
import { translator, type Lang, type Translate } from '../../app/i18n'
import { DisposeBag } from '../../render/dispose'
import { button, checkbox, el, textField, type FieldHandle, type ParseResult } from '../../ui/controls'
import { renderFormula } from '../../ui/formula'
import { quat } from '../../math'
import {
  compositionReadout,
  DEGREES,
  formatUnitProduct,
  MATRIX_PRODUCT_MULTIPLICATIONS,
  operations,
  productSteps,
  QUATERNION_PRODUCT_MULTIPLICATIONS,
  rotationReadout,
  snap,
  unitProduct,
  UNIT_NAMES,
  UNIT_QUATERNIONS,
  type UnitName,
} from './algebra'
import {
  displayHamilton,
  displayNumber,
  displayQuaternion,
  displayVector,
  productMatrixTex,
  productTex,
} from './format'
import {
  exactNumberText,
  formatHamilton,
  MAX_COMPONENT,
  parseQuaternion,
  parseScalar,
  type Parsed,
} from './parse'
import {
  ANGLE_LIMIT_DEGREES,
  decode,
  defaults,
  encode,
  LAMBDA_LIMIT,
  POINT_LIMIT,
  type Part,
  type State,
} from './state'
import { strings } from './strings'
import './quaternions.css'
import { createRotationView, CSS_COLORS, type RotationView } from './view'

type Key = keyof (typeof strings)['en']

/** "q_a" → q<sub>a</sub>: the lecture's subscripts, as DOM nodes (never HTML). */
function rich(text: string): (Node | string)[] {
  const out: (Node | string)[] = []
  let last = 0
  for (const match of text.matchAll(/([a-zA-Zλ])_([a-z0-9])/g)) {
    const at = match.index ?? 0
    out.push(text.slice(last, at) + match[1], el('sub', { text: match[2] }))
    last = at + match[0].length
  }
  out.push(text.slice(last))
  return out
}

/** Turns a parser error into a sentence in the UI language (never repeating the typed text). */
function errorMessage(
  t: Translate<Key>,
  parsed: Exclude<Parsed<unknown>, { ok: true }>,
  lang: Lang,
  number = false,
): string {
  const e = parsed.error
  const n = (v: number): string =>
    Math.abs(v) >= 1e5 || (v !== 0 && Math.abs(v) < 1e-3) ? formatPower(v) : displayNumber(v, lang)
  let message: string
  switch (e.code) {
    case 'tooLong':
      message = t('error.tooLong', { max: e.max })
      break
    case 'badCharacter':
      message = t(number ? 'error.badCharacterNumber' : 'error.badCharacter', { character: e.character })
      break
    case 'notANumber':
    case 'emptyPart':
      message = number ? t('error.notANumberSingle') : t(`error.${e.code}`, { part: e.part })
      break
    case 'tooLarge':
      message = t('error.tooLarge', { max: n(e.max) })
      break
    case 'tooSmall':
      message = t('error.tooSmall', { min: n(e.min) })
      break
    case 'wrongCount':
      message = t('error.wrongCount', { expected: e.expected, found: e.found })
      break
    case 'duplicateUnit':
      message = t('error.duplicateUnit', { unit: e.unit })
      break
    case 'missingOperator':
      message = t('error.missingOperator', { term: e.term })
      break
    case 'badTerm':
      message = t('error.badTerm', { term: e.term })
      break
    case 'outOfRange':
      message = t('error.outOfRange', { min: n(e.min), max: n(e.max) })
      break
    case 'badPairs':
      message = t('error.badPairs')
      break
    default:
      message = t('error.empty')
  }
  const hint = parsed.decimalCommaHint && lang === 'pl' && !number ? ` ${t('decimalCommaHint')}` : ''
  return `${message}${hint} ${t('keep')}`
}

/** 1000000 → "10⁶", 0.000001 → "10⁻⁶" (the limits are powers of ten). */
function formatPower(value: number): string {
  const exponent = Math.round(Math.log10(Math.abs(value)))
  const digits = String(exponent).replace(/./g, (ch) => '⁻⁰¹²³⁴⁵⁶⁷⁸⁹'['-0123456789'.indexOf(ch)])
  return `${value < 0 ? '\u2212' : ''}10${digits}`
}

/** A number field's text: exact, short, in the UI language. */
/** Play turns θ by this much a second: a full turn in 8 s, slow enough to follow on a projector. */
const PLAY_DEGREES_PER_SECOND = 45

const fieldNumber = (value: number, lang: Lang): string =>
  exactNumberText(Number(value.toPrecision(12)), lang)

const definition: SceneDefinition<State> = {
  id: 'quaternions',
  defaults,
  decode,
  encode,
  mount(context, initial) {
    const lang = context.lang
    const t: Translate<Key> = translator(strings, lang)
    const bag = new DisposeBag()
    const state: State = structuredClone(initial)
    const fields = new Map<string, FieldHandle<unknown>>()
    const register = <T>(name: string, field: FieldHandle<T>): FieldHandle<T> => {
      fields.set(name, field as FieldHandle<unknown>)
      field.element.dataset.field = name
      return field
    }
    const q = (v: ArrayLike<number>): string => displayQuaternion(v, lang)
    const vector = (v: ArrayLike<number>): string => displayVector(snap(v), lang)

    // ----- layout -----
    const tabs = el('div', { className: 'row quat-tabs', attrs: { role: 'group', 'aria-label': t('parts') } })
    const algebra = el('section', {
      className: 'quat-part quat-algebra',
      attrs: { 'aria-label': t('partAlgebra') },
    })
    const rotation = el('section', {
      className: 'quat-part quat-rotation',
      attrs: { 'aria-label': t('partRotation') },
    })
    const lab = el('div', { className: 'quat-lab' }, [tabs, algebra, rotation])
    context.root.append(lab)
    const partButtons: Record<Part, HTMLButtonElement> = {
      algebra: button(t('partAlgebra'), () => setPart('algebra'), { 'aria-pressed': 'false' }),
      rotation: button(t('partRotation'), () => setPart('rotation'), { 'aria-pressed': 'false' }),
    }
    tabs.append(partButtons.algebra, partButtons.rotation)

    // ----- the calculator: qa and qb -----
    const quaternionInput = (
      name: 'qa' | 'qb',
      label: string,
    ): { text: FieldHandle<number[]>; components: FieldHandle<number>[] } => {
      const zeroMessage = t('zeroQuaternion')
      const text = register(
        name,
        textField<number[]>({
          label,
          value: state[name],
          format: (value) => formatHamilton(value, lang),
          parse: (input): ParseResult<number[]> => {
            const parsed = parseQuaternion(input)
            if (!parsed.ok) return { ok: false, message: errorMessage(t, parsed, lang) }
            if (parsed.value.every((c) => c === 0)) return { ok: false, message: zeroMessage }
            return { ok: true, value: parsed.value }
          },
          onChange: (value) => {
            state[name] = [...value]
            components.forEach((field, i) => field.set(value[i]))
            update()
          },
          className: 'quat-text',
          inputAttrs: { size: '22', 'aria-describedby': 'quat-input-help' },
        }),
      )
      text.element.querySelector('label')?.replaceChildren(...rich(label))
      const components = ['s', 'x', 'y', 'z'].map((component, index) =>
        register(
          `${name}.${component}`,
          textField<number>({
            label: component,
            value: state[name][index],
            format: (value) => fieldNumber(value, lang),
            parse: (input): ParseResult<number> => {
              const parsed = parseScalar(input)
              if (!parsed.ok) return { ok: false, message: errorMessage(t, parsed, lang, true) }
              const next = [...state[name]]
              next[index] = parsed.value
              if (next.every((c) => c === 0)) return { ok: false, message: zeroMessage }
              return { ok: true, value: parsed.value }
            },
            onChange: (value) => {
              state[name][index] = value
              text.set(state[name])
              update()
            },
            className: 'quat-component',
            inputAttrs: {
              inputmode: 'decimal',
              size: '6',
              'aria-label': t('component', { name: component, q: name }),
            },
          }),
        ),
      )
      return { text, components }
    }
    const inputA = quaternionInput('qa', 'q_a =')
    const inputB = quaternionInput('qb', 'q_b =')
    const inputBlock = (input: {
      text: FieldHandle<number[]>
      components: FieldHandle<number>[]
    }): HTMLElement =>
      el('div', { className: 'quat-input' }, [
        input.text.element,
        el(
          'div',
          { className: 'row quat-components' },
          input.components.map((f) => f.element),
        ),
      ])

    // ----- the two products -----
    const productBlock = (
      names: readonly [string, string],
    ): {
      element: HTMLElement
      result: HTMLElement
      hamilton: HTMLElement
      steps: HTMLElement
      matrix: HTMLElement
      lastTex: { steps: string; matrix: string }
    } => {
      const label = `q_${names[0]}q_${names[1]}`
      const result = el('output', {
        className: 'quat-result mono',
        attrs: { 'data-product': names.join('') },
      })
      const hamilton = el('div', { className: 'quat-hamilton mono' })
      const steps = el('div', { className: 'quat-steps' })
      const matrix = el('div', { className: 'quat-matrix-form' })
      const element = el('div', { className: 'quat-product' }, [
        el('h3', {}, rich(t('productHeading', { product: label }))),
        el('div', { className: 'quat-result-line' }, [
          el('span', { className: 'quat-result-name' }, [...rich(label), ' =']),
          result,
        ]),
        hamilton,
        el('h4', {}, rich(t('stepByStep'))),
        steps,
        el('h4', { text: t('matrixForm') }),
        matrix,
      ])
      return { element, result, hamilton, steps, matrix, lastTex: { steps: '', matrix: '' } }
    }
    const productAB = productBlock(['a', 'b'])
    const productBA = productBlock(['b', 'a'])
    const commutator = el('p', { className: 'quat-commutator' })

    // ----- the other operations -----
    const lambdaField = register(
      'lambda',
      textField<number>({
        label: t('lambda'),
        value: state.lambda,
        format: (value) => fieldNumber(value, lang),
        parse: (input) => {
          const parsed = parseScalar(input, { min: -LAMBDA_LIMIT, max: LAMBDA_LIMIT, allowTiny: true })
          return parsed.ok ? parsed : { ok: false, message: errorMessage(t, parsed, lang, true) }
        },
        onChange: (value) => {
          state.lambda = value
          update()
        },
        className: 'quat-lambda',
        inputAttrs: { inputmode: 'decimal', size: '5' },
      }),
    )
    const operationRows: { key: string; formula: HTMLElement; value: HTMLElement; row: HTMLElement }[] = []
    const operationRow = (key: string, name: string, formula: (Node | string)[] = []): HTMLElement => {
      const formulaCell = el('td', { className: 'quat-op-formula' }, formula)
      const value = el('td', { className: 'mono quat-op-value' })
      const row = el('tr', { attrs: { 'data-op': key } }, [
        el('th', { attrs: { scope: 'row' }, text: name }),
        formulaCell,
        value,
      ])
      operationRows.push({ key, formula: formulaCell, value, row })
      return row
    }
    const operationsTable = el('table', { className: 'data quat-operations' }, [
      el('thead', {}, [
        el('tr', {}, [
          el('th', { text: t('operation') }),
          el('th', { text: '' }),
          el('th', { text: t('result') }),
        ]),
      ]),
      el('tbody', {}, [
        operationRow('sum', t('sum'), rich('q_a + q_b')),
        operationRow('difference', t('difference'), rich('q_a − q_b')),
        operationRow('scaled', t('scalarMultiple'), [lambdaField.element, ...rich(' λ q_a')]),
        operationRow('conjugateA', t('conjugate'), rich('q_a* = [s, −v]')),
        operationRow('conjugateB', t('conjugate'), rich('q_b*')),
        operationRow('normA', t('norm'), rich('|q_a| = √(s² + ‖v‖²)')),
        operationRow('normB', t('norm'), rich('|q_b|')),
        operationRow('normProduct', t('norm'), rich(t('normProperty'))),
        operationRow('normalizedA', t('normalized'), rich('q_a / |q_a|')),
        operationRow('normalizedB', t('normalized'), rich('q_b / |q_b|')),
        operationRow('inverseA', t('inverse'), rich('q_a⁻¹ = q_a* / |q_a|²')),
        operationRow('inverseB', t('inverse'), rich('q_b⁻¹ = q_b* / |q_b|²')),
        operationRow('checkInverseA', t('inverseCheck'), rich('q_a q_a⁻¹')),
      ]),
    ])
    const opValue = (key: string): HTMLElement => operationRows.find((r) => r.key === key)!.value

    // ----- the i, j, k table -----
    const explanation = el('p', { className: 'quat-explanation', attrs: { 'aria-live': 'polite' } })
    const loadButtonHolder = el('div', { className: 'row' })
    let selectedCell: { row: UnitName; column: UnitName } | null = null
    const cellButtons: HTMLButtonElement[] = []
    const explain = (row: UnitName, column: UnitName): void => {
      selectedCell = { row, column }
      for (const b of cellButtons)
        b.setAttribute('aria-pressed', String(b.dataset.cell === `${row}${column}`))
      const product = formatUnitProduct(unitProduct(row, column))
      const reverse = formatUnitProduct(unitProduct(column, row))
      const text =
        row === '1' || column === '1'
          ? t('explainOne', { a: row, b: column, p: product })
          : row === column
            ? t('explainSquare', { a: row })
            : t('explainPair', { a: row, b: column, p: product, q: reverse })
      explanation.textContent = text
      const label = t('loadIntoCalculator', { a: row, b: column })
      const load = button(label, () => {
        state.qa = [...UNIT_QUATERNIONS[row]]
        state.qb = [...UNIT_QUATERNIONS[column]]
        syncFields()
        update()
      })
      load.replaceChildren(...rich(label))
      loadButtonHolder.replaceChildren(load)
    }
    const unitTable = el('table', { className: 'data quat-units' }, [
      el('caption', { text: t('tableCaption') }),
      el('thead', {}, [
        el('tr', {}, [
          el('th', { text: '·' }),
          ...UNIT_NAMES.map((u) => el('th', { text: u, attrs: { scope: 'col' } })),
        ]),
      ]),
      el(
        'tbody',
        {},
        UNIT_NAMES.map((row) =>
          el('tr', {}, [
            el('th', { text: row, attrs: { scope: 'row' } }),
            ...UNIT_NAMES.map((column) => {
              const product = formatUnitProduct(unitProduct(row, column))
              const b = button(product, () => explain(row, column), {
                'aria-pressed': 'false',
                'aria-label': `${row} · ${column} = ${product}`,
                class: product.startsWith('\u2212') ? 'quat-unit negative' : 'quat-unit',
              })
              b.dataset.cell = `${row}${column}`
              cellButtons.push(b)
              return el('td', {}, [b])
            }),
          ]),
        ),
      ),
    ])

    algebra.append(
      el('h2', { text: t('calculator') }),
      el('div', { className: 'quat-inputs' }, [inputBlock(inputA), inputBlock(inputB)]),
      el('p', { className: 'quat-help', text: t('inputHelp'), attrs: { id: 'quat-input-help' } }),
      el('div', { className: 'quat-products' }, [productAB.element, productBA.element]),
      commutator,
      el('div', { className: 'quat-lower' }, [
        el('div', { className: 'quat-ops' }, [
          el('h3', { text: t('operations') }),
          el('div', { className: 'quat-scroll' }, [operationsTable]),
        ]),
        el('div', { className: 'quat-table' }, [
          el('h3', { text: t('table') }),
          el('p', { className: 'mono quat-table-intro', text: t('tableIntro') }),
          el('div', { className: 'quat-scroll' }, [unitTable]),
          explanation,
          loadButtonHolder,
        ]),
      ]),
      el('p', { className: 'note' }, [el('strong', { text: t('noteLabel') }), t('unitNote')]),
      el('details', { className: 'quat-history' }, [
        el('summary', { text: t('history') }),
        el('p', { text: t('historyText') }),
      ]),
    )

    // ----- the rotation part -----
    const viewElement = el('div', {
      className: 'view quat-view',
      attrs: { tabindex: '0', role: 'img', 'aria-label': t('view') },
    })
    const swatch = (color: string, text: string): HTMLElement =>
      el('span', { className: 'quat-legend-item' }, [
        el('span', { className: 'quat-swatch', attrs: { style: `background:${color}` } }),
        text,
      ])
    const compositionLegend = el('span', { className: 'quat-legend-composition' }, [
      swatch(CSS_COLORS.composed, t('legendComposed')),
      swatch(CSS_COLORS.otherOrder, t('legendOtherOrder')),
    ])
    viewElement.append(
      el('div', { className: 'view-overlay quat-legend' }, [
        swatch(CSS_COLORS.point, t('legendPoint')),
        swatch(CSS_COLORS.rotated, t('legendRotated')),
        swatch(CSS_COLORS.inverse, t('legendInverse')),
        swatch(CSS_COLORS.axis, t('legendAxis')),
        compositionLegend,
      ]),
      el('div', { className: 'view-overlay quat-drag-hint', text: t('dragHint') }),
    )
    const panel = el('div', { className: 'panel quat-panel' })
    const layout = el('div', { className: 'scene-layout quat-rotation-layout' }, [viewElement, panel])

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

    const vectorFields = (
      name: 'axis' | 'point' | 'axis2',
      componentLabel: Key,
      options: { min: number; max: number; direction: boolean },
    ): FieldHandle<number>[] =>
      ['x', 'y', 'z'].map((component, index) =>
        register(
          `${name}.${component}`,
          textField<number>({
            label: component,
            value: state[name][index],
            format: (value) => (options.direction ? displayNumber(value, lang) : fieldNumber(value, lang)),
            parse: (input): ParseResult<number> => {
              const parsed = parseScalar(input, {
                min: options.min,
                max: options.max,
                allowTiny: !options.direction,
              })
              if (!parsed.ok) return { ok: false, message: errorMessage(t, parsed, lang, true) }
              if (options.direction) {
                const next = [...state[name]]
                next[index] = parsed.value
                if (Math.hypot(...next) < 1e-6) return { ok: false, message: t('zeroAxis') }
              }
              return { ok: true, value: parsed.value }
            },
            onChange: (value) => {
              const next = [...state[name]]
              next[index] = value
              state[name] = options.direction ? normalizedVector(next) : next
              syncVector(name)
              update()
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
    const normalizedVector = (v: number[]): number[] => {
      const n = Math.hypot(...v)
      return v.map((c) => c / n)
    }
    const axisFields = vectorFields('axis', 'axisComponent', {
      min: -MAX_COMPONENT,
      max: MAX_COMPONENT,
      direction: true,
    })
    const pointFields = vectorFields('point', 'pointComponent', {
      min: -POINT_LIMIT,
      max: POINT_LIMIT,
      direction: false,
    })
    const axis2Fields = vectorFields('axis2', 'axisComponent', {
      min: -MAX_COMPONENT,
      max: MAX_COMPONENT,
      direction: true,
    })
    const syncVector = (name: 'axis' | 'point' | 'axis2'): void => {
      const list = name === 'axis' ? axisFields : name === 'point' ? pointFields : axis2Fields
      list.forEach((field, i) => field.set(state[name][i]))
    }

    const angleInput = (
      name: 'thetaDegrees' | 'theta2Degrees',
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
      slider.value = String(state[name])
      const field = register(
        name === 'thetaDegrees' ? 'theta' : 'theta2',
        textField<number>({
          label,
          value: state[name],
          format: (value) => fieldNumber(value, lang),
          parse: (input) => {
            const parsed = parseScalar(input, {
              min: -ANGLE_LIMIT_DEGREES,
              max: ANGLE_LIMIT_DEGREES,
              allowTiny: true,
            })
            return parsed.ok ? parsed : { ok: false, message: errorMessage(t, parsed, lang, true) }
          },
          onChange: (value) => {
            state[name] = value
            slider.value = String(value)
            update()
          },
          className: 'quat-angle',
          inputAttrs: { inputmode: 'decimal', size: '6' },
        }),
      )
      field.input.after(el('span', { className: 'unit', text: '°' }))
      bag.listen(slider, 'input', () => {
        state[name] = Number(slider.value)
        field.set(state[name])
        update()
      })
      field.element.append(slider)
      return { field, slider, element: field.element }
    }
    const angle1 = angleInput('thetaDegrees', t('angle'))
    const angle2 = angleInput('theta2Degrees', t('angle2'))

    const axisPreset = (label: string, axis: number[], target: 'axis' | 'axis2'): HTMLButtonElement =>
      button(label, () => {
        state[target] = normalizedVector(axis)
        syncVector(target)
        update()
      })
    const axisPresetRow = (target: 'axis' | 'axis2'): HTMLElement =>
      el('div', { className: 'row quat-axis-presets' }, [
        el('span', { text: t('axisPresets') }),
        axisPreset('x', [1, 0, 0], target),
        axisPreset('y', [0, 1, 0], target),
        axisPreset('z', [0, 0, 1], target),
        axisPreset('(1, 1, 1)', [1, 1, 1], target),
      ])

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
    const compositionToggle = checkbox(t('showComposition'), state.showComposition, (checked) => {
      state.showComposition = checked
      update()
    })

    const fieldRow = (label: string, list: FieldHandle<number>[]): HTMLElement =>
      el('fieldset', { className: 'quat-vector' }, [
        el('legend', {}, rich(label)),
        el(
          'div',
          { className: 'row' },
          list.map((f) => f.element),
        ),
      ])

    panel.append(
      el('h2', { text: t('rotation') }),
      fieldRow(t('axis'), axisFields),
      axisPresetRow('axis'),
      angle1.element,
      fieldRow(t('point'), pointFields),
      el('div', { className: 'quat-readouts' }, [rq.element, rp.element, rRotated.element, rInverse.element]),
      el('h3', { text: t('matrix') }),
      matrixGrid,
      rMatrixPoint.element,
      el('h3', { text: t('doubleCover') }),
      el('div', { className: 'quat-readouts' }, [rNegative.element, rNegativeRotated.element]),
    )

    const compositionCard = el('div', { className: 'panel quat-composition' }, [
      el('h2', {}, rich(t('composition'))),
      el('p', { className: 'quat-q1', text: t('q1IsQ') }),
      fieldRow(t('axis2'), axis2Fields),
      axisPresetRow('axis2'),
      angle2.element,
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
    ])
    rotation.append(layout)
    layout.replaceChildren(el('div', { className: 'quat-left' }, [viewElement, compositionCard]), panel)

    const view: RotationView = createRotationView(
      context.renderer,
      viewElement,
      layout,
      { point: 'p', rotated: 'qpq⁻¹', inverse: 'q⁻¹pq', axis: 'v̂', composed: 'q₂q₁', otherOrder: 'q₁q₂' },
      bag,
      (axis) => {
        state.axis = axis
        syncVector('axis')
        update()
      },
    )

    // ----- keeping the screen in step with the state -----
    const syncFields = (): void => {
      inputA.text.set(state.qa)
      inputB.text.set(state.qb)
      inputA.components.forEach((f, i) => f.set(state.qa[i]))
      inputB.components.forEach((f, i) => f.set(state.qb[i]))
      lambdaField.set(state.lambda)
      syncVector('axis')
      syncVector('point')
      syncVector('axis2')
      angle1.field.set(state.thetaDegrees)
      angle1.slider.value = String(state.thetaDegrees)
      angle2.field.set(state.theta2Degrees)
      angle2.slider.value = String(state.theta2Degrees)
      compositionToggle.input.checked = state.showComposition
    }

    let snapshot: Record<string, unknown> = {}
    const formula = (
      target: HTMLElement,
      cache: { steps: string; matrix: string },
      key: 'steps' | 'matrix',
      tex: string,
    ): void => {
      // KaTeX loads on first use: not at all while only the rotation part is shown.
      if (cache[key] === tex || state.part !== 'algebra') return
      cache[key] = tex
      renderFormula(target, tex, true).catch(() => {
        target.textContent = tex
      })
    }

    const renderAlgebra = (): void => {
      const ab = productSteps(state.qa, state.qb)
      const ba = productSteps(state.qb, state.qa)
      for (const [block, steps, names, second] of [
        [productAB, ab, ['a', 'b'], state.qb],
        [productBA, ba, ['b', 'a'], state.qa],
      ] as const) {
        block.result.textContent = q(steps.product)
        block.hamilton.textContent = `= ${displayHamilton(steps.product, lang)}`
        formula(block.steps, block.lastTex, 'steps', productTex(steps, names, lang))
        formula(
          block.matrix,
          block.lastTex,
          'matrix',
          productMatrixTex(quat.productMatrix(steps.a), second, steps.product, lang),
        )
      }
      const ops = operations(state.qa, state.qb, state.lambda)
      commutator.replaceChildren(...rich(t('notCommutative', { difference: q(ops.commutator) })))
      const maybe = (m: { ok: true; value: number[] } | { ok: false }): string =>
        m.ok ? q(m.value) : t('noInverse')
      const normText = (n2: number, n: number): string =>
        Number.isInteger(n2) && n2 < 1e9 && !Number.isInteger(n)
          ? `√${n2} = ${displayNumber(n, lang)}`
          : displayNumber(n, lang)
      opValue('sum').textContent = q(ops.sum)
      opValue('difference').textContent = q(ops.difference)
      opValue('scaled').textContent = q(ops.scaled)
      opValue('conjugateA').textContent = q(ops.conjugateA)
      opValue('conjugateB').textContent = q(ops.conjugateB)
      opValue('normA').textContent = normText(ops.normSquaredA, ops.normA)
      opValue('normB').textContent = normText(ops.normSquaredB, ops.normB)
      opValue('normProduct').textContent =
        `${displayNumber(ops.normOfProduct, lang)} = ${displayNumber(ops.productOfNorms, lang)}`
      opValue('normalizedA').textContent = maybe(ops.normalizedA)
      opValue('normalizedB').textContent = maybe(ops.normalizedB)
      const inverseText = (m: typeof ops.inverseA, conjugate: number[], n2: number): string =>
        m.ok && Number.isInteger(n2) && n2 !== 1 && conjugate.every(Number.isInteger)
          ? `${q(conjugate)} / ${displayNumber(n2, lang)} = ${q(m.value)}`
          : maybe(m)
      opValue('inverseA').textContent = inverseText(ops.inverseA, ops.conjugateA, ops.normSquaredA)
      opValue('inverseB').textContent = inverseText(ops.inverseB, ops.conjugateB, ops.normSquaredB)
      opValue('checkInverseA').textContent = ops.checkInverseA.ok
        ? q(snapRelative(ops.checkInverseA.value))
        : t('noInverse')
      snapshot = {
        ...snapshot,
        qa: [...state.qa],
        qb: [...state.qb],
        products: { ab: ab.product, ba: ba.product },
        productsText: { ab: productAB.result.textContent, ba: productBA.result.textContent },
        steps: {
          ab: { scalar: ab.scalar, dot: ab.dot, cross: ab.cross, vector: ab.vector },
          ba: { scalar: ba.scalar, dot: ba.dot, cross: ba.cross, vector: ba.vector },
        },
        operations: ops,
      }
    }

    const renderRotation = (): void => {
      const r = rotationReadout(state.axis, state.thetaDegrees * DEGREES, state.point)
      rq.value.textContent = q(snap(r.q))
      rp.value.textContent = q(r.pure)
      rRotated.value.textContent = q([0, ...snap(r.rotated)])
      rInverse.value.textContent = q([0, ...snap(r.rotatedInverse)])
      matrixGrid.replaceChildren(...snap(r.matrix).map((v) => el('span', { text: displayNumber(v, lang) })))
      rMatrixPoint.value.textContent = vector(r.matrixTimesPoint)
      rNegative.value.textContent = q(snap(r.negativeQ))
      rNegativeRotated.value.textContent = q([0, ...snap(r.rotatedByNegative)])
      const q2 = quat.fromAxisAngle(state.axis2, state.theta2Degrees * DEGREES)
      const c = compositionReadout(r.q, q2, state.point)
      rQ2.value.textContent = q(snap(q2))
      rComposed.value.textContent = q(snap(c.composed))
      rInTurn.value.textContent = vector(c.inTurn)
      rInOneGo.value.textContent = vector(c.inOneGo)
      rMatrices.value.textContent = vector(c.throughMatrices)
      rComposedOther.value.textContent = q(snap(c.composedOtherOrder))
      rOtherOrder.value.textContent = vector(c.otherOrder)
      const apart = Math.hypot(
        c.inOneGo[0] - c.otherOrder[0],
        c.inOneGo[1] - c.otherOrder[1],
        c.inOneGo[2] - c.otherOrder[2],
      )
      // 1e-9: far below what the screen shows (4 decimals), far above float64 noise (~1e-16).
      orderVerdict.textContent = apart > 1e-9 ? t('orderMatters') : t('orderSame')
      compositionLegend.hidden = !state.showComposition
      view.update({
        axis: r.axis,
        thetaRadians: r.thetaRadians,
        point: state.point,
        rotated: r.rotated,
        rotatedInverse: r.rotatedInverse,
        composition: { show: state.showComposition, inOneGo: c.inOneGo, otherOrder: c.otherOrder },
      })
      snapshot = { ...snapshot, rotation: r, composition: c, orderMatters: apart > 1e-9 }
    }

    const setPart = (part: Part): void => {
      if (part === 'algebra') stop()
      state.part = part
      update()
      partButtons[part].focus()
    }

    function update(report = true): void {
      for (const part of ['algebra', 'rotation'] as const)
        partButtons[part].setAttribute('aria-pressed', String(state.part === part))
      algebra.hidden = state.part !== 'algebra'
      // The rotation part (and its 3D view) leaves the page while the algebra is shown: a hidden .view would be
      // an invisible canvas for anyone looking for the scene's view, and the renderer skips detached views.
      if (state.part === 'rotation') {
        if (!rotation.isConnected) lab.append(rotation)
      } else rotation.remove()
      try {
        renderAlgebra()
        renderRotation()
      } catch (error) {
        // Every input is validated before it reaches the state, so this is a bug: keep the last good screen.
        console.warn('quaternions: could not compute', error)
      }
      context.renderer.requestRender()
      if (report) context.stateChanged(structuredClone(state))
    }

    // ----- play: θ turns on its own (space), for the lecture -----
    let stopPlaying: (() => void) | null = null
    const playButton = button(t('play'), () => togglePlay(), { 'aria-pressed': 'false', class: 'quat-play' })
    angle1.field.element.append(playButton)
    const stop = (): void => {
      if (!stopPlaying) return
      stopPlaying()
      stopPlaying = null
      playButton.setAttribute('aria-pressed', 'false')
      playButton.textContent = t('play')
      context.stateChanged(structuredClone(state)) // the URL once at the end, not every frame
    }
    bag.add(stop)
    const togglePlay = (): void => {
      if (stopPlaying) {
        stop()
        return
      }
      if (state.part !== 'rotation') state.part = 'rotation'
      playButton.setAttribute('aria-pressed', 'true')
      playButton.textContent = t('pause')
      stopPlaying = context.renderer.animate((deltaSeconds) => {
        let theta = state.thetaDegrees + PLAY_DEGREES_PER_SECOND * deltaSeconds
        if (theta > ANGLE_LIMIT_DEGREES) theta -= ANGLE_LIMIT_DEGREES // 360° is the identity rotation again
        state.thetaDegrees = Math.round(theta * 10) / 10
        angle1.field.set(state.thetaDegrees)
        angle1.slider.value = String(state.thetaDegrees)
        update(false)
      })
    }

    // ----- presets and keys -----
    const presets: { label: Key; apply(s: State): void }[] = [
      {
        label: 'presetSlide',
        apply: (s) => Object.assign(s, { part: 'algebra', qa: [2, -2, 3, -4], qb: [1, -2, 5, -6] }),
      },
      {
        label: 'presetUnits',
        apply: (s) => Object.assign(s, { part: 'algebra', qa: [0, 1, 0, 0], qb: [0, 0, 1, 0] }),
      },
      {
        label: 'presetCyclic',
        apply: (s) =>
          Object.assign(s, {
            part: 'rotation',
            axis: normalizedVector([1, 1, 1]),
            thetaDegrees: 120,
            point: [1, 0, 0],
          }),
      },
      {
        label: 'presetQuarter',
        apply: (s) =>
          Object.assign(s, { part: 'rotation', axis: [0, 0, 1], thetaDegrees: 90, point: [1, 0, 0.5] }),
      },
      {
        label: 'presetHalf',
        apply: (s) =>
          Object.assign(s, { part: 'rotation', axis: [1, 0, 0], thetaDegrees: 180, point: [0.5, 1, 0] }),
      },
      {
        label: 'presetCompose',
        apply: (s) =>
          Object.assign(s, {
            part: 'rotation',
            axis: [1, 0, 0],
            thetaDegrees: 90,
            axis2: [0, 1, 0],
            theta2Degrees: 90,
            point: [0, 0.6, 0.8],
            showComposition: true,
          }),
      },
      {
        label: 'presetFullTurn',
        apply: (s) =>
          Object.assign(s, { part: 'rotation', axis: [0, 0, 1], thetaDegrees: 360, point: [1, 0, 0] }),
      },
    ]

    const instance: SceneInstance = {
      presets: presets.map((p) => t(p.label).replace(/q_a/g, 'qa').replace(/q_b/g, 'qb')),
      applyPreset(index) {
        const preset = presets[index]
        if (!preset) return
        stop()
        preset.apply(state)
        syncFields()
        update()
      },
      togglePlay,
      step(direction) {
        if (state.part !== 'rotation') return
        stop()
        state.thetaDegrees = Math.max(
          -ANGLE_LIMIT_DEGREES,
          Math.min(ANGLE_LIMIT_DEGREES, state.thetaDegrees + 5 * direction),
        )
        syncFields()
        update()
      },
      shortcuts: [
        { key: 'a', label: t('shortcutAlgebra') },
        { key: 'r', label: t('shortcutRotation') },
        { key: '← →', label: t('shortcutAngle') },
      ],
      onKey(event) {
        if (event.key === 'a' || event.key === 'r') {
          setPart(event.key === 'a' ? 'algebra' : 'rotation')
          return true
        }
        return false
      },
      inspect() {
        const errors: Record<string, string> = {}
        for (const [name, field] of fields) {
          const message = field.element.querySelector('.field-error')?.textContent
          if (message) errors[name] = message
        }
        return JSON.parse(
          JSON.stringify({
            state,
            ...snapshot,
            errors,
            selectedCell,
            dragging: view.dragging,
            knob: view.knobClientPosition(),
          }),
        )
      },
      dispose() {
        bag.dispose()
        context.root.replaceChildren()
      },
    }
    update()
    return instance
  },
}

/** Rounding noise in a result of unit size (qa qa⁻¹ = [1, 1e-17, …]) shows as 0. */
function snapRelative(values: readonly number[]): number[] {
  const scale = Math.max(...values.map(Math.abs))
  return values.map((v) => (Math.abs(v) < 1e-12 * scale ? 0 : v))
}

export default definition
