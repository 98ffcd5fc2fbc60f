/**
 * The shared browser-test fixture: every test fails on a console error, an uncaught page
 * error, or a request that leaves 127.0.0.1 (the app must make no network request at run time).
 */
import { test as base, expect, type Frame, type Page } from '@playwright/test'

export interface PageWatch {
  consoleErrors: string[]
  offHostRequests: string[]
}

function isLocal(url: string): boolean {
  if (
    url.startsWith('data:') ||
    url.startsWith('blob:') ||
    url.startsWith('file:') ||
    url.startsWith('about:')
  )
    return true
  try {
    return new URL(url).hostname === '127.0.0.1'
  } catch {
    return false
  }
}

export const test = base.extend<{ watch: PageWatch }>({
  watch: [
    async ({ page }, use) => {
      const watch: PageWatch = { consoleErrors: [], offHostRequests: [] }
      page.on('console', (message) => {
        if (message.type() === 'error') watch.consoleErrors.push(message.text())
      })
      page.on('pageerror', (error) => watch.consoleErrors.push(`pageerror: ${error.message}`))
      page.on('request', (request) => {
        if (!isLocal(request.url())) watch.offHostRequests.push(request.url())
      })
      await use(watch)
      expect(watch.consoleErrors, 'console errors').toEqual([])
      expect(watch.offHostRequests, 'requests off 127.0.0.1').toEqual([])
    },
    { auto: true },
  ],
})

export { expect }

/** Opens a route (e.g. 'moon?step=5') and waits until its scene is mounted. */
export async function openScene(
  page: Page,
  route: string,
  options: { lang?: 'pl' | 'en'; embed?: boolean } = {},
): Promise<void> {
  const [path, query = ''] = route.split('?')
  const params = new URLSearchParams(query)
  params.set('lang', options.lang ?? 'en')
  if (options.embed) params.set('embed', '1')
  const target = `./#/${path}?${params.toString()}`
  // A hash change keeps the document: clear the ready mark so the wait below sees the new mount.
  const sameDocument = page.url().startsWith('http')
  if (sameDocument) await page.evaluate(() => delete document.body.dataset.ready)
  if (sameDocument && new URL(target, page.url()).href === page.url()) await page.reload()
  else await page.goto(target)
  await page.waitForFunction(
    (id) => document.body.dataset.scene === id && document.body.dataset.ready === 'true',
    path,
  )
}

/**
 * Saves a screenshot under screenshots/ to look at, only when SCREENSHOTS=1 (a failing test gets one anyway:
 * playwright.config.ts, screenshot: 'only-on-failure').
 */
export async function screenshot(
  page: Page,
  name: string,
  options: { fullPage?: boolean } = {},
): Promise<void> {
  if (process.env.SCREENSHOTS === '1') await page.screenshot({ path: `screenshots/${name}`, ...options })
}

/** Draws every view now and waits for the next frame, so a screenshot shows the current state. */
export async function settle(page: Page): Promise<void> {
  await page.evaluate(
    () =>
      new Promise<void>((resolve) => {
        window.animationLab?.renderNow()
        requestAnimationFrame(() => requestAnimationFrame(() => resolve()))
      }),
  )
}

/**
 * Waits until the page (or frame) has drawn `count` more frames: what an event did before them (a scroll, a
 * state change from a key) is in place by then. A wait for a condition, not for a time.
 */
export async function nextFrames(target: Page | Frame, count = 2): Promise<void> {
  await target.evaluate(async (n) => {
    for (let i = 0; i < n; i++) await new Promise((resolve) => requestAnimationFrame(resolve))
  }, count)
}

/** Waits until a lost WebGL context has put the scene away: the notice shows and the ready mark is gone. */
export async function contextLost(page: Page): Promise<void> {
  await expect(page.locator('.context-lost')).toBeVisible()
  await page.waitForFunction(() => document.body.dataset.ready === undefined)
}

/** The inspect() snapshot of the mounted scene. */
export async function inspect<T = Record<string, unknown>>(page: Page): Promise<T> {
  return (await page.evaluate(() => window.animationLab?.inspect())) as T
}

/**
 * The standard deviation of the luminance of a screenshot of `selector` (default: the first
 * .view): a blank or single-colour canvas gives ~0, a drawn scene gives several units. With
 * `center`, only the middle of the view counts, so overlays at its edges cannot pass for a scene.
 */
export async function pixelSpread(
  page: Page,
  selector = '.view',
  options: { center?: boolean } = {},
): Promise<number> {
  const locator = page.locator(selector).first()
  if (options.center) await locator.scrollIntoViewIfNeeded()
  await settle(page)
  let png: Buffer
  const box = options.center ? await locator.boundingBox() : null
  if (box) {
    // The middle of the view only: text overlays at its edges cannot make a blank canvas pass.
    png = await page.screenshot({
      clip: {
        x: box.x + box.width * 0.25,
        y: box.y + box.height * 0.25,
        width: box.width * 0.5,
        height: box.height * 0.4,
      },
    })
  } else {
    png = await locator.screenshot()
  }
  return (await decodePng(page, png)).spread
}

/** Width, height and the luminance's standard deviation of a PNG, decoded by the browser in `page`. */
export async function decodePng(
  page: Page,
  png: Buffer,
): Promise<{ width: number; height: number; spread: number }> {
  return page.evaluate(async (base64) => {
    const image = new Image()
    image.src = `data:image/png;base64,${base64}`
    await image.decode()
    const canvas = document.createElement('canvas')
    canvas.width = image.width
    canvas.height = image.height
    const context = canvas.getContext('2d')!
    context.drawImage(image, 0, 0)
    const { data } = context.getImageData(0, 0, image.width, image.height)
    let sum = 0
    let sumSquares = 0
    const n = data.length / 4
    for (let i = 0; i < data.length; i += 4) {
      const y = 0.2126 * data[i] + 0.7152 * data[i + 1] + 0.0722 * data[i + 2]
      sum += y
      sumSquares += y * y
    }
    const mean = sum / n
    return {
      width: image.width,
      height: image.height,
      spread: Math.sqrt(Math.max(0, sumSquares / n - mean * mean)),
    }
  }, png.toString('base64'))
}

/** |q1·q2| for unit quaternions [s, x, y, z]: 1 when they name the same orientation (q and −q do). */
export function sameOrientation(a: ArrayLike<number>, b: ArrayLike<number>): number {
  return Math.abs(a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3])
}
