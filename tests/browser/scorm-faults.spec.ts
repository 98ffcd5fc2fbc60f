/**
 * Issue 28: the student's work and grade are never lost, and a failed save is said out loud.
 *
 * The built orientation package (dist-scorm/, unzipped) runs under the fake SCORM 1.2 LMS of
 * tests/scorm/fake-lms.ts, over three sessions for each fault mode: a good one (the first
 * exercise solved), a faulty one (the second solved), a good one again. Each session checks what the
 * student sees (the role="alert" notices and the connection beside the score), what this browser
 * keeps in localStorage, and what the LMS holds. Then the plain app with full and blocked storage.
 */
import { mkdtemp, mkdir, readFile, rm, writeFile } from 'node:fs/promises'
import { tmpdir } from 'node:os'
import { dirname, join } from 'node:path'
import type { Frame, Page } from '@playwright/test'
import { readZip } from '../../scripts/zip'
import { installFakeLms, type FakeRecord, type FaultMode } from '../scorm/fake-lms'
import { test, expect, openScene } from './fixtures'
import { startStaticServer, type StaticServer } from './static-server'

const PACKAGE = join(process.env.SCORM_DIR ?? 'dist-scorm', 'animation-lab-orientation.zip')
const ITEMS = ['axis-angle', 'quaternions', 'interpolation']

/** `?mode=…&student=…&language=…`: the fake LMS on this page, the package in a frame (or a popup for 'opener'). */
const LMS_PAGE = `<!doctype html><title>LMS</title>
<script src="/fake-lms.js"></script>
<script>
  const params = new URLSearchParams(location.search)
  const mode = params.get('mode')
  installFakeLms(window, { mode, student: params.get('student'), language: params.get('language') || '' })
  if (mode === 'opener') window.open('index.html', 'sco', 'width=1200,height=850')
  else document.write('<iframe id="sco" src="index.html" width="1200" height="850"></iframe>')
</script>`

let folder: string
let lms: StaticServer

test.beforeAll(async () => {
  folder = await mkdtemp(join(tmpdir(), 'animation-lab-scorm-faults-'))
  for (const entry of readZip(await readFile(PACKAGE))) {
    const path = join(folder, entry.name)
    await mkdir(dirname(path), { recursive: true })
    await writeFile(path, entry.data)
  }
  lms = await startStaticServer(folder, {
    '/lms.html': LMS_PAGE,
    '/fake-lms.js': `window.installFakeLms = ${String(installFakeLms)}`,
  })
})

test.afterAll(async () => {
  await lms.close()
  await rm(folder, { recursive: true, force: true })
})

interface Session {
  frame: Frame
  /** The page whose window holds the LMS (and its records). */
  lmsPage: Page
}

async function launch(page: Page, mode: FaultMode, extra = ''): Promise<Session> {
  const popup = mode === 'opener' ? page.waitForEvent('popup') : null
  await page.goto(`${lms.origin}/lms.html?mode=${mode}&student=alice${extra}`)
  const frame = popup ? (await popup).mainFrame() : page.frame({ url: /index\.html/ })!
  await frame.waitForFunction(
    () => document.body.dataset.ready === 'true' && document.querySelector('.exercise-answers input'),
  )
  return { frame, lmsPage: page }
}

async function openItem(frame: Frame, index: number): Promise<void> {
  // The package opens on the first exercise not yet solved: that one may be shown already.
  if ((await frame.locator('.assignment-items a').nth(index).getAttribute('aria-current')) === 'step') return
  await frame.evaluate(() => delete document.body.dataset.ready)
  await frame.locator('.assignment-items a').nth(index).click()
  await frame.waitForFunction(
    (scene) =>
      document.body.dataset.scene === scene &&
      document.body.dataset.ready === 'true' &&
      document.querySelector('.exercise-answers input') &&
      window.animationLab?.exercise(),
    ITEMS[index],
  )
}

async function solve(frame: Frame): Promise<void> {
  const shown = (await frame.evaluate(() => window.animationLab?.exercise())) as {
    expected: Record<string, number>
  }
  const values = Object.values(shown.expected)
  const fields = frame.locator('.exercise-answers input')
  for (const [i, value] of values.entries()) await fields.nth(i).fill(String(value))
  await fields.last().press('Enter')
  await expect(frame.locator('.exercise-feedback')).toHaveText(/Dobrze|Correct/)
}

/** The LMS's record of alice, and the exercises solved in its suspend_data. */
async function lmsHolds(session: Session): Promise<{ record: FakeRecord; solved: string[] }> {
  const record = await session.lmsPage.evaluate(
    () => JSON.parse(localStorage.getItem('fake-lms:alice') ?? 'null') as FakeRecord,
  )
  let solved: string[] = []
  try {
    const records = JSON.parse(record.suspend_data) as Record<string, { correct?: boolean }>
    solved = Object.keys(records).filter((key) => records[key].correct)
  } catch {
    solved = []
  }
  return { record, solved: solved.map((key) => key.split(':')[0]).sort() }
}

