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
  nextFrames,
} from './fixtures'

interface GimbalSnapshot {
  angles: number[]
  order: string
  kind: string
  quaternion: number[]
  aircraftQuaternion: number[]
  matrix: number[]
  lock: { distanceDegrees: number; warning: boolean; warningVisible: boolean; locked: boolean }
  rings: string[]
  demo: string | null
  jumped: boolean
  probe: { ring: [number, number]; camera: [number, number, number] }
}

const DEG = Math.PI / 180

test("the slide's (10, 45, 90) pose matches three.js's Euler 'ZYX' (= fixed x-y-z, R = Rz·Ry·Rx)", async ({
  page,
}) => {
  await openScene(page, 'gimbal?angles=10,45,90&order=xyz&kind=fixed')
  // three's Euler is intrinsic: order 'ZYX' gives Rz(z)·Ry(y)·Rx(x), the lecture's fixed x-y-z with α = x, β = y, γ = z.
  const expected = new Quaternion().setFromEuler(new Euler(10 * DEG, 45 * DEG, 90 * DEG, 'ZYX'))
  const three = [expected.w, expected.x, expected.y, expected.z]
  const snapshot = await inspect<GimbalSnapshot>(page)
  expect(sameOrientation(snapshot.quaternion, three)).toBeGreaterThan(1 - 1e-12)
  // The aircraft in the rings (three.js scene graph) is where the readout says.
  expect(sameOrientation(snapshot.aircraftQuaternion, three)).toBeGreaterThan(1 - 1e-9)
  expect(snapshot.rings).toEqual(['z', 'y', 'x'])
  // The matrix readout: the nose (first column) is (0, 0.707, −0.707).
  const cells = await page.locator('.gimbal-matrix span').allTextContents()
  expect([cells[0], cells[3], cells[6]]).toEqual(['0.000', '0.707', '−0.707'])
  await expect(page.locator('.gimbal-quaternion .readout-value')).toHaveText(/^\[0\.\d{4}, /)
  await expect(page.locator('.gimbal-formula .katex')).toBeVisible()
  await expect(page.locator('.gimbal-formula')).toContainText('R')
  await expect(page.locator('.gimbal-lock-warning')).toBeHidden()
  // Another name of the same pose: (α + 180°, 180° − β, γ + 180°).
  await expect(page.locator('.gimbal-other-name')).toContainText('(−170.0, 135.0, −90.0)')
  expect(await pixelSpread(page)).toBeGreaterThan(5)
  await screenshot(page, 'gimbal-en.png')
})

test('the lock warning appears exactly near the lock: at 89.5°, not at 80°; bad input keeps the state', async ({
  page,
}) => {
  await openScene(page, 'gimbal?angles=10,45,90&order=xyz&kind=fixed', { lang: 'pl' })
  const beta = page.locator('.gimbal-angle input[type="text"]').nth(1)
  await beta.fill('89,5')
  await beta.press('Enter')
  await expect(page.locator('.gimbal-lock-warning')).toBeVisible()
  await expect(page.locator('.gimbal-lock-warning')).toContainText('Blokada przegubu')
  await expect(page.locator('.gimbal-lock-banner')).toBeVisible()
  let snapshot = await inspect<GimbalSnapshot>(page)
  expect(snapshot.angles).toEqual([10, 89.5, 90])
  expect(snapshot.lock.distanceDegrees).toBeCloseTo(0.5, 9)
  await expect(page.locator('.gimbal-lock-distance')).toContainText('0,50°')
  await screenshot(page, 'gimbal-lock-pl.png')
  await beta.fill('80')
  await beta.press('Enter')
  await expect(page.locator('.gimbal-lock-warning')).toBeHidden()
  await expect(page.locator('.gimbal-lock-banner')).toBeHidden()
  // A letter: a message beside the field, and the state stays as it was.
  await beta.fill('8o')
  await beta.press('Enter')
  await expect(page.locator('.gimbal-angle .field-error').nth(1)).not.toBeEmpty()
  snapshot = await inspect<GimbalSnapshot>(page)
  expect(snapshot.angles).toEqual([10, 80, 90])
  await expect.poll(() => page.evaluate(() => decodeURIComponent(location.hash))).toContain('angles=10,80,90')
})

test('presets and keys: 1–5, arrows nudge the selected angle, the URL follows', async ({ page }) => {
  await openScene(page, 'gimbal')
  await page.locator('.scene-title').click()
  await page.keyboard.press('3')
  let snapshot = await inspect<GimbalSnapshot>(page)
  expect(snapshot.angles).toEqual([30, 90, 60])
  expect(snapshot.lock.locked).toBe(true)
  await page.keyboard.press('4')
  await expect(page.locator('.gimbal-interp-note')).toBeVisible()
  await page.keyboard.press('1')
  await expect(page.locator('.gimbal-interp-note')).toBeHidden()
  await page.keyboard.press('ArrowDown') // select β
  await page.keyboard.press('ArrowRight')
  await page.keyboard.press('Shift+ArrowRight')
  snapshot = await inspect<GimbalSnapshot>(page)
  expect(snapshot.angles).toEqual([0, 11, 0])
  await expect
    .poll(() => page.evaluate(() => decodeURIComponent(location.hash)))
    .toContain('angles=0,11,0&order=xyz&kind=fixed')
})

test('any order and kind: proper z-x-z Euler angles lock at 0°, and the rings follow', async ({ page }) => {
  await openScene(page, 'gimbal?angles=20,30,40&order=zxz&kind=euler')
  let snapshot = await inspect<GimbalSnapshot>(page)
  expect(snapshot.rings).toEqual(['z', 'x', 'z'])
  // Independently: Euler z-x-z = Rz(20°)·Rx(30°)·Rz(40°) (three.js axis rotations).
  const z = (deg: number): Quaternion => new Quaternion().setFromEuler(new Euler(0, 0, deg * DEG))
  const x = new Quaternion().setFromEuler(new Euler(30 * DEG, 0, 0))
  const expected = z(20).multiply(x).multiply(z(40))
  expect(
    sameOrientation(snapshot.aircraftQuaternion, [expected.w, expected.x, expected.y, expected.z]),
  ).toBeGreaterThan(1 - 1e-9)
  await page.locator('.gimbal-panel select').nth(1).selectOption('fixed')
  snapshot = await inspect<GimbalSnapshot>(page)
  expect(snapshot.kind).toBe('fixed')
  expect(snapshot.rings).toEqual(['z', 'x', 'z'])
  const beta = page.locator('.gimbal-angle input[type="text"]').nth(1)
  await beta.fill('1')
  await beta.press('Enter')
  await expect(page.locator('.gimbal-lock-warning')).toBeVisible()
  await page.locator('.gimbal-panel select').first().selectOption('yxz')
  snapshot = await inspect<GimbalSnapshot>(page)
  expect(snapshot.rings).toEqual(['z', 'x', 'y'])
  await expect(page.locator('.gimbal-lock-warning')).toBeHidden()
})

test('dragging the aircraft turns it and the angles follow; the lock demonstration runs', async ({
  page,
}) => {
  await openScene(page, 'gimbal?angles=10,45,90&order=xyz&kind=fixed')
  const box = (await page.locator('.gimbal-view').boundingBox())!
  const before = await inspect<GimbalSnapshot>(page)
  await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2)
  await page.mouse.down()
  await page.mouse.move(box.x + box.width / 2 + 60, box.y + box.height / 2 + 20, { steps: 5 })
  await page.mouse.up()
  const after = await inspect<GimbalSnapshot>(page)
  expect(sameOrientation(before.quaternion, after.quaternion)).toBeLessThan(0.999)
  expect(after.angles).not.toEqual(before.angles)
  expect(sameOrientation(after.quaternion, after.aircraftQuaternion)).toBeGreaterThan(1 - 1e-9)
  // Demonstration from the lock preset (its first phase, the middle angle going to the lock, is unit-tested):
  // the outer angles swing.
  await page.locator('.scene-title').click()
  await page.keyboard.press('3')
  await page.locator('.gimbal-demo').click()
  await expect.poll(async () => (await inspect<GimbalSnapshot>(page)).demo, { timeout: 8000 }).toBe('first')
  const demo = await inspect<GimbalSnapshot>(page)
  expect(demo.angles[1]).toBeCloseTo(90, 9)
  await expect(page.locator('.gimbal-lock-warning')).toBeVisible()
  await settle(page)
  await screenshot(page, 'gimbal-demo-en.png')
  await page.locator('.gimbal-demo').click()
  expect((await inspect<GimbalSnapshot>(page)).demo).toBeNull()
})

