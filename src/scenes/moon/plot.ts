/**
 * The live log-scale plot of the errors against the frame number (uPlot, loaded on first use). It reads the
 * simulation's bounded, downsampled history; nothing here grows with the run's length.
 */
import { formatNumber, type Lang } from '../../ui/i18n'
import { loadUPlot } from '../../ui/plot'
import type { ErrorHistory, SeriesId } from './model'
import { SERIES } from './model'

type UPlotInstance = InstanceType<Awaited<ReturnType<typeof loadUPlot>>>

export interface PlotSeries {
  id: SeriesId
  label: string
  color: string
  dashed: boolean
}

export interface ErrorPlot {
  update(history: ErrorHistory): void
  destroy(): void
}

/** What the plot shows: ≤ 0 and non-finite values have no place on a log axis and become gaps. */
function column(values: Float64Array, length: number): (number | null)[] {
  const out = new Array<number | null>(length)
  for (let i = 0; i < length; i++) {
    const v = values[i]
    out[i] = v > 0 && v < Infinity ? v : null
  }
  return out
}

export function createErrorPlot(
  container: HTMLElement,
  series: readonly PlotSeries[],
  lang: Lang,
  frameLabel: string,
  height: number,
): ErrorPlot {
  let plot: UPlotInstance | null = null
  let destroyed = false
  let pending: ErrorHistory | null = null
  const observer = new ResizeObserver(() => {
    if (plot) plot.setSize({ width: Math.max(200, container.clientWidth), height })
  })
  observer.observe(container)

  const data = (history: ErrorHistory): (number | null)[][] => {
    const n = history.length
    const frames = Array.from(history.frames.subarray(0, n))
    return [frames, ...series.map((s) => column(history.values[SERIES.indexOf(s.id)], n))]
  }

  loadUPlot()
    .then((UPlot) => {
      if (destroyed) return
      container.replaceChildren()
      plot = new UPlot(
        {
          width: Math.max(200, container.clientWidth),
          height,
          scales: { x: { time: false }, y: { distr: 3, log: 10 } },
          axes: [
            { label: frameLabel, values: (_u, ticks) => ticks.map((v) => formatNumber(v, lang, 0)) },
            { size: 56, values: (_u, ticks) => ticks.map(powerOfTenLabel) },
          ],
          series: [
            { label: frameLabel, value: (_u, v) => (v == null ? '—' : formatNumber(v, lang, 0)) },
            ...series.map((s) => ({
              label: s.label,
              stroke: s.color,
              width: s.dashed ? 1.5 : 2.5,
              dash: s.dashed ? [6, 4] : undefined,
              spanGaps: false,
              points: { show: false },
              value: (_u: unknown, v: number | null) => (v == null ? '—' : formatNumber(v, lang, 2)),
            })),
          ],
          legend: { show: true, live: true },
          cursor: { drag: { x: true, y: false } },
        },
        (pending ? data(pending) : [[], ...series.map(() => [])]) as never,
        container,
      )
    })
    .catch((error) => {
      console.warn('the plot failed to load', error)
    })

  return {
    update(history) {
      pending = history
      if (plot) plot.setData(data(history) as never)
    },
    destroy() {
      destroyed = true
      observer.disconnect()
      plot?.destroy()
      plot = null
    },
  }
}

const SUPERSCRIPT = '⁰¹²³⁴⁵⁶⁷⁸⁹'

/** "10⁻⁵" at exact powers of ten, nothing at the ticks between (a log axis has nine a decade). */
function powerOfTenLabel(v: number): string {
  if (!(v > 0)) return ''
  const exponent = Math.round(Math.log10(v))
  if (Math.abs(v / 10 ** exponent - 1) > 1e-6) return ''
  const digits = String(Math.abs(exponent)).replace(/\d/g, (d) => SUPERSCRIPT[Number(d)])
  return `10${exponent < 0 ? '⁻' : ''}${digits}`
}

// The methods' colours are in ./colors.ts: the views need them from the first frame, the plot only later.
