import type { Page } from '@playwright/test'
import { test, expect, openScene, inspect, pixelSpread, settle, contextLost } from './fixtures'

interface Snapshot {
  state: Record<string, unknown> & { k: number; fromDegrees: number[]; firstAxis: number[] }
  playing: boolean
  turn: {
    axis: number[]
    angleDegrees: number
    longitudeDegrees: number
    latitudeDegrees: number
    endErrorDegrees: number
  }
  lecture: {
    a1: number[]
    theta1Degrees: number
    a2: number[]
    theta2Degrees: number
    b: number[]
    phiDegrees: number
    thetaAtKDegrees: number
    deviationFromSlerpDegrees: number
    maxDeviationFromSlerpDegrees: number
  }
  composition: {
    equivalentAxis: number[]
    equivalentAngleDegrees: number
    naiveAngleDegrees: number
    naiveErrorDegrees: number
  }
  views: number
  axisArrowDirection: number[]
}

const SLIDE = 'axis-angle?from=0,90,0&to=90,45,90&k=0.5'
const DEG = Math.PI / 180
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

test('Euler’s theorem on the slide pair: one 45° turn about x, drawn and animated', async ({ page }) => {
  await openScene(page, SLIDE)
  await expect(page.locator('.turn-angle .readout-value')).toHaveText('45°')
  await expect(page.locator('.turn-axis .readout-value')).toHaveText('(1, 0, 0)')
  await expect(page.locator('.turn-longitude .readout-value')).toHaveText('0°')
  await expect(page.locator('.turn-latitude .readout-value')).toHaveText('0°')
  await expect(page.locator('.euler-note')).toContainText('1776')
  const snap = await inspect<Snapshot>(page)
  // "The second is the first turned 45° about the x axis" (the slide), so the axis is x and the angle 45°.
  expect(snap.turn.angleDegrees).toBeCloseTo(45, 9)
  snap.turn.axis.forEach((v, i) => expect(v).toBeCloseTo([1, 0, 0][i], 9))
  snap.axisArrowDirection.forEach((v, i) => expect(v).toBeCloseTo([1, 0, 0][i], 6))
  expect(snap.turn.endErrorDegrees).toBeLessThan(1e-9)
  // The lecture's pairs: A = Ry(90°) is 90° about y; B = Rx(45°)Ry(90°) has s = cos 22.5° cos 45°.
  snap.lecture.a1.forEach((v, i) => expect(v).toBeCloseTo([0, 1, 0][i], 9))
  expect(snap.lecture.theta1Degrees).toBeCloseTo(90, 9)
  const theta2 = (2 * Math.acos(Math.cos(22.5 * DEG) * Math.cos(45 * DEG))) / DEG
  expect(snap.lecture.theta2Degrees).toBeCloseTo(theta2, 9)
  expect(snap.lecture.thetaAtKDegrees).toBeCloseTo((90 + theta2) / 2, 9)
  // B = A₁ × A₂, φ = ∠(A₁, A₂); and the lecture's path is not slerp's.
  const [x, y, z] = snap.lecture.a2
  snap.lecture.b.forEach((v, i) => expect(v).toBeCloseTo([z, 0, -x][i], 9))
  expect(snap.lecture.phiDegrees).toBeCloseTo(Math.acos(y) / DEG, 9)
  expect(snap.lecture.deviationFromSlerpDegrees).toBeGreaterThan(1)
  for (const nth of [0, 1, 2]) expect(await centerSpread(page, `.view >> nth=${nth}`)).toBeGreaterThan(5)
  await page.keyboard.press('Space')
  await expect.poll(async () => (await inspect<Snapshot>(page)).playing).toBe(true)
  await expect.poll(async () => (await inspect<Snapshot>(page)).state.k).not.toBe(0.5)
  await page.keyboard.press('Space')
})

