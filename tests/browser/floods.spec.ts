/**
 * Issue 28, floods and bad tour addresses: a course page that floods the host API, a window that floods
 * the presenter channel, and tour addresses out of range, malformed or too long.
 */
import type { Frame, Page } from '@playwright/test'
import { STEPS } from '../../src/tour/steps'
import * as axisAngle from '../../src/scenes/axis-angle/state'
import * as euler from '../../src/scenes/euler/state'
import * as gimbal from '../../src/scenes/gimbal/state'
import * as interpolation from '../../src/scenes/interpolation/state'
import * as moon from '../../src/scenes/moon/state'
import * as orthonormalization from '../../src/scenes/orthonormalization/state'
import * as quaternions from '../../src/scenes/quaternions/state'
import * as scale from '../../src/scenes/scale/state'
import { test, expect } from './fixtures'
import { useCoursePage } from './course-page'

/** The course page (./course-page.ts), which can also flood the frame. */
const course = useCoursePage({
  script: `
  /** Sends make(i) for i < count, perTick every 10 ms (perTick = 50: 5000 a second); resolves when all are sent. */
  window.flood = (kind, count, perTick) => new Promise((done) => {
    let i = 0
    const make = (i) => kind === 'set'
      ? { target: 'animation-lab', version: 1, type: 'set', state: { t: String((i + 1) / count) } }
      : kind === 'lang'
        ? { target: 'animation-lab', version: 1, type: 'lang', lang: i % 2 === 0 ? 'en' : 'pl' }
        : { target: 'animation-lab', version: 1, type: i % 2 === 0 ? 'play' : 'pause' }
    const timer = setInterval(() => {
      for (let k = 0; k < perTick && i < count; k++, i++) lab.contentWindow.postMessage(make(i), '*')
      if (i >= count) { clearInterval(timer); done() }
    }, 10)
  })`,
})
const received = course.received
const openHost = (page: Page, baseURL: string, route: string): Promise<Frame> =>
  course.open(page, baseURL, route)

/**
 * Starts recording the longest gap between ticks of a 16 ms timer in `frame`: the main thread's longest
 * task, which is what holds a frame back (requestAnimationFrame does not run in a cross-origin frame
 * nobody has interacted with). The returned function reads it, counting the time since the last tick
 * too, so a thread that stops counts.
 */
async function watchFrames(frame: Frame): Promise<() => Promise<number>> {
  await frame.evaluate(() => {
    const w = window as unknown as { frameWatch?: { maxGap: number; last: number; ticks: number } }
    const first = !w.frameWatch
    w.frameWatch = { maxGap: 0, last: performance.now(), ticks: 0 }
    if (!first) return
    setInterval(() => {
      const watch = w.frameWatch!
      const time = performance.now()
      watch.maxGap = Math.max(watch.maxGap, time - watch.last)
      watch.last = time
      watch.ticks++
    }, 16)
  })
  return async () => {
    const { gap, ticks } = await frame.evaluate(() => {
      const watch = (window as unknown as { frameWatch: { maxGap: number; last: number; ticks: number } })
        .frameWatch
      return { gap: Math.max(watch.maxGap, performance.now() - watch.last), ticks: watch.ticks }
    })
    expect(ticks, 'timer ticks while watched').toBeGreaterThan(2)
    return gap
  }
}

/** The longest frame gap a flood may add to the machine's own (issue 28). */
const MAX_FRAME_GAP_MS = 250

/** The longest frame gap in `frame` over `ms` of quiet: the machine's own, measured first. */
async function quietGap(frame: Frame, ms: number): Promise<number> {
  const read = await watchFrames(frame)
  await frame.evaluate((wait) => new Promise((done) => setTimeout(done, wait)), ms)
  return read()
}

