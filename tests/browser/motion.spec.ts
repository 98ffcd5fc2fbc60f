/**
 * prefers-reduced-motion (issue 24; WCAG 2.2.2, 2.3.3): with it, nothing starts by itself. Every scene is opened with
 * the preference set, and once its first frames are drawn no further frame is drawn over the next 30 animation
 * frames (the renderer draws on demand, so a drawn frame is something moving), and the scene does not say it plays.
 */
import { expect, inspect, nextFrames, openScene, test } from './fixtures'
import { SCENE_IDS } from './scene-ids'

const framesRendered = (page: import('@playwright/test').Page): Promise<number> =>
  page.evaluate(() => window.animationLab?.framesRendered() ?? 0)

for (const id of SCENE_IDS) {
  test(`#/${id}: with prefers-reduced-motion nothing moves by itself`, async ({ page }) => {
    await page.emulateMedia({ reducedMotion: 'reduce' })
    await openScene(page, id)
    // The first frames (the panel, the fonts, the orbit controls arriving) are drawn, then the count stands still.
    let last = -1
    await expect
      .poll(async () => {
        const now = await framesRendered(page)
        await nextFrames(page, 5)
        const settled = now === last && now === (await framesRendered(page))
        last = now
        return settled
      })
      .toBe(true)
    const before = await framesRendered(page)
    await nextFrames(page, 30)
    expect(await framesRendered(page)).toBe(before)
    const shown = await inspect<{ playing?: unknown }>(page)
    expect(shown.playing ?? false).toBe(false)
  })
}
