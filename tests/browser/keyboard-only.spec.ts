/**
 * Every scene's main task with the keyboard alone (issue 24, WCAG 2.1.1): Tab reaches the first 3D view (it shows a
 * focus ring), the camera orbits, zooms and comes back with keys, and the scene's own task is done by keys, each step
 * waiting for the state it should reach. No mouse anywhere in this file.
 */
import type { Page } from '@playwright/test'
import { expect, inspect, openScene, test } from './fixtures'
import { SCENE_IDS } from './scene-ids'
import { DEG, angles, quat } from '../../src/math'
import type { Order } from '../../src/math/types'

/** Tab until the first view of the frame has the focus; at most `limit` presses (no keyboard trap before it). */
async function tabToView(page: Page, limit = 80): Promise<number> {
  for (let presses = 1; presses <= limit; presses++) {
    await page.keyboard.press('Tab')
    const onView = await page.evaluate(
      () => document.activeElement === document.querySelector('.frame-views .view'),
    )
    if (onView) return presses
  }
  throw new Error(`Tab did not reach the first view in ${limit} presses`)
}

const camera = async (page: Page): Promise<number[]> =>
  ((await page.evaluate(() => window.animationLab?.cameras())) as number[][])[0]

type State = Record<string, unknown>
const state = async (page: Page): Promise<State> => (await inspect<{ state: State }>(page)).state

/** The scene's main task, keys only. */
const TASKS: Record<string, { route?: string; run(page: Page): Promise<void> }> = {
  gimbal: {
    // Reach gimbal lock: choose β (↓) and turn it from 45° to 90° (Shift + → is 10°, → is 1°).
    async run(page) {
      await page.keyboard.press('ArrowDown')
      for (let i = 0; i < 4; i++) await page.keyboard.press('Shift+ArrowRight')
      for (let i = 0; i < 5; i++) await page.keyboard.press('ArrowRight')
      await expect.poll(async () => (await state(page)).angles).toEqual([10, 90, 90])
      await expect(page.locator('.frame-views .view').first()).toHaveAccessibleDescription(/Gimbal lock/)
    },
  },
  euler: {
    // Build the rotation step by step: back to the start (r), then → three times, each step reached in turn.
    async run(page) {
      await page.keyboard.press('r')
      await expect.poll(async () => (await state(page)).step).toBe(0)
      for (const step of [1, 2, 3]) {
        await page.keyboard.press('ArrowRight')
        await expect.poll(async () => (await state(page)).step).toBe(step)
      }
      await expect(page.locator('.frame-views .view').first()).toHaveAccessibleDescription(
        /3 turns of 3 done/,
      )
    },
  },
  scale: {
    // Go far out (→ to 10 000 km), then turn on the remedy (o).
    async run(page) {
      await page.keyboard.press('ArrowRight')
      await expect.poll(async () => (await state(page)).distance).toBe(1e7)
      await page.keyboard.press('o')
      await expect.poll(async () => (await state(page)).localOrigin).toBe(true)
      await expect(page.locator('.frame-views .view').first()).toHaveAccessibleDescription(/Remedy on/)
    },
  },
  moon: {
    // Step the simulation frame by frame.
    async run(page) {
      for (const frame of [1, 2, 3]) {
        await page.keyboard.press('ArrowRight')
        await expect.poll(async () => (await state(page)).frame).toBe(frame)
      }
      await expect(page.locator('.frame-views .view').first()).toHaveAccessibleDescription(/frame 3/)
    },
  },
  orthonormalization: {
    // Repair the matrix: back to M (three ←), then the recipe's three steps (→).
    async run(page) {
      for (const step of [2, 1, 0]) {
        await page.keyboard.press('ArrowLeft')
        await expect.poll(async () => (await state(page)).step).toBe(step)
      }
      for (const step of [1, 2, 3]) {
        await page.keyboard.press('ArrowRight')
        await expect.poll(async () => (await state(page)).step).toBe(step)
      }
      await expect(page.locator('.frame-views .view').first()).toHaveAccessibleDescription(
        /after step 3 of 3/,
      )
    },
  },
  'axis-angle': {
    // Scrub k with the arrows.
    async run(page) {
      const k0 = (await state(page)).k as number
      await page.keyboard.press('ArrowRight')
      await expect.poll(async () => (await state(page)).k).toBeGreaterThan(k0)
      await page.keyboard.press('ArrowLeft')
      await page.keyboard.press('ArrowLeft')
      await expect.poll(async () => (await state(page)).k).toBeLessThan(k0)
    },
  },
  interpolation: {
    // Scrub t: to the start (Home), forward (→), to the end (End).
    async run(page) {
      await page.keyboard.press('Home')
      await expect.poll(async () => (await state(page)).t).toBe(0)
      await page.keyboard.press('ArrowRight')
      await expect.poll(async () => (await state(page)).t).toBeGreaterThan(0)
      await page.keyboard.press('End')
      await expect.poll(async () => (await state(page)).t).toBe(1)
      await expect(page.locator('.frame-views .view').first()).toHaveAccessibleDescription(/t = 1;/)
    },
  },
  quaternions: {
    route: 'quaternions?part=rotation',
    // Turn the angle θ with the arrows (the axis knob's keyboard path).
    async run(page) {
      const theta = (await state(page)).thetaDegrees as number
      await page.keyboard.press('ArrowRight')
      await expect.poll(async () => (await state(page)).thetaDegrees).toBeGreaterThan(theta)
    },
  },
}

