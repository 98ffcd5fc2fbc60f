/**
 * An own path through the lecture (issue 25, src/tour/path.ts): `#/tour/1?path=…` plays the named steps in
 * order and keeps the path while walking it, old links still play the built-in tour, hostile paths get the
 * notice for bad addresses, the overview's editor picks, reorders and notes steps, and a path survives
 * link → JSON file → link. The presenter view shows the own notes.
 */
import { readFileSync } from 'node:fs'
import type { Page } from '@playwright/test'
import AxeBuilder from '@axe-core/playwright'
import { STEPS } from '../../src/tour/steps'
import { test, expect, screenshot } from './fixtures'

const TOTAL = STEPS.length
const byId = (id: string) => STEPS.find((step) => step.id === id)!

/** Waits until position n of the path is mounted: its band, the step's scene, the scene ready. */
async function atPosition(page: Page, n: number, id: string): Promise<void> {
  await page.waitForFunction(
    ({ n, scene }) =>
      document.querySelector<HTMLElement>('.tour-band')?.dataset.step === String(n) &&
      document.body.dataset.scene === scene &&
      document.body.dataset.ready === 'true',
    { n, scene: byId(id).scene },
  )
}

const THREE = ['slerp-vs-fixed', 'moon-float32', 'fixed-gimbal-lock'] as const

test('#/tour/1?path= with three ids plays them in that order, 1 / 3 … 3 / 3 with PageDown, the path kept', async ({
  page,
}) => {
  await page.goto(`./#/tour/1?path=${THREE.join(',')}&lang=pl`)
  for (const [i, id] of THREE.entries()) {
    await atPosition(page, i + 1, id)
    await expect(page.locator('.tour-counter')).toHaveText(`${i + 1} / 3`)
    await expect(page.locator('.tour-title')).toHaveText(byId(id).title.pl)
    await expect(page.locator('.tour-progress')).toHaveAttribute('aria-valuemax', '3')
    const hash = new URL(page.url()).hash
    expect(hash).toMatch(new RegExp(`^#/tour/${i + 1}\\?`))
    expect(new URLSearchParams(hash.split('?')[1]).get('path')).toBe(THREE.join(','))
    if (i < 2) await page.keyboard.press('PageDown')
  }
  // The end of the path is the end: PageDown stays, End and Home go to its ends.
  await expect(page.locator('.tour-next')).toBeDisabled()
  await page.keyboard.press('Home')
  await atPosition(page, 1, THREE[0])
  await page.keyboard.press('End')
  await atPosition(page, 3, THREE[2])
  await expect(page.locator('.notices')).toBeEmpty()
})

test('#/tour/9 still plays the built-in step 9, of all 50', async ({ page }) => {
  await page.goto('./#/tour/9?lang=en')
  await atPosition(page, 9, STEPS[8].id)
  await expect(page.locator('.tour-counter')).toHaveText(`9 / ${TOTAL}`)
  await expect(page.locator('.tour-title')).toHaveText(STEPS[8].title.en)
  await page.keyboard.press('PageDown')
  await atPosition(page, 10, STEPS[9].id)
  expect(new URL(page.url()).hash).not.toContain('path=')
})

