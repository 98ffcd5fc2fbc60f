import { Euler, Quaternion } from 'three'
import {
  test,
  expect,
  openScene,
  inspect,
  pixelSpread,
  settle,
  sameOrientation,
  contextLost,
  screenshot,
} from './fixtures'

interface EulerSnapshot {
  angles: number[]
  order: string
  fixedOrder: string
  step: number
  progress: number
  playing: boolean
  localQuaternion: number[]
  globalQuaternion: number[]
  finalLocalQuaternion: number[]
  finalGlobalQuaternion: number[]
  aircraftQuaternions: number[][]
  currentRow: number
}

const DEG = Math.PI / 180

test('played step by step, Euler x-y-z (local) and fixed z-y-x (global) end equal, and equal three.js', async ({
  page,
}) => {
  await openScene(page, 'euler?angles=10,45,90&order=xyz&step=0')
  let snapshot = await inspect<EulerSnapshot>(page)
  expect(snapshot.progress).toBe(0)
  expect(snapshot.fixedOrder).toBe('zyx')
  await expect(page.locator('.euler-step-caption').first()).toContainText('Start')
  // Both views draw something.
  expect(await pixelSpread(page, '.euler-view >> nth=0')).toBeGreaterThan(5)
  expect(await pixelSpread(page, '.euler-view >> nth=1')).toBeGreaterThan(5)

  await page.locator('.euler-next').click()
  await expect.poll(async () => (await inspect<EulerSnapshot>(page)).step).toBe(1)
  snapshot = await inspect<EulerSnapshot>(page)
  expect(snapshot.currentRow).toBe(1)
  await expect(page.locator('.euler-step-caption').first()).toContainText('roll α = 10.0° about x')
  await expect(page.locator('.euler-step-caption').nth(1)).toContainText('γ = 90.0° about the global z axis')
  // After one step the two sides differ (Rx(10°) against Rz(90°)).
  expect(sameOrientation(snapshot.localQuaternion, snapshot.globalQuaternion)).toBeLessThan(0.9)

  // Play animates the remaining steps; a second press pauses at the last whole step. The second press is made
  // inside the page on the first frame past step 1: from the test's side, a loaded machine could let the 3.2 s
  // of animation end between the poll and the press, and a press at the end plays again from the start.
  await page.locator('.euler-play').click()
  snapshot = (await page.evaluate(async () => {
    const hook = window.animationLab!
    const progress = (): number => (hook.inspect() as { progress: number }).progress
    while (progress() <= 1) await new Promise((resolve) => requestAnimationFrame(resolve))
    document.querySelector<HTMLButtonElement>('.euler-play')!.click()
    return hook.inspect()
  })) as EulerSnapshot
  expect(snapshot.progress).toBeGreaterThan(1)
  expect(snapshot.progress).toBeLessThan(3)
  expect(snapshot.playing).toBe(false)
  expect(snapshot.step).toBe(Math.floor(snapshot.progress + 1e-9))

  // All three steps done (from the URL, so the test does not wait for the animation).
  await openScene(page, 'euler?angles=10,45,90&order=xyz&step=3')
  snapshot = await inspect<EulerSnapshot>(page)
  expect(snapshot.currentRow).toBe(3)
  expect(sameOrientation(snapshot.localQuaternion, snapshot.globalQuaternion)).toBeGreaterThan(1 - 1e-12)
  // three.js's Euler 'XYZ' is intrinsic (local axes): Rx(α)·Ry(β)·Rz(γ).
  const expected = new Quaternion().setFromEuler(new Euler(10 * DEG, 45 * DEG, 90 * DEG, 'XYZ'))
  const three = [expected.w, expected.x, expected.y, expected.z]
  expect(sameOrientation(snapshot.finalLocalQuaternion, three)).toBeGreaterThan(1 - 1e-12)
  expect(sameOrientation(snapshot.finalGlobalQuaternion, three)).toBeGreaterThan(1 - 1e-12)
  // The drawn aircraft are there too.
  for (const drawn of snapshot.aircraftQuaternions)
    expect(sameOrientation(drawn, three)).toBeGreaterThan(1 - 1e-9)
  await expect(page.locator('.euler-equality')).toHaveClass(/done/)
  await expect(page.locator('.euler-derivation tr.current .katex').first()).toBeVisible()
  await settle(page)
  await screenshot(page, 'euler-en.png')
})

