/**
 * The tour as the lecturer meets it (issue 26): a moon step never shows a stale frame 0 as if it were the answer,
 * views are redrawn where they are after a layout change, step 14's readouts compare like with like and its note
 * names a real option, and the scale's error reads with the same digits in the scene and in the tour.
 */
import type { Page } from '@playwright/test'
import { STEPS } from '../../src/tour/steps'
import { test, expect, openScene } from './fixtures'

async function atStep(page: Page, n: number): Promise<void> {
  await page.waitForFunction(
    ({ n, scene }) =>
      document.querySelector<HTMLElement>('.tour-band')?.dataset.step === String(n) &&
      document.body.dataset.scene === scene &&
      document.body.dataset.ready === 'true',
    { n, scene: STEPS[n - 1].scene },
  )
}

interface Sample {
  drawn: number
  frame: number | null
  veil: boolean
  table: string | null
  step: string | null
  /** View (a)'s veil, where it was shown: its top and bottom, the view's, the window's height, and what it said. */
  veilA: VeilSeen | null
}

interface VeilSeen {
  top: number
  bottom: number
  viewTop: number
  viewBottom: number
  innerHeight: number
  text: string
}

interface MoonSnapshot {
  frame: number
  busy: { kind: string; progress: number; target: number; inWorkers: boolean } | null
}

/** From the page's first script on, each animation frame notes whether views were drawn, the frame and the veil. */
async function recordFrames(page: Page): Promise<void> {
  await page.addInitScript(() => {
    const samples: Sample[] = []
    ;(window as unknown as { samples: typeof samples }).samples = samples
    const look = (): void => {
      const lab = window.animationLab
      const veil = [...document.querySelectorAll<HTMLElement>('.moon-busy')].some(
        (element) => !element.hidden && element.getBoundingClientRect().height > 0,
      )
      const state = lab?.inspect() as { frame?: number } | null | undefined
      // The readouts' table (which steps 5–7 point at) says whether its numbers are the answer yet.
      const table = document.querySelector('.moon-table-box')?.getAttribute('aria-busy') ?? null
      const step = document.querySelector<HTMLElement>('.tour-band')?.dataset.step ?? null
      // View (a)'s veil, read in the same frame as the rest: a check made after the fact can find the run ended.
      const veilA = document.querySelector<HTMLElement>('.moon-card-a .moon-busy')
      const viewA = document.querySelector<HTMLElement>('.moon-card-a .view')
      let seen: VeilSeen | null = null
      if (veilA && viewA && !veilA.hidden) {
        const v = veilA.getBoundingClientRect()
        const w = viewA.getBoundingClientRect()
        const text = veilA.textContent ?? ''
        seen = { top: v.top, bottom: v.bottom, viewTop: w.top, viewBottom: w.bottom, innerHeight, text }
      }
      samples.push({
        drawn: lab?.framesRendered() ?? 0,
        frame: state?.frame ?? null,
        veil,
        table,
        step,
        veilA: seen,
      })
      requestAnimationFrame(look)
    }
    requestAnimationFrame(look)
  })
}

