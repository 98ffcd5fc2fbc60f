/**
 * The quaternion lab's algebra part: the calculator for qa and qb (the side panel), the two products worked
 * step by step as the slide does it with their matrix form, the other operations and the i, j, k table (a cell
 * of the views: the part has no 3D view, so its figures take the views' room), and the notes on i, j, k.
 */
import { quat } from '../../math'
import { button, el, scrollBox, textField, type FieldHandle, type ParseResult } from '../../ui/controls'
import { renderFormula } from '../../ui/formula'
import {
  definitionTex,
  displayHamilton,
  displayNumber,
  displayQuaternion,
  productMatrixTex,
  productTex,
} from './format'
import { errorMessage, fieldNumber, rich, showInField, type Lab } from './fields'
import {
  denoiseAll,
  displaySteps,
  formatUnitProduct,
  operations,
  propertyChecks,
  type PropertyCheck,
  productSteps,
  unitProduct,
  UNIT_NAMES,
  UNIT_QUATERNIONS,
  type UnitName,
} from './model'
import { formatHamilton, parseQuaternion, parseScalar } from './parse'
import { LAMBDA_LIMIT, type QuaternionsState } from './state'

export interface AlgebraPanel {
  /** The figures: products, operations, the i, j, k table (for frame.views). */
  readonly cell: HTMLElement
  /** The calculator's inputs (for frame.controls). */
  readonly controls: HTMLElement
  /** The note on i, j, k and the history (for frame.notes). */
  readonly notes: HTMLElement[]
  /** Shows the state's quaternions in the fields (those not being typed in). */
  sync(state: QuaternionsState): void
  /** Recomputes the results; the formulas are typeset only while the part is shown. */
  update(state: QuaternionsState): void
  /** What inspect() reports of this part. */
  snapshot(): Record<string, unknown>
}

/** Rounding noise in a result of unit size (qa qa⁻¹ = [1, 1e-17, …]) shows as 0. */
function snapRelative(values: readonly number[]): number[] {
  const scale = Math.max(...values.map(Math.abs))
  return values.map((v) => (Math.abs(v) < 1e-12 * scale ? 0 : v))
}

