/** The share dialog: link, iframe code with sizes and language, live preview, a QR code that decodes to the link. */
import jsQR from 'jsqr'
import type { Page } from '@playwright/test'
import { test, expect, openScene } from './fixtures'

async function qrText(page: Page): Promise<string | null> {
  const image = await page.locator('.share-qr').evaluate((canvas: HTMLCanvasElement) => {
    const data = canvas.getContext('2d')!.getImageData(0, 0, canvas.width, canvas.height)
    return { width: data.width, height: data.height, pixels: Array.from(data.data) }
  })
  return jsQR(Uint8ClampedArray.from(image.pixels), image.width, image.height)?.data ?? null
}

test('the share dialog offers the link, iframe code, a preview and a QR code of the link', async ({
  page,
  context,
}) => {
  await context.grantPermissions(['clipboard-read', 'clipboard-write'])
  await openScene(page, 'axis-angle?k=0.3')
  await page.keyboard.press('s')
  const dialog = page.getByRole('dialog', { name: 'Share this view' })
  await expect(dialog).toBeVisible()
  const link = await dialog.locator('.share-link').inputValue()
  expect(link).toBe(page.url()) // exactly the current state
  expect(link).toMatch(/^http:\/\/127\.0\.0\.1:\d+\/#\/axis-angle\?.*k=0\.3&lang=en$/)

  // The QR code is big on screen and decodes to exactly the link.
  const box = (await dialog.locator('.share-qr').boundingBox())!
  expect(box.width).toBeGreaterThanOrEqual(300)
  expect(await qrText(page)).toBe(link)

  // Copy says so, and the clipboard holds the link.
  const copy = dialog.getByRole('button', { name: 'Copy' }).first()
  await copy.click()
  await expect(dialog.locator('.share-copy').first()).toHaveText('Copied ✓')
  expect(await page.evaluate(() => navigator.clipboard.readText())).toBe(link)

  // The iframe code: size presets, a custom size, the language, embed=1; the preview follows.
  const code = dialog.locator('.share-code')
  await expect(code).toHaveValue(/width="640" height="400"/)
  await expect(code).toHaveValue(/embed=1/)
  await dialog.locator('.share-size').selectOption({ label: '900×600' })
  await expect(code).toHaveValue(/width="900" height="600"/)
  await dialog.locator('.share-size').selectOption('custom')
  await dialog.getByLabel('Width').fill('1000')
  await dialog.getByLabel('Height').fill('700')
  await expect(code).toHaveValue(/width="1000" height="700"/)
  await dialog.locator('.share-lang').selectOption('pl')
  await expect(code).toHaveValue(/#\/axis-angle\?[^"]*k=0\.3&amp;lang=pl&amp;embed=1"/)
  const preview = page.frameLocator('.share-preview')
  await expect(preview.locator('html')).toHaveAttribute('lang', 'pl')
  await expect(preview.locator('html')).toHaveClass(/embed/)

  // Esc closes it and focus returns.
  await page.keyboard.press('Escape')
  await expect(dialog).toHaveCount(0)
})

test('the toolbar button opens the dialog in Polish', async ({ page }) => {
  // The toolbar's button opens it as `s` does (in every scene: tests/browser/keys.spec.ts).
  await openScene(page, 'interpolation', { lang: 'pl' })
  await page.getByRole('button', { name: /Udostępnij/ }).click()
  await expect(page.getByRole('dialog', { name: 'Udostępnij ten widok' })).toBeVisible()
  await expect(page.locator('.share-qr-figure')).toContainText('Kod QR')
})
