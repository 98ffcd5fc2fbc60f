/**
 * The scene frame fits where the app is used (issue: one scene frame, four presentations).
 *
 * For every scene, in each presentation and at each size the issue names, it measures:
 * - the page's scroll height against the window's height (lecture and embed never scroll);
 * - each .view rectangle against the viewport (wholly inside it);
 * - the views' share of the viewport's area (lecture: at least half);
 * - captions: each band under a view is at most 15% of the view's height, and nothing but the
 *   view's own overlays sits over a view;
 * - lecture text is at least 20 px; embedded, the toolbar is in view with its link out.
 * Run one scene: npx playwright test layout -g moon
 */
import type { Page } from '@playwright/test'
import { SCENE_IDS } from './scene-ids'
import { test, expect, openScene, screenshot, settle } from './fixtures'

/** The state each scene is measured in: its first 3D part (the quaternion lab opens on its algebra). */
const ROUTE: Record<string, string> = { quaternions: 'quaternions?part=rotation' }
const routeOf = (id: string): string => ROUTE[id] ?? id

const LECTURE_SIZES = [
  [1024, 768],
  [1280, 720],
  [1366, 768],
  [1920, 1080],
] as const
const EMBED_SIZES = [
  [360, 300],
  [640, 400],
  [900, 600],
] as const
const PHONE = [390, 844] as const

interface Measure {
  scrollHeight: number
  innerHeight: number
  innerWidth: number
  views: { left: number; top: number; right: number; bottom: number; width: number; height: number }[]
  bands: { band: number; view: number }[]
  smallText: string[]
  covered: string[]
}

async function measure(page: Page): Promise<Measure> {
  await settle(page)
  return page.evaluate(() => {
    const views = [...document.querySelectorAll<HTMLElement>('.view')]
      .filter((view) => view.getClientRects().length > 0)
      .map((view) => {
        const r = view.getBoundingClientRect()
        return {
          left: r.left,
          top: r.top,
          right: r.right,
          bottom: r.bottom,
          width: r.width,
          height: r.height,
        }
      })
    const bands = [...document.querySelectorAll<HTMLElement>('.view-cell')]
      .map((cell) => {
        const view = cell.querySelector<HTMLElement>('.view')
        const band = cell.querySelector<HTMLElement>('.view-band')
        return {
          band: band && band.getClientRects().length ? band.getBoundingClientRect().height : 0,
          view: view ? view.getBoundingClientRect().height : 0,
        }
      })
      .filter((entry) => entry.view > 0)
    // Text under 20 px in lecture mode: every visible element that directly holds text (KaTeX's
    // sub- and superscripts excepted; they are part of a formula set at ≥ 20 px).
    const smallText: string[] = []
    if (document.documentElement.classList.contains('lecture')) {
      const walker = document.createTreeWalker(document.querySelector('.main')!, NodeFilter.SHOW_TEXT)
      for (let node = walker.nextNode(); node; node = walker.nextNode()) {
        const parent = node.parentElement
        if (!parent || !node.textContent?.trim() || parent.closest('.katex, [hidden], .scene-title')) continue
        if (parent.getClientRects().length === 0) continue
        const size = parseFloat(getComputedStyle(parent).fontSize)
        if (size < 19.5)
          smallText.push(
            `${parent.className || parent.tagName}: ${size}px "${node.textContent.trim().slice(0, 30)}"`,
          )
      }
    }
    // Anything drawn over a view that is not the view's own overlay: probe a 5×5 grid of points.
    const covered: string[] = []
    for (const view of document.querySelectorAll<HTMLElement>('.view')) {
      const r = view.getBoundingClientRect()
      if (r.width === 0) continue
      for (let i = 1; i <= 5; i++)
        for (let j = 1; j <= 5; j++) {
          const x = r.left + (r.width * i) / 6
          const y = r.top + (r.height * j) / 6
          if (x < 0 || y < 0 || x >= innerWidth || y >= innerHeight) continue
          const hit = document.elementFromPoint(x, y)
          if (!hit || view.contains(hit) || hit === view) continue
          if (hit.closest('.frame-panel, .help-dialog, .notices, .notice')) continue // a drawer or dialog the person opened
          covered.push(
            `${(hit as HTMLElement).className || hit.tagName} over ${view.getAttribute('aria-label')}`,
          )
        }
    }
    return {
      scrollHeight: document.documentElement.scrollHeight,
      innerHeight,
      innerWidth,
      views,
      bands,
      smallText: smallText.slice(0, 5),
      covered: [...new Set(covered)].slice(0, 5),
    }
  })
}

