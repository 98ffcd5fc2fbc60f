/**
 * #/quaternions in the browser: the slide's products in the DOM, hostile input in every field, the rotation
 * readouts and the 3D view, dragging the axis, keys, the URL, embed mode, disposal and a lost context.
 */
import type { Page } from '@playwright/test'
import AxeBuilder from '@axe-core/playwright'
import {
  test,
  expect,
  openScene,
  inspect,
  pixelSpread,
  settle,
  contextLost,
  screenshot,
  nextFrames,
} from './fixtures'

interface Snapshot {
  state: Record<string, unknown> & { axis: number[]; thetaDegrees: number; qa: number[]; qb: number[] }
  products: { ab: number[]; ba: number[] }
  rotation: { rotated: number[]; rotatedInverse: number[]; q: number[] }
  composition: { inOneGo: number[]; otherOrder: number[] }
  errors: Record<string, string>
  knob: { x: number; y: number }
  dragging: boolean
}

const close = (actual: number[], expected: number[], tol = 1e-9): void => {
  expect(actual.length).toBe(expected.length)
  actual.forEach((v, i) =>
    expect(Math.abs(v - expected[i]), `[${i}] ${actual} vs ${expected}`).toBeLessThan(tol),
  )
}

test('the slide’s example: both products exactly, worked step by step, in both languages', async ({
  page,
}) => {
  await openScene(page, 'quaternions', { lang: 'en' })
  await expect(page.locator('[data-product="ab"]')).toHaveText('[−41, −4, 9, −20]')
  await expect(page.locator('[data-product="ba"]')).toHaveText('[−41, −8, 17, −12]')
  await expect(page.locator('.quat-hamilton').first()).toHaveText('= −41 − 4i + 9j − 20k')
  // The steps and the matrix form are typeset (KaTeX), not left as raw TeX.
  await expect(page.locator('.quat-steps .katex')).toHaveCount(2)
  await expect(page.locator('.quat-matrix-form .katex')).toHaveCount(2)
  await expect(page.locator('.quat-commutator')).toContainText('[0, 4, −8, −8]')
  await expect(page.locator('[data-op="inverseA"] .quat-op-value')).toHaveText(
    '[2, 2, −3, 4] / 33 = [0.0606, 0.0606, −0.0909, 0.1212]',
  )
  const snapshot = await inspect<Snapshot>(page)
  expect(snapshot.products).toEqual({ ab: [-41, -4, 9, -20], ba: [-41, -8, 17, -12] })

  await openScene(page, 'quaternions', { lang: 'pl' })
  await expect(page.locator('[data-product="ab"]')).toHaveText('[−41; −4; 9; −20]')
  await expect(page.locator('[data-product="ba"]')).toHaveText('[−41; −8; 17; −12]')
  await expect(page.locator('.quat-lab')).toContainText('Mnożenie kwaternionów nie jest przemienne')
  await expect(page.locator('.note')).toContainText('Uwaga:')
})

test('typing quaternions: text and components stay in step; the i, j, k table explains and loads', async ({
  page,
}) => {
  await openScene(page, 'quaternions', { lang: 'en' })
  const qa = page.locator('[data-field="qa"] input')
  await qa.fill('[0, i]')
  await qa.press('Enter')
  await expect(page.locator('[data-field="qa.x"] input')).toHaveValue('1')
  const qbY = page.locator('[data-field="qb.y"] input')
  await page.locator('[data-field="qb"] input').fill('j')
  await page.locator('[data-field="qb"] input').press('Enter')
  await expect(qbY).toHaveValue('1')
  await expect(page.locator('[data-product="ab"]')).toHaveText('[0, 0, 0, 1]') // ij = k
  await expect(page.locator('[data-product="ba"]')).toHaveText('[0, 0, 0, −1]') // ji = −k
  // A component field: s of qb = 2.5 (decimal point in English)
  await page.locator('[data-field="qb.s"] input').fill('2.5')
  await page.locator('[data-field="qb.s"] input').press('Enter')
  await expect(page.locator('[data-field="qb"] input')).toHaveValue('2.5 + j')

  await page.locator('[data-cell="kj"]').click()
  await expect(page.locator('.quat-explanation')).toHaveText(/kj = −i, but jk = i/)
  await page.getByRole('button', { name: /Into the calculator/ }).click()
  await expect(page.locator('[data-product="ab"]')).toHaveText('[0, −1, 0, 0]')
  expect((await inspect<Snapshot>(page)).state.qa).toEqual([0, 0, 0, 1])
})

