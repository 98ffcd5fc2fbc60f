/**
 * Reliability across all scenes (issue 8): switching scenes many times frees what it made,
 * and hostile URL parameters and field input never break a scene.
 */
import { SCENE_IDS } from './scene-ids'
import { test, expect, openScene } from './fixtures'
import type { Page } from '@playwright/test'

const SWITCHES = 300
/** A JS heap that grows by less than this over all the switches is not leaking scenes. */
const HEAP_GROWTH_LIMIT = 10 * 1024 * 1024

const HOSTILE = [
  '',
  'abc',
  'NaN',
  'Infinity',
  '-Infinity',
  '1e400',
  '9'.repeat(3000), // longer than any parameter, shorter than the longest address
  '<img src=x onerror=alert(1)>',
  '"><script>alert(1)</script>',
  '1,,2',
  '０x1F',
]

async function goHash(page: Page, hash: string): Promise<void> {
  // Clear the ready mark first, so that the wait below sees the new mount, not the old one.
  await page.evaluate((h) => {
    if (location.hash === h) return
    delete document.body.dataset.ready
    location.hash = h
  }, hash)
  const path = hash.replace(/^#\/?/, '').split('?')[0]
  await page.waitForFunction(
    (id) =>
      (document.body.dataset.scene ?? '') === (id || 'home') && document.body.dataset.ready !== undefined,
    path,
  )
  expect(await page.evaluate(() => document.body.dataset.ready), `${hash.slice(0, 80)} mounted`).toBe('true')
}

async function heapUsed(page: Page): Promise<number> {
  const cdp = await page.context().newCDPSession(page)
  await cdp.send('HeapProfiler.collectGarbage')
  await cdp.send('HeapProfiler.collectGarbage')
  const { usedSize } = (await cdp.send('Runtime.getHeapUsage')) as { usedSize: number }
  await cdp.detach()
  return usedSize
}

test(`switching scenes ${SWITCHES} times returns GPU memory to its baseline and keeps the heap bounded`, async ({
  page,
}) => {
  test.setTimeout(600_000)
  await openScene(page, SCENE_IDS[0])
  // One full round first, so that lazy chunks, shader programs and fonts are loaded once.
  for (const id of SCENE_IDS) await goHash(page, `#/${id}?lang=en`)
  await goHash(page, '#/?lang=en')
  const baseline = await page.evaluate(() => window.animationLab!.memory())
  const heapBefore = await heapUsed(page)
  for (let i = 0; i < SWITCHES; i++) await goHash(page, `#/${SCENE_IDS[i % SCENE_IDS.length]}?lang=en`)
  await goHash(page, '#/?lang=en')
  const after = await page.evaluate(() => window.animationLab!.memory())
  expect(after.geometries).toBe(baseline.geometries)
  expect(after.textures).toBe(baseline.textures)
  const growth = (await heapUsed(page)) - heapBefore
  expect(growth).toBeLessThan(HEAP_GROWTH_LIMIT)
})

for (const id of SCENE_IDS) {
  test(`#/${id} frees every geometry and texture it made when left`, async ({ page }) => {
    await openScene(page, id)
    await goHash(page, '#/?lang=en')
    const baseline = await page.evaluate(() => window.animationLab!.memory())
    await goHash(page, `#/${id}?lang=en`)
    await goHash(page, '#/?lang=en')
    await goHash(page, `#/${id}?lang=en`)
    await goHash(page, '#/?lang=en')
    const after = await page.evaluate(() => window.animationLab!.memory())
    expect({ geometries: after.geometries, textures: after.textures }).toEqual({
      geometries: baseline.geometries,
      textures: baseline.textures,
    })
  })
}

/** The parameter names a scene writes into the URL, after each of its presets. */
async function paramNames(page: Page, id: string): Promise<string[]> {
  await openScene(page, id)
  const names = new Set<string>()
  const collect = async (): Promise<void> => {
    const query = new URL(page.url()).hash.split('?')[1] ?? ''
    for (const name of new URLSearchParams(query).keys()) if (name !== 'lang') names.add(name)
  }
  await collect()
  for (let i = 1; i <= 9; i++) {
    await page.locator('body').press(String(i))
    await collect()
  }
  return [...names]
}

for (const id of SCENE_IDS) {
  test(`#/${id}: hostile URL parameters fall back to the defaults with a notice`, async ({ page }) => {
    test.setTimeout(180_000)
    const names = await paramNames(page, id)
    for (const name of names) {
      for (const value of HOSTILE) {
        const params = new URLSearchParams({ [name]: value, lang: 'en' })
        await goHash(page, `#/${id}?${params.toString()}`)
        const text = (await page.locator('body').innerText()).replace(/\s+/g, ' ')
        expect(text, `${name}=${value.slice(0, 20)}`).not.toMatch(/\bNaN\b/)
        await expect(page.locator('.notice'), `${name}=${value.slice(0, 20)}`).toContainText(name)
        expect(await page.locator('img[src="x"]').count()).toBe(0)
      }
    }
    // An address longer than any real one keeps the scene and drops the parameters, with a notice.
    await goHash(page, `#/${id}?${names[0] ?? 'x'}=${'7'.repeat(5000)}&lang=en`)
    await expect(page.locator('.notice')).toContainText('too long')
  })

  test(`#/${id}: hostile text in every field leaves the state as it was, with a message beside the field`, async ({
    page,
  }) => {
    test.setTimeout(180_000)
    await openScene(page, id)
    const fields = page.locator('.scene-root input[type="text"]:visible')
    const count = await fields.count()
    for (let i = 0; i < count; i++) {
      const field = fields.nth(i)
      if (!(await field.isEditable())) continue
      const urlBefore = page.url()
      for (const value of HOSTILE) {
        await field.fill(value.slice(0, 2000))
        await field.press('Enter')
        await expect(field, `field ${i}: ${value.slice(0, 20)}`).toHaveAttribute('aria-invalid', 'true')
        expect(page.url(), `field ${i}: ${value.slice(0, 20)}`).toBe(urlBefore)
      }
      const text = (await page.locator('.scene-root').innerText()).replace(/\s+/g, ' ')
      expect(text).not.toMatch(/\bNaN\b/)
    }
  })
}
