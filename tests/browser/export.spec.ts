/**
 * The export dialog (src/app/export): `e` opens it in every scene; the PNG decodes at the chosen size and is not
 * blank, the WebM plays in a <video> for one loop of the scene's motion, and the CSV parses with a header and holds
 * the very numbers of inspect(), in Polish (`;`, decimal comma) and English (`,`, point). A size the GPU cannot make
 * and a cancelled clip are said in the dialog, with nothing on the console (the fixture fails on any error).
 */
import { readFile } from 'node:fs/promises'
import type { Download, Page } from '@playwright/test'
import { test, expect, openScene, inspect, pixelSpread, decodePng } from './fixtures'

type Lang = 'pl' | 'en'
const TITLE: Record<Lang, string> = { pl: 'Eksport', en: 'Export' }

async function openDialog(page: Page, lang: Lang) {
  await page.keyboard.press('e')
  const dialog = page.getByRole('dialog', { name: TITLE[lang] })
  await expect(dialog).toBeVisible()
  return dialog
}

async function bytesOf(download: Download): Promise<Buffer> {
  return readFile(await download.path())
}

/** The alpha of a PNG's top-left pixel. */
async function cornerAlpha(page: Page, png: Buffer): Promise<number> {
  return page.evaluate(async (base64) => {
    const bytes = Uint8Array.from(atob(base64), (c) => c.charCodeAt(0))
    const bitmap = await createImageBitmap(new Blob([bytes], { type: 'image/png' }), {
      premultiplyAlpha: 'none',
    })
    const context = new OffscreenCanvas(1, 1).getContext('2d')!
    context.drawImage(bitmap, 0, 0)
    return context.getImageData(0, 0, 1, 1).data[3]
  }, png.toString('base64'))
}

/** The CSV as cells, numbers read the way a spreadsheet in that language reads them. */
function parseCsv(
  text: string,
  lang: Lang,
): { header: string[]; rows: (number | null)[][]; raw: string[][] } {
  expect(text.charCodeAt(0), 'a UTF-8 byte order mark for Excel').toBe(0xfeff)
  const separator = lang === 'pl' ? ';' : ','
  const lines = text.slice(1).split('\r\n')
  expect(lines.pop(), 'the file ends with a line break').toBe('')
  // RFC 4180: a quoted cell may hold the separator; a quote inside it is doubled.
  const split = (line: string): string[] => {
    const cells: string[] = []
    let cell = ''
    let quoted = false
    for (let i = 0; i < line.length; i++) {
      const c = line[i]
      if (quoted && c === '"' && line[i + 1] === '"') {
        cell += '"'
        i++
      } else if (c === '"') quoted = !quoted
      else if (c === separator && !quoted) {
        cells.push(cell)
        cell = ''
      } else cell += c
    }
    cells.push(cell)
    return cells
  }
  const raw = lines.map(split)
  const number = (cell: string): number | null => {
    if (cell === '') return null
    if (!/^-?(\d|Infinity$|NaN$)/.test(cell)) return null // a text: a name, a unit
    expect(cell, 'the ASCII hyphen-minus, never the true minus').not.toContain('−')
    if (lang === 'pl') expect(cell, 'a decimal comma in Polish').not.toMatch(/\d\.\d/)
    return Number(lang === 'pl' ? cell.replace(',', '.') : cell)
  }
  return { header: raw[0], rows: raw.slice(1).map((row) => row.map(number)), raw }
}

async function downloadFrom(page: Page, click: () => Promise<void>, timeout?: number): Promise<Download> {
  const [download] = await Promise.all([page.waitForEvent('download', { timeout }), click()])
  return download
}