/** Strings that no field accepts (each has a letter that is not i, j, k, e, or a symbol no number has). */
function hostileStrings(): string[] {
  const fixed = [
    '',
    '   ',
    'NaN',
    '-NaN',
    'Infinity',
    '-Infinity',
    '+Infinity',
    '∞',
    '1e400',
    '-1e400',
    '1e400i',
    '9'.repeat(400),
    'x'.repeat(10_000),
    '<img src=x onerror=alert(1)>',
    '<script>alert("NaN")</script>',
    '<b>1</b>',
    '"><svg onload=alert(1)>',
    '0 + 0i + 0j + 0k',
    '[0, 0, 0, 0]',
    '[0; 0; 0; 0]',
    'undefined',
    'null',
    'true',
    '0x1F',
    '1_000',
    '١٢',
    '\u0000',
    '\u202e1',
    'i + i',
    '2 3i',
    '--',
    '1e',
    '.',
    '−',
    '1,2,3',
    '[[1]]',
    'Number.MAX_VALUE',
    '${1}',
    '1/0',
    '0/0',
    'sqrt(2)',
    '½',
    '1 000',
  ]
  // Seeded pseudo-random junk, so a failure can be reproduced.
  let seed = 12345
  const random = (): number => (seed = (seed * 1103515245 + 12345) % 2 ** 31) / 2 ** 31
  const alphabet = 'abcdfghlmnopqrstuvwxyzABCDF<>&"\'/\\=%$#@!?~`^|{}0123456789 .,;+-−ijke[]()*·'
  const poison = 'abcdfgh<>&%$#@!?'
  const junk: string[] = []
  for (let n = 0; n < 20; n++) {
    let text = poison[Math.floor(random() * poison.length)]
    const length = Math.floor(random() * 30)
    for (let i = 0; i < length; i++) text += alphabet[Math.floor(random() * alphabet.length)]
    const at = Math.floor(random() * text.length)
    junk.push(text.slice(at) + text.slice(0, at))
  }
  return [...fixed, ...junk]
}

/** Types every string into the field (fill + change, in the page), checking after each that nothing changed. */
async function fuzzField(page: Page, field: string, strings: string[]): Promise<{ failures: string[] }> {
  return page.evaluate(
    ({ field, strings }) => {
      const hook = window.animationLab!
      const input = document.querySelector<HTMLInputElement>(`[data-field="${field}"] input`)!
      const error = document.querySelector<HTMLElement>(`[data-field="${field}"] .field-error`)!
      const before = JSON.stringify((hook.inspect() as { state: unknown }).state)
      const shownBefore = document.querySelector('.quat-lab')!.textContent
      const failures: string[] = []
      for (const text of strings) {
        input.value = text
        input.dispatchEvent(new Event('change', { bubbles: true }))
        const after = JSON.stringify((hook.inspect() as { state: unknown }).state)
        const label = JSON.stringify(text.slice(0, 30))
        if (after !== before) failures.push(`${field} ${label}: state changed`)
        if (!error.textContent) failures.push(`${field} ${label}: no message`)
        if (/NaN|undefined|Infinity/.test(document.body.textContent ?? ''))
          failures.push(`${field} ${label}: NaN on screen`)
        // (KaTeX draws its own <svg> brackets and the toolbar its own svg.icon; anything else would have
        // come from the typed text.)
        const injected = [
          ...document.querySelectorAll(
            '.quat-lab img, .quat-lab script, .quat-lab svg:not(.icon), .quat-lab b',
          ),
        ]
        if (injected.some((node) => !node.closest('.katex, svg.icon')))
          failures.push(`${field} ${label}: HTML injected`)
      }
      // The last good results stay on screen: apart from the messages, the scene shows what it showed.
      document.querySelectorAll<HTMLElement>('.quat-lab .field-error').forEach((e) => (e.textContent = ''))
      if (document.querySelector('.quat-lab')!.textContent !== shownBefore)
        failures.push(`${field}: the results changed`)
      return { failures }
    },
    { field, strings },
  )
}

