/**
 * #/moon in the browser: it draws, the readouts move the way the lecture says (DIGEST §1), repair works, bad input
 * is refused beside the field, long jumps run in slices and can be cancelled, and it survives a lost context.
 */
import { test, expect, openScene, inspect, pixelSpread, settle, contextLost, screenshot } from './fixtures'
import type { Page } from '@playwright/test'

type Method = 'a' | 'b' | 'c' | 'd'
interface Snapshot {
  frame: number
  roundingUnit: number
  errors: {
    radius: Record<Method, number>
    shape: Record<Method, number>
    orthonormality: Record<'b' | 'd', number>
    determinant: Record<'b' | 'd', number>
  }
  busy: null | { kind: string; progress: number; target: number }
  playing: boolean
  state: { precision: string; bits: number; step: number; repair: number; frame: number }
  history: { length: number; stride: number }
}

const idle = (page: Page) =>
  page.waitForFunction(() => (window.animationLab?.inspect() as { busy: unknown } | null)?.busy === null)

async function jumpBy(page: Page, frames: number): Promise<void> {
  const field = page.locator('.moon-jump-frames input[type=text]')
  await field.fill(String(frames))
  await field.press('Enter')
  await page.locator('.moon-jump').click()
  await idle(page)
}

test('draws four moons and shows the frame; (c) stays at rounding while (a) and (b) drift at 8 bits', async ({
  page,
}) => {
  await openScene(page, 'moon?precision=bits&bits=8&step=5&repair=0')
  expect(await pixelSpread(page)).toBeGreaterThan(5)
  expect(await pixelSpread(page, '.moon-card-d .view')).toBeGreaterThan(5)
  await jumpBy(page, 720)
  const s = await inspect<Snapshot>(page)
  expect(s.frame).toBe(720)
  const u = s.roundingUnit
  expect(u).toBe(2 ** -9)
  // The lecture: (a) and (b) drift (shrink, deform); (c) does not accumulate.
  expect(s.errors.shape.a).toBeGreaterThan(20 * u)
  expect(s.errors.shape.b).toBeGreaterThan(20 * u)
  expect(Math.abs(s.errors.radius.a)).toBeGreaterThan(10 * u)
  expect(s.errors.shape.c).toBeLessThan(8 * u * 1.25)
  expect(Math.abs(s.errors.radius.c)).toBeLessThan(4 * u)
  expect(s.errors.orthonormality.b).toBeGreaterThan(20 * u)
  await expect(page.locator('.moon-clock')).toContainText('720')
  await expect(page.locator('.pseudocode .line.current').first()).toContainText('record a frame')
  expect(s.history.length).toBeGreaterThan(10)
})

test('orthonormalizing every 10 frames brings ‖RᵀR − I‖ down to rounding level', async ({ page }) => {
  await openScene(page, 'moon?precision=bits&bits=10&step=5&repair=0')
  await jumpBy(page, 700)
  const drifting = await inspect<Snapshot>(page)
  const repair = page.locator('.moon-repair input[type=text]')
  await repair.fill('10')
  await repair.press('Enter')
  await expect(page).toHaveURL(/repair=10/)
  await jumpBy(page, 700)
  const repaired = await inspect<Snapshot>(page)
  const u = repaired.roundingUnit
  expect(repaired.state.repair).toBe(10)
  expect(drifting.errors.orthonormality.b).toBeGreaterThan(50 * u)
  expect(repaired.errors.orthonormality.b).toBeLessThan(6 * u)
  expect(Math.abs(repaired.errors.determinant.b - 1)).toBeLessThan(6 * u)
  expect(repaired.errors.orthonormality.d).toBeLessThan(1e-6) // (d) is float32 and repaired too
})