/**
 * What does not fit its box in the given regions (issue 15, the layout flaws):
 * - any element wider than its own box (scrollWidth > clientWidth + 1): it scrolls sideways or clips;
 * - a menu (the presets, a method…) narrower than its chosen name and its arrow;
 * - a text field narrower than the value the scene wrote in it (a matrix cell's "−0,98481");
 * - in lecture, a presets menu much wider than its name (`wide`: it took a fixed share of the toolbar);
 * - toolbar controls on top of one another or past the toolbar's edge (a group that overflows on the side it
 *   is aligned to, so that scrollWidth does not see it);
 * - panel tabs on more than one row.
 * Left out: KaTeX's inner boxes (the formula's own box is measured), SVG, the scrolling of text inputs (a
 * value being typed may run past its field under the caret), visually hidden text (1 px, clipped) and one-line
 * captions that end in an ellipsis on purpose.
 */
/**
 * How much room beyond its name a lecture presets menu may have, in px. Sized to its name (field-sizing:
 * content), it has 0.9–1.0 px (measured on the 8 scenes at 1024, 1280 and 1920 px in pl and en: 48 menus);
 * four times that maximum. Given a share of the toolbar (the flaw), they had 34–115 px.
 */
const WIDE_SLACK = 4

async function cramped(page: Page, regions: string[], wide = false): Promise<string[]> {
  await settle(page)
  return page.evaluate(
    ([selectors, slack]) => {
      const found: string[] = []
      const name = (e: Element): string =>
        `${e.tagName.toLowerCase()}${typeof e.className === 'string' && e.className ? '.' + e.className.trim().split(/\s+/).slice(0, 2).join('.') : ''}`
      const visible = (e: Element): boolean => e.getClientRects().length > 0
      for (const root of selectors.flatMap((s) => [...document.querySelectorAll<HTMLElement>(s)])) {
        if (!visible(root)) continue
        for (const e of [root, ...root.querySelectorAll<HTMLElement>('*')]) {
          if (!visible(e) || e.closest('.katex-html, .katex-mathml, svg') || e.tagName === 'INPUT') continue
          const style = getComputedStyle(e)
          if (style.textOverflow === 'ellipsis' || style.clipPath !== 'none') continue
          if (e.clientWidth > 1 && e.scrollWidth > e.clientWidth + 1)
            found.push(
              `${name(e)} ${e.scrollWidth} > ${e.clientWidth} px "${(e.textContent ?? '').trim().slice(0, 30)}"`,
            )
        }
      }
      // A menu shows its chosen name; Chromium's arrow takes 20 px beside the text (measured on a menu sized
      // to its content, field-sizing: content), none where the menu has no arrow (appearance: none). A text
      // field shows the value the scene wrote (no caret in it: the page was just opened).
      const context = document.createElement('canvas').getContext('2d')!
      const fields = selectors.flatMap((s) => [
        ...document.querySelectorAll<HTMLSelectElement | HTMLInputElement>(
          `${s} select, ${s} input[type='text']`,
        ),
      ])
      for (const field of new Set(fields)) {
        if (!visible(field)) continue
        const style = getComputedStyle(field)
        context.font = `${style.fontWeight} ${style.fontSize} ${style.fontFamily}`
        const menu = field instanceof HTMLSelectElement
        const text = menu ? (field.selectedOptions[0]?.text ?? '') : field.value
        const arrow = menu && style.appearance !== 'none' ? 19 : 0
        const room =
          field.clientWidth - parseFloat(style.paddingLeft) - parseFloat(style.paddingRight) - arrow
        const need = context.measureText(text).width
        const what = field.classList.contains('preset-select') ? 'presets menu' : menu ? 'menu' : 'field'
        if (need > room + 1)
          found.push(`${what} "${text}" needs ${need.toFixed(0)} px, has ${room.toFixed(0)}`)
        // A presets menu sized to its name (field-sizing: content) has 0–2 px to spare in Chromium (measured
        // over the 8 scenes, lecture at 1024–1920 px, pl and en; WIDE_SLACK).
        else if (what === 'presets menu' && room > need + slack)
          found.push(`presets menu "${text}" needs ${need.toFixed(0)} px, takes ${room.toFixed(0)}`)
      }
      for (const toolbar of document.querySelectorAll<HTMLElement>('.frame-toolbar')) {
        if (!visible(toolbar)) continue
        const box = toolbar.getBoundingClientRect()
        const controls = [...toolbar.querySelectorAll<HTMLElement>('button, select, a, input, output')]
          .filter((e) => visible(e) && !e.closest('[hidden]') && getComputedStyle(e).clipPath === 'none')
          .map((e) => ({ e, r: e.getBoundingClientRect() }))
          .filter(({ r }) => r.width > 1)
        for (const [i, { e, r }] of controls.entries()) {
          if (r.left < box.left - 1 || r.right > box.right + 1)
            found.push(`${name(e)} past the toolbar's edge "${(e.textContent ?? '').trim().slice(0, 20)}"`)
          for (const { e: f, r: q } of controls.slice(i + 1)) {
            const overlap = Math.min(r.right, q.right) - Math.max(r.left, q.left)
            const overlapY = Math.min(r.bottom, q.bottom) - Math.max(r.top, q.top)
            if (overlap > 1 && overlapY > 1 && !e.contains(f) && !f.contains(e))
              found.push(`${name(f)} over ${name(e)} by ${overlap.toFixed(0)} px`)
          }
        }
      }
      const tabs = [...document.querySelectorAll<HTMLElement>('.frame-tab')].filter(visible)
      const rows = new Set(tabs.map((tab) => Math.round(tab.getBoundingClientRect().top)))
      if (rows.size > 1) found.push(`tabs on ${rows.size} rows`)
      return found
    },
    [regions, wide ? WIDE_SLACK : Infinity] as const,
  )
}