test('hostile input in every field: a message beside the field, the state and the results unchanged', async ({
  page,
}) => {
  const strings = hostileStrings()
  expect(strings.length).toBeGreaterThan(50)
  let tried = 0
  for (const [part, fields] of [
    ['algebra', ['qa', 'qb', 'qa.s', 'qb.z', 'lambda']],
    ['rotation', ['axis.x', 'theta', 'point.y', 'axis2.z', 'theta2']],
  ] as const) {
    await openScene(page, `quaternions?part=${part}`, { lang: part === 'algebra' ? 'pl' : 'en' })
    for (const field of fields) {
      const { failures } = await fuzzField(page, field, strings)
      expect(failures).toEqual([])
      tried += strings.length
    }
    expect(await page.locator('body').innerText()).not.toMatch(/NaN/)
  }
  expect(tried).toBeGreaterThan(500)
})

test('clear messages: the zero quaternion, the zero axis, a decimal-comma hint', async ({ page }) => {
  await openScene(page, 'quaternions', { lang: 'en' })
  const qa = page.locator('[data-field="qa"]')
  await qa.locator('input').fill('0 + 0i + 0j + 0k')
  await qa.locator('input').press('Enter')
  await expect(qa.locator('.field-error')).toHaveText(/zero quaternion .* has no inverse/)
  await expect(page.locator('[data-product="ab"]')).toHaveText('[−41, −4, 9, −20]')
  await qa.locator('input').fill('2 - 2i + 3j - 4k')
  await qa.locator('input').press('Enter')
  await expect(qa.locator('.field-error')).toBeEmpty()

  await openScene(page, 'quaternions', { lang: 'pl' })
  await qa.locator('input').fill('2,5, 1')
  await qa.locator('input').press('Enter')
  await expect(qa.locator('.field-error')).toContainText('średnikami')
  await qa.locator('input').fill('[2,5; −2; 3; −4]')
  await qa.locator('input').press('Enter')
  expect((await inspect<Snapshot>(page)).state.qa).toEqual([2.5, -2, 3, -4])

  await openScene(page, 'quaternions?part=rotation&axis=0,0,1', { lang: 'en' })
  const z = page.locator('[data-field="axis.z"]')
  await z.locator('input').fill('0')
  await z.locator('input').press('Enter')
  await expect(z.locator('.field-error')).toHaveText(/zero vector/)
  expect((await inspect<Snapshot>(page)).state.axis).toEqual([0, 0, 1])
})

