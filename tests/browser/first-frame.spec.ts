/**
 * The shader programs a scene compiles for its first frame. Software WebGL (SwiftShader) compiles and links each
 * in 80–135 ms before that frame can show, so each scene keeps to one lit program, one unlit program (meshes and
 * lines: stage.ts shareUnlitProgram) and one for its labels, plus its wide lines' where it draws them
 * (src/render/wide-line.ts; dashed and solid ones share it). A new material type or
 * parameter (DoubleSide, a map, an opaque variant next to the blended ones…) in the first frame shows up here.
 */
import { test, expect } from './fixtures'
import { SCENE_IDS } from './scene-ids'
import { MAX_HOLD_MS } from '../../src/app/first-paint'

/** Lit + unlit + labels; moon and scale have no labels; wide lines, dashed or solid, add one program. */
const PROGRAMS: Record<string, number> = {
  moon: 2,
  scale: 2,
  'axis-angle': 4,
  interpolation: 4,
}
const ROUTE: Record<string, string> = { quaternions: 'quaternions?part=rotation' }

for (const id of SCENE_IDS) {
  test(`#/${id} compiles at most ${PROGRAMS[id] ?? 3} shader programs for its first frame`, async ({
    page,
  }) => {
    const route = ROUTE[id] ?? id
    await page.goto(`./#/${route}${route.includes('?') ? '&' : '?'}lang=en`)
    // Read in the page as soon as the first frame is drawn, before anything that appears later is compiled.
    const programs = await page.evaluate(
      () =>
        new Promise<number>((resolve) => {
          const poll = (): void => {
            const hook = window.animationLab
            if (hook && hook.firstFrameAt() > 0) resolve(hook.memory().programs)
            else requestAnimationFrame(poll)
          }
          poll()
        }),
    )
    expect(programs).toBeLessThanOrEqual(PROGRAMS[id] ?? 3)
  })
}

/**
 * The page is painted once, whole, with its first frame (src/app/first-paint.ts). An init script samples the
 * page at every animation frame from the start: no sample may show the page before the first frame, and none
 * may keep it hidden once the first frame is drawn.
 *
 * The hold's time limit (MAX_HOLD_MS) is for a machine too slow to draw in time. These tests hold that timer
 * back (holdTimeLimit), so they assert the same thing however loaded the machine is; the limit itself is
 * checked on its own, by letting it fire at once.
 */

/** An init script: the first timer of MAX_HOLD_MS the page sets is kept, not started; `fire` starts it at once. */
function holdTimeLimit(limit: number): void {
  const original = window.setTimeout.bind(window)
  let held = false
  const fire = (window as unknown as { fireHoldTimeLimit?: () => void }).fireHoldTimeLimit
  window.setTimeout = ((handler: TimerHandler, delay?: number, ...rest: unknown[]) => {
    if (!held && delay === limit && typeof handler === 'function') {
      held = true
      ;(window as unknown as { fireHoldTimeLimit: () => void }).fireHoldTimeLimit = () => original(handler, 0)
      if (fire) original(handler, 0)
      return 0
    }
    return original(handler, delay, ...rest)
  }) as typeof window.setTimeout
}

test('#/euler shows the page with its first frame, not before', async ({ page }) => {
  await page.addInitScript(holdTimeLimit, MAX_HOLD_MS)
  await page.addInitScript(() => {
    const samples: [number, number, boolean][] = []
    ;(window as unknown as { firstPaintSamples: typeof samples }).firstPaintSamples = samples
    const sample = (): void => {
      const held = document.documentElement.classList.contains('first-paint-held')
      samples.push([performance.now(), window.animationLab?.firstFrameAt() ?? 0, held])
      if (samples.length < 600) requestAnimationFrame(sample)
    }
    requestAnimationFrame(sample)
  })
  await page.goto('./#/euler?lang=en')
  await page.waitForFunction(() => (window.animationLab?.firstFrameAt() ?? 0) > 0)
  await page.waitForFunction(() => !document.documentElement.classList.contains('first-paint-held'))
  const { samples, reason, visibility } = await page.evaluate(() => ({
    samples: (window as unknown as { firstPaintSamples: [number, number, boolean][] }).firstPaintSamples,
    reason: document.documentElement.dataset.firstPaint,
    visibility: getComputedStyle(document.body).visibility,
  }))
  expect(visibility).toBe('visible')
  // From the first sample after the app's script held the page (before it runs, the body is still empty).
  const heldFrom = samples.findIndex(([, , held]) => held)
  expect(heldFrom, 'the page was held').toBeGreaterThanOrEqual(0)
  const before = samples.slice(heldFrom).filter(([, firstFrame]) => firstFrame === 0)
  expect(before.length, 'frames sampled before the first frame').toBeGreaterThan(0)
  expect(
    samples.filter(([, firstFrame, held]) => firstFrame > 0 && held),
    'hidden after the first frame',
  ).toEqual([])
  expect(reason).toBe('frame')
  expect(
    before.filter(([, , held]) => !held),
    'shown before the first frame',
  ).toEqual([])
})

