import { SCENE_IDS } from './scene-ids'
import { test, expect, openScene } from './fixtures'

test('the home page lists every scene in the lecture order, in both languages', async ({ page }) => {
  await page.goto('./#/?lang=en')
  const titles = page.locator('.scene-card-title')
  await expect(titles).toHaveCount(SCENE_IDS.length)
  const hrefs = await page
    .locator('.scene-card')
    .evaluateAll((links) => links.map((a) => a.getAttribute('href')))
  expect(hrefs).toEqual(SCENE_IDS.map((id) => `#/${id}`))
  await expect(titles.first()).toHaveText('Accumulation of rounding errors')
  await page.getByRole('button', { name: /Switch to Polish/ }).click()
  await expect(titles.first()).toHaveText('Akumulacja błędów zaokrągleń')
  await expect(page.locator('html')).toHaveAttribute('lang', 'pl')
})

test('the language choice is remembered', async ({ page }) => {
  await page.goto('./#/?lang=pl')
  await page.keyboard.press('l')
  await expect(page.locator('html')).toHaveAttribute('lang', 'en')
  await page.goto('./#/')
  await page.reload()
  await expect(page.locator('html')).toHaveAttribute('lang', 'en')
})

for (const id of SCENE_IDS) {
  test(`#/${id} loads in both languages and in embed mode`, async ({ page }) => {
    await openScene(page, id, { lang: 'pl' })
    await expect(page.locator('.chrome')).toBeVisible()
    const polish = await page.locator('.scene-title').textContent()
    await openScene(page, id, { lang: 'en', embed: true })
    await expect(page.locator('.chrome')).toBeHidden()
    await page.keyboard.press('l')
    await page.waitForFunction(() => document.documentElement.lang === 'pl')
    expect(polish).toBeTruthy()
  })
}

test('an unknown route and hostile parameters give a notice, never injected HTML', async ({ page }) => {
  await page.goto('./#/no-such-scene?lang=en')
  await expect(page.locator('.notice')).toContainText('There is no scene')
  await page.goto(`./#/<img src=x onerror=alert(1)>?lang=en`)
  await expect(page.locator('.notice')).toBeVisible()
  expect(await page.locator('img[src="x"]').count()).toBe(0)
})

test('the help overlay opens with ? and closes with Escape', async ({ page }) => {
  await page.goto('./#/?lang=en')
  await page.keyboard.press('?')
  await expect(page.getByRole('dialog')).toContainText('Keyboard shortcuts')
  await page.keyboard.press('Escape')
  await expect(page.getByRole('dialog')).toHaveCount(0)
})