test('rotation: q p q⁻¹ and q⁻¹ p q in the readouts and in 3D; dragging the knob turns the axis', async ({
  page,
}) => {
  await openScene(page, 'quaternions?part=rotation', { lang: 'en' })
  await expect(page.locator('.quat-panel')).toContainText('[0.5, 0.5, 0.5, 0.5]')
  await expect(page.locator('.quat-readout.rotated .quat-readout-value')).toHaveText('[0, 0, 1, 0]')
  await expect(page.locator('.quat-readout.inverse .quat-readout-value')).toHaveText('[0, 0, 0, 1]')
  expect(await pixelSpread(page, '.quat-view')).toBeGreaterThan(5)
  await screenshot(page, 'quaternions-rotation-en.png')
  const axe = await new AxeBuilder({ page }).include('.quat-lab').analyze()
  const serious = axe.violations
    .filter((v) => v.impact === 'serious' || v.impact === 'critical')
    .map((v) => `${v.id}: ${v.nodes.map((n) => n.target.join(' ')).join(', ')}`)
  expect(serious).toEqual([])

  // Dragging the background turns the camera, not the axis.
  const box = (await page.locator('.quat-view').boundingBox())!
  await page.mouse.move(box.x + 30, box.y + box.height - 30)
  await page.mouse.down()
  await page.mouse.move(box.x + 80, box.y + box.height - 40, { steps: 4 })
  await page.mouse.up()
  const unchanged = await inspect<Snapshot>(page)
  close(
    unchanged.state.axis,
    [1, 1, 1].map((c) => c / Math.sqrt(3)),
  )

  await settle(page)
  const { knob } = await inspect<Snapshot>(page)
  await page.mouse.move(knob.x, knob.y)
  await page.mouse.down()
  await page.mouse.move(knob.x - 60, knob.y + 40, { steps: 6 })
  await page.mouse.up()
  const moved = await inspect<Snapshot>(page)
  expect(Math.hypot(...moved.state.axis.map((c, i) => c - unchanged.state.axis[i]))).toBeGreaterThan(0.1)
  expect(Math.hypot(...moved.state.axis)).toBeCloseTo(1, 12)
  // The readouts follow: q p q⁻¹ keeps the length of p and is p turned by θ about the new axis.
  expect(Math.hypot(...moved.rotation.rotated)).toBeCloseTo(1, 12)
  expect(page.url()).toContain('axis=')
})

test('presets and keys: 90° about z, the arrow keys, composition in both orders, θ = 360°', async ({
  page,
}) => {
  await openScene(page, 'quaternions', { lang: 'en' })
  await page.locator('body').press('4') // 90° about z, p = (1, 0, 0.5)
  let s = await inspect<Snapshot>(page)
  expect(s.state.part).toBe('rotation')
  close(s.rotation.rotated, [0, 1, 0.5])
  await page.locator('body').press('ArrowRight')
  s = await inspect<Snapshot>(page)
  expect(s.state.thetaDegrees).toBe(95)
  await expect(page.locator('[data-field="theta"] input[type=text]')).toHaveValue('95')

  // 90° about x takes (x, y, z) to (x, −z, y); 90° about y takes it to (z, y, −x). p = (0, 0.6, 0.8):
  await page.locator('body').press('6')
  s = await inspect<Snapshot>(page)
  close(s.composition.inOneGo, [0.6, -0.8, 0]) // x first: (0, −0.8, 0.6), then y
  close(s.composition.otherOrder, [0.8, 0, 0.6]) // y first: (0.8, 0.6, 0), then x
  await expect(page.locator('.quat-readout.composed .quat-readout-value')).toHaveText('(0.6, −0.8, 0)')
  await expect(page.locator('.quat-readout.other-order .quat-readout-value')).toHaveText('(0.8, 0, 0.6)')
  await expect(page.locator('.quat-order')).toContainText('The order matters')
  await expect(page.locator('.quat-cost')).toContainText('16')
  await expect(page.locator('.quat-cost')).toContainText('27')

  await page.locator('body').press('7') // θ = 360°: q = −1, the same rotation as 1
  await expect(page.locator('.quat-panel .quat-readout.big').first()).toContainText('[−1, 0, 0, 0]')
  await expect(page.locator('.quat-readout.rotated .quat-readout-value')).toHaveText('[0, 1, 0, 0]')

  // Space turns θ on its own; space again stops, and the URL then holds the angle reached.
  await page.locator('body').press(' ')
  await page.waitForFunction(() => {
    const s = window.animationLab!.inspect() as { state: { thetaDegrees: number } }
    return s.state.thetaDegrees > 1 && s.state.thetaDegrees < 300
  })
  await page.locator('body').press(' ')
  const stopped = (await inspect<Snapshot>(page)).state.thetaDegrees
  // Playing, θ moves at every frame: ten frames later it has not.
  await nextFrames(page, 10)
  expect((await inspect<Snapshot>(page)).state.thetaDegrees).toBe(stopped)
  expect(decodeURIComponent(page.url())).toContain(`thetaDeg=${stopped}`)

  await page.locator('body').press('a')
  expect((await inspect<Snapshot>(page)).state.part).toBe('algebra')
})