test('the time limit shows the page before its first frame', async ({ page }) => {
  // The limit fires at once, as on a machine that cannot draw within MAX_HOLD_MS.
  await page.addInitScript(() => {
    ;(window as unknown as { fireHoldTimeLimit: () => void }).fireHoldTimeLimit = () => undefined
  })
  await page.addInitScript(holdTimeLimit, MAX_HOLD_MS)
  await page.goto('./#/euler?lang=en')
  await page.waitForFunction(() => document.documentElement.dataset.firstPaint !== undefined)
  // The first reason given is kept: 'timeout' means the page was shown before the first frame was drawn.
  expect(await page.evaluate(() => document.documentElement.dataset.firstPaint)).toBe('timeout')
  await page.waitForFunction(() => (window.animationLab?.firstFrameAt() ?? 0) > 0)
  await expect(page.locator('body')).toBeVisible()
})

for (const route of ['', 'quaternions']) {
  test(`#/${route} has no 3D view at first and is shown once it is in place, without waiting for a frame`, async ({
    page,
  }) => {
    await page.addInitScript(holdTimeLimit, MAX_HOLD_MS)
    // When the route's scene (or the home page) was put in place, and when the page was shown.
    await page.addInitScript(() => {
      const marks: { sceneAt?: number; shownAt?: number } = {}
      ;(window as unknown as { firstPaintMarks: typeof marks }).firstPaintMarks = marks
      new MutationObserver(() => {
        if (document.body?.dataset.scene) marks.sceneAt ??= performance.now()
        if (!document.documentElement.classList.contains('first-paint-held'))
          marks.shownAt ??= performance.now()
      }).observe(document, { attributes: true, subtree: true, attributeFilter: ['class', 'data-scene'] })
    })
    await page.goto(`./#/${route}?lang=en`)
    await page.waitForFunction(() => document.documentElement.dataset.firstPaint !== undefined)
    const { reason, marks, firstFrameAt } = await page.evaluate(() => ({
      reason: document.documentElement.dataset.firstPaint,
      marks: (window as unknown as { firstPaintMarks: { sceneAt?: number; shownAt?: number } })
        .firstPaintMarks,
      firstFrameAt: window.animationLab!.firstFrameAt(),
    }))
    expect(firstFrameAt, 'no view drawn').toBe(0)
    expect(reason).toBe('no-view')
    // Shown once in place, not before.
    expect(marks.shownAt!).toBeGreaterThanOrEqual(marks.sceneAt!)
  })
}

/**
 * A frame clears only its views' rectangles (src/render/renderer.ts): where a view was in the last frame shown and is
 * not now, the canvas must be transparent because the browser cleared it after showing that frame
 * (preserveDrawingBuffer is false). Read back in the same task as the frame, before it is shown.
 */
test('where a view was before the page scrolled, the next frame leaves the canvas transparent', async ({
  page,
}) => {
  await page.setViewportSize({ width: 390, height: 844 })
  await page.goto('./#/scale?lang=en')
  await page.waitForFunction(() => document.body.dataset.ready === 'true')
  const read = await page.evaluate(async () => {
    const shown = (): Promise<void> =>
      new Promise((resolve) => requestAnimationFrame(() => requestAnimationFrame(() => resolve())))
    const hook = window.animationLab!
    const gl = hook.gl()!
    const view = document.querySelector<HTMLElement>('.frame-views .view')!
    window.scrollTo(0, 0)
    await shown()
    const rect = view.getBoundingClientRect()
    const shift = Math.min(120, Math.floor(rect.height / 3))
    const x = Math.floor(rect.left + rect.width / 2)
    // A point near the view's bottom edge: inside the view now, above it once the page scrolls by `shift`.
    const y = Math.floor(rect.bottom - shift / 2)
    const alphaAt = (): number => {
      const pixel = new Uint8Array(4)
      const ratio = gl.drawingBufferHeight / (gl.canvas as HTMLCanvasElement).clientHeight
      gl.readPixels(
        Math.floor(x * ratio),
        gl.drawingBufferHeight - 1 - Math.floor(y * ratio),
        1,
        1,
        gl.RGBA,
        gl.UNSIGNED_BYTE,
        pixel,
      )
      return pixel[3]
    }
    hook.renderNow()
    const inside = alphaAt()
    await shown()
    window.scrollBy(0, shift)
    const moved = rect.bottom - view.getBoundingClientRect().bottom
    hook.renderNow()
    return { inside, after: alphaAt(), moved, shift }
  })
  expect(read.moved, 'the page scrolled the view up').toBe(read.shift)
  expect(read.inside, 'the view is drawn there before the scroll').toBe(255)
  expect(read.after, 'the canvas is transparent where the view was').toBe(0)
})
