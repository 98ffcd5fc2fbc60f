import { test, expect, openScene, inspect, pixelSpread, settle, contextLost, screenshot } from './fixtures'

interface Snapshot {
  input: { orthonormalityError: number; determinant: number }
  shown: { step: number; orthonormalityError: number; determinant: number }
  rows: { orthonormalityError: number; determinant: number; matrix: number[] }
  columns: { orthonormalityError: number; determinant: number; matrix: number[] }
  rowsMinusColumns: number
  repairs: { by: string; method: string; orthonormalityError: number; angleToTrue: number | null }[]
  mirror: boolean
  state: { step: number; seed: number; method: string }
}

test('orthonormalizing a noisy matrix brings ‖RᵀR − I‖ down to rounding level; rows ≠ columns', async ({
  page,
}) => {
  await openScene(page, 'orthonormalization')
  expect(await pixelSpread(page)).toBeGreaterThan(5)
  const s = await inspect<Snapshot>(page)
  expect(s.input.orthonormalityError).toBeGreaterThan(0.05)
  expect(s.shown.step).toBe(3)
  expect(s.shown.orthonormalityError).toBeLessThan(1e-14)
  expect(s.rows.orthonormalityError).toBeLessThan(1e-14)
  expect(s.columns.orthonormalityError).toBeLessThan(1e-14)
  expect(s.rows.determinant).toBeCloseTo(1, 12)
  expect(s.rowsMinusColumns).toBeGreaterThan(1e-3)
  // The big readout shows the rounding-level number in the page, not only in inspect().
  await expect(page.locator('.ortho-big output').nth(1)).toContainText('10⁻')
  await screenshot(page, 'orthonormalization-en.png')
})

test('the erratum as a step: the slide’s row1 × row3 gives det −1 (a mirror), row3 × row1 gives +1', async ({
  page,
}) => {
  await openScene(page, 'orthonormalization?step=2', { lang: 'pl' })
  await page.locator('select').filter({ hasText: 'dosłownie ze slajdu' }).selectOption('slide-literal')
  // Each change is waited for in inspect(), not read at once (the panel applies it in its own handler).
  await expect.poll(async () => (await inspect<Snapshot>(page)).state.method).toBe('slide-literal')
  let s = await inspect<Snapshot>(page)
  expect(s.shown.step).toBe(2)
  expect(s.mirror).toBe(false)
  await page.getByRole('button', { name: 'Krok ▶' }).click()
  await expect.poll(async () => (await inspect<Snapshot>(page)).shown.step).toBe(3)
  s = await inspect<Snapshot>(page)
  expect(s.shown.step).toBe(3)
  expect(s.shown.determinant).toBeCloseTo(-1, 12)
  expect(s.mirror).toBe(true)
  await expect(page.locator('.ortho-mirror')).toBeVisible()
  await expect(page.locator('.note.ortho-erratum')).toContainText('Uwaga')
  await page.evaluate(() => window.scrollTo(0, 0))
  await settle(page)
  await screenshot(page, 'orthonormalization-erratum-pl.png')
  await page.locator('select').filter({ hasText: 'dosłownie ze slajdu' }).selectOption('lecture')
  await expect.poll(async () => (await inspect<Snapshot>(page)).state.method).toBe('lecture')
  s = await inspect<Snapshot>(page)
  expect(s.shown.determinant).toBeCloseTo(1, 12)
  expect(s.mirror).toBe(false)
  await expect(page.locator('.ortho-mirror')).toBeHidden()
  // The address follows through the shell's throttled writer (150 ms): waited for, not read at once.
  await expect.poll(() => page.url()).not.toContain('step=') // step 3 is the default, so the URL leaves it out
  expect(page.url()).not.toContain('method=')
})

test('steps with the arrow keys, presets with digits, and the moon preset', async ({ page }) => {
  await openScene(page, 'orthonormalization')
  await page.locator('.view').focus()
  await page.keyboard.press('3') // step by step
  expect((await inspect<Snapshot>(page)).state.step).toBe(0)
  await page.keyboard.press('ArrowRight')
  await page.keyboard.press('ArrowRight')
  expect((await inspect<Snapshot>(page)).state.step).toBe(2)
  await page.keyboard.press('5') // the moon, float32, 10 000 frames
  const s = await inspect<Snapshot>(page)
  expect(s.input.orthonormalityError).toBeGreaterThan(1e-5)
  expect(s.input.orthonormalityError).toBeLessThan(1e-2)
  expect(s.shown.orthonormalityError).toBeLessThan(1e-14)
  // Its repairs land within a fraction of a degree of the true Ry(N·5°).
  for (const r of s.repairs) expect(r.angleToTrue!).toBeLessThan(0.01)
})