test('the URL keeps the state; a broken URL gives a notice and the defaults', async ({ page }) => {
  await openScene(page, 'quaternions?qa=1,2,3,4&qb=0,0,1,0&thetaDeg=45&p=0,1,0&part=rotation', { lang: 'en' })
  const s = await inspect<Snapshot>(page)
  expect(s.state.qa).toEqual([1, 2, 3, 4])
  expect(s.state.thetaDegrees).toBe(45)
  await page.reload()
  await page.waitForFunction(() => document.body.dataset.ready === 'true')
  expect((await inspect<Snapshot>(page)).state.qa).toEqual([1, 2, 3, 4])

  await openScene(page, 'quaternions?qa=0,0,0,0&axis=NaN,1,2&thetaDeg=1e400&part=<b>x</b>', { lang: 'en' })
  await expect(page.locator('.notice')).toContainText('qa')
  const d = await inspect<Snapshot>(page)
  expect(d.state.qa).toEqual([2, -2, 3, -4])
  expect(d.state.thetaDegrees).toBe(120)
  expect(await page.locator('body').innerText()).not.toMatch(/NaN/)
})

test('embedded at 360×300, then left and re-mounted after a lost context: nothing leaks, nothing blank', async ({
  page,
}) => {
  await page.setViewportSize({ width: 360, height: 300 })
  await openScene(page, 'quaternions?part=rotation', { lang: 'pl', embed: true })
  expect(await pixelSpread(page, '.quat-view')).toBeGreaterThan(5)
  const overflow = await page.evaluate(() => document.documentElement.scrollWidth - window.innerWidth)
  expect(overflow).toBeLessThanOrEqual(0)
  await screenshot(page, 'quaternions-embed-pl.png')
  await page.locator('body').press('a')
  await expect(page.locator('[data-product="ab"]')).toHaveText('[−41; −4; 9; −20]')
  expect(
    await page.evaluate(() => document.documentElement.scrollWidth - window.innerWidth),
  ).toBeLessThanOrEqual(0)
  await page.setViewportSize({ width: 1280, height: 720 })

  await page.goto('./#/?lang=en')
  await page.waitForFunction(() => document.body.dataset.scene === 'home')
  const baseline = await page.evaluate(() => window.animationLab!.memory())
  await openScene(page, 'quaternions?part=rotation', { lang: 'en' })
  await settle(page)
  await page.evaluate(() => window.animationLab!.loseContext())
  await contextLost(page)
  await page.evaluate(() => window.animationLab!.restoreContext())
  await page.waitForFunction(
    () => document.body.dataset.ready === 'true' && !!document.querySelector('.quat-view'),
  )
  expect(await pixelSpread(page, '.quat-view')).toBeGreaterThan(5)
  await page.goto('./#/?lang=en')
  await page.waitForFunction(() => document.body.dataset.scene === 'home')
  await settle(page)
  const after = await page.evaluate(() => window.animationLab!.memory())
  expect(after.geometries).toBe(baseline.geometries)
  expect(after.textures).toBe(baseline.textures)
})