for (const [name, query, plays, named] of [
  [
    'an unknown id',
    'path=moon-float32,no-such-step,scale-1000-km',
    ['moon-float32', 'scale-1000-km'],
    'path=no-such-step',
  ],
  [
    'markup as an id',
    `path=${encodeURIComponent('<img src=x onerror=alert(1)>')},moon-float32`,
    ['moon-float32'],
    'path=<img src=x onerror=alert…',
  ],
  ['a repeated id', 'path=moon-float32,moon-float32', ['moon-float32'], 'path=moon-float32'],
  [
    'a very long id',
    `path=${'x'.repeat(3000)},euler-rx-alpha`,
    ['euler-rx-alpha'],
    `path=${'x'.repeat(24)}…`,
  ],
  ['an empty path', 'path=', null, '(path)'],
  ['only commas', 'path=,,,', null, '(path)'],
  ['only unknown ids', 'path=__proto__,constructor,1e9', null, 'path=__proto__, path=constructor, path=1e9'],
  [
    'a note for no step of the path',
    'path=moon-float32&note=gone,s,hello',
    ['moon-float32'],
    'note=gone,s,hello',
  ],
] as const)
  test(`a path with ${name} gives the notice and plays ${plays ? 'without it' : 'the built-in tour'}`, async ({
    page,
  }) => {
    await page.goto(`./#/tour/1?${query}&lang=en`)
    const first = plays ? plays[0] : STEPS[0].id
    await atPosition(page, 1, first)
    await expect(page.locator('.notices .notice')).toContainText('Invalid parameters in the address (')
    await expect(page.locator('.notices .notice')).toContainText(named)
    await expect(page.locator('.tour-counter')).toHaveText(`1 / ${plays ? plays.length : TOTAL}`)
    // Nothing of the hostile value is rendered as markup, and the notice stays short.
    await expect(page.locator('.notices img')).toHaveCount(0)
    expect((await page.locator('.notices').innerText()).length).toBeLessThan(300)
    // The address now names only what plays, so a reload plays the same without the notice.
    const path = new URLSearchParams(new URL(page.url()).hash.split('?')[1] ?? '').get('path')
    expect(path).toBe(plays ? plays.join(',') : null)
    if (plays?.length === 2) {
      await page.keyboard.press('PageDown')
      await atPosition(page, 2, plays[1])
    }
  })

test('an address over the length limit gets the too-long notice and the built-in tour', async ({ page }) => {
  await page.goto(`./#/tour/1?path=${'moon-float32,'.repeat(400)}&lang=en`)
  await atPosition(page, 1, STEPS[0].id)
  await expect(page.locator('.notices')).toContainText('The address is too long')
  await expect(page.locator('.tour-counter')).toHaveText(`1 / ${TOTAL}`)
})

test('own notes: on screen in the band, presenter-only ones in the presenter view alone', async ({
  page,
  context,
}) => {
  const query = await openOwnPath(page, ['moon-float32', 'fixed-gimbal-lock'], {
    'moon-float32': 's,Zapytać, ile bitów ma float32.',
    'fixed-gimbal-lock': 'p,Najpierw niech zgadną.',
  })
  await expect(page.locator('.tour-own-note')).toContainText('Zapytać, ile bitów ma float32.')
  await page.keyboard.press('PageDown')
  await atPosition(page, 2, 'fixed-gimbal-lock')
  await expect(page.locator('.tour-own-note')).toHaveCount(0)
  await expect(page.locator('.tour-band')).not.toContainText('Najpierw niech zgadną.')

  const presenter = await context.newPage()
  query.set('presenter', '1')
  await presenter.goto(`./#/tour/2?${query}`)
  await presenter.waitForFunction(() => document.body.dataset.scene === 'tour-presenter')
  await expect(presenter.locator('.tour-presenter-counter')).toHaveText('2 / 2')
  await expect(presenter.locator('.tour-presenter-own-note')).toHaveText('Najpierw niech zgadną.')
  await expect(presenter.locator('.tour-presenter-notes-text')).toHaveText(byId('fixed-gimbal-lock').notes.pl)
  await expect(presenter.locator('.tour-presenter-next')).toHaveText('To ostatni krok.')
  // The presenter steps back: both windows follow the path's order, and the note for the screen shows here too.
  await presenter.keyboard.press('PageUp')
  await expect(presenter.locator('.tour-presenter-own-note')).toHaveText('Zapytać, ile bitów ma float32.')
  await atPosition(page, 1, 'moon-float32')
  await screenshot(presenter, 'tour-path-presenter-pl.png')
  await screenshot(page, 'tour-path-band-pl.png')
  // The main window takes another path (here the whole lecture): the presenter window takes it up too.
  await page.keyboard.press('g')
  await page.getByRole('button', { name: 'Własna ścieżka…' }).click()
  await page.getByRole('button', { name: 'Cały wykład' }).click()
  await atPosition(page, 1, STEPS[0].id)
  await expect(page.locator('.tour-counter')).toHaveText(`1 / ${TOTAL}`)
  await expect(presenter.locator('.tour-presenter-counter')).toHaveText(`1 / ${TOTAL}`)
  await expect(presenter.locator('.tour-presenter-own-note')).toBeHidden()
  expect(new URL(presenter.url()).hash).not.toContain('path=')
  await presenter.close()
})