test('embedded in a small iframe-sized page, and after a lost context, it still draws; leaving frees the GPU memory', async ({
  page,
}) => {
  await page.setViewportSize({ width: 360, height: 300 })
  await openScene(page, 'gimbal?angles=30,90,60&order=xyz&kind=fixed', { embed: true })
  expect(await pixelSpread(page)).toBeGreaterThan(5)
  await screenshot(page, 'gimbal-embed.png')
  await page.setViewportSize({ width: 1280, height: 720 })
  expect(await page.evaluate(() => window.animationLab!.loseContext())).toBe(true)
  await contextLost(page)
  await page.evaluate(() => window.animationLab!.restoreContext())
  await page.waitForFunction(() => document.body.dataset.ready === 'true' && !!window.animationLab?.inspect())
  const snapshot = await inspect<GimbalSnapshot>(page)
  expect(snapshot.angles).toEqual([30, 90, 60])
  expect(await pixelSpread(page)).toBeGreaterThan(5)
  // Leave, come back, leave again: nothing of the scene stays on the GPU, and nothing grows. (One texture may
  // stay: the renderer's own lookup table for physically based materials, made once per context.)
  const leave = async (): Promise<{ geometries: number; textures: number }> => {
    await page.evaluate(() => (location.hash = '#/?lang=en'))
    await page.waitForFunction(() => document.body.dataset.scene === 'home')
    await settle(page)
    return page.evaluate(() => window.animationLab!.memory())
  }
  const first = await leave()
  await openScene(page, 'gimbal?angles=10,45,90&order=zxz&kind=euler')
  await settle(page)
  const second = await leave()
  expect(first.geometries).toBe(0)
  expect(first.textures).toBeLessThanOrEqual(1)
  expect(second).toEqual(first)
})