/**
 * The regions measured: the side panel's open tab and the toolbar (lecture, embed); on the page and the
 * phone, the views' column, the toolbar and the side panel. (The notes keep their wide tables and
 * pseudocode in boxes that scroll sideways on purpose.)
 */
const PANEL = ['.frame-panel', '.frame-toolbar']
const FRAME = ['.frame-views', '.frame-toolbar', '.frame-side']

function expectInside(m: Measure, label: string): void {
  expect(m.views.length, `${label}: views shown`).toBeGreaterThan(0)
  for (const v of m.views) {
    expect(v.left, `${label}: view left`).toBeGreaterThanOrEqual(-0.5)
    expect(v.top, `${label}: view top`).toBeGreaterThanOrEqual(-0.5)
    expect(v.right, `${label}: view right`).toBeLessThanOrEqual(m.innerWidth + 0.5)
    expect(v.bottom, `${label}: view bottom`).toBeLessThanOrEqual(m.innerHeight + 0.5)
  }
}

const share = (m: Measure): number =>
  m.views.reduce((sum, v) => sum + v.width * v.height, 0) / (m.innerWidth * m.innerHeight)

/** One line per measurement in the test output, for the record (grep "layout:"). */
function report(label: string, m: Measure): void {
  const band = Math.max(0, ...m.bands.map((b) => (b.view > 0 ? b.band / b.view : 0)))
  console.log(
    `layout: ${label}: scroll ${m.scrollHeight}/${m.innerHeight} px, views ${(share(m) * 100).toFixed(1)}% of the viewport, ` +
      `${m.views.length} views, tallest band ${(band * 100).toFixed(1)}% of its view`,
  )
}