for (const id of SCENE_IDS) {
  test(`#/${id}: Tab reaches the view, the camera and the scene's main task by keys alone`, async ({
    page,
  }) => {
    const task = TASKS[id]
    expect(task, `a keyboard task for #/${id}`).toBeDefined()
    await openScene(page, task.route ?? id)
    await page.evaluate(() => (document.activeElement as HTMLElement | null)?.blur())
    const presses = await tabToView(page)
    expect(presses).toBeGreaterThan(0)
    const view = page.locator('.frame-views .view').first()
    await expect(view).toBeFocused()
    // The ring is drawn (3 px) while the view has the keyboard focus.
    expect(await view.evaluate((element) => getComputedStyle(element).outlineWidth)).toBe('3px')

    // A scene that moves its camera by itself (the scale scene's drift) is paused first, with space.
    if ((await inspect<{ state: State }>(page)).state.drift === true) {
      await page.keyboard.press(' ')
      await expect.poll(async () => (await state(page)).drift).toBe(false)
    }
    // The camera: Shift + → orbits in every scene but the gimbal's (whose arrows turn the aircraft); + zooms; Home
    // (or 0 where the scene takes Home) puts it back.
    const start = await camera(page)
    if (id !== 'gimbal') {
      await page.keyboard.press('Shift+ArrowRight')
      await expect.poll(() => camera(page)).not.toEqual(start)
    }
    await page.keyboard.press('+')
    await expect.poll(async () => Math.hypot(...(await camera(page)))).toBeLessThan(Math.hypot(...start))
    await page.keyboard.press('0')
    // Home puts the camera back through OrbitControls' update: the offset to the target goes to spherical
    // coordinates and back (sqrt, atan2, acos, sin, cos, three products, the target added), each within an ulp of
    // the distance r, about 8 ulps in all; twice that is the bound: 16·2⁻⁵²·r a component (at the scale scene's
    // r ≈ 10⁶, 3.6e-9; a test at 9 decimals there asked for 8.6 ulps and failed once in many runs).
    const homeBound = 16 * Number.EPSILON * Math.hypot(...start)
    await expect
      .poll(async () => Math.max(...(await camera(page)).map((v, i) => Math.abs(v - start[i]))))
      .toBeLessThanOrEqual(homeBound)

    await task.run(page)
    // The focus is still where the person left it: no key moved it away or trapped it.
    await expect(view).toBeFocused()
    await page.keyboard.press('Tab')
    await expect(view).not.toBeFocused()
    // The help lists the camera's keys, and Esc closes it.
    await page.keyboard.press('?')
    const help = page.getByRole('dialog')
    await expect(help.locator('.camera-keys dt')).toHaveText(['← → ↑ ↓', '+ −', 'Home / 0'])
    await page.keyboard.press('Escape')
    await expect(help).toHaveCount(0)
  })
}