/** Opens the overview's path editor. */
/**
 * Opens the tour in Polish at an own path (`path=` the ids) with own notes (`note=` id, then "s" on screen or "p"
 * presenter-only, then the text), at its first step; gives the address's query.
 */
async function openOwnPath(
  page: Page,
  ids: string[],
  notes: Record<string, string>,
): Promise<URLSearchParams> {
  const query = new URLSearchParams([
    ['path', ids.join(',')],
    ...Object.entries(notes).map(([id, note]) => ['note', `${id},${note}`]),
    ['lang', 'pl'],
  ])
  await page.goto(`./#/tour/1?${query}`)
  await atPosition(page, 1, ids[0])
  return query
}

async function openEditor(page: Page, name: string): Promise<void> {
  await page.keyboard.press('g')
  await page.getByRole('button', { name }).click()
  await expect(page.locator('.tour-path-editor')).toBeVisible()
}

test('the editor picks steps, reorders them by keyboard, buttons and drag, and plays them', async ({
  page,
}) => {
  await page.goto('./#/tour/1?lang=en')
  await atPosition(page, 1, STEPS[0].id)
  await openEditor(page, 'Own path…')
  await expect(page.getByRole('button', { name: 'Own path…' })).toHaveAttribute('aria-pressed', 'true')
  for (const id of ['moon-float64', 'scale-1000-km', 'euler-rx-alpha'])
    await page.getByRole('checkbox', { name: `Add to the path: ${byId(id).title.en}` }).check()
  const rows = page.locator('.tour-path-stop')
  const order = () => rows.evaluateAll((items) => items.map((item) => (item as HTMLElement).dataset.id))
  await expect(page.locator('.tour-path-count')).toHaveText('3 steps')
  expect(await order()).toEqual(['moon-float64', 'scale-1000-km', 'euler-rx-alpha'])

  // Alt+↑ in the last row's note: the row moves up, the focus stays in its note, and the move is announced.
  const rxNote = page.getByRole('textbox', {
    name: `Own note for the step: ${byId('euler-rx-alpha').title.en}`,
  })
  await rxNote.focus()
  await page.keyboard.type('Ask for the g key: typing stays in the note.')
  await page.keyboard.press('Alt+ArrowUp')
  await expect.poll(order).toEqual(['moon-float64', 'euler-rx-alpha', 'scale-1000-km'])
  await expect(page.locator('.tour-overview')).toBeVisible()
  await expect(
    page.getByRole('textbox', { name: `Own note for the step: ${byId('euler-rx-alpha').title.en}` }),
  ).toBeFocused()
  await expect(page.locator('.tour-path-editor [aria-live="polite"]').first()).toHaveText(
    `“${byId('euler-rx-alpha').title.en}”: position 2 of 3.`,
  )
  // The button by its accessible name.
  await page.getByRole('button', { name: `Move down: ${byId('moon-float64').title.en}` }).click()
  await expect.poll(order).toEqual(['euler-rx-alpha', 'moon-float64', 'scale-1000-km'])
  // Drag the last row by its handle onto the first.
  await rows.nth(2).locator('.tour-path-handle').dragTo(rows.nth(0))
  await expect.poll(order).toEqual(['scale-1000-km', 'euler-rx-alpha', 'moon-float64'])
  await page
    .getByRole('combobox', { name: `Where the note shows: ${byId('euler-rx-alpha').title.en}` })
    .selectOption('presenter')

  await page.getByRole('button', { name: 'Play this path' }).click()
  await atPosition(page, 1, 'scale-1000-km')
  await expect(page.locator('.tour-counter')).toHaveText('1 / 3')
  const params = new URLSearchParams(new URL(page.url()).hash.split('?')[1])
  expect(params.get('path')).toBe('scale-1000-km,euler-rx-alpha,moon-float64')
  expect(params.getAll('note')).toEqual(['euler-rx-alpha,p,Ask for the g key: typing stays in the note.'])
  await page.keyboard.press('PageDown')
  await atPosition(page, 2, 'euler-rx-alpha')
  await expect(page.locator('.tour-own-note')).toHaveCount(0) // for the presenter view only
  // The overview of a path lists the path, and jumps within it.
  await page.keyboard.press('g')
  await expect(page.locator('.tour-overview-step')).toHaveCount(3)
  await page.locator('.tour-overview-step[data-step="3"]').click()
  await atPosition(page, 3, 'moon-float64')
  expect(new URL(page.url()).hash).toContain('path=scale-1000-km,euler-rx-alpha,moon-float64')
})

