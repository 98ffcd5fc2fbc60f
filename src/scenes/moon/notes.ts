/**
 * The moon scene's notes region: what the views show, the live error plot (uPlot), each method's pseudocode with
 * its current line, and the lecturer's notes on the slides.
 */
import { formatNumber, type Lang, type Translate } from '../../ui/i18n'
import { el } from '../../ui/dom'
import { METHODS, pseudocode, type ErrorHistory, type MethodId } from './model'
import { createErrorPlot } from './plot'
import { METHOD_COLORS, paintMethod } from './colors'
import type { MoonState } from './state'
import type { MoonKey } from './strings'

const PLOT_INTERVAL_MS = 250
/** How long each pseudocode line stays highlighted when stepping one frame. */
const LINE_MS = 260

const SHAPE_SERIES = { a: 'shapeA', b: 'shapeB', c: 'shapeC', d: 'shapeD' } as const

export interface MoonNotes {
  /** Writes the pseudocode for the state's step and repair. */
  renderCode(state: Readonly<MoonState>): void
  /** Walks the highlight through the lines that run between two frames. */
  animateLines(state: Readonly<MoonState>): void
  stopHighlight(): void
  /** The plot follows the history (at most every PLOT_INTERVAL_MS while playing). */
  updatePlot(history: ErrorHistory, playing: boolean): void
  dispose(): void
}

export function createMoonNotes(
  notes: HTMLElement,
  t: Translate<MoonKey>,
  lang: Lang,
  options: { embed: boolean; reducedMotion: boolean },
): MoonNotes {
  const shortName = (method: MethodId): string =>
    t(`short${method.toUpperCase()}` as 'shortA' | 'shortB' | 'shortC' | 'shortD')
  let repairOn = false
  let highlight: { index: number; timer: number } | null = null
  let lastPlotUpdate = 0
  let disposed = false

  // ----- the plot -----
  const plotBox = el('div', { className: 'moon-plot', text: t('plotLoading') })
  const plot = createErrorPlot(
    plotBox,
    [
      ...METHODS.map((m) => ({
        id: SHAPE_SERIES[m],
        label: t('plotShape', { method: `(${m})` }),
        color: METHOD_COLORS[m],
        dashed: false,
      })),
      {
        id: 'orthoB' as const,
        label: t('plotOrtho', { method: '(b)' }),
        color: METHOD_COLORS.b,
        dashed: true,
      },
      {
        id: 'orthoD' as const,
        label: t('plotOrtho', { method: '(d)' }),
        color: METHOD_COLORS.d,
        dashed: true,
      },
    ],
    lang,
    t('plotFrame'),
    options.embed ? 150 : 220,
  )

  // ----- the pseudocode -----
  const codeBlocks = {} as Record<MethodId, HTMLElement>
  const codeLines = {} as Record<MethodId, HTMLElement[]>
  const codeCards = METHODS.map((method) => {
    const code = el('pre', {
      className: 'pseudocode',
      attrs: { 'aria-label': t('pseudocode', { method: shortName(method) }) },
    })
    codeBlocks[method] = code
    const details = el('details', { className: `moon-code moon-code-${method}`, attrs: { open: '' } }, [
      el('summary', { className: 'moon-code-title', text: t(`method${method.toUpperCase()}` as 'methodA') }),
      code,
    ])
    return paintMethod(details, method)
  })

  notes.append(
    el('p', { className: 'moon-legend', text: t('notToScale') }),
    el('details', { className: 'moon-plot-section', attrs: { open: '' } }, [
      el('summary', { text: t('plotTitle') }),
      plotBox,
    ]),
    el('div', { className: 'moon-code-grid' }, codeCards),
    el('p', { className: 'note', text: t('noteC') }),
    el('p', { className: 'note', text: t('notePeriodic') }),
    el('p', { className: 'note', text: t('noteRepair') }),
  )

  const markCurrentLines = (): void => {
    for (const method of METHODS) {
      const code = pseudocode(method, '', repairOn && method !== 'c' ? '' : null)
      const current = highlight
        ? code.sequence[Math.min(highlight.index, code.sequence.length - 1)]
        : code.record
      codeLines[method]?.forEach((line, i) => line.classList.toggle('current', i === current))
    }
  }

  const stopHighlight = (): void => {
    if (highlight) window.clearTimeout(highlight.timer)
    highlight = null
  }

  return {
    renderCode(state) {
      repairOn = state.repair > 0
      const stepText = formatNumber(state.step, lang, 3).replace(/[.,]?0+$/, '')
      for (const method of METHODS) {
        const repairLine =
          state.repair > 0 && method !== 'c'
            ? method === 'a'
              ? t('repairLineA', { n: state.repair })
              : t('repairLineB', { n: state.repair, by: t(state.by) })
            : null
        const code = pseudocode(method, stepText, repairLine)
        codeLines[method] = code.lines.map((line) => el('span', { className: 'line', text: line }))
        codeBlocks[method].replaceChildren(...codeLines[method])
      }
      markCurrentLines()
    },
    animateLines(state) {
      stopHighlight()
      if (options.reducedMotion) return
      const longest = Math.max(
        ...METHODS.map((m) => pseudocode(m, '', state.repair > 0 && m !== 'c' ? '' : null).sequence.length),
      )
      const advanceLine = (index: number): void => {
        if (disposed) return
        if (index >= longest) {
          highlight = null
          markCurrentLines()
          return
        }
        highlight = { index, timer: window.setTimeout(() => advanceLine(index + 1), LINE_MS) }
        markCurrentLines()
      }
      advanceLine(0)
    },
    stopHighlight() {
      stopHighlight()
      markCurrentLines()
    },
    updatePlot(history, playing) {
      const now = performance.now()
      if (!playing || now - lastPlotUpdate > PLOT_INTERVAL_MS) {
        lastPlotUpdate = now
        plot.update(history)
      }
    },
    dispose() {
      disposed = true
      stopHighlight()
      plot.destroy()
    },
  }
}
