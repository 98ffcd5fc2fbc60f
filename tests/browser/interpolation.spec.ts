import type { Page } from '@playwright/test'
import { test, expect, openScene, inspect, pixelSpread, settle, contextLost } from './fixtures'

interface MethodInfo {
  anglesDegrees: number[]
  quaternion: number[]
  fromStartDegrees: number
  toEndDegrees: number
  speed: { mean: number; maxDeviation: number }
  travelDegrees: number
  trail: {
    noseLengthDegrees: number
    wingLengthDegrees: number
    noseMaxSeparationFromSlerpDegrees: number
    wingMaxSeparationFromSlerpDegrees: number
  }
}
interface Snapshot {
  state: Record<string, unknown> & { t: number; fromDegrees: number[]; toDegrees: number[] }
  views: number
  playing: boolean
  slerpSpeedMaxDeviation: number
  shortestArc: { dot: number; flipped: boolean; slerpTravelDegrees: number }
  methods: Record<'lerp' | 'slerp' | 'axisAngle' | 'nlerp', MethodInfo>
}

const SLIDE = 'interpolation?from=0,90,0&to=90,45,90&t=0.5'
/** The home page: no 3D views, so the renderer's memory there is the baseline. */
async function openHome(page: Page): Promise<void> {
  await page.goto('./#/?lang=en')
  await page.waitForFunction(
    () => document.body.dataset.scene === 'home' && document.body.dataset.ready === 'true',
  )
}

/** The luminance spread of the middle of a view, away from its text overlays (see fixtures.ts). */
const centerSpread = (page: Page, selector: string): Promise<number> =>
  pixelSpread(page, selector, { center: true })

test('the slide example at t = 0.5 shows the lecture numbers, in the DOM and in inspect()', async ({
  page,
}) => {
  await openScene(page, SLIDE)
  const lerpRow = page.locator('tr[data-method="lerp"]')
  const slerpRow = page.locator('tr[data-method="slerp"]')
  await expect(lerpRow.locator('.angles')).toHaveText('(45, 67.5, 45)')
  await expect(lerpRow.locator('.from-start')).toHaveText('22.5°')
  await expect(lerpRow.locator('.to-end')).toHaveText('32.96°')
  await expect(slerpRow.locator('.angles')).toHaveText('(90, 67.5, 90)')
  await expect(slerpRow.locator('.from-start')).toHaveText('22.5°')
  await expect(slerpRow.locator('.to-end')).toHaveText('22.5°')
  await expect(page.locator('.view-numbers').first()).toContainText('(45, 67.5, 45)')
  await expect(page.locator('.slide-note')).toContainText('67.5° from the start')
  const snap = await inspect<Snapshot>(page)
  expect(snap.state.t).toBe(0.5)
  const { lerp, slerp } = snap.methods
  lerp.anglesDegrees.forEach((v, i) => expect(v).toBeCloseTo([45, 67.5, 45][i], 9))
  slerp.anglesDegrees.forEach((v, i) => expect(v).toBeCloseTo([90, 67.5, 90][i], 9))
  expect(lerp.fromStartDegrees).toBeCloseTo(22.5, 9)
  expect(lerp.toEndDegrees).toBeCloseTo(32.96, 2)
  expect(slerp.fromStartDegrees).toBeCloseTo(22.5, 9)
  expect(slerp.toEndDegrees).toBeCloseTo(22.5, 9)
  // slerp's angular speed is constant, the example's 45° per whole t, within 1e-6; the angles' lerp is not constant.
  expect(snap.slerpSpeedMaxDeviation).toBeLessThan(1e-6)
  expect(slerp.speed.mean).toBeCloseTo(45, 9)
  expect(lerp.speed.maxDeviation).toBeGreaterThan(1)
  expect(await centerSpread(page, '.view >> nth=0')).toBeGreaterThan(5)
  expect(await centerSpread(page, '.view >> nth=1')).toBeGreaterThan(5)
})

test('the trails differ: slerp turns the nose along a 45° arc, the angles take a longer detour', async ({
  page,
}) => {
  await openScene(page, SLIDE)
  const snap = await inspect<Snapshot>(page)
  // Rotating 45° about x, the nose (⟂ x) moves on a great circle: 45° of arc (closed form).
  expect(snap.methods.slerp.trail.noseLengthDegrees).toBeCloseTo(45, 6)
  expect(snap.methods.lerp.trail.noseLengthDegrees).toBeGreaterThan(46)
  expect(snap.methods.lerp.trail.noseMaxSeparationFromSlerpDegrees).toBeGreaterThan(5)
  expect(snap.methods.lerp.trail.wingMaxSeparationFromSlerpDegrees).toBeGreaterThan(5)
  // The trails are drawn: switching them off changes the picture.
  await page.locator('.view').first().scrollIntoViewIfNeeded()
  await settle(page)
  const withTrails = await page.locator('.view').first().screenshot()
  await page.getByLabel(/trails of the nose/).uncheck()
  await settle(page)
  const without = await page.locator('.view').first().screenshot()
  expect(withTrails.equals(without)).toBe(false)
})

