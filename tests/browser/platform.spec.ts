/**
 * The platform every scene stands on: context loss, no WebGL, the single-file build, the
 * strict Content-Security-Policy, lecture mode (axe: axe-wcag.spec.ts).
 */
import { existsSync } from 'node:fs'
import { resolve } from 'node:path'
import { pathToFileURL } from 'node:url'
import { SCENE_IDS } from './scene-ids'
import { test, expect, openScene, pixelSpread } from './fixtures'

/** Below this the screenshot is one flat colour; a drawn scene is far above it. */
const NOT_BLANK = 5

test('every response carries the strict Content-Security-Policy, and the app runs under it', async ({
  page,
}) => {
  const response = await page.goto('./#/?lang=en')
  const policy = response?.headers()['content-security-policy'] ?? ''
  expect(policy).toContain("script-src 'self'")
  expect(policy).not.toContain('unsafe-eval')
  await expect(page.locator('.scene-card')).toHaveCount(SCENE_IDS.length)
  // Any CSP violation would be a console error, which the fixture turns into a failure.
})

for (const id of SCENE_IDS) {
  test(`#/${id} survives a lost WebGL context and renders again`, async ({ page }) => {
    const warnings: string[] = []
    page.on('console', (message) => {
      if (message.type() !== 'warning' || !/WebGL|GL_|context/i.test(message.text())) return
      // The tests composite on the CPU (chromium.ts, CHROMIUM_TEST_ARGS), so the browser reads the canvas back each
      // frame, and ANGLE notes that as a performance matter. It is not about the lost context.
      if (/GL Driver Message \(OpenGL, Performance, .*GPU stall due to ReadPixels/.test(message.text()))
        return
      warnings.push(message.text())
    })
    await openScene(page, id)
    const hasView = (await page.locator('.view').count()) > 0
    if (hasView) expect(await pixelSpread(page, '.view', { center: true })).toBeGreaterThan(NOT_BLANK)
    expect(await page.evaluate(() => window.animationLab!.loseContext())).toBe(true)
    await expect(page.locator('.context-lost')).toBeVisible()
    await expect(page.locator('.context-lost')).toContainText('WebGL')
    await page.evaluate(() => window.animationLab!.restoreContext())
    await expect(page.locator('.context-lost')).toBeHidden()
    await page.waitForFunction(() => document.body.dataset.ready === 'true')
    const before = await page.evaluate(() => window.animationLab!.framesRendered())
    await page.evaluate(() => window.animationLab!.renderNow())
    expect(await page.evaluate(() => window.animationLab!.framesRendered())).toBeGreaterThan(before)
    if (hasView) expect(await pixelSpread(page, '.view', { center: true })).toBeGreaterThan(NOT_BLANK)
    // The old scene was disposed while the context was lost: no "object does not belong to this context".
    expect(warnings).toEqual([])
  })
}

test('where the WebGL2 context cannot be made, the console stays clean and the page says so', async ({
  page,
}) => {
  // The first webgl2 request succeeds and every later one fails: a context that three.js would have
  // asked for itself would fail and log a console error (which the fixture turns into a failure).
  await page.addInitScript(() => {
    const original = HTMLCanvasElement.prototype.getContext
    let webgl2Requests = 0
    HTMLCanvasElement.prototype.getContext = function (
      this: HTMLCanvasElement,
      type: string,
      ...rest: unknown[]
    ) {
      if (type === 'webgl2' && ++webgl2Requests > 1) return null
      if (type === 'webgl') return null
      return (original as (...args: unknown[]) => RenderingContext | null).call(this, type, ...rest)
    } as typeof original
  })
  await page.goto('./#/gimbal?lang=en')
  await page.waitForFunction(() => document.body.dataset.ready === 'true')
  expect(await page.locator('.view').count()).toBeGreaterThan(0)
})

test('without WebGL the page says so clearly, in the UI language', async ({ page }) => {
  await page.addInitScript(() => {
    const original = HTMLCanvasElement.prototype.getContext
    HTMLCanvasElement.prototype.getContext = function (
      this: HTMLCanvasElement,
      type: string,
      ...rest: unknown[]
    ) {
      if (type.startsWith('webgl')) return null
      return (original as (...args: unknown[]) => RenderingContext | null).call(this, type, ...rest)
    } as typeof original
  })
  await page.goto('./#/gimbal?lang=en')
  await expect(page.getByRole('alert').filter({ hasText: 'WebGL2' })).toBeVisible()
  await page.goto('./#/gimbal?lang=pl')
  await expect(page.getByRole('alert').filter({ hasText: 'WebGL2' })).toContainText('przeglądarka')
})

test('lecture mode switches to the high-contrast theme with large type', async ({ page }) => {
  await page.goto('./#/?lang=en')
  const size = () => page.evaluate(() => parseFloat(getComputedStyle(document.documentElement).fontSize))
  const normal = await size()
  await page.getByRole('button', { name: /Lecture mode/ }).click()
  await expect(page.locator('html')).toHaveClass(/lecture/)
  expect(await size()).toBeGreaterThan(normal * 1.2)
})

test('the single-file build renders from file:// with no network request', async ({ page }) => {
  const file = resolve('dist-single/index.html')
  test.skip(!existsSync(file), 'run npm run build:single first (npm test does)')
  const requests: string[] = []
  page.on('request', (request) => {
    if (!request.url().startsWith('file:') && !request.url().startsWith('data:')) requests.push(request.url())
  })
  // The single file's KaTeX has only the fonts, metrics and shapes the app's formulas need (vite.config.ts):
  // a formula that wanted more would warn here.
  const katexWarnings: string[] = []
  page.on('console', (message) => {
    if (message.type() === 'warning' && /metrics|LaTeX-incompatible|KaTeX/.test(message.text()))
      katexWarnings.push(message.text())
  })
  await page.goto(`${pathToFileURL(file).href}#/?lang=en`)
  await expect(page.locator('.scene-card')).toHaveCount(SCENE_IDS.length)
  for (const id of SCENE_IDS) {
    await page.goto(`${pathToFileURL(file).href}#/${id}?lang=en`)
    await page.waitForFunction(
      (scene) => document.body.dataset.scene === scene && document.body.dataset.ready === 'true',
      id,
    )
    if ((await page.locator('.view').count()) > 0) {
      expect(await pixelSpread(page, '.view', { center: true })).toBeGreaterThan(NOT_BLANK)
    }
    // Every formula shown is typeset (a TeX KaTeX could not set stays as text).
    await expect(page.locator('.formula:not(:has(.katex))')).toHaveCount(0)
  }
  expect(requests).toEqual([])
  expect(katexWarnings).toEqual([])
})
