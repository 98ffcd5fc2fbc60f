/**
 * One key map for the app (src/app/key-map.ts): in every scene the shell's keys are the shell's. `s` opens
 * Share, `c` shows and hides the panel, and the help lists each shell key once, as the shell's, beside the
 * scene's own keys (a scene that declared one would also be a console error, which fails the test).
 */
import type { Page } from '@playwright/test'
import { test, expect, openScene } from './fixtures'
import { SCENE_IDS } from './scene-ids'

/** The shell's keys as the help writes them (README, "Keyboard (lecture mode)"). */
const SHELL_ROWS = ['f', 'c', 'l', 's', 'e', '[ ]', '?']

for (const id of SCENE_IDS) {
  test(`#/${id}: s opens Share, c the panel, and the help lists every shell key once`, async ({ page }) => {
    await openScene(page, id)

    await page.keyboard.press('?')
    const help = page.getByRole('dialog', { name: 'Keyboard shortcuts' })
    await expect(help).toBeVisible()
    const rows = await help.locator('.shortcut-list dt').allTextContents()
    for (const row of SHELL_ROWS)
      expect(
        rows.filter((shown) => shown === row),
        `${id}: ${rows.join(' | ')}`,
      ).toHaveLength(1)
    const words = rows.flatMap((row) => row.split(/\s+|\//)).filter(Boolean)
    for (const key of ['f', 'c', 'l', 's', 'e', '[', ']', '?'])
      expect(
        words.filter((word) => word === key),
        `${id}: ${key} in ${rows.join(' | ')}`,
      ).toHaveLength(1)
    await page.keyboard.press('Escape')
    await expect(help).toHaveCount(0)

    const before = await address(page)
    await page.keyboard.press('s')
    const share = page.getByRole('dialog', { name: 'Share this view' })
    await expect(share).toBeVisible()
    await page.keyboard.press('Escape')
    await expect(share).toHaveCount(0)
    expect(await address(page), `${id}: s changed the scene`).toEqual(before)

    const panel = page.locator('.tool-panel')
    const open = await panel.getAttribute('aria-expanded')
    await page.keyboard.press('c')
    await expect(panel).toHaveAttribute('aria-expanded', open === 'true' ? 'false' : 'true')
    await page.keyboard.press('c')
    await expect(panel).toHaveAttribute('aria-expanded', open ?? 'false')
  })
}

/** The scene's state as the address holds it: a shell key must leave it as it was. */
async function address(page: Page): Promise<string> {
  return page.evaluate(() => location.hash)
}