test('5000 set messages a second: the scene ends on the last one, applies a few, and frames keep coming', async ({
  page,
  baseURL,
}) => {
  const frame = await openHost(page, baseURL!, 'interpolation?t=0&embed=1&lang=en')
  const quiet = await quietGap(frame, 1000)
  const maxGap = await watchFrames(frame)
  const before = (await received(page)).length
  const started = Date.now()
  await page.evaluate(() =>
    (window as unknown as { flood: (...a: unknown[]) => Promise<void> }).flood('set', 5000, 50),
  )
  const sentIn = Date.now() - started
  await expect
    .poll(
      async () =>
        ((await frame.evaluate(() => window.animationLab?.inspect())) as { state: { t: number } }).state.t,
    )
    .toBe(1)
  const gap = await maxGap()
  const states = (await received(page)).slice(before).filter((m) => m.type === 'state').length
  console.log(
    `set flood: 5000 sent in ${sentIn} ms, ${states} state reports, longest frame gap ${gap.toFixed(0)} ms (quiet: ${quiet.toFixed(0)} ms)`,
  )
  // One state applied per SET_APPLY_INTERVAL_MS (100 ms) at most while the flood lasts, and the last.
  expect(states).toBeLessThanOrEqual(Math.ceil((Date.now() - started) / 100) + 2)
  // A `set` is taken in place (src/app/scene-runner.ts, replaceState), not by a new mount: the flood adds at
  // most the goal's 250 ms to the longest gap the machine has of its own.
  expect(gap).toBeLessThan(quiet + MAX_FRAME_GAP_MS)
  // Beyond 200 a second the sets are dropped unread, but for each second's last: the host is told how many.
  const errors = (await received(page)).filter((m) => m.type === 'error')
  expect(errors.length).toBeGreaterThan(0)
  for (const error of errors) expect(error.kind).toBe('rate-limited')
  const droppedTotal = errors.reduce((sum, error) => sum + Number(error.dropped), 0)
  console.log(`set flood: ${droppedTotal} of 5000 dropped and reported`)
  expect(droppedTotal).toBeLessThan(5000)
})

/**
 * A second state for each scene, several fields away from its defaults (values from the lecture's examples),
 * written by the scene's own encoder: what a host's `set` carries.
 */
const OTHER_STATES: Record<string, URLSearchParams> = {
  'axis-angle': axisAngle.encode({
    ...axisAngle.defaults(),
    fromDegrees: [10, 45, 90],
    toDegrees: [-30, 20, 60],
    k: 0.25,
  }),
  euler: euler.encode({ ...euler.defaults(), angles: [30, 90, 60], step: 1 }),
  gimbal: gimbal.encode({ ...gimbal.defaults(), angles: [10, 90, 90], kind: 'euler' }),
  interpolation: interpolation.encode({
    ...interpolation.defaults(),
    t: 0.74,
    shortest: false,
    showNlerp: true,
  }),
  moon: moon.encode({ ...moon.defaults(), precision: 'float32', frame: 1000 }),
  orthonormalization: orthonormalization.encode({
    ...orthonormalization.defaults(),
    method: 'slide-literal',
    step: 2,
  }),
  quaternions: quaternions.encode({
    ...quaternions.defaults(),
    part: 'algebra',
    qa: [0, 1, 0, 0],
    qb: [0, 0, 1, 0],
  }),
  scale: scale.encode({ ...scale.defaults(), distance: 1000, localOrigin: true, drift: false }),
}

for (const [id, other] of Object.entries(OTHER_STATES)) {
  test(`${id}: a host's set is taken in place and shows what a fresh mount of that state shows`, async ({
    page,
    baseURL,
  }) => {
    const frame = await openHost(page, baseURL!, `${id}?embed=1&lang=en`)
    // The scene's frame element: a new mount would make a new one.
    await frame.evaluate(() => {
      ;(window as unknown as { firstView: Element | null }).firstView = document.querySelector('.scene-frame')
    })
    const wanted = Object.fromEntries(other)
    expect(Object.keys(wanted).length, 'the other state differs from the defaults').toBeGreaterThan(1)
    await page.evaluate((state) => {
      const lab = document.getElementById('lab') as HTMLIFrameElement
      lab.contentWindow!.postMessage({ target: 'animation-lab', version: 1, type: 'set', state }, '*')
    }, wanted)
    // The state the frame reports carries every parameter sent.
    await expect
      .poll(async () => {
        const states = (await received(page)).filter((m) => m.type === 'state')
        const last = states.at(-1)?.state as Record<string, string> | undefined
        return Object.entries(wanted).every(([name, value]) => last?.[name] === value)
      })
      .toBe(true)
    const samePage = await frame.evaluate(
      () => (window as unknown as { firstView: Element | null }).firstView?.isConnected === true,
    )
    expect(samePage, 'the scene was not mounted again').toBe(true)
    // Whatever the scene loads after its first frame (its panel) is in place in both before comparing.
    const settledInspect = async (target: Frame): Promise<unknown> => {
      let previous = ''
      await expect
        .poll(async () => {
          const now = JSON.stringify(await target.evaluate(() => window.animationLab?.inspect()))
          const same = now === previous
          previous = now
          return same
        })
        .toBe(true)
      return JSON.parse(previous) as unknown
    }
    const inPlace = await settledInspect(frame)
    const fresh = await settledInspect(await openHost(page, baseURL!, `${id}?${other}&embed=1&lang=en`))
    expect(inPlace).toEqual(fresh)
  })
}

