/** Exercises outside an LMS: the work is kept across a reload; exercise= brings the panel into view. */
import { test, expect, openScene } from './fixtures'

/** The open exercise's expected answers, from the test hook, as strings for the fields. */
async function expected(page: import('@playwright/test').Page): Promise<string[]> {
  // The exercises load after the scene's first frame.
  await page.waitForFunction(() => window.animationLab?.exercise() != null)
  const shown = (await page.evaluate(() => window.animationLab?.exercise())) as {
    expected: Record<string, number>
  }
  return Object.values(shown.expected).map((v) => String(v))
}

test('answers, revealed hints and the result survive a reload', async ({ page }) => {
  await openScene(page, 'axis-angle?exercise=1&seed=3')
  const panel = page.locator('.exercises')
  const fields = panel.locator('.exercise-answers input')
  const right = await expected(page)
  const last = right.length - 1
  await expect(fields).toHaveCount(right.length)
  for (const [i, value] of right.entries()) await fields.nth(i).fill(i === last ? '12345' : value)
  await panel.getByRole('button', { name: 'Check' }).click()
  await expect(panel.locator('.exercise-feedback')).toHaveText(/Not yet/)
  await panel.getByRole('button', { name: 'Hint' }).click()
  await expect(panel.locator('.exercise-hints li')).toHaveCount(1)
  await fields.nth(last).fill(right[last]) // typed after the check: kept too

  await page.reload()
  await page.waitForFunction(() => document.body.dataset.ready === 'true')
  await expect(fields.nth(0)).toHaveValue(right[0])
  await expect(fields.nth(last)).toHaveValue(right[last])
  await expect(panel.locator('.exercise-hints li')).toHaveCount(1)
  await expect(panel.locator('.exercise-feedback')).toHaveText(/Not yet/) // the last check, as it was
  await expect(fields.nth(last)).toHaveAttribute('aria-invalid', 'true')

  await panel.getByRole('button', { name: 'Check' }).click()
  await expect(panel.locator('.exercise-feedback')).toHaveText('Correct!')
  await page.reload()
  await page.waitForFunction(() => document.body.dataset.ready === 'true')
  await expect(panel.locator('.exercise-feedback')).toHaveText('Correct!')
  const work = await page.evaluate(() =>
    JSON.parse(localStorage.getItem('animation-lab:exercise-work') ?? '{}'),
  )
  expect(work['axis-angle:1:3']).toMatchObject({ attempts: 2, correct: true, best: 1, hints: 1 })
})

test('exercise= scrolls the panel into view and focuses its first field', async ({ page }) => {
  await openScene(page, 'gimbal?exercise=2&seed=5')
  const first = page.locator('.exercise-answers input').first()
  await expect(first).toBeFocused()
  await expect(page.locator('.exercises')).toBeInViewport()
})

test('an exercise number that does not exist gives the invalid-parameter notice', async ({ page }) => {
  await openScene(page, 'euler?exercise=9&seed=abc')
  await expect(page.locator('.notice')).toContainText('exercise, seed')
  await expect(page.locator('.exercise-body')).toBeEmpty()
})

test('an assignment in the address walks through its exercises with a score', async ({ page }) => {
  await page.goto('./#/?assignment=axis-angle:1,interpolation:2&lang=en')
  await page.waitForFunction(
    () => document.body.dataset.scene === 'axis-angle' && document.body.dataset.ready === 'true',
  )
  const bar = page.getByRole('navigation', { name: 'Assignment' })
  await expect(bar.locator('li')).toHaveCount(2)
  await expect(bar.locator('[aria-current="step"]')).toContainText('exercise 1')
  await expect(bar).toContainText('Score: 0%')
  expect(page.url()).toMatch(/exercise=1&seed=\d+&assignment=axis-angle(:|%3A)1,interpolation(:|%3A)2/)
  await page.waitForFunction(() => window.animationLab?.exercise() != null)
  const shown = (await page.evaluate(() => window.animationLab?.exercise())) as {
    expected: Record<string, number>
  }
  const fields = page.locator('.exercise-answers input')
  for (const [i, value] of Object.values(shown.expected).entries()) await fields.nth(i).fill(String(value))
  await fields.last().press('Enter')
  await expect(bar).toContainText('Score: 50%')
  await bar.getByRole('button', { name: /Next exercise/ }).click()
  await page.waitForFunction(
    () => document.body.dataset.scene === 'interpolation' && document.body.dataset.ready === 'true',
  )
  await expect(bar.locator('[aria-current="step"]')).toContainText('exercise 2')
})