test.describe('on a touch screen', () => {
  test.use({ hasTouch: true })

  test('a finger drags the axis knob', async ({ page }) => {
    await openScene(page, 'quaternions?part=rotation', { lang: 'en' })
    await settle(page)
    const before = await inspect<Snapshot>(page)
    const client = await page.context().newCDPSession(page)
    const touch = (type: 'touchStart' | 'touchMove' | 'touchEnd', x: number, y: number) =>
      client.send('Input.dispatchTouchEvent', { type, touchPoints: type === 'touchEnd' ? [] : [{ x, y }] })
    const { x, y } = before.knob
    await touch('touchStart', x, y)
    for (let i = 1; i <= 5; i++) await touch('touchMove', x + 12 * i, y + 8 * i)
    await touch('touchEnd', x + 60, y + 40)
    const after = await inspect<Snapshot>(page)
    expect(Math.hypot(...after.state.axis.map((c, i) => c - before.state.axis[i]))).toBeGreaterThan(0.1)
    expect(Math.hypot(...after.state.axis)).toBeCloseTo(1, 12)
    expect(after.dragging).toBe(false)
  })
})

test('issue 14, in Polish: the definition, the properties checked with both sides, the 4×4 form of q p q⁻¹', async ({
  page,
}) => {
  await openScene(page, 'quaternions', { lang: 'pl' })
  await expect(page.locator('.quat-definition')).toContainText('q = s + ia + jb + kc')
  await expect(page.locator('.quat-definition')).toContainText('ℍ')
  await expect(page.locator('.quat-definition-formula .katex')).toBeVisible()
  const row = (id: string) => page.locator(`[data-property="${id}"]`)
  await expect(row('conjugateA').locator('.quat-property-sides')).toHaveText(
    '[33; 0; 0; 0] = [33; 0; 0; 0] = 33',
  )
  await expect(row('conjugateProduct').locator('.quat-property-sides')).toHaveText(
    '[−41; 4; −9; 20] = [−41; 4; −9; 20]',
  )
  await expect(row('normProduct').locator('.quat-property-sides')).toHaveText('2178 = 33 · 66 = 2178')
  for (const id of ['conjugateA', 'conjugateB', 'conjugateProduct', 'normProduct', 'inverseProduct'])
    await expect(row(id).locator('.quat-property-check')).toHaveText('✓ zachodzi')
  await expect(page.locator('[data-property] th .katex')).toHaveCount(5)
  // The product's TeX ends in [−41; −4i + 9j − 20k] (KaTeX's MathML annotation keeps the TeX).
  await expect(page.locator('.quat-steps annotation').first()).toContainText('[-41;\\ -4i + 9j - 20k]')
  // A new qa: the checks follow it.
  await page.locator('[data-field="qa"] input').fill('[1; 1; 1; 1]')
  await page.locator('[data-field="qa"] input').press('Enter')
  await expect(row('conjugateA').locator('.quat-property-sides')).toHaveText(
    '[4; 0; 0; 0] = [4; 0; 0; 0] = 4',
  )
  await expect(row('normProduct').locator('.quat-property-sides')).toHaveText('264 = 4 · 66 = 264')

  // The rotation part's matrix, symbolically and as the slide's 4×4 form with today's numbers.
  await expect(page.locator('.quat-matrix-symbolic .katex')).toBeVisible()
  await expect(page.locator('.quat-sandwich-matrix annotation')).toContainText('1 - 2(y^2 + z^2)')
  await expect(page.locator('.quat-sandwich-matrix annotation')).toContainText(
    '[0{,}5;\\ 0{,}5i + 0{,}5j + 0{,}5k]',
  )
  // 180° about x: cos 90° = 6·10⁻¹⁷ shows as 0.
  await openScene(page, 'quaternions?part=rotation&axis=1,0,0&thetaDeg=180&p=0.5,1,0', { lang: 'pl' })
  await expect(page.locator('.quat-sandwich-matrix annotation')).toContainText('[0;\\ i]')
  await expect(page.locator('.quat-sandwich-matrix annotation')).not.toContainText('10^{')
  await page.locator('.quat-rotation-matrix-note').scrollIntoViewIfNeeded()
  await screenshot(page, 'i14-quaternions-rotation-notes-pl.png', { fullPage: true })
  await openScene(page, 'quaternions', { lang: 'pl' })
  await page.locator('.quat-properties').scrollIntoViewIfNeeded()
  await screenshot(page, 'i14-quaternions-notes-pl.png', { fullPage: true })
})
