/** Keyboard, Back and the shell's parameters (issue 14 §5 and §7). */
import { test, expect, openScene } from './fixtures'

test('Back after a language switch shows the scene and the language the address names', async ({ page }) => {
  await page.goto('./?lang=pl#/gimbal')
  await page.waitForFunction(
    () => document.body.dataset.scene === 'gimbal' && document.body.dataset.ready === 'true',
  )
  await page.locator('.scene-nav a[href="#/interpolation"]').click()
  await page.waitForFunction(
    () => document.body.dataset.scene === 'interpolation' && document.body.dataset.ready === 'true',
  )
  await page.getByRole('button', { name: /Przełącz na angielski/ }).click()
  await expect(page.locator('html')).toHaveAttribute('lang', 'en')
  await page.goBack()
  await page.waitForFunction(
    () => document.body.dataset.scene === 'gimbal' && document.body.dataset.ready === 'true',
  )
  expect(new URL(page.url()).hash).toMatch(/^#\/gimbal/)
  await page.goForward()
  await page.waitForFunction(
    () => document.body.dataset.scene === 'interpolation' && document.body.dataset.ready === 'true',
  )
  await expect(page.locator('html')).toHaveAttribute('lang', 'en')
})

test('invalid shell parameters give a notice and are not written back into the address', async ({ page }) => {
  await page.goto(`./#/gimbal?lang=abc&embed=NaN&seed=${'9'.repeat(300)}`)
  await page.waitForFunction(
    () => document.body.dataset.scene === 'gimbal' && document.body.dataset.ready === 'true',
  )
  // lang and embed in the shell's notice, seed in the exercises' one.
  await expect(page.locator('.notices')).toContainText(/lang/)
  await expect(page.locator('.notices')).toContainText(/embed/)
  await expect(page.locator('.notices')).toContainText(/seed/)
  await expect.poll(() => new URL(page.url()).hash).not.toMatch(/lang=|embed=|seed=/)
})

test('Esc leaves a field and gives the keys back to the scene', async ({ page }) => {
  await openScene(page, 'gimbal')
  const field = page.locator('.main input[type="text"]').first()
  await field.focus()
  await page.keyboard.press('Escape')
  await expect(field).not.toBeFocused()
  expect(await page.evaluate(() => document.activeElement?.classList.contains('view'))).toBe(true)
})

test('the help opens at its top, focused on itself, and lists no key twice', async ({ page }) => {
  await page.setViewportSize({ width: 1280, height: 720 })
  for (const id of ['gimbal', 'interpolation', 'euler', 'axis-angle']) {
    await openScene(page, id)
    await page.keyboard.press('?')
    const dialog = page.getByRole('dialog')
    await expect(dialog).toBeVisible()
    await expect(dialog).toBeFocused()
    expect(await dialog.evaluate((d) => d.scrollTop)).toBe(0)
    await expect(dialog.locator('h2')).toBeInViewport()
    const rows = await dialog.locator('.shortcut-list dt').allTextContents()
    const keys = rows.flatMap((row) => row.split(/\s+/)).filter((k) => k.length > 0)
    expect(new Set(keys).size, `${id}: ${rows.join(' | ')}`).toBe(keys.length)
    for (const [key, label] of await dialog
      .locator('.shortcut-list dt')
      .evaluateAll((dts) =>
        dts.map((dt) => [dt.textContent ?? '', dt.nextElementSibling?.textContent ?? '']),
      ))
      expect(label.startsWith(`${key}:`) || label.startsWith(`${key} —`), `${id}: "${key} — ${label}"`).toBe(
        false,
      )
    await page.keyboard.press('Escape')
  }
})

test('the language switch (l) keeps the animation playing and the camera where it was', async ({ page }) => {
  for (const id of ['moon', 'interpolation']) {
    await openScene(page, id)
    const view = page.locator('.frame-views .view').first()
    const box = (await view.boundingBox())!
    // Orbit the camera by dragging across the view, then play.
    await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2)
    await page.mouse.down()
    await page.mouse.move(box.x + box.width / 2 + 80, box.y + box.height / 2 + 30, { steps: 5 })
    await page.mouse.up()
    const before = await page.evaluate(() => window.animationLab!.cameras())
    await view.focus()
    await page.keyboard.press(' ')
    await expect
      .poll(() => page.evaluate(() => (window.animationLab!.inspect() as { playing: boolean }).playing))
      .toBe(true)
    await page.keyboard.press('l')
    await page.waitForFunction(
      () => document.documentElement.lang === 'pl' && document.body.dataset.ready === 'true',
    )
    expect(
      await page.evaluate(() => (window.animationLab!.inspect() as { playing: boolean }).playing),
      id,
    ).toBe(true)
    const after = await page.evaluate(() => window.animationLab!.cameras())
    expect(after.length, id).toBe(before.length)
    after.forEach((position, i) =>
      position.forEach((value, j) =>
        expect(Math.abs(value - before[i][j]), `${id} camera ${i}`).toBeLessThan(1e-6),
      ),
    )
    await page.keyboard.press(' ') // stop before the next scene
  }
})
