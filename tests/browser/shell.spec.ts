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

test('Reset shows the scene as it starts (state, cameras, playing), and Back undoes it', async ({ page }) => {
  // Null while the scene is mounted anew.
  const inspect = async () =>
    (await page.evaluate(() => window.animationLab?.inspect() ?? null)) as {
      state: Record<string, unknown>
      playing: boolean
    } | null
  const cameras = () => page.evaluate(() => window.animationLab?.cameras())
  // The scene as a fresh mount of its defaults shows it: the expected state and cameras.
  await openScene(page, 'interpolation')
  const start = (await inspect())!
  const startCameras = await cameras()
  await openScene(page, 'interpolation?t=0.74&shortest=0&show=nlerp')
  expect((await inspect())?.state.t).toBe(0.74)
  // The camera orbited by a drag across the first view's empty corner.
  const box = (await page.locator('.view').first().boundingBox())!
  await page.mouse.move(box.x + box.width * 0.1, box.y + box.height * 0.9)
  await page.mouse.down()
  await page.mouse.move(box.x + box.width * 0.4, box.y + box.height * 0.7, { steps: 8 })
  await page.mouse.up()
  expect(await cameras()).not.toEqual(startCameras)
  await page.keyboard.press(' ') // playing
  await expect.poll(async () => (await inspect())?.playing).toBe(true)
  await page.getByRole('button', { name: 'Reset', exact: true }).click()
  await expect.poll(async () => (await inspect())?.state).toEqual(start.state)
  await page.waitForFunction(() => document.body.dataset.ready === 'true')
  expect((await inspect())?.playing).toBe(start.playing)
  // Each view's camera is back where a fresh mount puts it. The orbit controls carry it position → spherical →
  // position (atan2, acos, sin, cos: each within 1 ulp in V8, so about 4 ulps a round), and two mounts run a
  // different count of rounds: 8 ulps of each coordinate's magnitude, two rounds, bound the difference.
  const after = (await cameras())!
  expect(after.length).toBe(startCameras!.length)
  after.forEach((position, view) =>
    position.forEach((value, axis) => {
      const expected = startCameras![view][axis]
      expect(Math.abs(value - expected)).toBeLessThanOrEqual(8 * Number.EPSILON * Math.abs(expected))
    }),
  )
  expect(new URL(page.url()).hash).not.toContain('t=0.74')
  // Back: the state as it was when Reset was pressed (the address had followed the playing t).
  await page.goBack()
  const backT = Number(new URLSearchParams(new URL(page.url()).hash.split('?')[1]).get('t'))
  expect(backT).not.toBe(start.state.t)
  await expect.poll(async () => (await inspect())?.state.t).toBe(backT)
  expect((await inspect())?.state.shortest).toBe(false)
})