test('URL state round-trips, and keys drive time, presets and toggles', async ({ page }) => {
  await openScene(
    page,
    'interpolation?from=10,20,30&to=-40,50,60&t=0.25&order=zyx&show=nlerp&layout=overlay&shortest=0',
  )
  let snap = await inspect<Snapshot>(page)
  expect(snap.state).toMatchObject({
    fromDegrees: [10, 20, 30],
    toDegrees: [-40, 50, 60],
    t: 0.25,
    order: 'zyx',
  })
  expect(snap.state).toMatchObject({
    showNlerp: true,
    showAxisAngle: false,
    layout: 'overlay',
    shortest: false,
  })
  expect(snap.views).toBe(1)
  await expect(page.locator('tr[data-method="nlerp"]')).toHaveCount(1)
  await page.locator('.view').first().click()
  await page.keyboard.press('ArrowRight')
  await expect.poll(() => page.evaluate(() => location.hash)).toContain('t=0.3')
  await page.reload()
  await page.waitForFunction(() => document.body.dataset.ready === 'true')
  snap = await inspect<Snapshot>(page)
  expect(snap.state).toMatchObject({
    fromDegrees: [10, 20, 30],
    toDegrees: [-40, 50, 60],
    t: 0.3,
    order: 'zyx',
    layout: 'overlay',
  })

  await page.keyboard.press('o')
  expect((await inspect<Snapshot>(page)).views).toBe(3)
  await page.keyboard.press('4') // 340° apart as numbers, 20° as orientations
  snap = await inspect<Snapshot>(page)
  expect(snap.state.fromDegrees).toEqual([170, 0, 0])
  expect(snap.shortestArc.dot).toBeLessThan(0)
  expect(snap.shortestArc.slerpTravelDegrees).toBeCloseTo(340, 6) // shortest=0 from the URL: the long way
  await page.keyboard.press('h')
  snap = await inspect<Snapshot>(page)
  expect(snap.shortestArc.flipped).toBe(true)
  expect(snap.shortestArc.slerpTravelDegrees).toBeCloseTo(20, 6)
  expect(snap.methods.lerp.travelDegrees).toBeCloseTo(340, 4)
  await expect(page.locator('.arc-flip')).toContainText('slerp uses −q₂')
  await page.keyboard.press('Space')
  await expect.poll(async () => (await inspect<Snapshot>(page)).playing).toBe(true)
  await page.keyboard.press('Space')
  expect((await inspect<Snapshot>(page)).playing).toBe(false)
})

test('bad input gets a message beside the field and changes nothing; a broken URL gives a notice', async ({
  page,
}) => {
  await openScene(page, SLIDE)
  const field = page.locator('input[data-angle="from-0"]')
  await field.fill('abc')
  await field.press('Enter')
  await expect(field).toHaveAttribute('aria-invalid', 'true')
  await expect(page.locator('.keyframe-from .field-error').first()).toContainText('Not a number')
  expect((await inspect<Snapshot>(page)).state.fromDegrees).toEqual([0, 90, 0])
  await field.fill('1e400')
  await field.press('Enter')
  expect((await inspect<Snapshot>(page)).state.fromDegrees).toEqual([0, 90, 0])
  await field.fill('90')
  await field.press('Enter')
  await expect(field).not.toHaveAttribute('aria-invalid', 'true')
  expect((await inspect<Snapshot>(page)).state.fromDegrees).toEqual([90, 90, 0])
  // The shell writes the URL a moment later (it merges quick changes); let it land before navigating.
  await expect.poll(() => page.evaluate(() => location.hash)).toContain('from=90,90,0')

  await openScene(page, 'interpolation?from=1,2&t=abc&order=<b>')
  await expect(page.locator('.notice')).toContainText('from')
  expect((await inspect<Snapshot>(page)).state.fromDegrees).toEqual([0, 90, 0])
})

test('Polish, embedded at 360×300, after a lost context, and after leaving: numbers stay right and memory is freed', async ({
  page,
}) => {
  await openHome(page)
  const baseline = await page.evaluate(() => window.animationLab!.memory())
  await openScene(page, SLIDE, { lang: 'pl' })
  await expect(page.locator('tr[data-method="lerp"] .angles')).toHaveText('(45; 67,5; 45)')
  await expect(page.locator('tr[data-method="lerp"] .to-end')).toHaveText('32,96°')
  await expect(page.locator('.slide-note')).toContainText('Uwaga:')

  expect(await page.evaluate(() => window.animationLab!.loseContext())).toBe(true)

  await contextLost(page)
  expect(await page.evaluate(() => window.animationLab!.restoreContext())).toBe(true)
  await page.waitForFunction(() => document.body.dataset.ready === 'true')
  await expect(page.locator('tr[data-method="slerp"] .angles')).toHaveText('(90; 67,5; 90)')
  expect(await centerSpread(page, '.view >> nth=1')).toBeGreaterThan(5)

  await openHome(page)
  await settle(page)
  const after = await page.evaluate(() => window.animationLab!.memory())
  expect(after.geometries).toBeLessThanOrEqual(baseline.geometries)
  expect(after.programs).toBeLessThanOrEqual(baseline.programs)
  // three.js keeps one texture of its own once a scene has been drawn (it does not grow with visits, checked below).
  expect(after.textures).toBeLessThanOrEqual(baseline.textures + 1)
  await openScene(page, SLIDE)
  await openHome(page)
  await settle(page)
  expect(await page.evaluate(() => window.animationLab!.memory())).toEqual(after)

  await page.setViewportSize({ width: 360, height: 300 })
  await openScene(page, SLIDE, { embed: true })
  await expect(page.locator('.view')).toHaveCount(2)
  const box = (await page.locator('.view').first().boundingBox())!
  expect(box.width).toBeGreaterThan(120)
  expect(await centerSpread(page, '.view >> nth=0')).toBeGreaterThan(5)
})

