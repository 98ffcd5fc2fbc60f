/**
 * The frame's one polite live region (issue 24, WCAG 4.1.3): it says what a change the person made did once the change
 * has settled, keeps quiet while the scene plays, and speaks on pause and when the playing ends.
 */
import { expect, inspect, openScene, test } from './fixtures'

test('#/interpolation: a settled change is said; nothing while playing; the state on pause', async ({
  page,
}) => {
  await openScene(page, 'interpolation')
  const live = page.locator('.scene-live')
  await expect(live).toHaveCount(1)
  await expect(live).toHaveAttribute('aria-live', 'polite')
  await expect(live).toHaveText('') // nothing at mount
  await page.locator('.frame-views .view').first().focus()
  await page.keyboard.press('End')
  await expect(live).toContainText('t = 1;')
  const settled = await live.textContent()

  await page.keyboard.press(' ')
  await expect.poll(async () => (await inspect<{ playing: boolean }>(page)).playing).toBe(true)
  // While it plays, t moves on every frame: the region still says what it said.
  const seen = new Set<string | null>()
  await expect
    .poll(async () => {
      seen.add(await live.textContent())
      const { state } = await inspect<{ state: { t: number } }>(page)
      return state.t > 0.2 && state.t < 0.8
    })
    .toBe(true)
  expect([...seen]).toEqual([settled])

  await page.keyboard.press(' ')
  await expect.poll(async () => (await inspect<{ playing: boolean }>(page)).playing).toBe(false)
  const { state } = await inspect<{ state: { t: number } }>(page)
  const t = String(Number(state.t.toFixed(2)))
  await expect(live).toContainText(`t = ${t};`)
})

test('#/euler: back to the start is said; the three steps play in silence, and the end is said', async ({
  page,
}) => {
  await openScene(page, 'euler')
  const live = page.locator('.scene-live')
  await page.locator('.frame-views .view').first().focus()
  await page.keyboard.press('r')
  await expect(live).toContainText('0 turns of 3 done; next: α = 10° about x')
  const said = await live.textContent()
  await page.keyboard.press(' ')
  const seen = new Set<string | null>()
  await expect
    .poll(async () => {
      // What the region says while it plays: read between two looks that both find it playing.
      const playing = async (): Promise<boolean> => (await inspect<{ playing: boolean }>(page)).playing
      const before = await playing()
      const text = await live.textContent()
      if (before && (await playing())) seen.add(text)
      return before
    })
    .toBe(false)
  expect([...seen]).toEqual([said])
  await expect(live).toContainText('3 turns of 3 done (α = 10° about x, β = 45° about y′, γ = 90° about z″)')
})
