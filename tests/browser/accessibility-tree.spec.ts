/**
 * Every 3D view in Chromium's own accessibility tree (issue 24, WCAG 1.1.1): an image with a name, whose description is
 * what the scene's describe.ts says of the state the scene is in (its numbers: the unit tests check them against closed
 * forms), in both languages, and which changes when the state changes by a key on the focused view.
 */
import type { Page } from '@playwright/test'
import type { SceneDescription } from '../../src/app/scene'
import { expect, inspect, openScene, test } from './fixtures'
import { SCENE_IDS } from './scene-ids'

type Describe = (state: never, lang: 'pl' | 'en') => SceneDescription

/** The route each scene is opened at (the quaternions' 3D view is its rotation part) and a key that changes its state. */
const CHANGE: Record<string, { route?: string; key: string }> = {
  euler: { key: 'ArrowLeft' }, // the default shows all three steps: one back
  orthonormalization: { key: 'ArrowLeft' }, // likewise, the repaired matrix: one step back
  quaternions: { route: 'quaternions?part=rotation', key: 'ArrowRight' },
  // t = 1: the end, whose numbers sit on no rounding boundary (t = 0.55 puts lerp at 24.75° from the start).
  interpolation: { key: 'End' },
}

async function loadDescribe(id: string): Promise<Describe> {
  const module = (await import(`../../src/scenes/${id}/describe.ts`)) as { describe: Describe }
  return module.describe
}

/** The views as Chromium exposes them: role, name and description from the accessibility tree (CDP). */
async function axViews(page: Page): Promise<{ role: string; name: string; description: string }[]> {
  const session = await page.context().newCDPSession(page)
  const count = await page.locator('.frame-views .view').count()
  const results: { role: string; name: string; description: string }[] = []
  for (let i = 0; i < count; i++) {
    const handle = (await session.send('Runtime.evaluate', {
      expression: `document.querySelectorAll('.frame-views .view')[${i}]`,
    })) as { result: { objectId: string } }
    const { nodes } = (await session.send('Accessibility.getPartialAXTree', {
      objectId: handle.result.objectId,
      fetchRelatives: false,
    })) as {
      nodes: { role?: { value: string }; name?: { value: string }; description?: { value: string } }[]
    }
    const node = nodes[0]
    results.push({
      role: node?.role?.value ?? '',
      name: node?.name?.value ?? '',
      description: node?.description?.value ?? '',
    })
  }
  await session.detach()
  return results
}

for (const id of SCENE_IDS) {
  for (const lang of ['pl', 'en'] as const) {
    test(`#/${id} (${lang}): every view is an image described from the state, and the text follows it`, async ({
      page,
    }) => {
      const describe = await loadDescribe(id)
      const change = CHANGE[id] ?? { key: 'ArrowRight' }
      await openScene(page, change.route ?? id, { lang })
      const expected = async (): Promise<string[]> => {
        const { state } = await inspect<{ state: never }>(page)
        return [...describe(state, lang).views]
      }
      const before = await expected()
      expect(before.length).toBeGreaterThan(0)
      await expect.poll(async () => (await axViews(page)).map((view) => view.description)).toEqual(before)
      for (const view of await axViews(page)) {
        expect(view.role).toBe('image')
        expect(view.name.length).toBeGreaterThan(0)
        expect(view.description).toMatch(/\d/)
      }
      // The summary is the first thing in the frame, and it carries the state too.
      await expect(page.locator('.scene-summary')).toHaveText(/\d/)

      await page.locator('.frame-views .view').first().focus()
      await page.keyboard.press(change.key)
      await expect.poll(expected).not.toEqual(before)
      const after = await expected()
      await expect.poll(async () => (await axViews(page)).map((view) => view.description)).toEqual(after)
    })
  }
}

test('embedded, the scene keeps its heading for a screen reader, with no box on screen', async ({ page }) => {
  await page.setViewportSize({ width: 640, height: 400 })
  await openScene(page, 'gimbal?embed=1', { lang: 'pl' })
  // In the accessibility tree (display: none would take it out), by its name: the scene's title.
  const heading = page.getByRole('heading', { level: 1, name: 'Ustalone osie i blokada przegubu' })
  await expect(heading).toHaveCount(1)
  // Visually hidden: a box of at most 1×1 px, clipped.
  const box = await heading.boundingBox()
  expect(box && box.width <= 1 && box.height <= 1).toBe(true)
})