test('an oblique axis as longitude and latitude; composition via quaternions; bad axes are refused', async ({
  page,
}) => {
  await openScene(page, SLIDE)
  await page.keyboard.press('3') // 90° about x → 90° about y
  let snap = await inspect<Snapshot>(page)
  // Ry(90°)·Rx(90°)⁻¹ is 120° about (−1, 1, 1)/√3: latitude asin(1/√3), longitude 135° (closed form).
  expect(snap.turn.angleDegrees).toBeCloseTo(120, 9)
  expect(snap.turn.latitudeDegrees).toBeCloseTo(Math.asin(1 / Math.sqrt(3)) / DEG, 9)
  expect(snap.turn.longitudeDegrees).toBeCloseTo(135, 9)
  await expect(page.locator('.turn-latitude .readout-value')).toHaveText('35.26°')
  await expect(page.locator('.turn-longitude .readout-value')).toHaveText('135°')

  // 90° about x, then 90° about y: 120° about (1, 1, −1)/√3; adding the rotation vectors gives 90√2° instead.
  expect(snap.composition.equivalentAngleDegrees).toBeCloseTo(120, 9)
  snap.composition.equivalentAxis.forEach((v, i) => expect(v).toBeCloseTo([1, 1, -1][i] / Math.sqrt(3), 9))
  expect(snap.composition.naiveAngleDegrees).toBeCloseTo(90 * Math.SQRT2, 9)
  expect(snap.composition.naiveErrorDegrees).toBeGreaterThan(10)
  await expect(page.locator('.composition-equivalent .readout-value')).toContainText('120°')

  const axis = page.locator('.axis-field-1 input')
  await axis.fill('0, 0, 0')
  await axis.press('Enter')
  await expect(page.locator('.axis-field-1 .field-error')).toContainText('zero vector')
  await axis.fill('1, x, 0')
  await axis.press('Enter')
  await expect(page.locator('.axis-field-1 .field-error')).toContainText('Three numbers')
  snap = await inspect<Snapshot>(page)
  expect(snap.state.firstAxis).toEqual([1, 0, 0])
  await axis.fill('0, 0, 2')
  await axis.press('Enter')
  snap = await inspect<Snapshot>(page)
  expect(snap.state.firstAxis).toEqual([0, 0, 2])
  // 90° about z then 90° about y: [c, 0, c, 0]·[c, 0, 0, c] = [½, ½, ½, ½] by the lecture's product rule
  // [s_a s_b − a·b, s_a b + s_b a + a × b] (c = cos 45°), so 120° about (1, 1, 1)/√3.
  snap.composition.equivalentAxis.forEach((v) => expect(v).toBeCloseTo(1 / Math.sqrt(3), 9))
  expect(snap.composition.equivalentAngleDegrees).toBeCloseTo(120, 9)
  await expect.poll(() => page.evaluate(() => location.hash)).toContain('axis1=0,0,2')
})

test('URL state round-trips; Polish; lost context; memory freed on leaving; embedded', async ({ page }) => {
  await openHome(page)
  const baseline = await page.evaluate(() => window.animationLab!.memory())
  await openScene(page, 'axis-angle?from=10,20,30&to=-40,50,60&k=0.25&order=zyz&axis1=0,1,1&angle1=30&loop=0')
  let snap = await inspect<Snapshot>(page)
  expect(snap.state).toMatchObject({
    fromDegrees: [10, 20, 30],
    k: 0.25,
    order: 'zyz',
    firstAxis: [0, 1, 1],
    loop: false,
  })
  await page.locator('.view').first().click()
  await page.keyboard.press('ArrowRight')
  await expect.poll(() => page.evaluate(() => location.hash)).toContain('k=0.3')
  await page.reload()
  await page.waitForFunction(() => document.body.dataset.ready === 'true')
  snap = await inspect<Snapshot>(page)
  expect(snap.state).toMatchObject({ fromDegrees: [10, 20, 30], k: 0.3, order: 'zyz', firstAxis: [0, 1, 1] })

  await openScene(page, SLIDE, { lang: 'pl' })
  await expect(page.locator('.turn-angle .readout-value')).toHaveText('45°')
  await expect(page.locator('.euler-note')).toContainText('XVIII')
  expect(await page.evaluate(() => window.animationLab!.loseContext())).toBe(true)
  await contextLost(page)
  expect(await page.evaluate(() => window.animationLab!.restoreContext())).toBe(true)
  await page.waitForFunction(() => document.body.dataset.ready === 'true')
  expect(await centerSpread(page, '.view >> nth=0')).toBeGreaterThan(5)

  await openHome(page)
  await settle(page)
  const after = await page.evaluate(() => window.animationLab!.memory())
  expect(after.geometries).toBeLessThanOrEqual(baseline.geometries)
  expect(after.textures).toBeLessThanOrEqual(baseline.textures + 1) // three.js's own texture, see interpolation.spec.ts

  await page.setViewportSize({ width: 360, height: 300 })
  await openScene(page, SLIDE, { embed: true })
  expect(await centerSpread(page, '.view >> nth=0')).toBeGreaterThan(5)
})