test.describe('on a touch screen', () => {
  test.use({ hasTouch: true, viewport: { width: 800, height: 700 } })

  test('a finger dragging the aircraft turns it', async ({ page }) => {
    await openScene(page, 'gimbal?angles=10,45,90&order=xyz&kind=fixed')
    const box = (await page.locator('.gimbal-view').boundingBox())!
    const x = box.x + box.width / 2
    const y = box.y + box.height / 2
    const cdp = await page.context().newCDPSession(page)
    await cdp.send('Input.dispatchTouchEvent', { type: 'touchStart', touchPoints: [{ x, y }] })
    for (let i = 1; i <= 5; i++) {
      await cdp.send('Input.dispatchTouchEvent', {
        type: 'touchMove',
        touchPoints: [{ x: x + 12 * i, y: y + 4 * i }],
      })
    }
    await cdp.send('Input.dispatchTouchEvent', { type: 'touchEnd', touchPoints: [] })
    const snapshot = await inspect<GimbalSnapshot>(page)
    expect(snapshot.angles).not.toEqual([10, 45, 90])
    const expected = new Quaternion().setFromEuler(new Euler(10 * DEG, 45 * DEG, 90 * DEG, 'ZYX'))
    expect(
      sameOrientation(snapshot.quaternion, [expected.w, expected.x, expected.y, expected.z]),
    ).toBeLessThan(0.999)
  })

  test('a finger on a ring orbits the camera; it does not turn an angle (the aircraft is the handle)', async ({
    page,
  }) => {
    await openScene(page, 'gimbal?angles=10,45,90&order=xyz&kind=fixed')
    const before = await inspect<GimbalSnapshot>(page)
    // A point on a ring's body over the aircraft's grab sphere (a mouse there turns the aircraft), off the aircraft.
    const [x, y] = before.probe.ring
    expect(x).toBeGreaterThan(0)
    const cdp = await page.context().newCDPSession(page)
    await cdp.send('Input.dispatchTouchEvent', { type: 'touchStart', touchPoints: [{ x, y }] })
    for (let i = 1; i <= 5; i++) {
      await cdp.send('Input.dispatchTouchEvent', {
        type: 'touchMove',
        touchPoints: [{ x: x - 12 * i, y: y + 4 * i }],
      })
    }
    await cdp.send('Input.dispatchTouchEvent', { type: 'touchEnd', touchPoints: [] })
    const after = await inspect<GimbalSnapshot>(page)
    expect(after.angles).toEqual([10, 45, 90])
    const moved = Math.hypot(...after.probe.camera.map((c, i) => c - before.probe.camera[i]))
    expect(moved).toBeGreaterThan(0.1)
  })
})

test('issue 14: the banner says "Odległość od blokady: 0,0°"', async ({ page }) => {
  await openScene(page, 'gimbal?angles=30,90,60', { lang: 'pl' })
  await expect(page.locator('.gimbal-lock-banner')).toHaveText('Odległość od blokady: 0,0°')
})