test('1000 alternating lang messages switch once, to the last, without freezing', async ({
  page,
  baseURL,
}) => {
  const frame = await openHost(page, baseURL!, 'interpolation?embed=1&lang=en')
  const quiet = await quietGap(frame, 1000)
  const maxGap = await watchFrames(frame)
  await page.evaluate(() =>
    (window as unknown as { flood: (...a: unknown[]) => Promise<void> }).flood('lang', 1000, 50),
  )
  const sentAt = Date.now()
  await expect(frame.locator('html')).toHaveAttribute('lang', 'pl')
  await frame.waitForFunction(() => document.body.dataset.ready === 'true')
  console.log(`lang flood: settled ${Date.now() - sentAt} ms after the last message`)
  const gap = await maxGap()
  console.log(`lang flood: longest frame gap ${gap.toFixed(0)} ms (quiet: ${quiet.toFixed(0)} ms)`)
  // One switch to the last language: the scene is mounted again once, not 1000 times (7.5 s frozen before).
  expect(gap).toBeLessThan(quiet + MAX_FRAME_GAP_MS * 4)
})

test('beyond the rate, dropped messages are answered with one rate-limited error naming how many', async ({
  page,
  baseURL,
}) => {
  await openHost(page, baseURL!, 'interpolation?embed=1&lang=en')
  await page.evaluate(() =>
    (window as unknown as { flood: (...a: unknown[]) => Promise<void> }).flood('play', 1000, 1000),
  )
  await expect.poll(async () => (await received(page)).filter((m) => m.type === 'error')).toHaveLength(1)
  const [error] = (await received(page)).filter((m) => m.type === 'error')
  expect(error.kind).toBe('rate-limited')
  // 200 a second are read, and the second's last; of 1000 in one burst 799 are dropped (fewer if it spans two seconds).
  expect(error.dropped).toBeGreaterThan(0)
  expect(error.dropped).toBeLessThanOrEqual(799)
})

test('5000 presenter-channel steps: the window settles on the newest, without walking through the others', async ({
  page,
  context,
}) => {
  await page.addInitScript(() => {
    const w = window as unknown as { hashChanges: number }
    w.hashChanges = 0
    window.addEventListener('hashchange', () => w.hashChanges++)
  })
  await page.goto('./#/tour/3?lang=en')
  await page.waitForFunction(() => document.querySelector<HTMLElement>('.tour-band')?.dataset.step === '3')
  const other = await context.newPage()
  await other.goto('./#/')
  const target = 12
  await other.evaluate((last) => {
    const channel = new BroadcastChannel('animation-lab:tour')
    for (let i = 0; i < 5000; i++) channel.postMessage({ type: 'step', n: i === 4999 ? last : 1 + (i % 50) })
    channel.close()
  }, target)
  const sentAt = Date.now()
  await page.waitForFunction(
    ({ n, scene }) =>
      document.querySelector<HTMLElement>('.tour-band')?.dataset.step === String(n) &&
      document.body.dataset.scene === scene &&
      document.body.dataset.ready === 'true',
    { n: target, scene: STEPS[target - 1].scene },
  )
  const changes = await page.evaluate(() => (window as unknown as { hashChanges: number }).hashChanges)
  console.log(
    `presenter flood: settled ${Date.now() - sentAt} ms after the last message, ${changes} step changes`,
  )
  // One step change per STEP_MAX_WAIT_MS of the flood at most, not one per message.
  expect(changes).toBeLessThanOrEqual(5)
  await other.close()
})

for (const [address, shown] of [
  ['0', 1],
  ['1e9', 1],
  ['abc', 1],
  [String(STEPS.length + 1), STEPS.length],
] as const)
  test(`#/tour/${address} shows step ${shown} with the invalid-address notice`, async ({ page }) => {
    await page.goto(`./#/tour/${address}?lang=en`)
    await page.waitForFunction(
      (n) => document.querySelector<HTMLElement>('.tour-band')?.dataset.step === String(n),
      shown,
    )
    await expect(page.locator('.notices')).toContainText(
      `Invalid parameters in the address (tour/${address})`,
    )
    expect(new URL(page.url()).hash).toMatch(new RegExp(`^#/tour/${shown}(\\?|$)`))
  })

test('a tour address of 5000 digits gets the too-long notice', async ({ page }) => {
  await page.goto(`./#/tour/${'9'.repeat(5000)}?lang=en`)
  await page.waitForFunction(() => document.querySelector('.tour-band'))
  await expect(page.locator('.notices')).toContainText('The address is too long')
  await expect(page.locator('.notices')).not.toContainText('Invalid parameters')
})