for (const n of [6, 7]) {
  test(`moon step ${n} opened directly: from its first drawn frame, a veil with progress over the views or the final frame`, async ({
    page,
  }) => {
    test.setTimeout(180_000)
    await page.setViewportSize({ width: 1024, height: 768 })
    await recordFrames(page)
    const target = Number(new URLSearchParams(STEPS[n - 1].params).get('frame'))
    await page.goto(`./#/tour/${n}?lang=pl`)
    await atStep(page, n)
    const veil = page.locator('.moon-card-a .moon-busy')
    if (n === 6) {
      await page.waitForFunction(
        (target) => (window.animationLab?.inspect() as { frame: number }).frame === target,
        target,
        { timeout: 150_000 },
      )
      await expect(veil).toBeHidden()
    } else {
      // 720 000 frames take longer than a test should wait on a shared machine: look while the run moves on.
      await page.waitForFunction(
        () =>
          ((window.animationLab?.inspect() as { busy: { progress: number } | null }).busy?.progress ?? 0) >
          0.02,
        undefined,
        { timeout: 60_000 },
      )
      await expect(veil).toContainText(/\d+%/)
    }
    const samples = await page.evaluate(
      () =>
        (
          window as unknown as {
            samples: Sample[]
          }
        ).samples,
    )
    const stale = samples.filter((s) => s.drawn > 0 && s.frame !== null && s.frame !== target && !s.veil)
    expect(samples.filter((s) => s.drawn > 0).length).toBeGreaterThan(0)
    // In every frame the veil was shown, it lay over view (a), on screen, with the frame it is computing. Step 7's
    // run is still going here, so its veil was seen; step 6's may have ended before the page's first frame.
    const veiled = samples.flatMap((s) => (s.veilA ? [s.veilA] : []))
    if (n === 7) expect(veiled.length).toBeGreaterThan(0)
    const targetText = target.toLocaleString('pl-PL').replace(/\s/g, '\u202f')
    expect(
      veiled.filter((b) => b.top < b.viewTop - 1 || b.bottom <= b.top),
      'veil above view (a), or of no height',
    ).toEqual([])
    expect(
      veiled.filter((b) => b.bottom > Math.min(b.viewBottom, b.innerHeight) + 1),
      'veil below view (a) or off screen',
    ).toEqual([])
    expect(
      veiled.filter((b) => !b.text.includes(targetText)).map((b) => b.text),
      'veil without the frame it computes',
    ).toEqual([])
    expect(stale, 'frames drawn that showed a stale frame without the veil').toEqual([])
    // While the views are veiled the table is marked busy (faded), and not once they show the final frame.
    expect(samples.filter((s) => s.veil && s.table === 'false')).toEqual([])
    expect(samples.filter((s) => !s.veil && s.frame === target && s.table === 'true')).toEqual([])
  })
}

test('arriving at moon steps 2–7 with PageDown: from each step’s first frame on, the veil or the final frame', async ({
  page,
}) => {
  test.setTimeout(180_000)
  await page.setViewportSize({ width: 1024, height: 768 })
  await recordFrames(page)
  await page.goto('./#/tour/1?lang=en')
  await atStep(page, 1)
  for (let n = 2; n <= 7; n++) {
    await page.keyboard.press('PageDown')
    await atStep(page, n)
    const target = Number(new URLSearchParams(STEPS[n - 1].params).get('frame'))
    await page.waitForFunction(
      (target) => {
        const state = window.animationLab?.inspect() as unknown as MoonSnapshot
        return state.busy === null && state.frame === target
      },
      target,
      { timeout: 150_000 },
    )
    const samples = await page.evaluate(
      (n) => (window as unknown as { samples: Sample[] }).samples.filter((s) => s.step === String(n)),
      n,
    )
    const stale = samples.filter((s) => s.frame !== null && s.frame !== target && !s.veil)
    expect(samples.length, `step ${n} was seen`).toBeGreaterThan(0)
    expect(stale, `step ${n}: frames that showed a stale frame without the veil`).toEqual([])
  }
})

test('PageDown during a moon run moves on at once and cancels the run: its workers are terminated', async ({
  page,
}) => {
  await page.setViewportSize({ width: 1024, height: 768 })
  await recordFrames(page)
  // Counts the workers the page starts and terminates.
  await page.addInitScript(() => {
    const counts = { started: 0, terminated: 0 }
    ;(window as unknown as { workerCounts: typeof counts }).workerCounts = counts
    const Native = window.Worker
    window.Worker = class extends Native {
      constructor(url: string | URL, options?: WorkerOptions) {
        super(url, options)
        counts.started++
      }
      override terminate(): void {
        counts.terminated++
        super.terminate()
      }
    }
  })
  const counts = () =>
    page.evaluate(
      () => (window as unknown as { workerCounts: { started: number; terminated: number } }).workerCounts,
    )
  await page.goto('./#/tour/7?lang=en')
  await atStep(page, 7)
  // The run has started in workers (a condition, not a time: the veil is up and the workers are there).
  await page.waitForFunction(
    () =>
      (window.animationLab?.inspect() as unknown as MoonSnapshot).busy !== null &&
      (window as unknown as { workerCounts: { started: number } }).workerCounts.started > 0,
  )
  const busy = await page.evaluate(() => (window.animationLab?.inspect() as unknown as MoonSnapshot).busy)
  expect(busy, 'step 7 is still computing when it is ready').not.toBeNull()
  expect(busy!.inWorkers).toBe(true)
  await page.keyboard.press('PageDown')
  await atStep(page, 8)
  // The new step is a fresh moon from frame 0, not the old run carried on.
  const after = (await page.evaluate(() => window.animationLab?.inspect())) as MoonSnapshot
  expect(after.frame).toBe(0)
  expect(after.busy).toBeNull()
  await expect(page.locator('.moon-busy:visible')).toHaveCount(0)
  // Every worker started was terminated, and the run never reached its frame: it was cancelled, not finished.
  const { started, terminated } = await counts()
  expect(started).toBeGreaterThan(0)
  expect(terminated).toBe(started)
  const samples = await page.evaluate(
    () => (window as unknown as { samples: { frame: number | null }[] }).samples,
  )
  expect(samples.some((s) => s.frame === 720_000)).toBe(false)
})

