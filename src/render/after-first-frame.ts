/**
 * Resolves once the page has drawn the frame after this call (two animation frames, then a task): what
 * a scene's first frame does not need (formulas, plots, the exercises) loads after it, so a lecture-hall
 * laptop shows the 3D view first. In a hidden tab, where animation frames wait, a timer lets it through.
 */
const HIDDEN_TAB_FALLBACK_MS = 250

export function afterFirstFrame(): Promise<void> {
  return new Promise((resolve) => {
    let done = false
    const finish = (): void => {
      if (done) return
      done = true
      setTimeout(resolve, 0)
    }
    requestAnimationFrame(() => requestAnimationFrame(finish))
    setTimeout(finish, HIDDEN_TAB_FALLBACK_MS)
  })
}