test('dragging in a view turns the chosen keyframe, about the screen axes', async ({ page }) => {
  await openScene(page, SLIDE)
  await page.getByLabel('Dragging in a view turns').selectOption('to')
  const view = page.locator('.view').nth(1)
  const box = (await view.boundingBox())!
  await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2)
  await page.mouse.down()
  await page.mouse.move(box.x + box.width / 2 + 60, box.y + box.height / 2, { steps: 6 })
  await page.mouse.up()
  const snap = await inspect<Snapshot>(page)
  expect(snap.state.fromDegrees).toEqual([0, 90, 0])
  expect(snap.state.toDegrees).not.toEqual([90, 45, 90])
  // 60 px at 0.005 rad/px is a 0.3 rad = 17.2° turn of the end: the keyframes are no longer 45° apart.
  expect(Math.abs((snap as unknown as { separationDegrees: number }).separationDegrees - 45)).toBeGreaterThan(
    1,
  )
  await expect.poll(() => page.evaluate(() => location.hash)).not.toContain('to=90,45,90')
  await expect(page.locator('input[data-angle="to-0"]')).toHaveValue(String(snap.state.toDegrees[0]))
})

test('issue 14, in Polish: slerp’s formula, the readout jump, 17,1° off the true midpoint, ⟨q₁, q₂⟩, plurals', async ({
  page,
}) => {
  await openScene(page, SLIDE, { lang: 'pl' })
  // The naive midpoint's distance from the true midpoint (DIGEST §4: 17.1°).
  await expect(page.locator('.slide-note')).toContainText(
    'leży 22,5° od początku, ale 32,96° od końca i 17,1° od prawdziwego środka',
  )
  // Slerp's formula, typeset, with its name spelled out once.
  const section = page.locator('.slerp-section')
  await expect(section.locator('h2')).toHaveText('Slerp: sferyczna interpolacja liniowa')
  await expect(section.locator('.katex')).toHaveCount(3)
  await expect(section.locator('.slerp-formula annotation')).toContainText('\\frac{\\sin((1 - t)\\,\\Omega)}')
  await expect(section.locator('.slerp-omega-formula annotation')).toContainText('\\langle q_1, q_2 \\rangle')
  await expect(section.locator('.slerp-flip-formula annotation')).toContainText('q_2 \\to -q_2')
  // The 4D dot product is ⟨q₁, q₂⟩: cos 22,5° = 0,9239, Ω = 22,5°.
  await expect(page.locator('.arc-dot')).toHaveText('⟨q₁, q₂⟩ = 0,9239')
  await expect(page.locator('.arc-omega')).toHaveText('Ω = 22,5°')
  await expect(page.getByText('q₁·q₂')).toHaveCount(0)
  // The readout jump the note explains: (0; 90; 0) at t = 0, (90; 90 − 45t; 90) just after.
  await expect(page.locator('.jump-note')).toContainText('(90; 90 − 45t; 90)')
  await page.locator('.view').first().click()
  await page.keyboard.press('Home')
  await expect(page.locator('tr[data-method="slerp"] .angles')).toHaveText('(0; 90; 0)')
  await page.keyboard.press('ArrowRight') // t = 0,05: 90 − 45·0,05 = 87,75
  await expect(page.locator('tr[data-method="slerp"] .angles')).toHaveText('(90; 87,75; 90)')
  // Polish plurals of the speed unit: 2,5 przejścia, 5 przejść, 2 przejścia, 1 przejście.
  const speed = page.locator('.number-field').filter({ hasText: 'Szybkość' })
  await expect(speed.locator('.unit')).toHaveText('przejścia / 10 s')
  for (const [value, form] of [
    ['5', 'przejść'],
    ['2', 'przejścia'],
    ['1', 'przejście'],
    ['12', 'przejść'],
  ]) {
    await speed.locator('input').fill(value)
    await speed.locator('input').press('Enter')
    await expect(speed.locator('.unit')).toHaveText(`${form} / 10 s`)
  }
})