test('issue 14, in Polish: start and end, q₂q₁, KaTeX for R_B and arccos, A₁ := A₂ at the identity', async ({
  page,
}) => {
  await openScene(page, SLIDE, { lang: 'pl' })
  await expect(page.locator('.keyframe-from .keyframe-name')).toHaveText('Początek')
  await expect(page.locator('.keyframe-to .keyframe-name')).toHaveText('Koniec')
  // A pair takes the semicolon in Polish (issue 26).
  await expect(page.locator('.lecture-pair-a .readout-label')).toHaveText('(A₁; θ₁) początku')
  await expect(page.locator('.method-table th').nth(1)).toHaveText('od początku')
  // B is only the lecture's B = A₁ × A₂: no orientation is called A or B anywhere on the page.
  const text = await page.locator('body').innerText()
  expect(text).not.toMatch(/\b[AB] → [AB]\b|położeni[ae] [AB]\b|od A\b|do B\b/)
  // The product is juxtaposition.
  await expect(page.locator('.composition-product .readout-label')).toHaveText('q₂q₁')
  await expect(page.locator('.compose-note')).toContainText('daje q₂q₁')
  expect(text).not.toContain('q₂·q₁')
  // R_B with a subscript and the arccos with the denominator in brackets, typeset by KaTeX.
  const axisK = page.locator('.lecture-axis-k .readout-label')
  await expect(axisK.locator('.katex')).toBeVisible()
  await expect(axisK.locator('math msub').filter({ hasText: /^RB$/ })).toHaveCount(1)
  await expect(page.locator('.lecture-phi .readout-label annotation')).toContainText(
    '\\,/\\, (\\lVert A_1 \\rVert\\, \\lVert A_2 \\rVert)',
  )
  expect(await page.locator('.readouts').innerText()).not.toContain('R_B')

  // Preset 2 starts at the identity (θ₁ = 0): A₁ := A₂, said on screen, and the lecture's method is slerp.
  await page.locator('.view').first().click()
  await page.keyboard.press('2')
  const snap = await inspect<Snapshot>(page)
  expect(snap.state.fromDegrees).toEqual([0, 0, 0])
  expect(snap.lecture.theta1Degrees).toBe(0)
  snap.lecture.a1.forEach((v, i) => expect(v).toBeCloseTo(snap.lecture.a2[i], 12))
  expect(snap.lecture.maxDeviationFromSlerpDegrees).toBeLessThan(1e-6)
  await expect(page.locator('.lecture-special')).toBeVisible()
  await expect(page.locator('.lecture-special')).toContainText('przyjmujemy A₁ := A₂')
  await expect(page.locator('.lecture-max-deviation .readout-value')).toHaveText('0°')
  // Rounding noise in the end check (about 10⁻¹⁵°) reads as 0.
  await expect(page.locator('.turn-check')).toHaveText(
    'sprawdzenie: obrót o θ przeprowadza początek w koniec, błąd 0,000°',
  )
})

// Issue 15, layout flaws: at the default pose the axis is x, and its label ("oś" / "axis") was drawn on the x
// axis's label. No arrow's label may sit on a coordinate axis's label (their text rectangles on the screen,
// projected from the label sprites), in any presentation, before and after an orbit of the camera.
test('arrow labels keep clear of the axis labels (default pose, four presentations, after an orbit)', async ({
  page,
}) => {
  const overlaps = async (): Promise<string[]> => {
    await settle(page)
    return (await inspect<{ labelOverlaps: string[] }>(page)).labelOverlaps
  }
  for (const [width, height, route, embed] of [
    [1280, 720, 'axis-angle', false],
    [1024, 768, 'axis-angle?lecture=1', false],
    [640, 400, 'axis-angle', true],
    [390, 844, 'axis-angle', false],
  ] as const) {
    await page.setViewportSize({ width, height })
    for (const lang of ['pl', 'en'] as const) {
      await openScene(page, route, { lang, embed })
      expect(await overlaps(), `${route} ${width}×${height} ${lang}`).toEqual([])
    }
  }
  // An orbit: drag across the first view; the labels follow the camera.
  const box = (await page.locator('.view').first().boundingBox())!
  await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2)
  await page.mouse.down()
  await page.mouse.move(box.x + box.width / 2 + 60, box.y + box.height / 2 + 25, { steps: 5 })
  await page.mouse.up()
  expect(await overlaps(), 'after an orbit').toEqual([])
})
