/**
 * Plots with uPlot, loaded only by the scenes that call this, on first use.
 */
import { afterFirstFrame } from '../render/after-first-frame'

export type UPlotModule = typeof import('uplot')

let uplotPromise: Promise<UPlotModule> | null = null

export function loadUPlot(): Promise<UPlotModule> {
  // After the first frame: a plot is read after the view is seen.
  uplotPromise ??= afterFirstFrame()
    .then(() => Promise.all([import('uplot'), import('uplot/dist/uPlot.min.css')]))
    .then(([module]) => module.default as unknown as UPlotModule)
  return uplotPromise
}
