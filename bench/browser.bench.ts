/**
 * Load, first frame and frame cost of every scene, against a hello-cube three.js page built with the
 * same vite in the same run (bench/hello-cube). Everything is measured side by side in this one run;
 * read the ratios, not the milliseconds (software GL varies by up to 50% between runs).
 *
 * Load and first frame are measured on the users' build (`vite build`, as dist/), which has no test hook:
 * it marks its first frame with `performance.mark('first-frame')`, and so does the hello cube. Frame cost
 * needs the hook (renderNow, gl), so it is measured on the test build (`vite build --mode test`, as
 * dist-test/: the same app plus window.animationLab). The table says which build each column comes from.
 *
 * - Load: every JavaScript file the browser really fetched before the first frame with a view (its
 *   Resource Timing entry ends before the 'first-frame' mark), gzipped. Chunks that arrive later (panels,
 *   formulas, plots, exercises) do not count; chunks that arrive earlier count whatever a manifest says.
 * - First frame: the 'first-frame' mark's time (the first frame drawn with a view), after a fresh load.
 * - Frame cost: renderNow() + a 1-pixel readPixels (which waits for the GPU), with the scene playing
 *   where it can (space), at 1280×720 and in lecture mode at 1920×1080, against the cube's frame measured just
 *   before and just after the scene (their mean; the table's cube row is the median of all), in
 *   FRAME_COST_ROUNDS interleaved rounds, of which the round with the median ratio is reported (this part of
 *   the run takes that many times as long). A scene with a round that drew no view is reported as such: it
 *   cannot be compared.
 *
 * The table also gives the draw calls, triangles and line segments of a 1280×720 frame and the number of shader
 * programs: software GL's cost grows with pixels × MSAA samples, vertices and draw calls (an instanced draw
 * counts as one call here but costs SwiftShader a draw per instance: see src/render/wide-line.ts).
 *
 * - Tour steps: each of the tour's steps opened directly in the users' build, the time from the navigation to its
 *   final content (the page marked ready, and no progress veil left over a view), against 2 s.
 * - SCORM zips: the packages made from the users' build (scripts/build-scorm.ts), against 0.8 MB each.
 *
 * At the end one table gives, per scene and measure, the goal, the ratio and pass or fail.
 */
import { spawn, execFileSync, type ChildProcess } from 'node:child_process'
import { existsSync, mkdtempSync, readFileSync, readdirSync, statSync } from 'node:fs'
import { tmpdir } from 'node:os'
import { join } from 'node:path'
import { gzipSync } from 'node:zlib'
import { chromium, type Page } from '@playwright/test'
import { CHROMIUM_ARGS, findChromium } from '../tests/browser/chromium'
import { SCENE_IDS } from '../tests/browser/scene-ids'
import { STEPS } from '../src/tour/steps'

const APP_PORT = 4391
const CUBE_PORT = 4392
const TEST_APP_PORT = 4393
const FIRST_FRAME_RUNS = 5
const FRAMES = 40
/** Interleaved rounds of every scene's frame cost; the median ratio is reported (see costsAt). */
const FRAME_COST_ROUNDS = 3
/** Where a scene's first part has no 3D view, the bench opens the part that has one. */
const ROUTE: Record<string, string> = { quaternions: 'quaternions?part=rotation' }
/** Issue 27's goals: ratios to the hello cube, a tour step's final content in ms, a SCORM zip in bytes (0.8 MB). */
const GOALS = { load: 1.2, firstFrame: 1.5, frame: 2, tourStepMs: 2000, zipBytes: 800_000 } as const

const work = mkdtempSync(join(tmpdir(), 'animation-lab-bench-'))
const appDir = join(work, 'app')
const testAppDir = join(work, 'app-test')
const cubeDir = join(work, 'cube')
const vite = (args: string[]): void => {
  execFileSync('npx', ['vite', 'build', ...args, '--logLevel', 'warn'], { stdio: 'inherit' })
}
vite(['--outDir', appDir, '--emptyOutDir'])
vite(['--mode', 'test', '--outDir', testAppDir, '--emptyOutDir'])
vite(['bench/hello-cube', '--outDir', cubeDir, '--base', './', '--emptyOutDir'])
// The SCORM packages of this same users' build, as an LMS gets them.
const scormDir = join(work, 'scorm')
execFileSync('npx', ['tsx', 'scripts/build-scorm.ts'], {
  stdio: 'ignore',
  env: { ...process.env, APP_DIR: appDir, SCORM_OUT_DIR: scormDir },
})
const zips = readdirSync(scormDir)
  .filter((name) => name.endsWith('.zip'))
  .map((name) => ({ name, bytes: statSync(join(scormDir, name)).size }))

