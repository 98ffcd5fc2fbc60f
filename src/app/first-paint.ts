/**
 * The page is painted once, whole, at its first 3D frame, instead of in the steps it is built in: the
 * chrome, then "Loading…", then the scene's frame and panels, then the view.
 *
 * Each of those steps is a frame the browser rasterizes and composites. With software GL (SwiftShader,
 * the bench's Chromium) the GPU thread spends 10–45 ms on each, and the WebGL context's creation and the
 * first render wait behind them: holding them back brought the first frame of #/gimbal, #/moon and
 * #/axis-angle forward by 60–120 ms (firstFrameAt as the bench reads it, medians of 7 loads each, side by side
 * in one run).
 *
 * `holdFirstPaint` hides the body until `releaseFirstPaint`, which the shell calls once the first route
 * has drawn its first frame (or has nothing to draw). It lets go after `MAX_HOLD_MS` whatever happens, so
 * a slow machine still sees the shell before its scene.
 */
const HELD_CLASS = 'first-paint-held'
/** Longer than a scene's first frame on the bench's software GL (about 0.3–0.5 s), short enough not to look broken. */
export const MAX_HOLD_MS = 1000

/** Why the page was shown: its first frame, a first route with nothing to draw, or the time limit. */
export type FirstPaintReason = 'frame' | 'no-view' | 'timeout'

export function holdFirstPaint(): void {
  document.documentElement.classList.add(HELD_CLASS)
  setTimeout(() => releaseFirstPaint('timeout'), MAX_HOLD_MS)
}

/** Shows the page; the first call's reason is kept in `data-first-paint` on <html> (the browser tests read it). */
export function releaseFirstPaint(reason: FirstPaintReason): void {
  const root = document.documentElement
  if (!root.classList.contains(HELD_CLASS)) return
  root.classList.remove(HELD_CLASS)
  root.dataset.firstPaint = reason
}
