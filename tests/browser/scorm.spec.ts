/**
 * A SCORM package in a real SCORM 1.2 run-time: scorm-again's Scorm12API on an LMS page that
 * loads the built package (dist-scorm/*.zip, unzipped here) in a frame, both served from one
 * static server on 127.0.0.1 (an LMS serves its packages from its own origin).
 */
import { mkdtemp, mkdir, readFile, rm, writeFile } from 'node:fs/promises'
import { tmpdir } from 'node:os'
import { dirname, join } from 'node:path'
import type { Frame, Page } from '@playwright/test'
import { readZip } from '../../scripts/zip'
import { test, expect } from './fixtures'
import { startStaticServer, type StaticServer } from './static-server'

const PACKAGE = join(process.env.SCORM_DIR ?? 'dist-scorm', 'animation-lab-orientation.zip')
const ITEMS = [
  { scene: 'axis-angle', exercise: 1 },
  { scene: 'quaternions', exercise: 1 },
  { scene: 'interpolation', exercise: 2 },
]

/**
 * The LMS: `?student=` names the learner, `?api=throw|false` breaks the run-time. Each commit is
 * kept in localStorage per student and loaded back on the next launch, as an LMS keeps its records.
 */
const LMS_PAGE = `<!doctype html><title>LMS</title>
<script src="/scorm12.min.js"></script>
<script>
  const params = new URLSearchParams(location.search)
  const student = params.get('student') || 'nobody'
  const key = 'lms:' + student
  window.commits = []
  const saved = JSON.parse(localStorage.getItem(key) || 'null')
  const api = new Scorm12API({ logLevel: 5, autocommit: false })
  api.loadFromJSON({
    core: { student_id: student, student_name: student, lesson_status: saved ? saved.status : 'not attempted' },
    suspend_data: saved ? saved.suspend : '',
  })
  api.on('LMSCommit', () => {
    const record = { status: api.cmi.core.lesson_status, raw: api.cmi.core.score.raw, suspend: api.cmi.suspend_data }
    localStorage.setItem(key, JSON.stringify(record))
    window.commits.push(record)
  })
  api.on('LMSFinish', () => localStorage.setItem('finished:' + student, String(Date.now())))
  const broken = params.get('api')
  const fail = broken === 'throw' ? () => { throw new Error('LMS down') } : () => 'false'
  window.API = broken
    ? { LMSInitialize: fail, LMSFinish: fail, LMSGetValue: fail, LMSSetValue: fail, LMSCommit: fail, LMSGetLastError: () => '101' }
    : api
</script>
<iframe id="sco" src="index.html" width="1200" height="850"></iframe>`

let folder: string
let lms: StaticServer

test.beforeAll(async () => {
  folder = await mkdtemp(join(tmpdir(), 'animation-lab-scorm-'))
  const entries = readZip(await readFile(PACKAGE))
  expect(entries.map((e) => e.name)).toContain('imsmanifest.xml')
  for (const entry of entries) {
    const path = join(folder, entry.name)
    await mkdir(dirname(path), { recursive: true })
    await writeFile(path, entry.data)
  }
  const runtime = await readFile(join('node_modules', 'scorm-again', 'dist', 'scorm12.min.js'))
  lms = await startStaticServer(folder, { '/lms.html': LMS_PAGE, '/scorm12.min.js': runtime })
})

test.afterAll(async () => {
  await lms.close()
  await rm(folder, { recursive: true, force: true })
})

interface Commit {
  status: string
  raw: string
  suspend: string
}

async function launch(page: Page, query: string): Promise<Frame> {
  await page.goto(`${lms.origin}/lms.html?${query}`)
  const frame = page.frame({ url: /index\.html/ })!
  await frame.waitForFunction(
    () => document.body.dataset.ready === 'true' && document.querySelector('.exercise-answers input'),
  )
  return frame
}

/** The seed the package opened each exercise with, walking the assignment bar. */
async function currentSeed(frame: Frame): Promise<number> {
  return Number(new URLSearchParams(new URL(frame.url()).hash.split('?')[1]).get('seed'))
}

async function openItem(frame: Frame, index: number): Promise<void> {
  // The link may lead to the scene already shown: clear the ready mark, so the wait sees the new mount.
  await frame.evaluate(() => delete document.body.dataset.ready)
  await frame.locator('.assignment-items a').nth(index).click()
  await frame.waitForFunction(
    (scene) =>
      document.body.dataset.scene === scene &&
      document.body.dataset.ready === 'true' &&
      document.querySelector('.exercise-answers input') &&
      window.animationLab?.exercise(),
    ITEMS[index].scene,
  )
}

