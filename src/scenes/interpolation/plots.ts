/**
 * The interpolation scene's two plots over t (uPlot, loaded lazily): the angular speed of each method,
 * and the angle left to the end. A dashed line marks the current t.
 */
import type { Lang } from '../../ui/i18n'
import { el } from '../../ui/dom'
import { formatValue } from '../../ui/format'
import { loadUPlot } from '../../ui/plot'
import type { MethodCurves } from './model'
import type { Method } from './state'
import { panelTranslate } from './panel-strings'
import { METHOD_COLORS } from './view'

type UPlotInstance = InstanceType<Awaited<ReturnType<typeof loadUPlot>>>

const PLOT_HEIGHT = 190

export interface InterpolationPlots {
  /** The plots' element (for the notes region). */
  readonly element: HTMLElement
  /** New curves (or methods): the plots are made again. */
  build(methods: Method[], curves: Map<Method, MethodCurves>): void
  /** Moves the t line. */
  redraw(): void
  dispose(): void
}

export function createInterpolationPlots(options: {
  lang: Lang
  /** The current t, for the cursor line. */
  time(): number
}): InterpolationPlots {
  const { lang } = options
  const t = panelTranslate(lang)
  const speedPlot = el('div', { className: 'plot plot-speed' }, [el('h3', { text: t('plotSpeed') })])
  const toEndPlot = el('div', { className: 'plot plot-to-end' }, [el('h3', { text: t('plotToEnd') })])
  const loading = el('p', { className: 'plot-loading', text: t('plotLoading') })
  speedPlot.append(loading)
  const element = el('div', { className: 'plots' }, [speedPlot, toEndPlot])
  let plots: UPlotInstance[] = []
  let generation = 0
  let disposed = false

  const cursorLine = {
    hooks: {
      draw: [
        (u: UPlotInstance) => {
          const x = u.valToPos(options.time(), 'x', true)
          const ctx = u.ctx
          ctx.save()
          ctx.strokeStyle = '#111'
          ctx.lineWidth = 2 * devicePixelRatio
          ctx.setLineDash([6, 4])
          ctx.beginPath()
          ctx.moveTo(x, u.bbox.top)
          ctx.lineTo(x, u.bbox.top + u.bbox.height)
          ctx.stroke()
          ctx.restore()
        },
      ],
    },
  }

  const build = async (methods: Method[], curves: Map<Method, MethodCurves>): Promise<void> => {
    const mine = ++generation
    const UPlot = await loadUPlot()
    if (disposed || mine !== generation) return
    loading.remove()
    for (const plot of plots) plot.destroy()
    plots = []
    const make = (
      container: HTMLElement,
      xs: Float64Array,
      ys: Float64Array[],
      yLabel: string,
    ): UPlotInstance => {
      const width = Math.max(200, container.clientWidth - 8)
      const maxY = Math.max(1, ...ys.map((y) => Math.max(...y)))
      const font = '14px system-ui, sans-serif'
      // Tick labels in the UI's notation: "0,2" in Polish.
      const ticks = (_u: unknown, splits: number[]): string[] =>
        splits.map((v) => formatValue(v, lang, { digits: 2, style: 'trim' }))
      return new UPlot(
        {
          width,
          height: PLOT_HEIGHT,
          scales: { x: { time: false, range: [0, 1] }, y: { range: [0, maxY * 1.1] } },
          axes: [
            { label: 't', font, labelFont: font, values: ticks },
            { label: yLabel, font, labelFont: font, size: 56, values: ticks },
          ],
          legend: { show: true, live: false },
          cursor: { drag: { x: false, y: false } },
          series: [
            { label: 't' },
            ...methods.map((m) => ({
              label: t(`short.${m}`),
              stroke: METHOD_COLORS[m].css,
              width: 3,
              value: (_u: unknown, v: number | null) =>
                v === null ? '—' : formatValue(v, lang, { digits: 2 }),
            })),
          ],
          plugins: [cursorLine],
        },
        [Array.from(xs), ...ys.map((y) => Array.from(y))],
        container,
      )
    }
    plots.push(
      make(
        speedPlot,
        curves.get('slerp')!.speedT,
        methods.map((m) => curves.get(m)!.speedDegrees),
        '°',
      ),
      make(
        toEndPlot,
        curves.get('slerp')!.t,
        methods.map((m) => curves.get(m)!.toEndDegrees),
        '°',
      ),
    )
  }

  const resize = new ResizeObserver(() => {
    const containers = [speedPlot, toEndPlot]
    plots.forEach((plot, i) =>
      plot.setSize({ width: Math.max(200, containers[i].clientWidth - 8), height: PLOT_HEIGHT }),
    )
  })
  resize.observe(speedPlot)

  return {
    element,
    build: (methods, curves) => void build(methods, curves),
    redraw() {
      for (const plot of plots) plot.redraw(false, false)
    },
    dispose() {
      disposed = true
      resize.disconnect()
      for (const plot of plots) plot.destroy()
      plots = []
    },
  }
}
