/**
 * The lecture as one guided path (#/tour/N, src/tour): every step loads and draws, the keys move the
 * hash and the counter together, the overview jumps, the presenter window and the main window follow
 * each other both ways, and ] / [ walk the scenes outside the tour.
 */
import type { Page } from '@playwright/test'
import { STEPS } from '../../src/tour/steps'
import { SCENE_IDS } from './scene-ids'
import { test, expect, openScene, pixelSpread } from './fixtures'

const TOTAL = STEPS.length

/** Waits until step n is mounted: its band, its scene, the scene ready. */
async function atStep(page: Page, n: number): Promise<void> {
  await page.waitForFunction(
    ({ n, scene }) =>
      document.querySelector<HTMLElement>('.tour-band')?.dataset.step === String(n) &&
      document.body.dataset.scene === scene &&
      document.body.dataset.ready === 'true',
    { n, scene: STEPS[n - 1].scene },
  )
}

test('every step loads with a drawn view and no console error, stepping with PageDown', async ({ page }) => {
  test.setTimeout(300_000)
  await page.goto('./#/tour/1?lang=pl')
  for (let n = 1; n <= TOTAL; n++) {
    await atStep(page, n)
    await expect(page.locator('.tour-counter')).toHaveText(`${n} / ${TOTAL}`)
    await expect(page.locator('.tour-title')).toHaveText(STEPS[n - 1].title.pl)
    // The frame's views (a scene's figures; the quaternion algebra is one), else its first visible 3D view.
    const views = page.locator('.frame-views:visible, .view:visible').first()
    const selector = (await views.count()) > 0 ? '.frame-views:visible, .view:visible' : '.scene-root'
    expect(await pixelSpread(page, selector, { center: true }), `step ${n} draws`).toBeGreaterThan(5)
    // The band is above the views, never over one.
    const band = await page.locator('.tour-band').boundingBox()
    const view = await page.locator(selector).first().boundingBox()
    expect(band && view && band.y + band.height <= view.y + 1, `step ${n}: the band is above the view`).toBe(
      true,
    )
    if (n < TOTAL) await page.keyboard.press('PageDown')
  }
  await expect(page.locator('html')).toHaveClass(/lecture/)
})