/** The route in the lecture presentation. */
const lectureRoute = (id: string): string => `${routeOf(id)}${routeOf(id).includes('?') ? '&' : '?'}lecture=1`

// One page per scene and presentation, in each language, resized to each size (issue 23: a page load per size
// and language was most of this file's time).
for (const id of SCENE_IDS) {
  test.describe(`#/${id} layout`, () => {
    test(`lecture ${LECTURE_SIZES.map(([w, h]) => `${w}×${h}`).join(', ')}`, async ({ page }) => {
      test.setTimeout(180_000) // what was four tests (three for embed), each with its own 60 s
      for (const lang of ['pl', 'en'] as const) {
        await page.setViewportSize({ width: LECTURE_SIZES[0][0], height: LECTURE_SIZES[0][1] })
        await openScene(page, lectureRoute(id), { lang })
        for (const [width, height] of LECTURE_SIZES) {
          await page.setViewportSize({ width, height })
          const m = await measure(page)
          const label = `${id} lecture ${width}×${height} ${lang}`
          report(label, m)
          expect(m.innerWidth, `${label}: resized`).toBe(width)
          expect(m.scrollHeight, `${label}: page scrolls`).toBeLessThanOrEqual(m.innerHeight + 1)
          expectInside(m, label)
          expect(share(m), `${label}: views' share of the viewport`).toBeGreaterThanOrEqual(0.5)
          for (const b of m.bands)
            expect(b.band, `${label}: caption band`).toBeLessThanOrEqual(0.15 * b.view + 0.5)
          expect(m.smallText, `${label}: text under 20 px`).toEqual([])
          expect(m.covered, `${label}: something over a view`).toEqual([])
          // At every size, 1024×768 too, where the side panel is 264–352 px.
          expect(await cramped(page, PANEL, true), `${label}: wider than its box`).toEqual([])
          if (width === 1920 || width === 1024)
            await screenshot(page, `layout-${id}-lecture-${width}-${lang}.png`)
          // c collapses the side panel and the views take its room; c again brings it back.
          await page.locator('.frame-views .view').first().focus()
          await page.keyboard.press('c')
          const collapsed = await measure(page)
          expect(share(collapsed), `${label}: collapsed`).toBeGreaterThan(share(m))
          expectInside(collapsed, `${label} collapsed`)
          await page.keyboard.press('c')
          await expect(page.locator('.frame-panel')).toBeVisible()
        }
      }
    })

    test(`embed ${EMBED_SIZES.map(([w, h]) => `${w}×${h}`).join(', ')}`, async ({ page }) => {
      test.setTimeout(180_000) // what was four tests (three for embed), each with its own 60 s
      for (const lang of ['pl', 'en'] as const) {
        await page.setViewportSize({ width: EMBED_SIZES[0][0], height: EMBED_SIZES[0][1] })
        await openScene(page, routeOf(id), { lang, embed: true })
        for (const [width, height] of EMBED_SIZES) {
          await page.setViewportSize({ width, height })
          const m = await measure(page)
          const label = `${id} embed ${width}×${height} ${lang}`
          report(label, m)
          expect(m.innerWidth, `${label}: resized`).toBe(width)
          expect(m.scrollHeight, `${label}: the frame scrolls`).toBeLessThanOrEqual(m.innerHeight + 1)
          expectInside(m, label)
          expect(m.covered, `${label}: something over a view`).toEqual([])
          const toolbar = await page.locator('.frame-toolbar').boundingBox()
          expect(toolbar, `${label}: toolbar`).not.toBeNull()
          expect(toolbar!.y + toolbar!.height).toBeLessThanOrEqual(height + 0.5)
          expect(toolbar!.x + toolbar!.width).toBeLessThanOrEqual(width + 0.5)
          const link = page.locator('.tool-open-app')
          await expect(link).toBeVisible()
          await expect(link).toHaveAttribute('target', '_blank')
          expect(await link.getAttribute('href')).not.toContain('embed=1')
          // No exercise was asked for: no exercise panel.
          await expect(page.locator('.exercises')).toHaveCount(0)
          await screenshot(page, `layout-${id}-embed-${width}-${lang}.png`)
          // The drawer and the toolbar: nothing wider than its box.
          // The drawer and the toolbar: nothing wider than its box. The drawer is closed again for the next size.
          if (width !== 900) {
            const drawer = page.locator('.frame-panel')
            const wasOpen = await drawer.isVisible()
            if (!wasOpen) await page.locator('.tool-panel').click()
            await expect(drawer).toBeVisible()
            expect(await cramped(page, PANEL), `${label}: wider than its box`).toEqual([])
            if (!wasOpen) await page.locator('.tool-panel').click()
            if (!wasOpen) await expect(drawer).toBeHidden()
          }
        }
      }
    })

    // The page presentation: on a phone, and at 1280×720 (the quaternion lab's algebra there: its step-by-step
    // formulas sit in two cells).
    test('page: phone 390×844, 1280×720 at 200% (640×360), and 1280×720 with nothing wider than its box', async ({
      page,
    }) => {
      const pageRoute = id === 'quaternions' ? 'quaternions?part=algebra' : id
      for (const lang of ['pl', 'en'] as const) {
        await page.setViewportSize({ width: PHONE[0], height: PHONE[1] })
        await openScene(page, routeOf(id), { lang })
        const m = await measure(page)
        const label = `${id} phone ${lang}`
        report(label, m)
        const header = await page.locator('.chrome').boundingBox()
        expect(header!.height, `${label}: header`).toBeLessThanOrEqual(64)
        expectInside(m, label)
        const top = Math.min(...m.views.map((v) => v.top))
        const bottom = Math.max(...m.views.map((v) => v.bottom))
        expect(top, `${label}: the view comes first`).toBeLessThanOrEqual(header!.height + 80)
        expect(bottom - top, `${label}: views' height`).toBeLessThanOrEqual(0.6 * PHONE[1] + 1)
        expect(m.covered, `${label}: something over a view`).toEqual([])
        expect(await cramped(page, FRAME), `${label}: wider than its box`).toEqual([])
        await screenshot(page, `layout-${id}-phone-${lang}.png`)

        // Text at 200% (WCAG 1.4.4): a 1280×720 window zoomed to 200% is 640×360 CSS px. Nothing is cut off or
        // wider than its box, and nothing leaves the page sideways.
        await page.setViewportSize({ width: 640, height: 360 })
        const zoomed = await measure(page)
        // The page scrolls down, never sideways: every view within the width.
        expect(zoomed.views.length, `${id} page at 200% ${lang}: views shown`).toBeGreaterThan(0)
        for (const v of zoomed.views) {
          expect(v.left, `${id} page at 200% ${lang}: view left`).toBeGreaterThanOrEqual(-0.5)
          expect(v.right, `${id} page at 200% ${lang}: view right`).toBeLessThanOrEqual(
            zoomed.innerWidth + 0.5,
          )
        }
        expect(await page.evaluate(() => document.documentElement.scrollWidth)).toBeLessThanOrEqual(640)
        expect(await cramped(page, FRAME), `${id} page at 200% ${lang}: wider than its box`).toEqual([])

        await page.setViewportSize({ width: 1280, height: 720 })
        if (pageRoute !== routeOf(id)) await openScene(page, pageRoute, { lang })
        expect(await cramped(page, FRAME), `${id} page ${lang}: wider than its box`).toEqual([])
      }
    })
  })
}

test('an exercise asked for in an embed opens in the drawer', async ({ page }) => {
  await page.setViewportSize({ width: 900, height: 600 })
  await openScene(page, 'gimbal?exercise=1&seed=7', { embed: true })
  await expect(page.locator('.exercises')).toBeVisible()
})
