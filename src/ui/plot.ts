/**
 * Plots with uPlot, loaded only by the scenes that call this, on first use.
 */
export type UPlotModule = typeof import('uplot')

let uplotPromise: Promise<UPlotModule> | null = null

export function loadUPlot(): Promise<UPlotModule> {
  uplotPromise ??= Promise.all([import('uplot'), import('uplot/dist/uPlot.min.css')]).then(
    ([module]) => module.default as unknown as UPlotModule,
  )
  return uplotPromise
}