const gzipCache = new Map<string, number>()
/** The gzipped size of a built file, by the path of its URL. */
function gzipBytes(dir: string, url: string): number {
  const path = join(dir, decodeURIComponent(new URL(url).pathname))
  if (!existsSync(path)) return 0
  if (!gzipCache.has(path)) gzipCache.set(path, gzipSync(readFileSync(path)).length)
  return gzipCache.get(path)!
}

function serve(dir: string, port: number): ChildProcess {
  // Its own process group, killed as a group when the bench ends.
  return spawn(
    'npx',
    [
      'vite',
      'preview',
      '--outDir',
      dir,
      '--host',
      '127.0.0.1',
      '--port',
      String(port),
      '--strictPort',
      '--bypass-lock',
    ],
    { detached: true, stdio: 'ignore' },
  )
}
const servers = [serve(appDir, APP_PORT), serve(cubeDir, CUBE_PORT), serve(testAppDir, TEST_APP_PORT)]
const stopServers = (): void => {
  for (const server of servers) {
    try {
      process.kill(-server.pid!, 'SIGTERM')
    } catch {
      // already gone
    }
  }
}
process.on('exit', stopServers)

async function waitForServer(port: number): Promise<void> {
  for (let i = 0; i < 100; i++) {
    try {
      if ((await fetch(`http://127.0.0.1:${port}/`)).ok) return
    } catch {
      // not up yet
    }
    await new Promise((r) => setTimeout(r, 200))
  }
  throw new Error(`preview server on ${port} did not start`)
}

/** The item whose key is the median (the upper middle one of an even count). */
const medianBy = <T>(items: readonly T[], key: (item: T) => number): T =>
  [...items].sort((a, b) => key(a) - key(b))[Math.floor(items.length / 2)]
const median = (values: number[]): number => medianBy(values, (value) => value)

/** Waits for the first frame with a view: the User Timing mark every build sets (src/render/renderer.ts). */
async function drawn(page: Page): Promise<void> {
  await page.waitForFunction(
    () => performance.getEntriesByName('first-frame', 'mark').length > 0,
    undefined,
    {
      timeout: 60_000,
    },
  )
}

/** A fresh load: the first frame's time, and the gzipped JavaScript fetched before it. */
async function firstFrame(page: Page, url: string, dir: string): Promise<{ ms: number; kb: number }> {
  await page.goto('about:blank')
  await page.goto(url)
  await drawn(page)
  const { at, scripts } = await page.evaluate(() => {
    const at = performance.getEntriesByName('first-frame', 'mark')[0].startTime
    const scripts = performance
      .getEntriesByType('resource')
      .filter((entry) => entry.name.endsWith('.js') && (entry as PerformanceResourceTiming).responseEnd <= at)
      .map((entry) => entry.name)
    // The entry module is the document's own script: it has no resource entry in some builds.
    for (const script of document.querySelectorAll<HTMLScriptElement>('script[src]')) scripts.push(script.src)
    return { at, scripts: [...new Set(scripts)] }
  })
  const kb = scripts.reduce((sum, script) => sum + gzipBytes(dir, script), 0) / 1024
  return { ms: at, kb }
}

/** A tour step opened directly: ms from the navigation to its final content (ready, no progress veil shown). */
async function tourStep(page: Page, url: string): Promise<number> {
  await page.goto('about:blank')
  await page.goto(url)
  await page.waitForFunction(
    () =>
      document.body.dataset.ready === 'true' &&
      ![...document.querySelectorAll<HTMLElement>('.moon-busy')].some((veil) => !veil.hidden),
    undefined,
    { timeout: 120_000, polling: 'raf' },
  )
  return page.evaluate(() => performance.now())
}

interface Cost {
  total: number
  views: number
  /** Draw calls, triangles and line segments of the last frame, and the renderer's shader programs. */
  calls: number
  triangles: number
  lines: number
  programs: number
}

/** A scene's frame cost as the bench reports it: the round of its median ratio to the cube. */
interface ReportedFrame {
  cost: Cost
  ratio: number
  /** A round that drew no view cannot be compared, and fails the scene. */
  drewEveryRound: boolean
}

async function frameCost(page: Page, url: string, play: boolean): Promise<Cost> {
  await page.goto('about:blank')
  await page.goto(url)
  await drawn(page)
  if (play) {
    // Playing where the scene can: the frame loop's own work (simulation, readouts) counts too.
    await page.evaluate(() => (document.querySelector('.frame-views .view') as HTMLElement | null)?.focus())
    await page.keyboard.press(' ')
    await page.waitForTimeout(300)
  }
  return page.evaluate((frames) => {
    const hook = window.animationLab!
    const gl = hook.gl()!
    const pixel = new Uint8Array(4)
    const start = performance.now()
    for (let i = 0; i < frames; i++) {
      hook.renderNow()
      gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, pixel)
    }
    // The hello cube has no such counts: one draw call, 12 triangles, one program.
    const drawn = hook.drawn?.() ?? { calls: 1, triangles: 12, lines: 0 }
    return {
      total: (performance.now() - start) / frames,
      views: hook.viewsDrawn(),
      calls: drawn.calls,
      triangles: drawn.triangles,
      lines: drawn.lines,
      programs: hook.memory?.().programs ?? 1,
    }
  }, FRAMES)
}

