import { test, expect, openScene, inspect, pixelSpread, settle, contextLost, screenshot } from './fixtures'
import type { Page } from '@playwright/test'

interface Snapshot {
  state: { distance: number; localOrigin: boolean; drift: boolean }
  spacing: number
  vertexError: number
  largestBufferCoordinate: number
  readouts: { distance: string; spacing: string; error: string; largest: string }
}

/**
 * The view's pixels as grey levels below its caption (whose text names D), every other pixel, to compare two
 * pictures of one camera. Passed back as base64 bytes: a JSON array of 300 000 numbers is slow.
 */
async function viewPixels(page: Page): Promise<Buffer> {
  await settle(page)
  const png = await page.locator('.view').first().screenshot()
  const base64 = await page.evaluate(async (source) => {
    const image = new Image()
    image.src = `data:image/png;base64,${source}`
    await image.decode()
    const canvas = document.createElement('canvas')
    canvas.width = image.width
    canvas.height = image.height
    const context = canvas.getContext('2d')!
    context.drawImage(image, 0, 0)
    const captionHeight = 48
    const { data } = context.getImageData(0, captionHeight, image.width, image.height - captionHeight)
    const grey = new Uint8Array(Math.floor(data.length / 8))
    for (let i = 0; i < grey.length; i++) {
      const p = 8 * i
      grey[i] = 0.2126 * data[p] + 0.7152 * data[p + 1] + 0.0722 * data[p + 2]
    }
    let text = ''
    for (let i = 0; i < grey.length; i += 8192) text += String.fromCharCode(...grey.subarray(i, i + 8192))
    return btoa(text)
  }, png.toString('base64'))
  return Buffer.from(base64, 'base64')
}

function meanDifference(a: Buffer, b: Buffer): number {
  let sum = 0
  for (let i = 0; i < a.length; i++) sum += Math.abs(a[i] - b[i])
  return sum / a.length
}

test('at 10 000 km: 1 m float32 spacing, a large vertex error without the remedy, ≈0 with it', async ({
  page,
}) => {
  await openScene(page, 'scale?d=10000000&drift=0')
  expect(await pixelSpread(page)).toBeGreaterThan(5)
  let s = await inspect<Snapshot>(page)
  expect(s.spacing).toBe(1)
  expect(s.readouts.spacing).toBe('1 m')
  expect(s.readouts.distance).toBe('10\u202f000 km')
  expect(s.largestBufferCoordinate).toBeGreaterThan(9.99e6)
  expect(s.vertexError).toBeGreaterThan(0.1)
  await screenshot(page, 'scale-10000km-en.png')
  await page.getByRole('button', { name: 'Local origin: off' }).click()
  s = await inspect<Snapshot>(page)
  expect(s.state.localOrigin).toBe(true)
  expect(s.largestBufferCoordinate).toBeLessThan(10)
  expect(s.vertexError).toBeLessThan(1e-4)
  await expect(page.locator('.scale-readouts output').nth(2)).toHaveText(/^\d+ (nm|µm)$/)
  await screenshot(page, 'scale-10000km-local-en.png')
})

test('at 1 000 km the spacing is 6.25 cm and the person is off by centimetres', async ({ page }) => {
  await openScene(page, 'scale?drift=0', { lang: 'pl' })
  const s = await inspect<Snapshot>(page)
  expect(s.state.distance).toBe(1e6)
  expect(s.readouts.spacing).toBe('6,25 cm')
  expect(s.vertexError).toBeGreaterThan(0.005)
  expect(s.vertexError).toBeLessThan(0.25)
  await screenshot(page, 'scale-1000km-pl.png')
})

test('the fault shows in the picture: 10 000 km differs from 1 m; with a local origin it is the same picture', async ({
  page,
}) => {
  await openScene(page, 'scale?d=1&drift=0')
  const near = await viewPixels(page)
  await screenshot(page, 'scale-1m-en.png')
  await page.keyboard.press('3') // preset: 10 000 km, no remedy
  expect((await inspect<Snapshot>(page)).state.distance).toBe(1e7)
  const far = await viewPixels(page)
  await page.keyboard.press('4') // preset: 10 000 km, local origin
  const remedied = await viewPixels(page)
  expect(meanDifference(near, far)).toBeGreaterThan(5)
  expect(meanDifference(near, remedied)).toBeLessThan(0.1)
})

test('the drift makes the error jump about at 10 000 km (jitter); with a local origin it stays ≈0; space pauses', async ({
  page,
}) => {
  await openScene(page, 'scale?d=10000000')
  expect((await inspect<Snapshot>(page)).state.drift).toBe(true)
  const sample = async (): Promise<number[]> => {
    const errors: number[] = []
    for (let i = 0; i < 4; i++) {
      const frames = await page.evaluate(() => window.animationLab!.framesRendered())
      await page.waitForFunction((n) => window.animationLab!.framesRendered() > n + 1, frames)
      errors.push((await inspect<Snapshot>(page)).vertexError)
    }
    return errors
  }
  const faulty = await sample()
  expect(Math.max(...faulty) - Math.min(...faulty)).toBeGreaterThan(0.01)
  await page.locator('.view').focus()
  await page.keyboard.press('o') // the remedy
  const remedied = await sample()
  expect(Math.max(...remedied)).toBeLessThan(1e-4)
  await page.keyboard.press(' ')
  expect((await inspect<Snapshot>(page)).state.drift).toBe(false)
  expect(page.url()).toContain('drift=0')
  expect(page.url()).toContain('local=1')
})

test('a letter in the distance field gets a message; a hostile URL gets a notice', async ({ page }) => {
  await openScene(page, 'scale?d=1e400&drift=0')
  await expect(page.locator('.notice')).toContainText('d')
  expect((await inspect<Snapshot>(page)).state.distance).toBe(1e6)
  const field = page.getByLabel('D (km)')
  await field.fill('12a')
  await field.press('Enter')
  await expect(page.locator('.field-error').first()).toContainText('Not a number')
  expect((await inspect<Snapshot>(page)).state.distance).toBe(1e6)
  await field.fill('1,5')
  await field.press('Enter')
  expect((await inspect<Snapshot>(page)).state.distance).toBe(1500)
})

test('embed at 360×300 in Polish, context loss, and cleanup on leave', async ({ page }) => {
  await page.setViewportSize({ width: 360, height: 300 })
  await openScene(page, 'scale?drift=0', { lang: 'pl', embed: true })
  expect(await pixelSpread(page)).toBeGreaterThan(5)
  await screenshot(page, 'scale-embed-pl.png')
  await page.setViewportSize({ width: 1280, height: 720 })
  expect(await page.evaluate(() => window.animationLab!.loseContext())).toBe(true)
  await contextLost(page)
  await page.evaluate(() => window.animationLab!.restoreContext())
  await page.waitForFunction(() => document.body.dataset.ready === 'true')
  expect(await pixelSpread(page)).toBeGreaterThan(5)
  await page.evaluate(() => (location.hash = '#/?lang=en'))
  await page.waitForFunction(() => document.body.dataset.scene === 'home')
  const memory = await page.evaluate(() => window.animationLab!.memory())
  expect(memory.geometries).toBe(0)
  expect(memory.textures).toBe(0)
})