test('a layout change that moves the views without resizing them draws them again where they are', async ({
  page,
}) => {
  await page.setViewportSize({ width: 1024, height: 768 })
  await openScene(page, 'gimbal')
  for (const height of [120, 0]) {
    const before = await page.evaluate(() => window.animationLab!.framesRendered())
    const sizeBefore = await page.locator('.view').first().boundingBox()
    // A box above the frame grows (as the tour's band does when a step's text wraps): the views move, same size.
    await page.evaluate((height) => {
      let spacer = document.getElementById('test-spacer')
      if (!spacer) {
        spacer = document.createElement('div')
        spacer.id = 'test-spacer'
        document.querySelector('.scene-frame')!.before(spacer)
      }
      spacer.style.height = `${height}px`
    }, height)
    const sizeAfter = await page.locator('.view').first().boundingBox()
    expect(sizeAfter!.width).toBe(sizeBefore!.width)
    expect(sizeAfter!.height).toBe(sizeBefore!.height)
    expect(sizeAfter!.y).not.toBe(sizeBefore!.y)
    await page.waitForFunction((before) => window.animationLab!.framesRendered() > before, before, {
      timeout: 5_000,
    })
  }
})

test('step 14: before and after are the same quantity, labelled; the note names options that exist', async ({
  page,
}) => {
  await page.setViewportSize({ width: 1024, height: 768 })
  await page.goto('./#/tour/14?lang=pl')
  await atStep(page, 14)
  const labels = page.locator('.ortho-big-label')
  await expect(labels.nth(0)).toContainText('‖(M/L)ᵀ(M/L) − I‖')
  await expect(labels.nth(1)).toContainText('‖(M/L)ᵀ(M/L) − I‖')
  const { matrix } = (
    (await page.evaluate(() => window.animationLab?.inspect())) as { input: { matrix: number[] } }
  ).input
  // Independently: L is the rows' mean length (length=mean), and ‖(M/L)ᵀ(M/L) − I‖_F.
  const rows = [0, 1, 2].map((i) => matrix.slice(3 * i, 3 * i + 3))
  const L = rows.reduce((sum, row) => sum + Math.hypot(...row), 0) / 3
  const scaled = matrix.map((v) => v / L)
  let sum = 0
  for (let i = 0; i < 3; i++)
    for (let j = 0; j < 3; j++) {
      let dot = 0
      for (let k = 0; k < 3; k++) dot += scaled[3 * k + i] * scaled[3 * k + j]
      sum += (dot - (i === j ? 1 : 0)) ** 2
    }
  const expected = Math.sqrt(sum)
  const shown = Number((await page.locator('.ortho-big output').nth(0).textContent())!.replace(',', '.'))
  // Shown with 3 decimals: within half a unit of the last digit.
  expect(Math.abs(shown - expected)).toBeLessThanOrEqual(0.0005 + 1e-12)
  // The note's quoted names are the panel's own label and option.
  const quoted = [...STEPS[13].notes.pl.matchAll(/„([^”]+)”/g)].map((m) => m[1])
  expect(quoted.length).toBeGreaterThan(0)
  const panelText = await page
    .locator('.frame-side')
    .evaluate((side) => [...side.querySelectorAll('label, option, legend')].map((e) => e.textContent?.trim()))
  for (const name of quoted) expect(panelText, name).toContain(name)
})