/** A clip's duration as a <video> element reports it (in a page of its own: the app's CSP allows no blob: media). */
async function clipDuration(page: Page, webm: Buffer): Promise<number> {
  const player = await page.context().newPage()
  try {
    return await player.evaluate(async (base64) => {
      const bytes = Uint8Array.from(atob(base64), (c) => c.charCodeAt(0))
      const video = document.createElement('video')
      video.muted = true
      video.src = URL.createObjectURL(new Blob([bytes], { type: 'video/webm' }))
      await new Promise((resolve, reject) => {
        video.onloadedmetadata = resolve
        video.onerror = () => reject(new Error(`the video does not load: ${video.error?.message}`))
      })
      // A muxer may leave the duration to be found: seeking far makes the element read it.
      if (!Number.isFinite(video.duration)) {
        video.currentTime = 1e101
        await new Promise((resolve) => (video.ondurationchange = resolve))
      }
      return video.duration
    }, webm.toString('base64'))
  } finally {
    await player.close()
  }
}

for (const lang of ['en', 'pl'] as const) {
  for (const id of ['moon', 'gimbal', 'interpolation']) {
    test(`#/${id} (${lang}): e opens the export dialog; the PNG is 1920×1080, not blank`, async ({
      page,
    }) => {
      await openScene(page, id, { lang })
      const dialog = await openDialog(page, lang)
      const png = await bytesOf(
        await downloadFrom(page, () => dialog.getByRole('button', { name: /PNG/ }).click()),
      )
      const image = await decodePng(page, png)
      expect(image.width).toBe(1920)
      expect(image.height).toBe(1080)
      // A drawn scene has a luminance spread of tens; a blank or one-colour image about 0.
      expect(image.spread).toBeGreaterThan(5)
    })
  }
}

test('#/gimbal: the file is named by the scene and its angles; the window size; no GPU memory left', async ({
  page,
}) => {
  await openScene(page, 'gimbal?angles=10,90,90', { lang: 'en' })
  const memory = () => page.evaluate(() => window.animationLab?.memory())
  const before = await memory()
  const dialog = await openDialog(page, 'en')
  await dialog.getByLabel('Size').first().selectOption({ index: 0 })
  const download = await downloadFrom(page, () => dialog.getByRole('button', { name: /PNG/ }).click())
  expect(download.suggestedFilename()).toBe('gimbal-10_90_90.png')
  const image = await decodePng(page, await bytesOf(download))
  const viewport = page.viewportSize()!
  expect([image.width, image.height]).toEqual([viewport.width, viewport.height])
  expect(image.spread).toBeGreaterThan(5)
  // The figure is drawn with what the screen has: no geometry, texture or program is left behind.
  expect(await memory()).toEqual(before)
  // With a transparent background the corners (no object there) have alpha 0; without, 255.
  await dialog.getByLabel('transparent background').check()
  const clear = await bytesOf(
    await downloadFrom(page, () => dialog.getByRole('button', { name: /PNG/ }).click()),
  )
  expect(await cornerAlpha(page, clear)).toBe(0)
  expect(await cornerAlpha(page, await bytesOf(download))).toBe(255)
  // Esc closes it, and the view is drawn as before.
  await page.keyboard.press('Escape')
  await expect(dialog).toHaveCount(0)
  expect(await pixelSpread(page, '.view', { center: true })).toBeGreaterThan(5)
})

