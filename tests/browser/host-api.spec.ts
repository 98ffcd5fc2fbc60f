/**
 * The host API (docs/embedding.md) seen from a course page: a host page on another origin
 * (http://127.0.0.1:9, served by page.route) embeds the app in an iframe and talks to it.
 */
import { readFile } from 'node:fs/promises'
import type { Frame, Page } from '@playwright/test'
import { test, expect, nextFrames } from './fixtures'
import { useCoursePage, type Received } from './course-page'
import { startStaticServer } from './static-server'

const course = useCoursePage()
const { received, waitFor, send } = course
const openHost = (page: Page, baseURL: string, route: string): Promise<Frame> =>
  course.open(page, baseURL, route)

/**
 * A `set` that names a parameter of the shell (`embed`): answered with an error naming it, and nothing else
 * in these tests is. The frame reads messages in order, so once its answer is back, everything sent before it
 * has been read. Within a flood's second the bridge drops messages (LIMITS.perSecond): it is sent again until
 * it is answered.
 */
async function drained(page: Page): Promise<void> {
  const answered = (): Promise<number> =>
    page.evaluate(
      () =>
        (window as unknown as { received: Received[] }).received.filter(
          (m) => m.type === 'error' && JSON.stringify(m.invalid) === '["embed"]',
        ).length,
    )
  const before = await answered()
  await expect
    .poll(async () => {
      await send(page, { target: 'animation-lab', version: 1, type: 'set', state: { embed: '1' } })
      return answered()
    })
    .toBeGreaterThan(before)
}

/** Whether anything reached Object.prototype inside the frame (a polluting merge puts `t` there). */
async function prototypePolluted(frame: Frame): Promise<boolean> {
  return frame.evaluate(() => {
    const probe = {} as Record<string, unknown>
    return 't' in probe || Object.getOwnPropertyNames(Object.prototype).some((name) => name === 't')
  })
}

async function inspectFrame(frame: Frame): Promise<Record<string, unknown>> {
  return (await frame.evaluate(() => window.animationLab?.inspect())) as Record<string, unknown>
}

const stateOf = async (frame: Frame) =>
  (await inspectFrame(frame)).state as { t: number; fromDegrees: number[] }

test('on load the host hears resize and ready with the scene and its state', async ({ page, baseURL }) => {
  await openHost(page, baseURL!, 'interpolation?t=0.25&embed=1&lang=en')
  const messages = await received(page)
  const ready = messages.find((m) => m.type === 'ready')!
  expect(ready).toMatchObject({ source: 'animation-lab', version: 1, scene: 'interpolation' })
  expect((ready.state as Record<string, string>).t).toBe('0.25')
  const resize = messages.find((m) => m.type === 'resize')!
  expect(resize.height).toBeGreaterThan(100)
  expect(messages.filter((m) => m.type === 'ready')).toHaveLength(1)
})

test('set, play, pause, preset and lang drive the scene; state follows', async ({ page, baseURL }) => {
  const frame = await openHost(page, baseURL!, 'interpolation?t=0.25&embed=1&lang=en')
  await send(page, { target: 'animation-lab', version: 1, type: 'set', state: { t: '0.75' } })
  await expect.poll(async () => (await stateOf(frame)).t).toBe(0.75)
  const state = await waitFor(
    page,
    (m) => m.type === 'state' && (m.state as Record<string, string>).t === '0.75',
  )
  expect(state.state).not.toHaveProperty('lang') // only the scene's parameters
  await expect.poll(() => frame.evaluate(() => location.hash)).toMatch(/t=0\.75/)

  await send(page, { target: 'animation-lab', version: 1, type: 'play' })
  await expect.poll(async () => (await inspectFrame(frame)).playing).toBe(true)
  await send(page, { target: 'animation-lab', version: 1, type: 'play' }) // already playing: stays so
  await drained(page)
  expect((await inspectFrame(frame)).playing).toBe(true)
  await send(page, { target: 'animation-lab', version: 1, type: 'pause' })
  await expect.poll(async () => (await inspectFrame(frame)).playing).toBe(false)

  const before = JSON.stringify(await stateOf(frame))
  await send(page, { target: 'animation-lab', version: 1, type: 'preset', index: 1 })
  await expect.poll(async () => JSON.stringify(await stateOf(frame))).not.toBe(before)

  await send(page, { target: 'animation-lab', version: 1, type: 'lang', lang: 'pl' })
  await expect.poll(() => frame.evaluate(() => document.documentElement.lang)).toBe('pl')
})