test('an own path survives link → JSON file → link; a file that is not a path is refused beside the control', async ({
  page,
}, testInfo) => {
  const query = await openOwnPath(page, ['quat-hamilton-1843', 'moon-c-fresh-matrix', 'slerp-angle-wraps'], {
    'moon-c-fresh-matrix': 's,Ułamki, przecinki & znaki: 50% — ąęłńóśźż',
    'slerp-angle-wraps': 'p,Druga linia\nniżej',
  })
  await openEditor(page, 'Własna ścieżka…')
  const link = page.locator('.tour-path-link')
  await expect(link).toHaveValue(/#\/tour\/1\?path=quat-hamilton-1843,moon-c-fresh-matrix,slerp-angle-wraps/)
  const before = await link.inputValue()
  const paramsOf = (address: string) => [...new URLSearchParams(new URL(address).hash.split('?')[1])]
  expect(paramsOf(before)).toEqual(paramsOf(page.url()))
  await screenshot(page, 'tour-path-editor-pl-1280.png')

  const [download] = await Promise.all([
    page.waitForEvent('download'),
    page.getByRole('button', { name: 'Zapisz plik JSON' }).click(),
  ])
  const file = testInfo.outputPath('path.json')
  await download.saveAs(file)
  const text = readFileSync(file, 'utf8')
  const data = JSON.parse(text) as {
    format: string
    steps: { id: string; note?: { text: string; place: string } }[]
  }
  expect(data.format).toBe('animation-lab-tour-path')
  expect(data.steps.map((step) => step.id)).toEqual(query.get('path')!.split(','))
  expect(data.steps[1].note).toEqual({ text: 'Ułamki, przecinki & znaki: 50% — ąęłńóśźż', place: 'screen' })
  expect(data.steps[2].note).toEqual({ text: 'Druga linia\nniżej', place: 'presenter' })

  await page.getByRole('button', { name: 'Wyczyść wybór' }).click()
  await expect(page.locator('.tour-path-stop')).toHaveCount(0)
  await expect(link).toHaveValue('')
  const files = page.locator('.tour-path-file')
  await files.setInputFiles({ name: 'path.json', mimeType: 'application/json', buffer: Buffer.from(text) })
  await expect(page.locator('.tour-path-message')).toHaveText('Wczytano ścieżkę: 3 kroki.')
  await expect(link).toHaveValue(before)

  // Files that are not paths: each says so beside the control, and the path stays.
  for (const [content, message] of [
    ['to nie jest JSON', 'Ten plik nie jest plikiem JSON. Bieżąca ścieżka została bez zmian.'],
    ['{"steps": []}', 'Ten plik JSON nie jest ścieżką wykładu'],
    [
      JSON.stringify({ format: 'animation-lab-tour-path', version: 1, steps: [{ id: 'zniknął' }] }),
      'Żaden krok',
    ],
  ] as const) {
    await files.setInputFiles({
      name: 'bad.json',
      mimeType: 'application/json',
      buffer: Buffer.from(content),
    })
    await expect(page.locator('.tour-path-message')).toContainText(message)
    await expect(page.locator('.tour-path-message')).toHaveClass(/tour-path-problem/)
    await expect(link).toHaveValue(before)
    await expect(page.locator('.tour-path-stop')).toHaveCount(3)
  }

  // The link plays: the same address as before.
  await page.goto('./#/tour/5?lang=pl')
  await atPosition(page, 5, STEPS[4].id)
  await page.goto(before)
  await atPosition(page, 1, 'quat-hamilton-1843')
  await expect(page.locator('.tour-counter')).toHaveText('1 / 3')
  await page.keyboard.press('PageDown')
  await atPosition(page, 2, 'moon-c-fresh-matrix')
  await expect(page.locator('.tour-own-note')).toContainText('Ułamki, przecinki & znaki: 50% — ąęłńóśźż')
})

test('notes too long for an address: the editor says so beside the link, and the file still holds them', async ({
  page,
}) => {
  await page.goto('./#/tour/1?lang=en')
  await atPosition(page, 1, STEPS[0].id)
  await openEditor(page, 'Own path…')
  const ids = STEPS.slice(0, 12).map((step) => step.id)
  for (const id of ids)
    await page.getByRole('checkbox', { name: `Add to the path: ${byId(id).title.en}` }).check()
  const notes = page.locator('.tour-path-note')
  for (let i = 0; i < ids.length; i++) await notes.nth(i).fill('ż'.repeat(400))
  await expect(page.locator('.tour-path-message')).toContainText('The link would be too long')
  await expect(page.locator('.tour-path-link')).toHaveValue('')
  await expect(page.locator('.tour-path-link')).toHaveAttribute('aria-invalid', 'true')
  await expect(page.getByRole('button', { name: 'Play this path' })).toBeDisabled()
  await expect(page.getByRole('button', { name: 'Save JSON file' })).toBeEnabled()
  await notes.nth(0).fill('')
  for (let i = 1; i < ids.length; i++) await notes.nth(i).fill('short')
  await expect(page.locator('.tour-path-message')).toBeEmpty()
  await expect(page.locator('.tour-path-link')).toHaveValue(/path=/)
})

for (const [width, height] of [
  [1280, 720],
  [1024, 768],
] as const)
  for (const lang of ['pl', 'en'] as const)
    test(`the editor fits ${width}×${height} in ${lang}`, async ({ page }) => {
      await page.setViewportSize({ width, height })
      await page.goto(
        `./#/tour/1?path=moon-float32,fixed-gimbal-lock,slerp-vs-fixed&note=moon-float32,s,Notatka&lang=${lang}`,
      )
      await atPosition(page, 1, 'moon-float32')
      await openEditor(page, lang === 'pl' ? 'Własna ścieżka…' : 'Own path…')
      const dialog = (await page.locator('.tour-overview').boundingBox())!
      for (const selector of ['.tour-path-editor', '.tour-path-picker', '.tour-path-play', '.tour-path-link'])
        await expect(page.locator(selector)).toBeInViewport()
      const editor = (await page.locator('.tour-path-editor').boundingBox())!
      expect(editor.x + editor.width).toBeLessThanOrEqual(dialog.x + dialog.width + 1)
      await screenshot(page, `tour-path-editor-${lang}-${width}x${height}.png`)
    })

test('on a phone the path goes under the list, nothing wider than the dialog', async ({ page }) => {
  await page.setViewportSize({ width: 390, height: 844 })
  await page.goto('./#/tour/1?path=moon-float32,fixed-gimbal-lock&note=moon-float32,p,Notatka&lang=pl')
  await atPosition(page, 1, 'moon-float32')
  await openEditor(page, 'Własna ścieżka…')
  const picker = (await page.locator('.tour-path-picker').boundingBox())!
  const editor = (await page.locator('.tour-path-editor').boundingBox())!
  expect(editor.y).toBeGreaterThanOrEqual(picker.y + picker.height - 1)
  const overflowing = await page
    .locator('.tour-overview-head, .tour-overview-body, .tour-path-editor, .tour-path-stop')
    .evaluateAll((items) =>
      items.filter((item) => item.scrollWidth > item.clientWidth + 1).map((item) => item.className),
    )
  expect(overflowing).toEqual([])
  const play = page.getByRole('button', { name: 'Odtwórz ścieżkę' })
  await play.scrollIntoViewIfNeeded()
  await expect(play).toBeInViewport()
  await screenshot(page, 'tour-path-editor-pl-390x844.png')
  await play.click()
  await atPosition(page, 1, 'moon-float32')
})

for (const lang of ['pl', 'en'] as const)
  test(`the path editor has no axe violations (${lang})`, async ({ page }) => {
    await page.goto(`./#/tour/1?path=moon-float32,fixed-gimbal-lock&note=moon-float32,p,Notatka&lang=${lang}`)
    await atPosition(page, 1, 'moon-float32')
    await openEditor(page, lang === 'pl' ? 'Własna ścieżka…' : 'Own path…')
    const results = await new AxeBuilder({ page }).include('.tour-overview').analyze()
    expect(
      results.violations.map((v) => `${v.id}: ${v.nodes.map((n) => n.target.join(' ')).join(', ')}`),
    ).toEqual([])
  })