for (const lang of ['en', 'pl'] as const) {
  test(`#/moon (${lang}): the CSV has a header, a row a frame, and the errors inspect() has`, async ({
    page,
  }) => {
    await openScene(page, 'moon?frame=30', { lang })
    // The simulation runs to frame 30 in slices over animation frames.
    await expect.poll(async () => (await inspect<{ frame: number; busy: unknown }>(page)).busy).toBeNull()
    const shown = await inspect<{
      frame: number
      errors: {
        radius: Record<string, number>
        shape: Record<string, number>
        orthonormality: Record<string, number>
      }
    }>(page)
    expect(shown.frame).toBe(30)
    const dialog = await openDialog(page, lang)
    const download = await downloadFrom(page, () => dialog.getByRole('button', { name: /CSV/ }).click())
    expect(download.suggestedFilename()).toMatch(/^moon-.*\.csv$/)
    const { header, rows } = parseCsv((await bytesOf(download)).toString('utf8'), lang)
    expect(header[0]).toBe(lang === 'pl' ? 'klatka' : 'frame')
    expect(header[1]).toBe(lang === 'pl' ? 'kąt [°]' : 'angle [°]')
    expect(rows.length).toBeGreaterThanOrEqual(10)
    // Frames 0…30, one a row (the history keeps every frame until it outgrows its capacity).
    expect(rows.map((row) => row[0])).toEqual(Array.from({ length: 31 }, (_, i) => i))
    // The angle: 5° a frame (the default step), within one turn.
    expect(rows[30][1]).toBe((30 * 5) % 360)
    const last = rows[30]
    const column = (start: RegExp, method: string): number =>
      header.findIndex((name) => start.test(name) && name.endsWith(`(${method})`))
    for (const method of ['a', 'b', 'c', 'd']) {
      expect(last[column(/^(błąd kształtu|shape error)/, method)], `shape ${method}`).toBe(
        shown.errors.shape[method],
      )
      expect(last[column(/^(błąd promienia|radius error)/, method)], `radius ${method}`).toBe(
        Math.abs(shown.errors.radius[method]),
      )
    }
    for (const method of ['b', 'd'])
      expect(last[column(/^‖RᵀR − I‖/, method)], `orthonormality ${method}`).toBe(
        shown.errors.orthonormality[method],
      )
  })

  test(`#/interpolation (${lang}): the CSV has the angles and the speed of every method at every sample`, async ({
    page,
  }) => {
    await openScene(page, 'interpolation?t=0.5', { lang })
    const shown = await inspect<{
      state: { t: number }
      methods: Record<string, { anglesDegrees: number[]; speed: { min: number; max: number; mean: number } }>
    }>(page)
    const dialog = await openDialog(page, lang)
    const download = await downloadFrom(page, () => dialog.getByRole('button', { name: /CSV/ }).click())
    const { header, rows } = parseCsv((await bytesOf(download)).toString('utf8'), lang)
    // t, then per method three angles and the speed.
    expect(header).toHaveLength(1 + 4 * 4)
    expect(header[0]).toBe('t')
    expect(header.filter((name) => name.endsWith('[°]'))).toHaveLength(12)
    expect(header.filter((name) => name.endsWith('[°/t]'))).toHaveLength(4)
    // 120 segments of t: 121 samples, t = i/120.
    expect(rows).toHaveLength(121)
    rows.forEach((row, i) => expect(row[0]).toBeCloseTo(i / 120, 15))
    const half = rows.find((row) => row[0] === shown.state.t)!
    expect(half, 'a sample at the shown t').toBeDefined()
    for (const [m, method] of ['lerp', 'slerp', 'axisAngle', 'nlerp'].entries()) {
      const first = 1 + 4 * m
      expect(half.slice(first, first + 3), method).toEqual(shown.methods[method].anglesDegrees)
      const speed = rows.slice(0, 120).map((row) => row[first + 3] as number)
      expect(rows[120][first + 3], 'the last sample starts no segment').toBeNull()
      expect(Math.max(...speed), method).toBe(shown.methods[method].speed.max)
      expect(Math.min(...speed), method).toBe(shown.methods[method].speed.min)
    }
  })
}

test('#/gimbal (pl): the CSV lists the readouts with units, equal to inspect()', async ({ page }) => {
  await openScene(page, 'gimbal?angles=10,20,-30', { lang: 'pl' })
  const shown = await inspect<{ angles: number[]; quaternion: number[]; matrix: number[] }>(page)
  const dialog = await openDialog(page, 'pl')
  const download = await downloadFrom(page, () => dialog.getByRole('button', { name: /CSV/ }).click())
  const { header, raw, rows } = parseCsv((await bytesOf(download)).toString('utf8'), 'pl')
  expect(header).toEqual(['wielkość', 'wartość', 'jednostka'])
  const value = (name: string): number => rows[raw.findIndex((row) => row[0] === name) - 1][1] as number
  expect(['α', 'β', 'γ'].map((g) => value(`kąt ${g}`))).toEqual(shown.angles)
  expect(raw.find((row) => row[0] === 'kąt γ')![1]).toBe('-30')
  expect(['s', 'x', 'y', 'z'].map((c) => value(`kwaternion ${c}`))).toEqual(shown.quaternion)
  const matrix = [11, 12, 13, 21, 22, 23, 31, 32, 33].map((ij) => value(`macierz R ${ij}`))
  expect(matrix).toEqual(shown.matrix)
})