test('any order, in Polish: z-x-z steps back and forth, keys ← →, and both sides end equal', async ({
  page,
}) => {
  await openScene(page, 'euler?angles=30,60,-45&order=zxz&step=3', { lang: 'pl' })
  let snapshot = await inspect<EulerSnapshot>(page)
  expect(sameOrientation(snapshot.finalLocalQuaternion, snapshot.finalGlobalQuaternion)).toBeGreaterThan(
    1 - 1e-12,
  )
  // Independently: Rz(30°)·Rx(60°)·Rz(−45°).
  const z = (deg: number): Quaternion => new Quaternion().setFromEuler(new Euler(0, 0, deg * DEG))
  const expected = z(30)
    .multiply(new Quaternion().setFromEuler(new Euler(60 * DEG, 0, 0)))
    .multiply(z(-45))
  expect(
    sameOrientation(snapshot.localQuaternion, [expected.w, expected.x, expected.y, expected.z]),
  ).toBeGreaterThan(1 - 1e-12)
  await page.locator('.scene-title').click()
  await page.keyboard.press('ArrowLeft')
  await expect.poll(async () => (await inspect<EulerSnapshot>(page)).step).toBe(2)
  // z-x-z: the second turn is about the once-turned nose axis x′, a roll.
  await expect(page.locator('.euler-step-caption').first()).toContainText('przechylenie β = 60,0° wokół x′')
  await page.keyboard.press('r')
  snapshot = await inspect<EulerSnapshot>(page)
  expect(snapshot.step).toBe(0)
  expect(sameOrientation(snapshot.localQuaternion, [1, 0, 0, 0])).toBeGreaterThan(1 - 1e-12)
  await page.keyboard.press('ArrowRight')
  await expect.poll(async () => (await inspect<EulerSnapshot>(page)).step).toBe(1)
  await expect(page.locator('.euler-step-caption').first()).toContainText('odchylenie')
  // A bad angle: a message beside the field, the state unchanged.
  const alpha = page.locator('.euler-angle input[type="text"]').first()
  await alpha.fill('dziesięć')
  await alpha.press('Enter')
  await expect(page.locator('.euler-angle .field-error').first()).not.toBeEmpty()
  expect((await inspect<EulerSnapshot>(page)).angles).toEqual([30, 60, -45])
  await expect
    .poll(() => page.evaluate(() => decodeURIComponent(location.hash)))
    .toContain('angles=30,60,-45&order=zxz&step=1')
  await settle(page)
  await screenshot(page, 'euler-pl.png')
})

test('embedded at 360×300 both views draw; after a lost context the state survives; leaving frees the GPU memory', async ({
  page,
}) => {
  await page.setViewportSize({ width: 360, height: 300 })
  await openScene(page, 'euler?angles=10,45,90&order=yzx&step=2', { embed: true })
  expect(await pixelSpread(page)).toBeGreaterThan(5)
  await screenshot(page, 'euler-embed.png')
  await page.setViewportSize({ width: 1280, height: 720 })
  expect(await page.evaluate(() => window.animationLab!.loseContext())).toBe(true)
  await contextLost(page)
  await page.evaluate(() => window.animationLab!.restoreContext())
  await page.waitForFunction(() => document.body.dataset.ready === 'true' && !!window.animationLab?.inspect())
  const snapshot = await inspect<EulerSnapshot>(page)
  expect(snapshot.order).toBe('yzx')
  expect(snapshot.step).toBe(2)
  expect(await pixelSpread(page, '.euler-view >> nth=1')).toBeGreaterThan(5)
  const leave = async (): Promise<{ geometries: number; textures: number }> => {
    await page.evaluate(() => (location.hash = '#/?lang=en'))
    await page.waitForFunction(() => document.body.dataset.scene === 'home')
    await settle(page)
    return page.evaluate(() => window.animationLab!.memory())
  }
  const first = await leave()
  await openScene(page, 'euler?angles=10,45,90&order=xyz&step=1')
  await settle(page)
  const second = await leave()
  expect(first.geometries).toBe(0)
  expect(first.textures).toBeLessThanOrEqual(1)
  expect(second).toEqual(first)
})