try {
  await Promise.all([waitForServer(APP_PORT), waitForServer(CUBE_PORT), waitForServer(TEST_APP_PORT)])
  const browser = await chromium.launch({
    executablePath: findChromium(),
    args: CHROMIUM_ARGS,
    headless: true,
  })
  const page = await browser.newPage({ viewport: { width: 1280, height: 720 } })
  const cubeUrl = `http://127.0.0.1:${CUBE_PORT}/`
  const route = (id: string): string => ROUTE[id] ?? id
  /** The scene in the users' build (`port` APP_PORT) or the test build (TEST_APP_PORT). */
  const sceneUrl = (id: string, extra = '', port = APP_PORT): string =>
    `http://127.0.0.1:${port}/#/${route(id)}${route(id).includes('?') ? '&' : '?'}lang=en${extra}`

  // Interleave the cube and the scenes, so drift in the machine's speed hits them alike.
  const first: Record<string, { ms: number; kb: number }[]> = { cube: [] }
  for (let run = 0; run < FIRST_FRAME_RUNS; run++) {
    first.cube.push(await firstFrame(page, cubeUrl, cubeDir))
    for (const id of SCENE_IDS) (first[id] ??= []).push(await firstFrame(page, sceneUrl(id), appDir))
  }
  // Each scene's frame is set against the cube measured just before and just after it (the mean of the two),
  // so that a change in the machine's load during the run hits a scene and its reference alike. A single such
  // ratio moved by up to a factor of 1.6 between rounds of one run (axis-angle at 1280×720: 1.84–2.91 in five rounds),
  // so each scene is measured in FRAME_COST_ROUNDS interleaved rounds and the round of the median ratio is
  // the one reported, cube and all.
  const costsAt = async (extra: string) => {
    /** A round's cost of one scene, and its cube reference (the mean of the cube just before and after). */
    type Round = { cost: Cost; reference: number }
    const ratioOf = (round: Round): number => round.cost.total / round.reference
    const rounds: Record<string, Round[]> = {}
    const cube = [(await frameCost(page, cubeUrl, false)).total]
    for (let round = 0; round < FRAME_COST_ROUNDS; round++) {
      for (const id of SCENE_IDS) {
        const scene = await frameCost(page, sceneUrl(id, extra, TEST_APP_PORT), true)
        cube.push((await frameCost(page, cubeUrl, false)).total)
        ;(rounds[id] ??= []).push({ cost: scene, reference: (cube.at(-2)! + cube.at(-1)!) / 2 })
      }
    }
    const scenes: Record<string, ReportedFrame> = {}
    for (const id of SCENE_IDS) {
      const middle = medianBy(rounds[id], ratioOf)
      scenes[id] = {
        cost: middle.cost,
        ratio: ratioOf(middle),
        drewEveryRound: rounds[id].every((round) => round.cost.views > 0),
      }
    }
    return { scenes, cube }
  }
  const frames = await costsAt('')
  await page.setViewportSize({ width: 1920, height: 1080 })
  const lectureFrames = await costsAt('&lecture=1')
  await page.setViewportSize({ width: 1280, height: 720 })
  const tourMs: number[] = []
  for (let n = 1; n <= STEPS.length; n++)
    tourMs.push(await tourStep(page, `http://127.0.0.1:${APP_PORT}/#/tour/${n}?lang=en`))
  await browser.close()

  const cubeKb = median(first.cube.map((f) => f.kb))
  const cubeFirst = median(first.cube.map((f) => f.ms))
  const cubeFrame = median(frames.cube)
  const cubeFrameLecture = median(lectureFrames.cube)
  const pad = (text: string, width: number): string => text.padStart(width)
  console.log('\nLoad, first frame and frame cost against a hello-cube three.js page (same vite, same run)')
  console.log("  JS gzip kB, 1st frame ms: the users' build (dist/, performance.mark('first-frame'))")
  console.log(
    '  frame ms, views, lecture ms, calls, triangles, lines, progs: the test build (dist-test/, its hook), each from the',
  )
  console.log(
    "  round of the scene's median ratio; the cube's frame ms are the median of all its measurements",
  )
  console.log(
    `  ${'page'.padEnd(22)}${pad('JS gzip kB', 11)}${pad('1st frame ms', 13)}${pad('frame ms', 10)}${pad('views', 6)}` +
      `${pad('lecture ms', 11)}${pad('views', 6)}${pad('calls', 7)}${pad('triangles', 10)}${pad('lines', 7)}${pad('progs', 6)}`,
  )
  console.log(
    `  ${'hello cube'.padEnd(22)}${pad(cubeKb.toFixed(1), 11)}${pad(cubeFirst.toFixed(0), 13)}` +
      `${pad(cubeFrame.toFixed(2), 10)}${pad('1', 6)}${pad(cubeFrameLecture.toFixed(2), 11)}${pad('1', 6)}` +
      `${pad('1', 7)}${pad('12', 10)}${pad('0', 7)}${pad('1', 6)}`,
  )
  for (const id of SCENE_IDS) {
    const kb = median(first[id].map((f) => f.kb))
    const ms = median(first[id].map((f) => f.ms))
    const cost = frames.scenes[id].cost
    const lecture = lectureFrames.scenes[id].cost
    console.log(
      `  ${('#/' + id).padEnd(22)}${pad(kb.toFixed(1), 11)}${pad(ms.toFixed(0), 13)}` +
        `${pad(cost.total.toFixed(2), 10)}${pad(String(cost.views), 6)}` +
        `${pad(lecture.total.toFixed(2), 11)}${pad(String(lecture.views), 6)}` +
        `${pad(String(cost.calls), 7)}${pad(String(cost.triangles), 10)}` +
        `${pad(String(cost.lines), 7)}${pad(String(cost.programs), 6)}`,
    )
  }

  console.log('\nGoals (ratio to the hello cube, measured in this run)')
  console.log(
    `  ${'scene'.padEnd(22)}${'measure'.padEnd(26)}${'build'.padEnd(8)}${pad('goal', 8)}${pad('ratio', 8)}  result`,
  )
  let failures = 0
  /** `measure`'s build: load and first frame on the users' build, frame cost on the test build (its hook). */
  const buildOf = (measure: string): string => (measure.startsWith('frame') ? 'test' : 'users')
  const row = (id: string, measure: string, goal: number, ratio: number, valid = true): void => {
    const pass = valid && ratio <= goal
    if (!pass) failures++
    const result = valid ? (pass ? 'pass' : 'FAIL') : 'FAIL (no view drawn)'
    console.log(
      `  ${('#/' + id).padEnd(22)}${measure.padEnd(26)}${buildOf(measure).padEnd(8)}` +
        `${pad(`≤ ${goal}×`, 8)}${pad(ratio.toFixed(2), 8)}  ${result}`,
    )
  }
  for (const id of SCENE_IDS) {
    row(id, 'load (JS before 1st frame)', GOALS.load, median(first[id].map((f) => f.kb)) / cubeKb)
    row(id, 'first frame', GOALS.firstFrame, median(first[id].map((f) => f.ms)) / cubeFirst)
    const { ratio, drewEveryRound } = frames.scenes[id]
    row(id, 'frame, 1280×720', GOALS.frame, ratio, drewEveryRound)
    const lecture = lectureFrames.scenes[id]
    row(id, 'frame, lecture 1920×1080', GOALS.frame, lecture.ratio, lecture.drewEveryRound)
  }
  // The tour's steps: the slowest, and every step over its goal.
  const slowest = tourMs.indexOf(Math.max(...tourMs))
  const late = tourMs.flatMap((ms, index) => (ms > GOALS.tourStepMs ? [index + 1] : []))
  failures += late.length
  console.log(
    `  ${'tour, 50 steps'.padEnd(22)}${'final content, opened'.padEnd(26)}${'users'.padEnd(8)}` +
      `${pad(`≤ ${GOALS.tourStepMs} ms`, 10)}  slowest step ${slowest + 1}: ${tourMs[slowest].toFixed(0)} ms; ` +
      (late.length
        ? `FAIL at ${late.map((n) => `${n} (${tourMs[n - 1].toFixed(0)} ms)`).join(', ')}`
        : 'pass'),
  )
  for (const zip of zips) {
    const pass = zip.bytes <= GOALS.zipBytes
    if (!pass) failures++
    console.log(
      `  ${zip.name.replace('animation-lab-', '').padEnd(23)} ${'SCORM zip'.padEnd(26)}${'users'.padEnd(8)}` +
        `${pad('≤ 0.8 MB', 10)}  ${(zip.bytes / 1e6).toFixed(2)} MB  ${pass ? 'pass' : 'FAIL'}`,
    )
  }
  console.log(`  ${failures === 0 ? 'every goal met' : `${failures} goals not met`}`)
} finally {
  stopServers()
}