test('issue 14: a digit typed into a field is the field’s only; Enter gives the keys back, so "3" then picks preset 3', async ({
  page,
}) => {
  await openScene(page, 'gimbal', { lang: 'pl' })
  const field = page.locator('.gimbal-angle input[type=text]').first()
  await field.click()
  await field.fill('')
  await page.keyboard.type('30')
  expect((await inspect<GimbalSnapshot>(page)).angles).toEqual([10, 45, 90]) // no preset, no commit yet
  await page.keyboard.press('Enter')
  expect((await inspect<GimbalSnapshot>(page)).angles).toEqual([30, 45, 90])
  await page.keyboard.press('3') // the lock preset (30; 90; 60), not "303" in the field
  await expect(field).not.toHaveValue(/303/)
  expect((await inspect<GimbalSnapshot>(page)).angles).toEqual([30, 90, 60])
  await expect(field).toHaveValue('30')
  // Typing again: the digits go to the field, and no preset fires.
  await field.click()
  await field.fill('')
  await page.keyboard.type('25')
  await expect(field).toHaveValue('25')
  expect((await inspect<GimbalSnapshot>(page)).angles).toEqual([30, 90, 60])
})

test('issue 14: in an iframe, a press on the aircraft or a ring, then space or arrows, never scroll the host page', async ({
  page,
  baseURL,
}) => {
  await page.route('**/host-page.html', (route) =>
    route.fulfill({
      contentType: 'text/html',
      body: `<!doctype html><meta charset="utf-8"><body><div style="height:300px">host</div><iframe id="lab" src="${baseURL}?lang=pl#/gimbal" width="800" height="500"></iframe><div style="height:3000px">more</div></body>`,
    }),
  )
  await page.goto('host-page.html')
  const lab = page.frameLocator('#lab')
  await lab.locator('body[data-ready=true]').waitFor({ state: 'attached' })
  const inner = page.frames().find((f) => f !== page.mainFrame())!
  const iframeBox = (await page.locator('#lab').boundingBox())!
  const viewBox = (await lab.locator('.view').first().boundingBox())!
  const probe = (
    await inner.evaluate(
      () => (window.animationLab!.inspect() as { probe: { ring: [number, number] } }).probe,
    )
  ).ring
  const places: [string, number, number][] = [
    ['aircraft', viewBox.x + viewBox.width / 2, viewBox.y + viewBox.height / 2],
    ['ring', iframeBox.x + probe[0], iframeBox.y + probe[1]],
  ]
  for (const [what, x, y] of places) {
    for (const key of [' ', 'ArrowDown', 'ArrowRight', 'ArrowUp', 'ArrowLeft']) {
      await page.evaluate(() => window.scrollTo(0, 0))
      await page.mouse.click(x, y)
      await page.keyboard.press(key)
      // A key's scroll, if any, is applied before the next frames of the page and of the frame are drawn.
      await nextFrames(inner)
      await nextFrames(page)
      expect(await page.evaluate(() => window.scrollY), `${what}, ${JSON.stringify(key)}`).toBe(0)
      expect(await inner.evaluate(() => document.activeElement?.classList.contains('view'))).toBe(true)
      if (key === ' ') await page.keyboard.press(' ') // the demonstration started; stop it
    }
  }
})

test('issue 14: the slide’s two aircraft, the initial pose and (10; 45; 90), side by side on request', async ({
  page,
}) => {
  await openScene(page, 'gimbal', { lang: 'pl' })
  const toggle = page.getByRole('button', { name: 'Pokaż dwa samoloty ze slajdu' })
  await expect(page.locator('.gimbal-pair')).toBeHidden()
  await toggle.click()
  const views = page.locator('.gimbal-pair .gimbal-pair-view')
  await expect(views).toHaveCount(2)
  await expect(page.locator('.gimbal-pair')).toBeVisible()
  await expect(page.locator('.gimbal-pair')).toContainText('Położenie początkowe (0; 0; 0)°')
  await expect(page.locator('.gimbal-pair')).toContainText('Ustalone osie x-y-z: (10; 45; 90)°')
  const [left, right] = [(await views.nth(0).boundingBox())!, (await views.nth(1).boundingBox())!]
  expect(Math.abs(left.y - right.y)).toBeLessThan(2) // side by side
  expect(right.x).toBeGreaterThan(left.x + left.width - 1)
  await views.nth(1).scrollIntoViewIfNeeded()
  await settle(page)
  expect(await pixelSpread(page, '.gimbal-pair-view >> nth=0', { center: true })).toBeGreaterThan(5)
  expect(await pixelSpread(page, '.gimbal-pair-view >> nth=1', { center: true })).toBeGreaterThan(5)
  await page.locator('.gimbal-pair').screenshot({ path: 'screenshots/gimbal-slide-pair-pl.png' })
  expect((await inspect<{ slidePair: boolean }>(page)).slidePair).toBe(true)
  await page.getByRole('button', { name: 'Ukryj samoloty ze slajdu' }).click()
  await expect(page.locator('.gimbal-pair')).toBeHidden()
  await page.locator('.scene-title').click()
  await page.keyboard.press('p')
  await expect(page.locator('.gimbal-pair')).toBeVisible()
})