test('a set with one invalid parameter changes nothing and is answered with an error', async ({
  page,
  baseURL,
}) => {
  const frame = await openHost(page, baseURL!, 'interpolation?t=0.25&embed=1&lang=en')
  const before = await stateOf(frame)
  await send(page, { target: 'animation-lab', version: 1, type: 'set', state: { t: '7', from: '10,20,30' } })
  const error = await waitFor(page, (m) => m.type === 'error')
  expect(error).toMatchObject({ request: 'set', invalid: ['t'] })
  expect(await stateOf(frame)).toEqual(before)
  // An own `__proto__` key (as JSON.parse makes it) beside a valid parameter: nothing changes.
  await page.evaluate(() =>
    (window as unknown as { send: (m: unknown) => void }).send(
      JSON.parse(
        '{"target":"animation-lab","version":1,"type":"set","state":{"__proto__":{"t":"0.9"},"t":"0.5"}}',
      ),
    ),
  )
  await expect.poll(async () => (await received(page)).filter((m) => m.type === 'error').length).toBe(2)
  expect(await stateOf(frame)).toEqual(before)
  expect(await prototypePolluted(frame), 'Object.prototype in the frame').toBe(false)
})

test('a flood of hostile messages changes nothing and logs nothing', async ({ page, baseURL }) => {
  // The frame reads 10 000 messages (770 of them a million characters) on the host page's thread: slow when loaded.
  test.setTimeout(180_000)
  const frame = await openHost(page, baseURL!, 'interpolation?t=0.25&embed=1&lang=en')
  const before = await stateOf(frame)
  const count = await page.evaluate(() => {
    const lab = (document.getElementById('lab') as HTMLIFrameElement).contentWindow!
    let deep: Record<string, unknown> = {}
    for (let i = 0; i < 1000; i++) deep = { a: deep }
    const huge = 'x'.repeat(1_000_000)
    const hostile: unknown[] = [
      null,
      'play',
      42,
      [1, 2, 3],
      { target: 'animation-lab', version: 1, type: 'set', state: deep },
      { target: 'animation-lab', version: 1, type: 'set', state: { t: huge } },
      { target: 'animation-lab', version: 1, type: huge },
      { target: 'animation-lab', version: 1, type: '<img src=x onerror=alert(1)>' },
      { target: 'animation-lab', version: 1, type: 'set', state: JSON.parse('{"__proto__":{"t":"0.9"}}') },
      { target: 'animation-lab', version: 1, type: 'preset', index: 1e9 },
      { target: 'animation-lab', version: 1, type: 'lang', lang: { toString: 'en' } },
      { target: 'animation-lab', version: 99, type: 'play' },
      { target: 'animation-lab', type: 'set', state: { t: '0.9' } },
    ]
    for (let i = 0; i < 10_000; i++) lab.postMessage(hostile[i % hostile.length], '*')
    return 10_000
  })
  expect(count).toBe(10_000)
  // Read to the end (and past the bridge's one-second window), a set's change applied on the next task.
  await drained(page)
  await frame.evaluate(() => new Promise((resolve) => setTimeout(resolve, 0)))
  expect(await stateOf(frame)).toEqual(before)
  expect(await frame.evaluate(() => document.querySelectorAll('img[src="x"]').length)).toBe(0)
  // The flood held an own `__proto__` key (JSON.parse makes one): nothing reached Object.prototype in the frame.
  expect(await prototypePolluted(frame), 'Object.prototype in the frame').toBe(false)
  // Still listening after the flood.
  await send(page, { target: 'animation-lab', version: 1, type: 'set', state: { t: '0.5' } })
  await expect.poll(async () => (await stateOf(frame)).t).toBe(0.5)
})

test('with origin=… naming the host, the host hears the app and is heard', async ({ page, baseURL }) => {
  const frame = await openHost(
    page,
    baseURL!,
    `interpolation?t=0.25&embed=1&lang=en&origin=${encodeURIComponent(course.origin)}`,
  )
  await send(page, { target: 'animation-lab', version: 1, type: 'set', state: { t: '0.5' } })
  await expect.poll(async () => (await stateOf(frame)).t).toBe(0.5)
  await waitFor(page, (m) => m.type === 'state')
})