test('bad input shows a message beside the field and changes nothing', async ({ page }) => {
  await openScene(page, 'moon?precision=bits&bits=8')
  const bits = page.locator('.moon-bits input[type=text]')
  await bits.fill('8x')
  await bits.press('Enter')
  await expect(page.locator('.moon-bits .field-error')).not.toBeEmpty()
  await expect(bits).toHaveAttribute('aria-invalid', 'true')
  const step = page.locator('.moon-step input[type=text]')
  await step.fill('0')
  await step.press('Enter')
  await expect(page.locator('.moon-step .field-error')).not.toBeEmpty()
  const s = await inspect<Snapshot>(page)
  expect(s.state.bits).toBe(8)
  expect(s.state.step).toBe(5)
  // A broken URL gives a notice and the defaults.
  await openScene(page, 'moon?precision=float16&bits=1e400&step=abc')
  await expect(page.locator('.notice')).toContainText('precision')
  expect((await inspect<Snapshot>(page)).state.precision).toBe('float64')
})

test('keyboard: → steps one frame, space plays and pauses; a long jump shows progress and can be cancelled', async ({
  page,
}) => {
  await openScene(page, 'moon?precision=float32')
  await page.locator('.moon-card-a .view').focus()
  await page.keyboard.press('ArrowRight')
  await page.keyboard.press('ArrowRight')
  expect((await inspect<Snapshot>(page)).frame).toBe(2)
  await page.keyboard.press(' ')
  await page.waitForFunction(() => (window.animationLab?.inspect() as { frame: number }).frame > 6)
  await page.keyboard.press(' ')
  const paused = await inspect<Snapshot>(page)
  expect(paused.playing).toBe(false)
  // float32 for 10⁷ frames takes far longer than a test: it must run in slices, and Cancel must leave things be.
  const field = page.locator('.moon-jump-frames input[type=text]')
  await field.fill('10000000')
  await field.press('Enter')
  await page.locator('.moon-jump').click()
  await expect(page.locator('.moon-progress progress')).toBeVisible()
  await page.waitForFunction(() => ((window.animationLab?.inspect() as Snapshot).busy?.progress ?? 0) > 0.001)
  // Not frozen: the page answers and the work moves on between two looks.
  const first = (await inspect<Snapshot>(page)).busy!.progress
  await page.waitForFunction(
    (before) => ((window.animationLab?.inspect() as Snapshot).busy?.progress ?? 0) > before,
    first,
  )
  await page.locator('.moon-cancel').click()
  const after = await inspect<Snapshot>(page)
  expect(after.busy).toBeNull()
  expect(after.frame).toBe(paused.frame)
  await expect(page.locator('.moon-progress')).toBeHidden()
  await expect(page.locator('.moon-cancelled')).not.toBeEmpty()
})

test('the URL keeps the state, and a lost WebGL context re-mounts it; leaving frees the GPU memory', async ({
  page,
}) => {
  await openScene(page, 'moon?precision=bits&bits=12&step=5&repair=0&frame=144')
  await idle(page)
  expect((await inspect<Snapshot>(page)).frame).toBe(144)
  await page.keyboard.press('3') // preset: 8-bit mantissa
  await expect(page).toHaveURL(/precision=bits&bits=8/)
  expect(await page.evaluate(() => window.animationLab!.loseContext())).toBe(true)
  await contextLost(page)
  expect(await page.evaluate(() => window.animationLab!.restoreContext())).toBe(true)
  await page.waitForFunction(() => document.body.dataset.ready === 'true')
  await idle(page)
  const s = await inspect<Snapshot>(page)
  expect(s.state.bits).toBe(8)
  expect(await pixelSpread(page)).toBeGreaterThan(5)
  const mounted = await page.evaluate(() => window.animationLab!.memory())
  await page.goto('./#/?lang=en')
  await page.waitForFunction(() => document.body.dataset.scene === 'home')
  const left = await page.evaluate(() => window.animationLab!.memory())
  expect(left.geometries).toBeLessThan(mounted.geometries)
  expect(left.geometries).toBe(0)
})

