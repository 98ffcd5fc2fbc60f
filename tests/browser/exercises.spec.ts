import { test, expect, openScene } from './fixtures'

test('an exercise opens from the URL, checks answers, and remembers progress (en and pl)', async ({
  page,
}) => {
  await openScene(page, 'quaternions?exercise=1&seed=1')
  const panel = page.locator('.exercises')
  await expect(panel.getByRole('heading', { name: /Exercise 1/ })).toBeVisible()
  await expect(panel).toContainText('[2, −2i + 3j − 4k]') // the slide's qa
  // A wrong answer, with a letter in one field: marked, and nothing else happens.
  const fields = panel.locator('.exercise-answers input')
  await expect(fields).toHaveCount(4)
  for (const [i, value] of ['-41', '-4', 'abc', '-20'].entries()) await fields.nth(i).fill(value)
  await panel.getByRole('button', { name: 'Check' }).click()
  await expect(panel.locator('.exercise-feedback')).toHaveText(/Not yet/)
  await expect(fields.nth(2)).toHaveAttribute('aria-invalid', 'true')
  // The letter is said to be no number, not marked as a wrong answer (issue 14 §7).
  await expect(panel.locator('.answer-status').nth(2)).toHaveText(/not a number/)
  await expect(panel.locator('.answer-status').nth(0)).toHaveText(/right/)
  // The lecture's qb·qa = [−41, −8, 17, −12].
  for (const [i, value] of ['-41', '-8', '17', '-12'].entries()) await fields.nth(i).fill(value)
  await panel.getByRole('button', { name: 'Check' }).click()
  await expect(panel.locator('.exercise-feedback')).toHaveText('Correct!')
  // Hints come one at a time, the solution is there, the link names the variant.
  await panel.getByRole('button', { name: 'Hint' }).click()
  await expect(panel.locator('.exercise-hints li')).toHaveCount(1)
  await panel.getByText('Worked solution').click()
  await expect(panel.locator('.exercise-solution')).toContainText('−41')
  await expect(panel.locator('.exercise-share')).toContainText('exercise=1&seed=1')
  // Progress is kept in this browser, and the list shows it after a reload, in Polish.
  expect(await page.evaluate(() => localStorage.getItem('animation-lab:exercises'))).toContain(
    'quaternions:1:1',
  )
  await openScene(page, 'quaternions?exercise=1&seed=1', { lang: 'pl' })
  await expect(page.locator('.exercises')).toContainText('Ćwiczenie 1')
  await expect(page.locator('.exercise-list button').first()).toContainText('✓')
})

test('another variant changes the numbers and the URL', async ({ page }) => {
  await openScene(page, 'gimbal?exercise=2&seed=5')
  const prompt = page.locator('.exercise-prompt')
  const before = await prompt.textContent()
  await page.getByRole('button', { name: 'Another variant' }).click()
  await expect(prompt).not.toHaveText(before ?? '')
  expect(page.url()).toMatch(/exercise=2/)
  expect(page.url()).not.toMatch(/seed=5(&|$)/)
})
