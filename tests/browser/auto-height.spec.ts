/**
 * Auto-height (issue 26, defect 6): a course page that sizes its iframe from the `resize` messages hears the
 * settled height of each page, never one measured while the shell swaps pages (a route change posted 9279 px).
 */
import type { Frame } from '@playwright/test'
import { test, expect } from './fixtures'
import { useCoursePage } from './course-page'

const course = useCoursePage({ width: 800, height: 600 })
const received = course.received

/** The frame's page height as the app measures it, once the page is ready and two frames have passed. */
async function settledHeight(frame: Frame, scene: string): Promise<number> {
  await frame.waitForFunction(
    (scene) => document.body.dataset.scene === scene && document.body.dataset.ready === 'true',
    scene,
  )
  return frame.evaluate(
    () =>
      new Promise<number>((resolve) =>
        requestAnimationFrame(() =>
          requestAnimationFrame(() => {
            const body = document.body
            const style = getComputedStyle(body)
            resolve(
              Math.ceil(
                body.getBoundingClientRect().height +
                  parseFloat(style.marginTop) +
                  parseFloat(style.marginBottom),
              ),
            )
          }),
        ),
      ),
  )
}

test('each route’s resize messages carry its settled height only', async ({ page, baseURL }) => {
  const frame = await course.open(page, baseURL!, 'gimbal?lang=en')
  const first = await settledHeight(frame, 'gimbal')
  await expect
    .poll(async () => (await received(page)).filter((m) => m.type === 'resize').at(-1)?.height)
    .toBe(first)
  for (const scene of ['quaternions', 'orthonormalization', 'gimbal']) {
    const before = (await received(page)).length
    await frame.evaluate((scene) => (location.hash = `#/${scene}?lang=en`), scene)
    const height = await settledHeight(frame, scene)
    const heights = (await received(page))
      .slice(before)
      .filter((m) => m.type === 'resize')
      .map((m) => m.height)
    // Nothing in between: every height posted for this route is the settled one (none at all if it equals the last).
    expect(
      heights.every((h) => h === height),
      `${scene}: ${heights.join(', ')} vs ${height}`,
    ).toBe(true)
    await expect
      .poll(async () => (await received(page)).filter((m) => m.type === 'resize').at(-1)?.height)
      .toBe(height)
  }
})
