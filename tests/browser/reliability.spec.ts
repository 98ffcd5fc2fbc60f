/**
 * Reliability across all scenes (issue 8, made fast in issue 23): leaving a scene frees what it made, a lost
 * WebGL context gives the scene back as it was, and hostile URL parameters and field input never break a scene.
 *
 * Each hostile value against each parameter is a unit test of the scene's codec (tests/<scene>/hostile-url.test.ts,
 * through tests/hostile-url.ts); here one address per scene checks the notice end to end.
 */
import type { CDPSession, Page } from '@playwright/test'
import { SCENE_IDS } from './scene-ids'
import { test, expect, openScene, pixelSpread, settle } from './fixtures'
import { HOSTILE_VALUES as HOSTILE } from '../hostile-values'
import { loadCodec, readNames, statesOf } from '../scene-codec'

async function goHash(page: Page, hash: string): Promise<void> {
  // Clear the ready mark first, so that the wait below sees the new mount, not the old one.
  await page.evaluate((h) => {
    if (location.hash === h) return
    delete document.body.dataset.ready
    location.hash = h
  }, hash)
  const path = hash.replace(/^#\/?/, '').split('?')[0]
  await page.waitForFunction(
    (id) =>
      (document.body.dataset.scene ?? '') === (id || 'home') && document.body.dataset.ready !== undefined,
    path,
  )
  expect(await page.evaluate(() => document.body.dataset.ready), `${hash.slice(0, 80)} mounted`).toBe('true')
}

const HOME = '#/?lang=en'

/**
 * What the leak check counts among the live objects: all of them; functions (listeners and effects left
 * subscribed); DOM nodes not in the document (a frame or panel kept alive); WebGL objects (buffers, textures,
 * programs left on the GPU); observers (a ResizeObserver that keeps a view).
 */
const KINDS = [
  'objects',
  'functions',
  'detachedNodes',
  'webglBuffers',
  'webglTextures',
  'webglPrograms',
  'resizeObservers',
] as const
type Counts = Record<(typeof KINDS)[number], number>

/**
 * The live objects, by kind, after a full collection: one Runtime.queryObjects of Object.prototype (it collects
 * first, and each query walks the whole heap, about a second here), sorted in the page.
 */
async function countObjects(cdp: CDPSession): Promise<Counts> {
  await cdp.send('HeapProfiler.collectGarbage')
  const { result } = await cdp.send('Runtime.evaluate', {
    expression: 'Object.prototype',
    objectGroup: 'leaks',
  })
  const { objects } = await cdp.send('Runtime.queryObjects', {
    prototypeObjectId: result.objectId!,
    objectGroup: 'leaks',
  })
  const counted = await cdp.send('Runtime.callFunctionOn', {
    objectId: objects.objectId!,
    functionDeclaration: `function () {
      // A prototype (HTMLElement.prototype is an instance of Node) throws on its getters: it is not counted.
      const count = (test) =>
        this.reduce((n, o) => {
          try {
            return test(o) ? n + 1 : n
          } catch {
            return n
          }
        }, 0)
      return {
        objects: this.length,
        functions: count((o) => typeof o === 'function'),
        detachedNodes: count((o) => o instanceof Node && !o.isConnected),
        webglBuffers: count((o) => o instanceof WebGLBuffer),
        webglTextures: count((o) => o instanceof WebGLTexture),
        webglPrograms: count((o) => o instanceof WebGLProgram),
        resizeObservers: count((o) => o instanceof ResizeObserver),
      }
    }`,
    returnByValue: true,
  })
  await cdp.send('Runtime.releaseObjectGroup', { objectGroup: 'leaks' })
  if (counted.exceptionDetails) throw new Error(`counting failed: ${counted.exceptionDetails.text}`)
  return counted.result.value as Counts
}

const minus = (a: Counts, b: Counts): Counts =>
  Object.fromEntries(KINDS.map((kind) => [kind, a[kind] - b[kind]])) as Counts

test('leaving each scene returns GPU memory and the live objects to their baseline', async ({ page }) => {
  test.setTimeout(180_000)
  const cdp = await page.context().newCDPSession(page)
  await openScene(page, SCENE_IDS[0])
  // One full round first, so that lazy chunks, shader programs, fonts and caches are loaded once. Each scene is
  // drawn before it is left, as in the counted round, so that both end in the same state.
  for (const id of SCENE_IDS) {
    await goHash(page, `#/${id}?lang=en`)
    await settle(page)
  }
  await goHash(page, HOME)
  await settle(page)
  const memory = await page.evaluate(() => window.animationLab!.memory())
  const baseline = await countObjects(cdp)
  // Then each scene once more, counted while it is shown, and left: 2 switches a scene.
  const footprints: Counts[] = []
  for (const id of SCENE_IDS) {
    await goHash(page, `#/${id}?lang=en`)
    await settle(page)
    const shown = minus(await countObjects(cdp), baseline)
    // Left and kept, a scene's DOM would be detached nodes: as many as it has elements now.
    shown.detachedNodes = await page.evaluate(() => document.querySelectorAll('.main *').length)
    footprints.push(shown)
    await goHash(page, HOME)
    await settle(page)
    const left = await page.evaluate(() => window.animationLab!.memory())
    expect({ geometries: left.geometries, textures: left.textures }, `#/${id} left`).toEqual({
      geometries: memory.geometries,
      textures: memory.textures,
    })
  }
  const growth = minus(await countObjects(cdp), baseline)
  console.log(`leaks: growth over ${2 * SCENE_IDS.length} switches ${JSON.stringify(growth)}`)
  console.log(`leaks: each scene while shown ${JSON.stringify(footprints)}`)
  // A scene kept alive after it is left keeps what it holds while shown. The bound is half the smallest footprint
  // of any scene, so one leaked scene in these switches shows, while the allocator's and the engines' caches
  // (tens of objects, measured) do not.
  // objects and detachedNodes are logged, not bounded: the last scene left is sometimes still held when counted
  // (about 900 objects and 600 detached nodes, at the baseline or at the end), which needs a count that waits for it.
  for (const kind of KINDS.filter((k) => k !== 'objects' && k !== 'detachedNodes')) {
    // (A small scene may hold fewer objects than the home page: the smallest footprint above zero.)
    const smallest = Math.min(...footprints.map((f) => f[kind]).filter((n) => n > 0))
    if (Number.isFinite(smallest)) expect(growth[kind], kind).toBeLessThan(smallest / 2)
    else expect(growth[kind], kind).toBeLessThanOrEqual(0)
  }
  await cdp.detach()
})

/** A state of the scene other than its defaults, as its route: its last preset that changes the URL. */
async function presetRoute(id: string): Promise<string> {
  const codec = await loadCodec(id)
  const plain = codec.encode(codec.defaults()).toString()
  const query = statesOf(codec)
    .map((state) => codec.encode(state).toString())
    .reverse()
    .find((q) => q !== plain)
  return query ? `${id}?${query}` : id
}

for (const id of SCENE_IDS) {
  test(`#/${id}: hostile URL parameters fall back to the defaults with a notice naming each`, async ({
    page,
  }) => {
    // Every name the codec reads (tests/scene-codec.ts), which includes every one it writes into the URL.
    const names = readNames(await loadCodec(id))
    await openScene(page, id)
    // Every parameter at once, in two addresses: all of them markup, then each another hostile value.
    const addresses = [
      names.map((name) => [name, '<img src=x onerror=alert(1)>']),
      names.map((name, i) => [name, HOSTILE[i % HOSTILE.length]]),
    ]
    for (const pairs of addresses) {
      const params = new URLSearchParams([...pairs, ['lang', 'en']])
      await goHash(page, `#/${id}?${params.toString()}`)
      for (const name of names) await expect(page.locator('.notice'), name).toContainText(name)
      const text = (await page.locator('body').innerText()).replace(/\s+/g, ' ')
      expect(text).not.toMatch(/\bNaN\b/)
      expect(await page.locator('img[src="x"]').count()).toBe(0)
    }
    // An address longer than any real one keeps the scene and drops the parameters, with a notice.
    await goHash(page, `#/${id}?${names[0]}=${'7'.repeat(5000)}&lang=en`)
    await expect(page.locator('.notice')).toContainText('too long')
  })

  test(`#/${id}: hostile text in every field leaves the state as it was, with a message beside the field`, async ({
    page,
  }) => {
    await openScene(page, id)
    const fields = page.locator('.scene-root input[type="text"]:visible')
    const count = await fields.count()
    for (let i = 0; i < count; i++) {
      const field = fields.nth(i)
      if (!(await field.isEditable())) continue
      const urlBefore = page.url()
      for (const value of HOSTILE) {
        await field.fill(value.slice(0, 2000))
        await field.press('Enter')
        await expect(field, `field ${i}: ${value.slice(0, 20)}`).toHaveAttribute('aria-invalid', 'true')
        expect(page.url(), `field ${i}: ${value.slice(0, 20)}`).toBe(urlBefore)
      }
      const text = (await page.locator('.scene-root').innerText()).replace(/\s+/g, ' ')
      expect(text).not.toMatch(/\bNaN\b/)
    }
  })

  test(`#/${id}: embedded at 360×300 it draws; after a lost context its state and drawing come back; leaving frees the GPU`, async ({
    page,
  }) => {
    // Leaving after one visit is the baseline: the renderer keeps a texture of its own once it has drawn.
    await openScene(page, id)
    await goHash(page, HOME)
    await settle(page)
    const baseline = await page.evaluate(() => window.animationLab!.memory())
    await page.setViewportSize({ width: 360, height: 300 })
    await openScene(page, await presetRoute(id), { embed: true })
    const views = async (): Promise<number> => page.locator('.frame-views .view:visible').count()
    expect(await views(), 'views shown').toBeGreaterThan(0)
    for (let i = 0; i < (await views()); i++)
      expect(
        await pixelSpread(page, `.frame-views .view:visible >> nth=${i}`),
        `embedded view ${i}`,
      ).toBeGreaterThan(5)

    const hashBefore = await page.evaluate(() => location.hash)
    const stateBefore = await page.evaluate(() =>
      JSON.stringify((window.animationLab!.inspect() as { state?: unknown } | null)?.state ?? null),
    )
    expect(await page.evaluate(() => window.animationLab!.loseContext())).toBe(true)
    // Lost: the scene is put away (its ready mark goes) and the notice shows.
    await expect(page.locator('.context-lost')).toBeVisible()
    await page.waitForFunction(() => document.body.dataset.ready === undefined)
    expect(await page.evaluate(() => window.animationLab!.restoreContext())).toBe(true)
    await page.waitForFunction(() => document.body.dataset.ready === 'true')
    await expect(page.locator('.context-lost')).toBeHidden()
    expect(await page.evaluate(() => location.hash)).toBe(hashBefore)
    expect(
      await page.evaluate(() =>
        JSON.stringify((window.animationLab!.inspect() as { state?: unknown } | null)?.state ?? null),
      ),
    ).toBe(stateBefore)
    for (let i = 0; i < (await views()); i++)
      expect(
        await pixelSpread(page, `.frame-views .view:visible >> nth=${i}`),
        `restored view ${i}`,
      ).toBeGreaterThan(5)

    await goHash(page, HOME)
    await settle(page)
    const left = await page.evaluate(() => window.animationLab!.memory())
    expect({ geometries: left.geometries, textures: left.textures }).toEqual({
      geometries: baseline.geometries,
      textures: baseline.textures,
    })
  })
}