test('#/interpolation: with a keyframe chosen for dragging, the arrows on the focused view turn it by 5°', async ({
  page,
}) => {
  await openScene(page, 'interpolation')
  // The panel's choice of what a drag turns, by keyboard: its select.
  await page.getByLabel('Dragging in a view turns').selectOption('from')
  const view = page.locator('.frame-views .view').first()
  await view.focus()
  const before = await state(page)
  await page.keyboard.press('ArrowRight')
  await expect.poll(async () => (await state(page)).fromDegrees).not.toEqual(before.fromDegrees)
  const after = await state(page)
  // The key was the keyframe's: t did not step, the end keyframe stayed.
  expect(after.t).toBe(before.t)
  expect(after.toDegrees).toEqual(before.toDegrees)
  // One press turns the start keyframe by 5°. The angles are read back rounded to 0.1°: each of the three is off
  // by at most 0.05°, and the three rotations' errors add at most 0.15° to the angle between the orientations.
  const order = after.order as Order
  const turned =
    quat.angleBetween(
      angles.toQuat(
        (before.fromDegrees as number[]).map((a) => a * DEG),
        order,
        'fixed',
      ),
      angles.toQuat(
        (after.fromDegrees as number[]).map((a) => a * DEG),
        order,
        'fixed',
      ),
    ) / DEG
  expect(Math.abs(turned - 5)).toBeLessThanOrEqual(0.15)
  await expect(view).toBeFocused()
  // The help lists the keyframe's keys.
  await page.keyboard.press('?')
  await expect(page.getByRole('dialog')).toContainText('turn the keyframe chosen for dragging')
})

test('#/quaternions: the axis knob has a keyboard handle over it; its arrows turn v̂ by 5° a press', async ({
  page,
}) => {
  await openScene(page, 'quaternions?part=rotation')
  const handle = page.getByRole('button', { name: /Axis knob v̂/ })
  await handle.focus()
  await expect(handle).toBeFocused()
  // The handle sits over the knob (its centre within 2 px of the knob's on screen).
  const knob = (await inspect<{ knob: { x: number; y: number } }>(page)).knob
  const box = (await handle.boundingBox())!
  expect(Math.abs(box.x + box.width / 2 - knob.x)).toBeLessThanOrEqual(2)
  expect(Math.abs(box.y + box.height / 2 - knob.y)).toBeLessThanOrEqual(2)
  const before = await state(page)
  await page.keyboard.press('ArrowRight')
  await expect.poll(async () => (await state(page)).axis).not.toEqual(before.axis)
  const after = await state(page)
  // The key was the knob's: θ did not step.
  expect(after.thetaDegrees).toBe(before.thetaDegrees)
  // One press turns the axis by 5° about the screen's vertical (the camera's up, through the centre). The axis then
  // moves by 2·asin(sin 2.5° · sin φ), φ its angle to that vertical. The camera looks at the origin with z up
  // (the view's stage), so its up is (r × f) with f = −position/|position| and r = f × z. Float64 rounding in the
  // turn and in asin/acos is a few ulps with condition ≈ 1/sin 5° ≈ 11 near 5°: 1e-9° is far above it.
  const position = ((await page.evaluate(() => window.animationLab?.cameras())) as number[][])[0]
  const cross = (u: number[], v: number[]): number[] => [
    u[1] * v[2] - u[2] * v[1],
    u[2] * v[0] - u[0] * v[2],
    u[0] * v[1] - u[1] * v[0],
  ]
  const unit = (v: number[]): number[] => v.map((x) => x / Math.hypot(...v))
  const forward = unit(position.map((x) => -x))
  const up = unit(cross(unit(cross(forward, [0, 0, 1])), forward))
  const [a, b] = [unit(before.axis as number[]), unit(after.axis as number[])]
  const turned = Math.acos(Math.min(1, a[0] * b[0] + a[1] * b[1] + a[2] * b[2])) / DEG
  const expected = (2 * Math.asin(Math.sin(2.5 * DEG) * Math.hypot(...cross(a, up)))) / DEG
  expect(Math.abs(turned - expected)).toBeLessThanOrEqual(1e-9)
  await expect(handle).toBeFocused()
})