/** Answers the open exercise: the right values, or 999 in every field. */
async function answer(frame: Frame, right: boolean): Promise<void> {
  const shown = (await frame.evaluate(() => window.animationLab?.exercise())) as {
    expected: Record<string, number>
  }
  const values = Object.values(shown.expected)
  const fields = frame.locator('.exercise-answers input')
  await expect(fields).toHaveCount(values.length)
  for (const [i, value] of values.entries()) await fields.nth(i).fill(right ? String(value) : '999')
  await fields.last().press('Enter')
  await expect(frame.locator('.exercise-feedback')).toHaveText(right ? /Correct|Dobrze/ : /Not yet|Jeszcze/)
}

async function commits(page: Page): Promise<Commit[]> {
  return page.evaluate(() => (window as unknown as { commits: Commit[] }).commits)
}

test('wrong answers score 0, right ones 100 and passed; a reload restores the progress', async ({ page }) => {
  const frame = await launch(page, 'student=alice')
  await expect(frame.locator('.assignment-bar')).toBeVisible()
  for (let i = 0; i < ITEMS.length; i++) {
    await openItem(frame, i)
    await answer(frame, false)
  }
  await expect.poll(async () => (await commits(page)).at(-1)).toMatchObject({ raw: '0', status: 'failed' })

  for (let i = 0; i < ITEMS.length; i++) {
    await openItem(frame, i)
    await answer(frame, true)
    if (i < ITEMS.length - 1) expect((await commits(page)).at(-1)?.status).toBe('failed') // every exercise checked, not all right yet
  }
  await expect.poll(async () => (await commits(page)).at(-1)).toMatchObject({ raw: '100', status: 'passed' })
  const last = (await commits(page)).at(-1)!
  expect(Object.keys(JSON.parse(last.suspend))).toHaveLength(ITEMS.length)
  expect(last.suspend.length).toBeLessThanOrEqual(4096)

  expect(await page.evaluate(() => localStorage.getItem('finished:alice'))).toBeNull()
  // Back the next day: the LMS hands suspend_data back, and the work is there.
  const again = await launch(page, 'student=alice')
  // Leaving the page finished the session (LMSFinish on pagehide).
  expect(await page.evaluate(() => localStorage.getItem('finished:alice'))).not.toBeNull()
  await expect(again.locator('.assignment-items a')).toHaveCount(ITEMS.length)
  for (let i = 0; i < ITEMS.length; i++)
    await expect(again.locator('.assignment-items a').nth(i)).toContainText('✓')
  await openItem(again, 0)
  await expect(again.locator('.exercise-feedback')).toHaveText(/Correct|Dobrze/)
  await expect(again.locator('.exercise-answers input').first()).not.toHaveValue('')
  await expect(again.locator('.assignment-score')).toContainText('100%')
})

test('each student has a variant of their own, the same one every time', async ({ page }) => {
  const seeds: Record<string, number[]> = {}
  for (const student of ['alice', 'bob', 'alice']) {
    const frame = await launch(page, `student=${student}`)
    const list: number[] = []
    for (let i = 0; i < ITEMS.length; i++) {
      await openItem(frame, i)
      list.push(await currentSeed(frame))
    }
    if (seeds[student]) expect(list).toEqual(seeds[student])
    seeds[student] = list
  }
  expect(seeds.alice).not.toEqual(seeds.bob)
  expect(seeds.alice.some((seed, i) => seed !== seeds.bob[i])).toBe(true)
})

for (const broken of ['throw', 'false'])
  test(`an LMS API that answers ${broken === 'throw' ? 'by throwing' : "'false'"} leaves the exercises working locally`, async ({
    page,
  }) => {
    const frame = await launch(page, `student=carol&api=${broken}`)
    await expect(frame.locator('.assignment-notice')).toBeVisible()
    await answer(frame, true)
    await expect(frame.locator('.assignment-items a').first()).toContainText('✓')
    expect(await commits(page)).toEqual([])
    await launch(page, `student=carol&api=${broken}`)
    // The page opens the next exercise not yet solved; the solved one is kept in this browser.
    const kept = page.frame({ url: /index\.html/ })!
    await expect(kept.locator('.assignment-items a').first()).toContainText('✓')
    await openItem(kept, 0)
    await expect(kept.locator('.exercise-feedback')).toHaveText(/Correct|Dobrze/)
  })