test('embedded at 360×300 in Polish it still draws and reads', async ({ page }) => {
  await page.setViewportSize({ width: 360, height: 300 })
  await openScene(page, 'moon?precision=bits&bits=8&frame=200', { lang: 'pl', embed: true })
  await idle(page)
  expect(await pixelSpread(page)).toBeGreaterThan(5)
  await expect(page.locator('.moon-clock')).toContainText('Klatka')
  await screenshot(page, 'moon-embed-pl.png')
})

test('screenshots in both languages', async ({ page }) => {
  await page.setViewportSize({ width: 1280, height: 1700 })
  for (const lang of ['en', 'pl'] as const) {
    await openScene(page, 'moon?precision=bits&bits=8&step=5&repair=0&frame=300', { lang })
    await idle(page)
    await settle(page)
    await screenshot(page, `moon-${lang}.png`, { fullPage: true })
  }
})

test('issue 14: the slide’s full titles on screen; periodicity per method, measured, in Polish plurals', async ({
  page,
}) => {
  // float64, 10 000 orbits: (b)'s R repeats every 72 frames, (a)'s points every 792, gl-matrix's (d) does not repeat.
  await openScene(page, 'moon?precision=float64&frame=720000', { lang: 'pl' })
  await expect(page.locator('.moon-band-a .moon-title-full')).toBeVisible()
  await expect(page.locator('.moon-band-a .moon-title-full')).toHaveText(
    '(a) Obracanie przez zastosowanie macierzy przyrostowego obrotu',
  )
  await expect(page.locator('.moon-band-c .moon-title-full')).toHaveText(
    '(c) Obracanie przy użyciu macierzy przekształcenia utworzonej osobno dla każdej klatki',
  )
  const status = page.locator('.moon-status')
  await expect(status).toContainText('792 klatki (11,0 okrążenia)', { timeout: 40_000 })
  await expect(status).toContainText('(b): R powtarza się co 72 klatki (1,0 okrążenia)')
  await expect(status).toContainText('(d): R nie powtórzyła się')
  await expect(status).not.toContainText('klatek (')
  await page.locator('.moon-card').first().scrollIntoViewIfNeeded()
  await screenshot(page, 'moon-titles-periodicity-pl.png', { fullPage: true })
})

test('issue 27: a long seek runs in workers; where none can start, on the main thread, to the same numbers', async ({
  page,
}) => {
  // From the page's first script on, each animation frame notes where the running job's work is done.
  await page.addInitScript(() => {
    const seen: boolean[] = []
    ;(window as unknown as { inWorkers: boolean[] }).inWorkers = seen
    const look = (): void => {
      const busy = (window.animationLab?.inspect() as { busy?: { inWorkers: boolean } | null } | null)?.busy
      if (busy && !seen.includes(busy.inWorkers)) seen.push(busy.inWorkers)
      requestAnimationFrame(look)
    }
    requestAnimationFrame(look)
  })
  const route = 'moon?precision=float32&step=5&repair=0&frame=100000'
  const run = async (): Promise<{ where: boolean[]; s: Snapshot }> => {
    await page.goto('about:blank')
    await openScene(page, route)
    await idle(page)
    const where = await page.evaluate(() => (window as unknown as { inWorkers: boolean[] }).inWorkers)
    return { where, s: await inspect<Snapshot>(page) }
  }
  const inWorkers = await run()
  expect(inWorkers.where).toEqual([true])
  expect(inWorkers.s.frame).toBe(100_000)
  // A page whose policy or browser refuses workers: the constructor throws. No console error, the same numbers.
  await page.addInitScript(() => {
    window.Worker = class {
      constructor() {
        throw new DOMException('workers are refused here', 'SecurityError')
      }
    } as unknown as typeof Worker
  })
  const here = await run()
  // (Meant for workers until the first one fails to start, then here.)
  expect(here.where.at(-1)).toBe(false)
  expect(here.s.errors).toEqual(inWorkers.s.errors)
  expect(here.s.history).toEqual(inWorkers.s.history)
  expect(here.s.frame).toBe(100_000)
})