test('an origin other than the parent’s hears nothing, and the app does not post to it', async ({
  page,
  baseURL,
}) => {
  const frame = await openHost(page, baseURL!, 'interpolation?t=0.25&embed=1&lang=en')
  // Point the frame at the same scene with a foreign origin: nothing reaches this host.
  await page.evaluate(() => ((window as unknown as { received: unknown[] }).received = []))
  await frame.evaluate(() => {
    location.hash = '#/interpolation?t=0.25&embed=1&lang=en'
    location.search = '?origin=https%3A%2F%2Fmoodle.example.edu'
  })
  // The frame loads anew with the origin: wait for the new document, not the old one's ready mark.
  await frame.waitForURL(/origin=/)
  await frame.waitForFunction(
    () => location.search.includes('origin=') && document.body.dataset.ready === 'true',
  )
  const frameNow = page.frames().find((f) => f !== page.mainFrame())!
  // The bridge is loaded (its chunks fetched, then the frame has drawn twice) and the ready it sent went elsewhere.
  await frameNow.waitForFunction(() =>
    ['host-api', 'shell-port', 'exercise-storage'].every((chunk) =>
      performance.getEntriesByType('resource').some((entry) => entry.name.includes(`/${chunk}-`)),
    ),
  )
  await nextFrames(frameNow)
  // A listener of the test's own, added after the app's, sees the message once the app has read it.
  await frameNow.evaluate(() => {
    const counter = window as unknown as { seenByTest: number }
    counter.seenByTest = 0
    window.addEventListener('message', () => counter.seenByTest++)
  })
  await send(page, { target: 'animation-lab', version: 1, type: 'set', state: { t: '0.5' } })
  await frameNow.waitForFunction(() => (window as unknown as { seenByTest: number }).seenByTest > 0)
  await nextFrames(frameNow) // a set is applied on the next task, and its state posted with the frame
  expect((await stateOf(frameNow)).t).toBe(0.25)
  expect(await received(page)).toEqual([])
})

test('each exercise check is reported to the host', async ({ page, baseURL }) => {
  const frame = await openHost(page, baseURL!, 'axis-angle?exercise=1&seed=3&embed=1&lang=en')
  await frame.waitForFunction(() => window.animationLab?.exercise() != null)
  const shown = (await frame.evaluate(() => window.animationLab?.exercise())) as {
    expected: Record<string, number>
  }
  const right = Object.values(shown.expected).map(String)
  const fields = frame.locator('.exercise-answers input')
  for (let i = 0; i < right.length; i++) await fields.nth(i).fill('999')
  await fields.last().press('Enter') // submits the form (the embedded drawer is small)
  const wrong = await waitFor(page, (m) => m.type === 'exercise')
  expect(wrong).toMatchObject({
    scene: 'axis-angle',
    exercise: 1,
    seed: 3,
    correct: false,
    attempts: 1,
    score: 0,
  })
  for (const [i, value] of right.entries()) await fields.nth(i).fill(value)
  await fields.last().press('Enter')
  const correct = await waitFor(page, (m) => m.type === 'exercise' && m.correct === true)
  expect(correct).toMatchObject({ exercise: 1, seed: 3, attempts: 2, score: 1 })
})

test('the auto-height snippet of docs/embedding.md settles on the content height', async ({
  page,
  baseURL,
}) => {
  const doc = await readFile('docs/embedding.md', 'utf8')
  const snippet = /## Auto-height[\s\S]*?```html\n([\s\S]*?)```/.exec(doc)?.[1]
  expect(snippet).toBeTruthy()
  const src = new URL('./#/gimbal?lang=en', baseURL).href
  const page2 = snippet!.replace(/src="[^"]*"/, `src="${src}"`)
  const server = await startStaticServer(null, { '/auto.html': `<!doctype html><title>auto</title>${page2}` })
  try {
    await page.goto(`${server.origin}/auto.html`)
    const height = () => page.locator('#lab').evaluate((frame: HTMLIFrameElement) => frame.clientHeight)
    await expect.poll(height).not.toBe(600)
    // It follows the content as notes and plots load: once the scene, its panel and fonts are in, the frame's
    // height meets the content's.
    const inner = page.frames()[1]
    await inner.waitForFunction(() => document.body.dataset.ready === 'true')
    await inner.evaluate(() => document.fonts.ready.then(() => undefined))
    const content = (): Promise<number> => inner.evaluate(() => document.body.getBoundingClientRect().height)
    await expect.poll(async () => Math.abs((await height()) - (await content()))).toBeLessThanOrEqual(2)
    // Then it stays: no growth loop (each resize would post a new height, and the host would set it, frame
    // after frame). Sampled at every frame of the host page for 60 frames.
    const samples = await page.evaluate(async () => {
      const frame = document.getElementById('lab') as HTMLIFrameElement
      const seen: number[] = []
      for (let i = 0; i < 60; i++) {
        await new Promise((resolve) => requestAnimationFrame(resolve))
        seen.push(frame.clientHeight)
      }
      return seen
    })
    const first = samples[0]
    expect(
      samples.every((h) => h === first),
      samples.join(' '),
    ).toBe(true)
    expect(first).toBeLessThan(5000)
    expect(Math.abs(first - (await content()))).toBeLessThanOrEqual(2)
  } finally {
    await server.close()
  }
})