test('scale: the vertex error reads with two significant digits in the scene and in the tour', async ({
  page,
}) => {
  const digits = (text: string): number => text.replace(/[^\d]/g, '').replace(/^0+/, '').length
  await openScene(page, 'scale?drift=0')
  const inScene = (
    (await page.evaluate(() => window.animationLab?.inspect())) as { readouts: { error: string } }
  ).readouts.error
  await page.goto('./#/tour/18?lang=pl')
  await atStep(page, 18)
  const inTour = (
    (await page.evaluate(() => window.animationLab?.inspect())) as { readouts: { error: string } }
  ).readouts.error
  expect(digits(inScene), inScene).toBe(2)
  expect(digits(inTour), inTour).toBe(2)
})

test('the overview shows every step at 1280×720, and the arrows move through it', async ({ page }) => {
  await page.goto('./#/tour/3?lang=pl')
  await atStep(page, 3)
  await page.keyboard.press('g')
  const steps = page.locator('.tour-overview-step')
  await expect(steps).toHaveCount(STEPS.length)
  const box = (await page.locator('.tour-overview-groups').boundingBox())!
  // Every step's button lies wholly inside the list's visible box (no scrolling needed at this size).
  const outside = await steps.evaluateAll(
    (buttons, box) =>
      buttons
        .map((b) => [b.textContent, b.getBoundingClientRect()] as const)
        .filter(
          ([, r]) =>
            r.top < box.y - 1 || r.bottom > box.y + box.height + 1 || r.right > box.x + box.width + 1,
        )
        .map(([text]) => text),
    box,
  )
  expect(outside).toEqual([])
  await expect(page.locator('.tour-overview-step[aria-current="step"]')).toBeFocused()
  await page.keyboard.press('ArrowDown')
  await expect(page.locator('.tour-overview-step[data-step="4"]')).toBeFocused()
  await page.keyboard.press('ArrowUp')
  await page.keyboard.press('ArrowUp')
  await expect(page.locator('.tour-overview-step[data-step="2"]')).toBeFocused()
  await page.keyboard.press('End')
  await expect(page.locator(`.tour-overview-step[data-step="${STEPS.length}"]`)).toBeFocused()
  await page.keyboard.press('Home')
  await page.keyboard.press('Enter')
  await atStep(page, 1)
  // Inside the tour the chrome offers no "Lecture mode" toggle: the tour is always in it.
  await expect(page.locator('.chrome .lecture-toggle')).toBeHidden()
})

test('a remote’s arrows and space move the tour when nothing has the focus, not when a view has it', async ({
  page,
}) => {
  await page.goto('./#/tour/20?lang=en')
  await atStep(page, 20)
  await page.evaluate(() => (document.activeElement as HTMLElement | null)?.blur())
  await page.keyboard.press('ArrowRight')
  await atStep(page, 21)
  await page.evaluate(() => (document.activeElement as HTMLElement | null)?.blur())
  await page.keyboard.press(' ')
  await atStep(page, 22)
  await page.evaluate(() => (document.activeElement as HTMLElement | null)?.blur())
  await page.keyboard.press('ArrowLeft')
  await atStep(page, 21)
  // A focused view keeps its keys: the step stays.
  await page.locator('.view').first().focus()
  await page.keyboard.press('ArrowRight')
  await expect(page.locator('.tour-band')).toHaveAttribute('data-step', '21')
})

for (const n of STEPS.flatMap((step, index) => (step.show ? [index + 1] : [])))
  test(`step ${n} at 1024×768 shows the part of the panel its text cites`, async ({ page }) => {
    await page.setViewportSize({ width: 1024, height: 768 })
    await page.goto(`./#/tour/${n}?lang=pl`)
    await atStep(page, n)
    const part = page.locator(STEPS[n - 1].show!).first()
    await expect
      .poll(async () => {
        const box = await part.boundingBox()
        return box !== null && box.y >= 0 && box.y + Math.min(box.height, 60) <= 768
      })
      .toBe(true)
  })
