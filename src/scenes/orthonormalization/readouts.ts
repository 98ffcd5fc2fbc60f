/**
 * What #/orthonormalization shows in words and numbers: the caption and the mirror warning in the band under the
 * view; ‖MᵀM − I‖ before and after, and det, as big readouts; and in the notes the recipe (pseudocode with the
 * current step), the erratum and the shear notes, and the tables that compare rows with columns and all repairs.
 */
import type { Lang, Translate } from '../../ui/i18n'
import type { SceneFrame } from '../../ui/scene-frame'
import { el } from '../../ui/controls'
import { formatNumber } from '../../ui/format'
import { DEG, mat3 } from '../../math'
import { COMPARED, frobeniusDistance, orthonormalityErrorScaled, type Derived, type Repair } from './model'
import type { OrthonormalizationState } from './state'
import type { strings } from './strings'
import { recipeLines } from './recipe-lines'

type T = Translate<keyof (typeof strings)['en']>

export interface OrthoReadouts {
  update(state: OrthonormalizationState, derived: Derived): void
  readonly mirror: boolean
  readonly texts: { before: string | null; after: string | null; det: string | null }
}

export function createOrthoReadouts(frame: SceneFrame, band: HTMLElement, t: T, lang: Lang): OrthoReadouts {
  const num = (value: number, digits = 4): string => formatNumber(value, lang, digits)
  /** Matrix entries in fixed notation: 8.7·10⁻¹⁷ (cos 90° in float64) reads as 0.0000, and columns stay aligned. */
  const entry = (value: number, digits = 4): string =>
    formatNumber(Math.abs(value) < 0.5 * 10 ** -digits ? 0 : value, lang, digits)
  const degrees = (angle: number): string => (Number.isNaN(angle) ? '—' : `${num(angle / DEG, 4)}°`)
  const detText = (det: number): string => num(det, 6)
  const rowSymbol = t('rowSymbol')
  const columnSymbol = t('columnSymbol')

  // ----- the band under the view -----
  const caption = el('div', { className: 'ortho-caption' })
  const mirrorBanner = el('div', { className: 'ortho-mirror', text: t('mirror'), attrs: { role: 'status' } })
  band.append(caption, mirrorBanner)

  // ----- big numbers beside the picture -----
  const big = (label: string): { element: HTMLElement; label: HTMLElement; value: HTMLElement } => {
    const labelElement = el('div', { className: 'ortho-big-label big-readout-label', text: label })
    const value = el('output', { className: 'mono ortho-big-value big-readout-value' })
    return { element: el('div', {}, [labelElement, value]), label: labelElement, value }
  }
  const bigBefore = big(t('bigBefore'))
  const bigAfter = big(t('bigAfter', { step: 3 }))
  const bigDet = big(t('bigDet'))
  /** Why a readout shows "—": the rows (columns) are zero or (nearly) parallel, and have no orthonormal repair. */
  const bigReason = el('p', { className: 'ortho-no-repair', attrs: { role: 'status' } })
  frame.readouts.append(
    el('div', { className: 'ortho-big big-readouts', attrs: { 'aria-live': 'polite' } }, [
      bigBefore.element,
      bigAfter.element,
      bigDet.element,
    ]),
    bigReason,
  )
  const reasonFor = (by: 'rows' | 'columns'): string => t(by === 'rows' ? 'noRepairRows' : 'noRepairColumns')
  /** A cell's text, or "—" with the reason as its tooltip. */
  const fill = (cell: HTMLElement, text: string | null, reason: string | null): void => {
    cell.textContent = text ?? '—'
    if (text === null && reason) cell.title = reason
    else cell.removeAttribute('title')
  }

  // ----- the recipe and its notes -----
  const pseudocode = el('pre', { className: 'pseudocode', attrs: { 'aria-label': t('repairHeading') } })
  const note = (text: string, className: string): HTMLElement =>
    el('p', { className: `note ${className}` }, [el('strong', { text: t('noteTitle') }), text])
  const erratumNote = note(t('noteErratum'), 'ortho-erratum')
  const shearNote = note(t('noteShear'), 'ortho-shear')

  // ----- rows vs columns, side by side; all repairs -----
  const matrixCell = (): { element: HTMLElement; cells: HTMLElement[] } => {
    const cells = Array.from({ length: 9 }, () => el('span'))
    return { element: el('div', { className: 'matrix' }, cells), cells }
  }
  const sideBySide = [matrixCell(), matrixCell(), matrixCell()]
  const numberCells = (): HTMLElement[] => [0, 1, 2].map(() => el('td', { className: 'mono' }))
  const errorCells = numberCells()
  const detCells = numberCells()
  const angleCells = numberCells()
  const differenceCell = el('td', { className: 'mono ortho-difference', attrs: { colspan: '3' } })
  const th = (text: string): HTMLElement => el('th', { text, attrs: { scope: 'col' } })
  const rowHeader = (text: string): HTMLElement =>
    el('th', { className: 'ortho-row-header', text, attrs: { scope: 'row' } })
  // The error rows name what they measure: ‖RᵀR − I‖ for the unit repairs, ‖(R/L)ᵀ(R/L) − I‖ once rows get length L.
  const errorHeader = rowHeader(t('rowError'))
  const allErrorHeader = th(t('rowError'))
  const compareTable = el('table', { className: 'data ortho-compare' }, [
    el('thead', {}, [el('tr', {}, [el('td'), th(t('colInput')), th(t('colRows')), th(t('colColumns'))])]),
    el('tbody', {}, [
      el('tr', {}, [el('td'), ...sideBySide.map((s) => el('td', {}, [s.element]))]),
      el('tr', {}, [errorHeader, ...errorCells]),
      el('tr', {}, [rowHeader(t('rowDet')), ...detCells]),
      el('tr', {}, [rowHeader(t('rowAngle')), ...angleCells]),
      el('tr', {}, [rowHeader(t('rowsMinusColumns')), differenceCell]),
    ]),
  ])
  const allLabels = [t('lectureRows'), t('lectureColumns'), t('gsRows'), t('gsColumns')]
  const allCells = COMPARED.map(() => numberCells())
  const allTable = el('table', { className: 'data ortho-all' }, [
    el('thead', {}, [el('tr', {}, [th(t('colMethod')), allErrorHeader, th(t('rowDet')), th(t('rowAngle'))])]),
    el(
      'tbody',
      {},
      allCells.map((cells, i) => el('tr', {}, [rowHeader(allLabels[i]), ...cells])),
    ),
  ])
  const truthLine = el('p', { className: 'ortho-truth' })
  const tableReason = el('p', { className: 'ortho-no-repair ortho-table-reason' })
  frame.notes.append(
    el('section', { className: 'ortho-recipe' }, [el('h2', { text: t('repairHeading') }), pseudocode]),
    erratumNote,
    shearNote,
    el('div', { className: 'ortho-results' }, [
      el('h2', { text: t('tableHeading') }),
      compareTable,
      el('h2', { text: t('allHeading') }),
      allTable,
      tableReason,
      truthLine,
    ]),
  )

  const showMatrix = (target: { cells: HTMLElement[] }, m: ArrayLike<number> | null): void => {
    target.cells.forEach((cell, i) => (cell.textContent = m ? entry(m[i]) : '—'))
  }
  const updatePseudocode = (state: OrthonormalizationState): void => {
    const v = state.by === 'rows' ? rowSymbol : columnSymbol
    const lines = recipeLines(state, v, t('slideWrong'))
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

  return {
    get mirror() {
      return !mirrorBanner.hidden
    },
    get texts() {
      return {
        before: bigBefore.value.textContent,
        after: bigAfter.value.textContent,
        det: bigDet.value.textContent,
      }
    },
    update(state, d) {
      shearNote.hidden = state.source !== 'scaled'
      // No repair (zero or nearly parallel vectors): "—" and the reason, never the input's numbers as a result.
      const failed = d.steps === null
      const shownReason = failed ? reasonFor(state.by) : null
      const detShown = mat3.determinant(d.shown)
      mirrorBanner.hidden = failed || !(detShown < 0)
      caption.textContent = failed ? shownReason! : t('caption', { step: state.step })
      // Like with like (issue 26, defect 9): before and after measure the same quantity, ‖MᵀM − I‖ when the repair
      // normalizes, and ‖(M/L)ᵀ(M/L) − I‖ with the same L when it gives the vectors the length L.
      const scaled = state.lengthMode !== 'unit'
      bigBefore.label.textContent = scaled
        ? t('bigBeforeScaled', { length: num(d.length, 3) })
        : t('bigBefore')
      bigBefore.value.textContent = num(orthonormalityErrorScaled(d.m, d.length), 3)
      bigAfter.label.textContent = t(scaled ? 'bigAfterScaled' : 'bigAfter', { step: state.step })
      fill(bigAfter.value, failed ? null : num(orthonormalityErrorScaled(d.shown, d.length), 3), shownReason)
      errorHeader.textContent = allErrorHeader.textContent = t(scaled ? 'rowErrorScaled' : 'rowError')
      fill(bigDet.value, failed ? null : detText(detShown), shownReason)
      bigDet.value.classList.toggle('negative', !failed && detShown < 0)
      bigReason.textContent = shownReason ?? ''
      bigReason.hidden = !failed
      showMatrix(sideBySide[0], d.m)
      showMatrix(sideBySide[1], d.rows?.matrix ?? null)
      showMatrix(sideBySide[2], d.columns?.matrix ?? null)
      const inputRow = {
        orthonormalityError: orthonormalityErrorScaled(d.m, d.length),
        determinant: mat3.determinant(d.m),
      }
      const cellsFor: (Pick<Repair, 'orthonormalityError' | 'determinant'> | null)[] = [
        inputRow,
        d.rows,
        d.columns,
      ]
      const reasons: (string | null)[] = [null, reasonFor('rows'), reasonFor('columns')]
      cellsFor.forEach((r, i) => {
        fill(errorCells[i], r ? num(r.orthonormalityError, 3) : null, reasons[i])
        fill(detCells[i], r ? detText(r.determinant) : null, reasons[i])
      })
      angleCells[0].textContent = '—'
      fill(angleCells[1], d.rows ? degrees(d.rows.angleToTrue) : null, reasons[1])
      fill(angleCells[2], d.columns ? degrees(d.columns.angleToTrue) : null, reasons[2])
      fill(
        differenceCell,
        d.rows && d.columns ? num(frobeniusDistance(d.rows.matrix, d.columns.matrix), 3) : null,
        d.rows ? reasons[2] : reasons[1],
      )
      d.all.forEach((r, i) => {
        const reason = reasonFor(COMPARED[i].by)
        fill(allCells[i][0], r ? num(r.orthonormalityError, 3) : null, reason)
        fill(allCells[i][1], r ? detText(r.determinant) : null, reason)
        fill(allCells[i][2], r ? degrees(r.angleToTrue) : null, reason)
      })
      const failedBy = [...new Set(COMPARED.filter((_, i) => d.all[i] === null).map((c) => c.by))]
      if (!d.rows && !failedBy.includes('rows')) failedBy.push('rows')
      if (!d.columns && !failedBy.includes('columns')) failedBy.push('columns')
      tableReason.textContent = failedBy.map((by) => `— ${reasonFor(by)}`).join(' ')
      tableReason.hidden = failedBy.length === 0
      truthLine.textContent =
        state.source === 'moon'
          ? t('truthMoon')
          : state.source === 'scaled'
            ? t('truthScaled')
            : d.truth
              ? t('truthGrid')
              : t('truthNone')
      updatePseudocode(state)
    },
  }
}