test('issue 14: keys 1–3 load the presets, listed in the help; the exercise marks each field on its own', async ({
  page,
}) => {
  await openScene(page, 'euler?angles=0,0,0&step=0', { lang: 'pl' })
  await page.locator('.view').first().click()
  await page.keyboard.press('1')
  await expect.poll(async () => (await inspect<EulerSnapshot>(page)).angles).toEqual([10, 45, 90])
  expect((await inspect<EulerSnapshot>(page)).step).toBe(3)
  await page.keyboard.press('2')
  await expect.poll(async () => (await inspect<EulerSnapshot>(page)).angles).toEqual([30, 90, 60])
  await expect(page.locator('.euler-lock-note')).toBeVisible()
  await page.keyboard.press('3')
  await expect.poll(async () => (await inspect<EulerSnapshot>(page)).order).toBe('zyx')
  expect((await inspect<EulerSnapshot>(page)).angles).toEqual([90, 45, 10])
  await expect(page.locator('.preset-select option')).toHaveCount(4)
  await page.keyboard.press('?')
  await expect(page.getByRole('dialog')).toContainText('1–9')
  await expect(page.getByRole('dialog')).toContainText('(10; 45; 90)')
  await page.keyboard.press('Escape')

  // Exercise 1, seed 1: Euler x-y-z; the answer is the angles reversed.
  await openScene(page, 'euler?exercise=1&seed=1', { lang: 'pl' })
  const panel = page.locator('.exercises')
  const prompt = (await panel.locator('.exercise-prompt').textContent()) ?? ''
  const abc = /\(([^)]*)\)°/
    .exec(prompt)![1]
    .split('; ')
    .map((v) => Number(v.replace('−', '-')))
  const fields = panel.locator('.exercise-answers input')
  const status = panel.locator('.answer-status')
  // Unreversed: the middle angle is right, the outer ones are not.
  await fields.nth(0).fill(String(abc[0]).replace('-', '−'))
  await fields.nth(1).fill(String(abc[1]).replace('-', '−'))
  await fields.nth(2).fill(String(abc[2]).replace('-', '−'))
  await panel.getByRole('button', { name: 'Sprawdź' }).click()
  if (abc[0] !== abc[2]) {
    await expect(status.nth(0)).toHaveText(/✗/)
    await expect(status.nth(2)).toHaveText(/✗/)
  }
  await expect(status.nth(1)).toHaveText(/✓/)
  // An empty field next to wrong angles: nothing is marked right.
  await fields.nth(0).fill('')
  await fields.nth(1).fill(String(abc[1] + 20))
  await panel.getByRole('button', { name: 'Sprawdź' }).click()
  for (let i = 0; i < 3; i++) await expect(status.nth(i)).not.toHaveText(/✓/)
  // The reversed angles: all right.
  await fields.nth(0).fill(String(abc[2]))
  await fields.nth(1).fill(String(abc[1]))
  await fields.nth(2).fill(String(abc[0]))
  await panel.getByRole('button', { name: 'Sprawdź' }).click()
  await expect(panel.locator('.exercise-feedback')).toHaveText('Dobrze!')
})