for (const [id, route, frames, lang] of [
  // One orbit at 5° a frame: 72 frames.
  ['moon', 'moon', 72, 'en'],
  // t from 0 to 1 once at 10 passes per ten seconds: 1 s.
  ['interpolation', 'interpolation?speed=10', 30, 'pl'],
] as const) {
  test(`#/${id} (${lang}): the WebM clip plays for one loop, ${frames} frames at 30 fps`, async ({
    page,
  }) => {
    test.setTimeout(120_000)
    await page.setViewportSize({ width: 640, height: 400 })
    await openScene(page, route, { lang })
    const before = await inspect<{ state: unknown }>(page)
    const dialog = await openDialog(page, lang)
    const download = await downloadFrom(
      page,
      () => dialog.getByRole('button', { name: /WebM/ }).click(),
      100_000,
    )
    expect(download.suggestedFilename()).toMatch(new RegExp(`^${id}.*\\.webm$`))
    const duration = await clipDuration(page, await bytesOf(download))
    // The last frame ends at frames/30 s; a player may report the last frame's start instead (one frame less),
    // and WebM keeps times in whole milliseconds.
    expect(duration).toBeGreaterThanOrEqual((frames - 1) / 30 - 0.001)
    expect(duration).toBeLessThanOrEqual(frames / 30 + 0.001)
    // The scene is back as it was.
    await expect.poll(async () => (await inspect<{ state: unknown }>(page)).state).toEqual(before.state)
  })
}

test('#/gimbal: Cancel stops the clip, says so, saves nothing and puts the angles back', async ({ page }) => {
  await page.setViewportSize({ width: 640, height: 400 })
  await openScene(page, 'gimbal?angles=10,20,30', { lang: 'en' })
  const downloads: Download[] = []
  page.on('download', (download) => downloads.push(download))
  const dialog = await openDialog(page, 'en')
  await dialog.getByRole('button', { name: /WebM/ }).click()
  const progress = dialog.getByRole('progressbar')
  await expect.poll(async () => Number(await progress.getAttribute('value'))).toBeGreaterThan(2)
  await dialog.getByRole('button', { name: 'Cancel' }).click()
  await expect(dialog.getByRole('status')).toHaveText('Recording cancelled; nothing was saved.')
  await expect(progress).toBeHidden()
  expect(downloads).toEqual([])
  await expect.poll(async () => (await inspect<{ angles: number[] }>(page)).angles).toEqual([10, 20, 30])
})

test('#/moon: one view alone fills the figure', async ({ page }) => {
  await openScene(page, 'moon', { lang: 'en' })
  const dialog = await openDialog(page, 'en')
  const views = dialog.getByLabel('Views')
  // All four views, and each alone.
  await expect(views.locator('option')).toHaveCount(5)
  await views.selectOption({ index: 2 })
  const all = await decodePng(
    page,
    await bytesOf(await downloadFrom(page, () => dialog.getByRole('button', { name: /PNG/ }).click())),
  )
  expect([all.width, all.height]).toEqual([1920, 1080])
  expect(all.spread).toBeGreaterThan(5)
})

test('#/moon: a size the GPU cannot make is said in the dialog, and the view stays', async ({ page }) => {
  // A GPU whose largest drawing buffer is 2048 pixels wide: the browser gives less than asked for.
  await page.addInitScript(() => {
    const proto = WebGL2RenderingContext.prototype
    const width = Object.getOwnPropertyDescriptor(proto, 'drawingBufferWidth')!
    Object.defineProperty(proto, 'drawingBufferWidth', {
      get(this: WebGL2RenderingContext) {
        return Math.min(2048, width.get!.call(this) as number)
      },
    })
  })
  await openScene(page, 'moon', { lang: 'pl' })
  const downloads: Download[] = []
  page.on('download', (download) => downloads.push(download))
  const dialog = await openDialog(page, 'pl')
  await dialog.getByLabel('Rozmiar').first().selectOption('3840×2160')
  await dialog.getByRole('button', { name: /PNG/ }).click()
  await expect(dialog.getByRole('status')).toHaveText(
    'Karta graficzna nie utworzy obrazu 3840×2160. Wybierz mniejszy rozmiar.',
  )
  expect(downloads).toEqual([])
  await page.keyboard.press('Escape')
  expect(await pixelSpread(page, '.view', { center: true })).toBeGreaterThan(5)
})