/** The scenes with a solved record in this browser's copies (every student key of the package). */
async function browserHolds(frame: Frame): Promise<string[]> {
  return frame.evaluate(() => {
    const solved = new Set<string>()
    for (let i = 0; i < localStorage.length; i++) {
      const key = localStorage.key(i)!
      if (!key.startsWith('animation-lab:scorm:')) continue
      const records = JSON.parse(localStorage.getItem(key)!) as Record<string, { correct?: boolean }>
      for (const [variant, work] of Object.entries(records))
        if (work.correct) solved.add(variant.split(':')[0])
    }
    return [...solved].sort()
  })
}

const alerts = (frame: Frame) => frame.locator('.assignment-notices [role="alert"]')
const connection = (frame: Frame) => frame.locator('.assignment-connection')

interface Expectation {
  /** The notice(s) shown in the faulty session (Polish: the package is built in Polish). */
  notice: RegExp[]
  /** When the notice shows: at launch, or after the check. */
  after: 'launch' | 'check'
  /** The second exercise's variant is this browser's own (student id unreadable): the third session has another. */
  ownVariant?: boolean
  /** The LMS had both exercises by the end of the faulty session. */
  lmsTookIt?: boolean
}

const MODES: Record<Exclude<FaultMode, 'good'>, Expectation> = {
  'read-throws-once': {
    notice: [/Nie udało się odczytać pracy zapisanej w kursie \(wyjątek\)/],
    after: 'launch',
    lmsTookIt: true,
  },
  'read-throws-always': {
    notice: [
      /Nie udało się odczytać identyfikatora studenta/,
      /Nie udało się odczytać pracy zapisanej w kursie/,
    ],
    after: 'launch',
    ownVariant: true,
  },
  'write-false': { notice: [/Kurs nie zapisał wyniku \(błąd 101\)/], after: 'check' },
  'write-throws': { notice: [/Kurs nie zapisał wyniku \(wyjątek\)/], after: 'check' },
  'error-405': { notice: [/Kurs nie zapisał wyniku \(błąd 405\)/], after: 'check' },
  'no-api': { notice: [/Brak połączenia z kursem/], after: 'launch', ownVariant: true },
  opener: { notice: [], after: 'launch', lmsTookIt: true },
  garbage: {
    notice: [/Kurs przechowuje zapis, którego ta strona nie umie odczytać \(znaków: 30\)/],
    after: 'launch',
  },
  huge: { notice: [/nie umie odczytać \(znaków: 1\D?048\D?576\)/], after: 'launch' },
  'no-student-id': {
    notice: [/Nie udało się odczytać identyfikatora studenta \(błąd 101\)/],
    after: 'launch',
    ownVariant: true,
    lmsTookIt: true,
  },
}

for (const [mode, expected] of Object.entries(MODES) as [Exclude<FaultMode, 'good'>, Expectation][])
  test(`good → ${mode} → good: the student is told, and nothing is lost`, async ({ page }) => {
    test.setTimeout(240_000) // three launches of the package, on a shared machine
    // Session 1, a good LMS: the first exercise solved, saved to the course.
    const first = await launch(page, 'good')
    await expect(alerts(first.frame)).toHaveCount(0)
    await expect(connection(first.frame)).toHaveText('zapisano w kursie')
    await solve(first.frame)
    await expect.poll(async () => (await lmsHolds(first)).solved).toEqual(['axis-angle'])
    const grade = (await lmsHolds(first)).record.score_raw
    expect(Number(grade)).toBe(33) // 1 of 3: round(100 / 3)

    // Session 2, the fault.
    const faulty = await launch(page, mode)
    if (expected.after === 'launch') {
      for (const [i, notice] of expected.notice.entries())
        await expect(alerts(faulty.frame).nth(i)).toHaveText(notice)
      await expect(alerts(faulty.frame)).toHaveCount(expected.notice.length)
    }
    if (mode === 'opener') await expect(connection(faulty.frame)).toHaveText('zapisano w kursie')
    else if (expected.after === 'launch' && mode !== 'read-throws-once' && mode !== 'no-student-id')
      await expect(connection(faulty.frame)).toHaveText(/^nie zapisano: /)
    // The first exercise is shown solved unless this visit has variants of its own.
    await expect(faulty.frame.locator('.assignment-items a').first()).toContainText(
      expected.ownVariant ? /ćwiczenie 1$/ : '✓',
    )
    await openItem(faulty.frame, 1)
    await solve(faulty.frame)
    await expect(faulty.frame.locator('.assignment-items a').nth(1)).toContainText('✓')
    if (expected.after === 'check') {
      await expect(alerts(faulty.frame)).toHaveText(expected.notice)
      await expect(connection(faulty.frame)).toHaveText(/^nie zapisano: kurs odmówił zapisu/)
    }
    // Kept in this browser at once, whatever the LMS did.
    expect(await browserHolds(faulty.frame)).toEqual(['axis-angle', 'quaternions'])
    // The LMS still holds session 1 (and, where it took the save, session 2), and the grade is not lower.
    const during = await lmsHolds(faulty)
    expect(during.solved).toEqual(expected.lmsTookIt ? ['axis-angle', 'quaternions'] : ['axis-angle'])
    expect(Number(during.record.score_raw)).toBeGreaterThanOrEqual(Number(grade))

    // Session 3, a good LMS again (a reload: session 2 ends with pagehide).
    const after = await launch(page, 'good')
    await expect(alerts(after.frame)).toHaveCount(0)
    await expect(after.frame.locator('.assignment-items a').first()).toContainText('✓')
    if (expected.ownVariant) {
      // The second exercise was solved in this browser's own variant: kept there, not merged into alice's.
      await expect(after.frame.locator('.assignment-items a').nth(1)).not.toContainText('✓')
      expect(await browserHolds(after.frame)).toEqual(['axis-angle', 'quaternions'])
      // The LMS holds it too where it took the save (every variant it held is kept in suspend_data).
      await expect
        .poll(async () => (await lmsHolds(after)).solved)
        .toEqual(expected.lmsTookIt ? ['axis-angle', 'quaternions'] : ['axis-angle'])
    } else {
      await expect(after.frame.locator('.assignment-items a').nth(1)).toContainText('✓')
      // What the LMS missed is sent at launch.
      await expect.poll(async () => (await lmsHolds(after)).solved).toEqual(['axis-angle', 'quaternions'])
      await expect.poll(async () => (await lmsHolds(after)).record.score_raw).toBe('67')
      await expect(connection(after.frame)).toHaveText('zapisano w kursie')
    }
  })