test('PageDown five times from step 1 lands on step 6, hash and counter agreeing; the keys go back and to the ends', async ({
  page,
}) => {
  await page.goto('./#/tour/1?lang=en')
  await atStep(page, 1)
  for (let i = 0; i < 5; i++) {
    await page.keyboard.press('PageDown')
    await atStep(page, i + 2)
  }
  expect(new URL(page.url()).hash).toMatch(/^#\/tour\/6(\?|$)/)
  await expect(page.locator('.tour-counter')).toHaveText(`6 / ${TOTAL}`)
  await expect(page.locator('.tour-progress')).toHaveAttribute('aria-valuenow', '6')
  await page.keyboard.press('p')
  await atStep(page, 5)
  await page.keyboard.press('PageUp')
  await atStep(page, 4)
  await page.keyboard.press('n')
  await atStep(page, 5)
  await page.keyboard.press('End')
  await atStep(page, TOTAL)
  await page.keyboard.press('Home')
  await atStep(page, 1)
  // A reload returns to the step.
  await page.goto('./#/tour/6?lang=en')
  await page.reload()
  await atStep(page, 6)
})

const firstGimbal = STEPS.findIndex((step) => step.scene === 'gimbal') + 1

test('a step of the same scene is taken in place: the angles turn, or jump with reduced motion', async ({
  page,
}) => {
  for (const reducedMotion of ['no-preference', 'reduce'] as const) {
    await page.emulateMedia({ reducedMotion })
    await page.goto(`./#/tour/${firstGimbal}?lang=en`)
    await page.reload()
    await atStep(page, firstGimbal)
    // A mark on the view: a fresh mount would drop it.
    await page.evaluate(() => (document.querySelector<HTMLElement>('.view')!.dataset.mark = 'kept'))
    await page.keyboard.press('PageDown')
    await page.waitForFunction(
      (n) => document.querySelector<HTMLElement>('.tour-band')?.dataset.step === String(n),
      firstGimbal + 1,
    )
    const target = new URLSearchParams(STEPS[firstGimbal].params).get('angles')!.split(',').map(Number)
    const at = (): Promise<number[]> =>
      page.evaluate(() => (window.animationLab?.inspect() as { angles: number[] }).angles)
    if (reducedMotion === 'reduce') expect(await at()).toEqual(target)
    else {
      expect(await at(), 'still turning').not.toEqual(target)
      await expect.poll(at, { timeout: 5000 }).toEqual(target)
    }
    expect(await page.evaluate(() => document.querySelector<HTMLElement>('.view')?.dataset.mark)).toBe('kept')
    await expect(page.locator('.tour-band')).toHaveCount(1)
    await expect(page.locator('.tour-counter')).toHaveText(`${firstGimbal + 1} / ${TOTAL}`)
  }
})

test('the overview lists the steps by section, jumps, and closes with Esc; b blanks the screen', async ({
  page,
}) => {
  await page.goto('./#/tour/2?lang=pl')
  await atStep(page, 2)
  await page.keyboard.press('g')
  const dialog = page.getByRole('dialog')
  await expect(dialog).toBeVisible()
  await expect(dialog.locator('.tour-overview-section')).toHaveCount(8)
  await expect(dialog.locator('.tour-overview-step')).toHaveCount(TOTAL)
  await expect(dialog.locator('[aria-current="step"]')).toHaveAttribute('data-step', '2')
  await page.keyboard.press('Escape')
  await expect(dialog).toHaveCount(0)
  await atStep(page, 2)
  await page.keyboard.press('g')
  await page.locator('.tour-overview-step[data-step="20"]').click()
  await atStep(page, 20)
  await expect(page.getByRole('dialog')).toHaveCount(0)
  expect(new URL(page.url()).hash).toMatch(/^#\/tour\/20(\?|$)/)
  await page.keyboard.press('b')
  await expect(page.locator('.tour-blank')).toBeVisible()
  await page.keyboard.press('x')
  await expect(page.locator('.tour-blank')).toHaveCount(0)
  await atStep(page, 20)
})

test('the presenter window and the main window stay in step both ways', async ({ page, context }) => {
  test.setTimeout(120_000)
  await page.goto('./#/tour/3?lang=pl')
  await atStep(page, 3)
  const presenter = await context.newPage()
  const presenterErrors: string[] = []
  presenter.on('console', (message) => {
    if (message.type() === 'error') presenterErrors.push(message.text())
  })
  presenter.on('pageerror', (error) => presenterErrors.push(error.message))
  await presenter.goto('./#/tour/3?presenter=1&lang=pl')
  await presenter.waitForFunction(() => document.body.dataset.scene === 'tour-presenter')
  await expect(presenter.locator('.tour-presenter-counter')).toHaveText(`3 / ${TOTAL}`)
  await expect(presenter.locator('.tour-presenter-notes-text')).toHaveText(STEPS[2].notes.pl)
  await expect(presenter.locator('.tour-presenter-next')).toContainText(STEPS[3].title.pl)
  await expect(presenter.locator('.tour-clock')).toHaveText(/^\d\d:\d\d:\d\d$/)
  await expect(presenter.locator('iframe.tour-preview')).toHaveAttribute('src', /#\/moon\?.*embed=1/)

  // The presenter moves: the main window follows.
  await presenter.keyboard.press('PageDown')
  await expect(presenter.locator('.tour-presenter-counter')).toHaveText(`4 / ${TOTAL}`)
  expect(new URL(presenter.url()).hash).toMatch(/^#\/tour\/4\?presenter=1/)
  await atStep(page, 4)
  // The main window moves: the presenter follows.
  await page.keyboard.press('PageDown')
  await atStep(page, 5)
  await expect(presenter.locator('.tour-presenter-counter')).toHaveText(`5 / ${TOTAL}`)
  await expect(presenter.locator('.tour-presenter-notes-text')).toHaveText(STEPS[4].notes.pl)
  // The buttons and the overview count as moves too.
  await presenter.locator('.tour-next').click()
  await atStep(page, 6)
  await page.keyboard.press('g')
  await page.locator('.tour-overview-step[data-step="9"]').click()
  await atStep(page, 9)
  await expect(presenter.locator('.tour-presenter-counter')).toHaveText(`9 / ${TOTAL}`)
  await expect(presenter.locator('iframe.tour-preview')).toHaveAttribute('src', /#\/orthonormalization\?/)
  // The preview draws the step's scene.
  const preview = presenter.frameLocator('iframe.tour-preview')
  await expect(preview.locator('.view').first()).toBeVisible()
  await presenter.close()
  expect(presenterErrors).toEqual([])
})

test('outside the tour, ] and [ go to the next and the previous scene in the lecture order', async ({
  page,
}) => {
  await openScene(page, SCENE_IDS[0])
  await page.keyboard.press(']')
  await page.waitForFunction(
    (id) => document.body.dataset.scene === id && document.body.dataset.ready === 'true',
    SCENE_IDS[1],
  )
  expect(new URL(page.url()).hash).toMatch(new RegExp(`^#/${SCENE_IDS[1]}`))
  await page.keyboard.press('[')
  await page.waitForFunction(
    (id) => document.body.dataset.scene === id && document.body.dataset.ready === 'true',
    SCENE_IDS[0],
  )
  // In embed mode too, and the language stays.
  await openScene(page, SCENE_IDS[3], { lang: 'pl', embed: true })
  await page.keyboard.press(']')
  await page.waitForFunction(
    (id) => document.body.dataset.scene === id && document.body.dataset.ready === 'true',
    SCENE_IDS[4],
  )
  expect(new URL(page.url()).hash).toContain('lang=pl')
  expect(new URL(page.url()).hash).toContain('embed=1')
})