test('R·S: Gram–Schmidt on the columns recovers R; the row recipe does not', async ({ page }) => {
  await openScene(page, 'orthonormalization?source=scaled&noise=0')
  const s = await inspect<Snapshot>(page)
  const gsColumns = s.repairs.find((r) => r.by === 'columns' && r.method === 'gram-schmidt')!
  const lectureRows = s.repairs.find((r) => r.by === 'rows' && r.method === 'lecture')!
  expect(gsColumns.angleToTrue!).toBeLessThan(1e-6)
  expect(lectureRows.angleToTrue!).toBeGreaterThan(0.05)
  await expect(page.locator('.note.ortho-shear')).toBeVisible()
})

test('a letter in a matrix cell gets a message and leaves the state as it was', async ({ page }) => {
  await openScene(page, 'orthonormalization')
  const before = await inspect<Snapshot>(page)
  const cell = page.getByLabel('A, row 1, column 2')
  await cell.fill('0.3x')
  await cell.press('Enter')
  await expect(page.locator('.ortho-grid + .field-error')).toContainText('Not a number')
  expect((await inspect<Snapshot>(page)).input).toEqual(before.input)
  await cell.fill('0,25')
  await cell.press('Enter')
  await expect(page.locator('.ortho-grid + .field-error')).toBeEmpty()
  expect(page.url()).toContain('m=')
})

test('embed mode at 360×300, Polish, cleanup on leave, and a lost WebGL context', async ({ page }) => {
  await page.setViewportSize({ width: 360, height: 300 })
  await openScene(page, 'orthonormalization', { lang: 'pl', embed: true })
  expect(await pixelSpread(page)).toBeGreaterThan(5)
  await screenshot(page, 'orthonormalization-embed-pl.png')
  await page.setViewportSize({ width: 1280, height: 720 })
  const baseline = await page.evaluate(() => window.animationLab!.memory())
  await page.evaluate(() => (location.hash = '#/?lang=en'))
  await page.waitForFunction(() => document.body.dataset.scene === 'home')
  await openScene(page, 'orthonormalization')
  await page.evaluate(() => (location.hash = '#/?lang=en'))
  await page.waitForFunction(() => document.body.dataset.scene === 'home')
  const after = await page.evaluate(() => window.animationLab!.memory())
  expect(after.geometries).toBeLessThanOrEqual(baseline.geometries)
  expect(after.geometries).toBe(0)
  expect(after.textures).toBe(0)
  // A lost WebGL context: the shell re-mounts the scene from its state.
  await openScene(page, 'orthonormalization?step=1')
  expect(await page.evaluate(() => window.animationLab!.loseContext())).toBe(true)
  await contextLost(page)
  await page.evaluate(() => window.animationLab!.restoreContext())
  await page.waitForFunction(() => document.body.dataset.ready === 'true')
  expect((await inspect<Snapshot>(page)).state.step).toBe(1)
  expect(await pixelSpread(page)).toBeGreaterThan(5)
})

test('space steps through the recipe 0 → 1 → 2 → 3 → 0, and the help lists it', async ({ page }) => {
  await openScene(page, 'orthonormalization?step=1', { lang: 'pl' })
  await page.locator('.view').focus()
  const steps: number[] = []
  for (let i = 0; i < 4; i++) {
    await page.keyboard.press(' ')
    steps.push((await inspect<Snapshot>(page)).state.step)
  }
  expect(steps).toEqual([2, 3, 0, 1])
  await page.keyboard.press('?')
  await expect(page.locator('.help-dialog')).toContainText('następny krok przepisu')
})

for (const [query, label] of [
  ['m=0.1,0.7,0.3,0.3,2.1,0.9,0,0,1&noise=0', 'row 2 = 3 × row 1'],
  ['m=5,5,5,5,5,5,5,5,5&noise=0&method=gram-schmidt', 'all fives, Gram–Schmidt'],
] as const) {
  test(`(nearly) parallel rows (${label}): "—" with the reason in every readout, no result`, async ({
    page,
  }) => {
    // The fixture fails the test on any console error.
    await openScene(page, `orthonormalization?${query}`, { lang: 'pl' })
    const s = await inspect<Snapshot & { shown: unknown; rows: unknown; columns: unknown }>(page)
    expect(s.shown).toBeNull()
    expect(s.rows).toBeNull()
    expect(s.columns).toBeNull()
    const big = page.locator('.ortho-big output')
    await expect(big.nth(1)).toHaveText('—') // after the step: no number from the input passed off as a result
    await expect(big.nth(2)).toHaveText('—')
    await expect(page.locator('.frame-readouts .ortho-no-repair')).toContainText(
      'wiersze są (prawie) równoległe',
    )
    for (const cell of await page.locator('.ortho-all td').all()) {
      await expect(cell).toHaveText('—')
      await expect(cell).toHaveAttribute('title', /równoległe/)
    }
    for (const table of ['.ortho-compare', '.ortho-all']) {
      const text = (await page.locator(table).innerText()).replace(/\s+/g, ' ')
      expect(text).not.toMatch(/0[,.]577/) // never three rows of ±0.577 as if a result
    }
    await expect(page.locator('.ortho-table-reason')).toContainText('wiersze')
    await expect(page.locator('.ortho-table-reason')).toContainText('kolumny')
    await expect(page.locator('.ortho-mirror')).toBeHidden()
  })
}