test('the language: the LMS’s preference first, then the package’s (Polish)', async ({ page }) => {
  const english = await launch(page, 'good', '&language=en-GB')
  await expect(english.frame.locator('html')).toHaveAttribute('lang', 'en')
  await expect(connection(english.frame)).toHaveText('saved to the course')
  const polish = await launch(page, 'good')
  await expect(polish.frame.locator('html')).toHaveAttribute('lang', 'pl')
})

test('in an assignment neither the worked solution nor another variant is offered', async ({ page }) => {
  const { frame } = await launch(page, 'good')
  await expect(frame.locator('.exercise-answers')).toBeVisible()
  await expect(frame.locator('.exercise-solution')).toHaveCount(0)
  await expect(frame.locator('.exercise-variant button', { hasText: 'Inny wariant' })).toHaveCount(0)
})

test('the SCORM notices, in Polish and in English', async ({ page }) => {
  for (const [language, lang, text] of [
    ['', 'pl', 'Kurs przechowuje zapis'],
    ['&language=en', 'en', 'The course holds a saved record'],
  ]) {
    const { frame } = await launch(page, 'garbage', language)
    await expect(alerts(frame)).toHaveCount(1)
    await expect(alerts(frame)).toContainText(text)
    await expect(connection(frame)).toHaveText(lang === 'pl' ? /^nie zapisano: / : /^not saved: /)
    await frame.evaluate(() => window.scrollTo(0, 0))
    await page.setViewportSize({ width: 1240, height: 900 })
    await page.screenshot({ path: `test-results/scorm-notices-${lang}.png` })
  }
})

/** Fills this origin's localStorage to its quota (before the app runs), as a full disk would. */
function fillStorage(): void {
  if (sessionStorage.getItem('filled')) return
  sessionStorage.setItem('filled', '1')
  let size = 1 << 20
  for (let i = 0; size >= 1; i++) {
    try {
      localStorage.setItem(`filler-${i}`, 'x'.repeat(size))
    } catch {
      size = Math.floor(size / 2)
    }
  }
}

function blockStorage(): void {
  Object.defineProperty(window, 'localStorage', {
    get() {
      throw new DOMException('The operation is insecure.', 'SecurityError')
    },
  })
}

for (const [name, script] of [
  ['full', fillStorage],
  ['blocked', blockStorage],
] as const)
  test(`outside an LMS, with ${name} storage, a check gives a notice and the answers can be downloaded`, async ({
    page,
  }) => {
    await page.addInitScript(script)
    await openScene(page, 'axis-angle?exercise=1&seed=12')
    const panel = page.locator('.exercises')
    await expect(panel.locator('.exercise-storage-notice')).toBeHidden()
    const input = panel.locator('.exercise-answers input').first()
    await input.fill('1,5')
    await input.press('Enter')
    const notice = panel.locator('.exercise-storage-notice[role="alert"]')
    await expect(notice).toContainText('storage full or blocked')
    const download = page.waitForEvent('download')
    await notice.getByRole('link', { name: 'Download the answers (JSON)' }).click()
    const file = await (await download).path()
    const saved = JSON.parse(await readFile(file, 'utf8')) as {
      work: Record<string, { answers: Record<string, string>; attempts: number }>
    }
    expect(Object.values(saved.work['axis-angle:1:12'].answers)).toContain('1,5')
    expect(saved.work['axis-angle:1:12'].attempts).toBe(1)
    // The work stays in memory for this visit: another exercise and back, and it is there.
    await panel.getByRole('button', { name: /^Exercise 2/ }).click()
    await panel.getByRole('button', { name: /^Exercise 1/ }).click()
    await expect(panel.locator('.exercise-answers input').first()).toHaveValue('1,5')
  })