// The scale's camera drifts (and its measured vertex error with it) unless drift=0.
for (const route of ['scale?drift=0', 'orthonormalization', 'euler', 'axis-angle', 'quaternions']) {
  const id = route.split('?')[0]
  test(`#/${id}: e opens the dialog; the CSV lists inspect()'s numbers, each under its path`, async ({
    page,
  }) => {
    await openScene(page, route, { lang: 'pl' })
    const shown = await inspect<unknown>(page)
    const dialog = await openDialog(page, 'pl')
    const download = await downloadFrom(page, () => dialog.getByRole('button', { name: /CSV/ }).click())
    const { header, raw, rows } = parseCsv((await bytesOf(download)).toString('utf8'), 'pl')
    expect(header).toEqual(['wielkość', 'wartość', 'jednostka'])
    expect(rows.length).toBeGreaterThan(3)
    const at = (path: string): unknown =>
      path.split('.').reduce<unknown>((value, key) => (value as Record<string, unknown>)?.[key], shown)
    raw.slice(1).forEach((row, i) => expect(rows[i][1], row[0]).toBe(at(row[0])))
    // A quantity named in degrees has the unit °.
    for (const row of raw.slice(1)) if (/Degrees(\.\d+)?$/.test(row[0])) expect(row[2], row[0]).toBe('°')
  })
}

test('#/scale: a scene without motion says so, and its WebM button is off', async ({ page }) => {
  await openScene(page, 'scale', { lang: 'en' })
  const dialog = await openDialog(page, 'en')
  await expect(dialog.getByText('This scene has no motion of its own to record.')).toBeVisible()
  await expect(dialog.getByRole('button', { name: /WebM/ })).toBeDisabled()
})

/** Opens `route` at 640×400, records its clip with the dialog's WebM button, and gives the file's duration in s. */
async function recordedClipSeconds(page: Page, route: string, lang: Lang, timeout: number): Promise<number> {
  await page.setViewportSize({ width: 640, height: 400 })
  await openScene(page, route, { lang })
  const dialog = await openDialog(page, lang)
  const download = await downloadFrom(
    page,
    () => dialog.getByRole('button', { name: /WebM/ }).click(),
    timeout,
  )
  return clipDuration(page, await bytesOf(download))
}

/**
 * A clip of `frames` frames at 30 fps lasts frames/30 s, or (frames − 1)/30 where the container's duration ends at
 * the last frame's timestamp; ±1 ms for WebM's millisecond timestamps.
 */
function expectClipOfFrames(duration: number, frames: number): void {
  expect(duration).toBeGreaterThanOrEqual((frames - 1) / 30 - 0.001)
  expect(duration).toBeLessThanOrEqual(frames / 30 + 0.001)
}

test('#/euler (pl): the clip is the build step by step, three steps of 1.6 s', async ({ page }) => {
  test.setTimeout(120_000)
  const duration = await recordedClipSeconds(page, 'euler', 'pl', 100_000)
  expectClipOfFrames(duration, 3 * 1.6 * 30)
})

test('#/quaternions (en): the clip is one full turn of θ at the player’s 45°/s, and the state comes back', async ({
  page,
}) => {
  test.setTimeout(180_000)
  const duration = await recordedClipSeconds(page, 'quaternions?part=algebra&thetaDeg=30', 'en', 160_000)
  expectClipOfFrames(duration, (360 / 45) * 30) // the lecture's full turn at LIMITS.playDegreesPerSecond
  // The part and θ as they were before the clip.
  const state = (await page.evaluate(() => window.animationLab?.inspect())) as {
    state: { part: string; thetaDegrees: number }
  }
  expect(state.state).toMatchObject({ part: 'algebra', thetaDegrees: 30 })
})