export function createAlgebraPanel(lab: Lab): AlgebraPanel {
  const { t, lang, store, register } = lab
  const q = (v: ArrayLike<number>): string => displayQuaternion(v, lang)

  // ----- the calculator: qa and qb -----
  const quaternionInput = (
    name: 'qa' | 'qb',
    label: string,
  ): { text: FieldHandle<number[]>; components: FieldHandle<number>[]; element: HTMLElement } => {
    const zeroMessage = t('zeroQuaternion')
    const text = register(
      name,
      textField<number[]>({
        label,
        value: store.value[name],
        format: (value) => formatHamilton(value, lang),
        parse: (input): ParseResult<number[]> => {
          const parsed = parseQuaternion(input)
          if (!parsed.ok) return { ok: false, message: errorMessage(t, parsed, lang) }
          if (parsed.value.every((c) => c === 0)) return { ok: false, message: zeroMessage }
          return { ok: true, value: parsed.value }
        },
        onChange: (value) => store.set({ [name]: [...value] }),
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
          value: store.value[name][index],
          format: (value) => fieldNumber(value, lang),
          parse: (input): ParseResult<number> => {
            const parsed = parseScalar(input)
            if (!parsed.ok) return { ok: false, message: errorMessage(t, parsed, lang, true) }
            const next = [...store.value[name]]
            next[index] = parsed.value
            if (next.every((c) => c === 0)) return { ok: false, message: zeroMessage }
            return { ok: true, value: parsed.value }
          },
          onChange: (value) => {
            const next = [...store.value[name]]
            next[index] = value
            store.set({ [name]: next })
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
    const element = el('div', { className: 'quat-input' }, [
      text.element,
      el(
        'div',
        { className: 'row quat-components' },
        components.map((f) => f.element),
      ),
    ])
    return { text, components, element }
  }
  const inputA = quaternionInput('qa', 'q_a =')
  const inputB = quaternionInput('qb', 'q_b =')

  // ----- the two products -----
  const productBlock = (names: readonly [string, string]) => {
    const label = `q_${names[0]}q_${names[1]}`
    const result = el('output', { className: 'quat-result mono', attrs: { 'data-product': names.join('') } })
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
      value: store.value.lambda,
      format: (value) => fieldNumber(value, lang),
      parse: (input) => {
        const parsed = parseScalar(input, { min: -LAMBDA_LIMIT, max: LAMBDA_LIMIT, allowTiny: true })
        return parsed.ok ? parsed : { ok: false, message: errorMessage(t, parsed, lang, true) }
      },
      onChange: (value) => store.set({ lambda: value }),
      className: 'quat-lambda',
      inputAttrs: { inputmode: 'decimal', size: '5' },
    }),
  )
  const opValues = new Map<string, HTMLElement>()
  const operationRow = (key: string, name: string, formula: (Node | string)[] = []): HTMLElement => {
    const value = el('td', { className: 'mono quat-op-value' })
    opValues.set(key, value)
    return el('tr', { attrs: { 'data-op': key } }, [
      el('th', { attrs: { scope: 'row' }, text: name }),
      el('td', { className: 'quat-op-formula' }, formula),
      value,
    ])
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
      // [s; −v] in Polish, where the decimal comma takes the comma (as in every tuple of numbers).
      operationRow('conjugateA', t('conjugate'), rich(lang === 'pl' ? 'q_a* = [s; −v]' : 'q_a* = [s, −v]')),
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
  const opValue = (key: string): HTMLElement => opValues.get(key)!

  // ----- the i, j, k table -----
  const explanation = el('p', { className: 'quat-explanation', attrs: { 'aria-live': 'polite' } })
  const loadButtonHolder = el('div', { className: 'row' })
  let selectedCell: { row: UnitName; column: UnitName } | null = null
  const cellButtons: HTMLButtonElement[] = []
  const explain = (row: UnitName, column: UnitName): void => {
    selectedCell = { row, column }
    for (const b of cellButtons) b.setAttribute('aria-pressed', String(b.dataset.cell === `${row}${column}`))
    const product = formatUnitProduct(unitProduct(row, column))
    const reverse = formatUnitProduct(unitProduct(column, row))
    explanation.textContent =
      row === '1' || column === '1'
        ? t('explainOne', { a: row, b: column, p: product })
        : row === column
          ? t('explainSquare', { a: row })
          : t('explainPair', { a: row, b: column, p: product, q: reverse })
    const label = t('loadIntoCalculator', { a: row, b: column })
    const load = button(label, () =>
      store.set({ qa: [...UNIT_QUATERNIONS[row]], qb: [...UNIT_QUATERNIONS[column]] }),
    )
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

  // ----- the regions -----
  const controls = el(
    'section',
    { className: 'quat-part quat-algebra', attrs: { 'aria-label': t('partAlgebra') } },
    [
      el('h2', { text: t('calculator') }),
      el('div', { className: 'quat-inputs' }, [inputA.element, inputB.element]),
      el('p', { className: 'quat-help', text: t('inputHelp'), attrs: { id: 'quat-input-help' } }),
    ],
  )
  const cell = el(
    'section',
    {
      className: 'view-cell quat-algebra-cell',
      attrs: { 'aria-label': t('partAlgebra'), tabindex: '0' },
    },
    [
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
    ],
  )
  // ----- the notes: the definition, and the properties checked on the current qa and qb -----
  const definitionFormula = el('div', { className: 'quat-definition-formula' })
  const definition = el('section', { className: 'quat-definition' }, [
    el('h3', { text: t('definitionTitle') }),
    el('p', { text: t('definitionText') }),
    definitionFormula,
  ])
  const PROPERTY_TEX: Record<PropertyCheck['id'], string> = {
    conjugateA: 'q_a q_a^* = q_a^* q_a = |q_a|^2',
    conjugateB: 'q_b q_b^* = q_b^* q_b = |q_b|^2',
    conjugateProduct: '(q_a q_b)^* = q_b^* q_a^*',
    normProduct: '|q_a q_b|^2 = |q_a|^2 |q_b|^2',
    inverseProduct: '(q_a q_b)^{-1} = q_b^{-1} q_a^{-1}',
  }
  const propertyCells = new Map<PropertyCheck['id'], { sides: HTMLElement; check: HTMLElement }>()
  const propertyRows = (Object.keys(PROPERTY_TEX) as PropertyCheck['id'][]).map((id) => {
    const formulaCell = el('th', { attrs: { scope: 'row' } })
    void renderFormula(formulaCell, PROPERTY_TEX[id]).catch(() => {})
    const sides = el('td', { className: 'mono quat-property-sides' })
    const check = el('td', { className: 'quat-property-check' })
    propertyCells.set(id, { sides, check })
    return el('tr', { attrs: { 'data-property': id } }, [formulaCell, sides, check])
  })
  const properties = el('section', { className: 'quat-properties' }, [
    el('h3', {}, rich(t('propertiesTitle'))),
    scrollBox('quat-scroll', t('propertiesTitle').replace(/_/g, ''), [
      el('table', { className: 'data quat-property-table' }, [
        el('thead', {}, [
          el('tr', {}, [
            el('th', { text: t('propertyColumn') }),
            el('th', { text: t('sidesColumn') }),
            el('th', { text: t('checkColumn') }),
          ]),
        ]),
        el('tbody', {}, propertyRows),
      ]),
    ]),
  ])
  let lastDefinition = ''
  const notes = [
    definition,
    properties,
    el('p', { className: 'note' }, [el('strong', { text: t('noteLabel') }), t('unitNote')]),
    el('details', { className: 'quat-history' }, [
      el('summary', { text: t('history') }),
      el('p', { text: t('historyText') }),
    ]),
  ]

  const cellText = (id: PropertyCheck['id']): string => propertyCells.get(id)?.sides.textContent ?? ''

  // ----- state → screen -----
  let snapshot: Record<string, unknown> = {}
  const formula = (
    target: HTMLElement,
    cache: { steps: string; matrix: string },
    key: 'steps' | 'matrix',
    tex: string,
    shown: boolean,
  ): void => {
    // KaTeX loads on first use: not at all while only the rotation part is shown.
    if (cache[key] === tex || !shown) return
    cache[key] = tex
    renderFormula(target, tex, true).catch(() => {
      target.textContent = tex
    })
  }

  return {
    cell,
    controls,
    notes,
    sync(state) {
      showInField(inputA.text, state.qa)
      showInField(inputB.text, state.qb)
      inputA.components.forEach((f, i) => showInField(f, state.qa[i]))
      inputB.components.forEach((f, i) => showInField(f, state.qb[i]))
      showInField(lambdaField, state.lambda)
    },
    update(state) {
      const shown = state.part === 'algebra'
      // What the screen shows: the sums cleaned of rounding noise against |qa||qb| (the exact steps stay in inspect()).
      const exactAB = productSteps(state.qa, state.qb)
      const exactBA = productSteps(state.qb, state.qa)
      const ab = displaySteps(exactAB)
      const ba = displaySteps(exactBA)
      for (const [block, steps, names, second] of [
        [productAB, ab, ['a', 'b'], state.qb],
        [productBA, ba, ['b', 'a'], state.qa],
      ] as const) {
        block.result.textContent = q(steps.product)
        block.hamilton.textContent = `= ${displayHamilton(steps.product, lang)}`
        formula(block.steps, block.lastTex, 'steps', productTex(steps, names, lang), shown)
        formula(
          block.matrix,
          block.lastTex,
          'matrix',
          productMatrixTex(quat.productMatrix(steps.a), second, steps.product, lang),
          shown,
        )
      }
      const ops = operations(state.qa, state.qb, state.lambda)
      const operandScale = ops.normA * ops.normB
      commutator.replaceChildren(
        ...rich(t('notCommutative', { difference: q(denoiseAll(ops.commutator, operandScale)) })),
      )
      const definitionText = definitionTex(state.qa, lang)
      if (definitionText !== lastDefinition) {
        lastDefinition = definitionText
        renderFormula(definitionFormula, definitionText, true).catch(() => {
          definitionFormula.textContent = definitionText
        })
      }
      const checks = propertyChecks(state.qa, state.qb)
      const side = (v: number[] | number): string => (typeof v === 'number' ? displayNumber(v, lang) : q(v))
      for (const check of checks) {
        const cells = propertyCells.get(check.id)!
        const texts = check.sides.map(side)
        if (check.id === 'normProduct')
          texts[1] = `${displayNumber(ops.normSquaredA, lang)} · ${displayNumber(ops.normSquaredB, lang)} = ${texts[1]}`
        cells.sides.textContent = texts.join(' = ')
        cells.check.textContent = check.holds ? t('propertyHolds') : t('propertyFails')
        cells.check.className = `quat-property-check ${check.holds ? 'right' : 'wrong'}`
      }
      const maybe = (m: { ok: true; value: number[] } | { ok: false }): string =>
        m.ok ? q(m.value) : t('noInverse')
      const normText = (n2: number, n: number): string =>
        Number.isInteger(n2) && n2 < 1e9 && !Number.isInteger(n)
          ? `√${n2} = ${displayNumber(n, lang)}`
          : displayNumber(n, lang)
      const sumScale = Math.max(ops.normA, ops.normB)
      opValue('sum').textContent = q(denoiseAll(ops.sum, sumScale))
      opValue('difference').textContent = q(denoiseAll(ops.difference, sumScale))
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
        qa: [...state.qa],
        qb: [...state.qb],
        products: { ab: exactAB.product, ba: exactBA.product },
        properties: checks.map((c) => ({ id: c.id, holds: c.holds, sides: cellText(c.id) })),
        productsText: { ab: productAB.result.textContent, ba: productBA.result.textContent },
        steps: {
          ab: { scalar: exactAB.scalar, dot: exactAB.dot, cross: exactAB.cross, vector: exactAB.vector },
          ba: { scalar: exactBA.scalar, dot: exactBA.dot, cross: exactBA.cross, vector: exactBA.vector },
        },
        operations: ops,
      }
    },
    snapshot: () => ({ ...snapshot, selectedCell }),
  }
}
