/**
 * axe on every scene, in both languages and in every presentation: the page, the lecture (?lecture=1) and the embed
 * (?embed=1). One browser page per scene and language; the presentations are reached by navigating it, so each test
 * loads the app once. Each axe run has every rule, and two things fail it:
 * - any violation of a WCAG 2.0 or 2.1 A or AA rule (issue 24), whatever its impact;
 * - a serious or critical violation of any other rule (axe's best practices; these were platform.spec.ts's own axe
 *   runs, one per scene in English, before they were folded in here).
 * The home page is checked the same way, in both languages.
 */
import AxeBuilder from '@axe-core/playwright'
import type { Page } from '@playwright/test'
import { expect, openScene, test } from './fixtures'
import { SCENE_IDS } from './scene-ids'

const WCAG_21_AA = ['wcag2a', 'wcag2aa', 'wcag21a', 'wcag21aa']
const PRESENTATIONS = [
  { name: 'page', params: '' },
  { name: 'embed', params: 'embed=1' },
  { name: 'lecture', params: 'lecture=1' },
] as const

/** A violation this spec fails on: any of a WCAG 2.x A/AA rule, and a serious or critical one of any other rule. */
function failsHere(violation: { tags: string[]; impact?: string | null }): boolean {
  if (violation.tags.some((tag) => WCAG_21_AA.includes(tag))) return true
  return violation.impact === 'serious' || violation.impact === 'critical'
}

/** axe on the page as it is now, every rule: the violations this spec fails on, a line each. */
async function violationsHere(page: Page): Promise<string[]> {
  // label-content-name-mismatch (2.5.3, label in name) is one of axe's experimental rules: asked for by name.
  // The shared canvas is the renderer's drawing surface (aria-hidden); the views over it are the images.
  const results = await new AxeBuilder({ page })
    .options({ rules: { 'label-content-name-mismatch': { enabled: true } } })
    .exclude('.shared-canvas')
    .analyze()
  return results.violations
    .filter(failsHere)
    .map(
      (violation) =>
        `${violation.id} (${violation.impact}): ${violation.help} — ${violation.nodes
          .map((node) => node.target.join(' '))
          .join(', ')}`,
    )
}

for (const lang of ['pl', 'en'] as const)
  test(`the home page #/ (${lang}): no WCAG 2.1 A/AA violation, nor a serious best-practice one`, async ({
    page,
  }) => {
    await page.goto(`./#/?lang=${lang}`)
    await expect(page.locator('.scene-card').first()).toBeVisible()
    expect(await violationsHere(page)).toEqual([])
  })

for (const id of SCENE_IDS) {
  for (const lang of ['pl', 'en'] as const) {
    test(`#/${id} (${lang}): no WCAG 2.1 A/AA violation, nor a serious best-practice one, in the page, lecture and embed presentations`, async ({
      page,
    }) => {
      const found: string[] = []
      for (const presentation of PRESENTATIONS) {
        await openScene(page, presentation.params ? `${id}?${presentation.params}` : id, { lang })
        // The lecture presentation is read when the app starts: the same address, loaded again.
        if (presentation.name === 'lecture') {
          await page.reload()
          await page.waitForFunction(
            (scene) => document.body.dataset.scene === scene && document.body.dataset.ready === 'true',
            id,
          )
        }
        if (presentation.name !== 'page')
          await expect(page.locator('html')).toHaveClass(new RegExp(`\\b${presentation.name}\\b`))
        for (const violation of await violationsHere(page)) found.push(`${presentation.name}: ${violation}`)
      }
      expect(found).toEqual([])
    })
  }
}
