/**
 * Load, first frame and frame cost of the home page and every scene, against a hello-cube
 * three.js page built with the same vite in the same run (bench/hello-cube). Everything is
 * measured side by side in this one run; read the ratios, not the milliseconds (software GL
 * varies by up to 50% between runs).
 *
 * - Load: the JavaScript a page needs before it can draw (entry + static imports, plus the
 *   scene's lazy chunk and its imports), gzipped, from vite's manifest.
 * - First frame: performance.now() at the first frame drawn with a view, after a fresh load.
 * - Frame cost: renderNow() + a 1-pixel readPixels (which waits for the GPU) at 1280×720; the
 *   JS column is the time spent in renderNow() alone.
 */
import { spawn, execFileSync, type ChildProcess } from 'node:child_process'
import { mkdtempSync, readFileSync } from 'node:fs'
import { tmpdir } from 'node:os'
import { join } from 'node:path'
import { gzipSync } from 'node:zlib'
import { chromium, type Page } from '@playwright/test'
import { CHROMIUM_ARGS, findChromium } from '../tests/browser/chromium'
import { SCENE_IDS } from '../tests/browser/scene-ids'

const APP_PORT = 4301
const CUBE_PORT = 4302
const FIRST_FRAME_RUNS = 5
const FRAMES = 40

interface ManifestChunk {
  file: string
  isEntry?: boolean
  imports?: string[]
  dynamicImports?: string[]
  src?: string
}
type Manifest = Record<string, ManifestChunk>

const work = mkdtempSync(join(tmpdir(), 'animation-lab-bench-'))
const appDir = join(work, 'app')
const cubeDir = join(work, 'cube')
const vite = (args: string[]): void => {
  execFileSync('npx', ['vite', 'build', ...args, '--manifest', '--logLevel', 'warn'], { stdio: 'inherit' })
}
vite(['--outDir', appDir, '--emptyOutDir'])
vite(['bench/hello-cube', '--outDir', cubeDir, '--base', './', '--emptyOutDir'])

function readManifest(dir: string): Manifest {
  return JSON.parse(readFileSync(join(dir, '.vite', 'manifest.json'), 'utf8')) as Manifest
}

/** The chunk keys a page needs: the entry, optionally one dynamic import, and their static imports. */
function closure(manifest: Manifest, roots: string[]): Set<string> {
  const seen = new Set<string>()
  const visit = (key: string): void => {
    if (seen.has(key) || !manifest[key]) return
    seen.add(key)
    for (const next of manifest[key].imports ?? []) visit(next)
  }
  roots.forEach(visit)
  return seen
}

function gzipKilobytes(dir: string, manifest: Manifest, keys: Set<string>): number {
  let bytes = 0
  for (const key of keys) {
    const file = manifest[key].file
    if (file.endsWith('.js')) bytes += gzipSync(readFileSync(join(dir, file))).length
  }
  return bytes / 1024
}

const appManifest = readManifest(appDir)
const cubeManifest = readManifest(cubeDir)
const entryKey = (m: Manifest): string => Object.keys(m).find((k) => m[k].isEntry)!
const appEntry = entryKey(appManifest)
const rendererKey = Object.keys(appManifest).find((k) => k.endsWith('src/app/renderer.ts'))
const sceneKey = (id: string): string | undefined =>
  Object.keys(appManifest).find((k) => k.endsWith(`src/scenes/${id}/index.ts`))
const cubeKb = gzipKilobytes(cubeDir, cubeManifest, closure(cubeManifest, [entryKey(cubeManifest)]))
const loadKb: Record<string, number> = {
  home: gzipKilobytes(appDir, appManifest, closure(appManifest, [appEntry])),
}
for (const id of SCENE_IDS) {
  const roots = [appEntry, rendererKey, sceneKey(id)].filter((k): k is string => Boolean(k))
  loadKb[id] = gzipKilobytes(appDir, appManifest, closure(appManifest, roots))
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
const servers = [serve(appDir, APP_PORT), serve(cubeDir, CUBE_PORT)]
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

const median = (values: number[]): number => [...values].sort((a, b) => a - b)[Math.floor(values.length / 2)]

/** Waits for the first frame with a view; false for a page that has no 3D view (a placeholder). */
async function drawn(page: Page): Promise<boolean> {
  await page.waitForFunction(
    () => (window.animationLab?.firstFrameAt() ?? 0) > 0 || document.body.dataset.ready === 'true',
    undefined,
    { timeout: 60_000 },
  )
  if (!(await page.evaluate(() => document.querySelector('.view') !== null || !document.body.dataset.scene)))
    return false
  await page.waitForFunction(() => (window.animationLab?.firstFrameAt() ?? 0) > 0, undefined, {
    timeout: 60_000,
  })
  return true
}

async function firstFrame(page: Page, url: string): Promise<number> {
  await page.goto('about:blank')
  await page.goto(url)
  if (!(await drawn(page))) return NaN
  return page.evaluate(() => window.animationLab!.firstFrameAt())
}

async function frameCost(page: Page, url: string): Promise<{ total: number; js: number }> {
  await page.goto(url)
  if (!(await drawn(page))) return { total: NaN, js: NaN }
  return page.evaluate((frames) => {
    const hook = window.animationLab!
    const gl = hook.gl()!
    const pixel = new Uint8Array(4)
    let js = 0
    const start = performance.now()
    for (let i = 0; i < frames; i++) {
      const t0 = performance.now()
      hook.renderNow()
      js += performance.now() - t0
      gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, pixel)
    }
    return { total: (performance.now() - start) / frames, js: js / frames }
  }, FRAMES)
}

try {
  await Promise.all([waitForServer(APP_PORT), waitForServer(CUBE_PORT)])
  const context = await chromium.launchPersistentContext(
    mkdtempSync(join(tmpdir(), 'animation-lab-chromium-')),
    {
      executablePath: findChromium(),
      args: CHROMIUM_ARGS,
      headless: true,
      viewport: { width: 1280, height: 720 },
    },
  )
  const page = await context.newPage()
  const cubeUrl = `http://127.0.0.1:${CUBE_PORT}/`
  const sceneUrl = (id: string): string => `http://127.0.0.1:${APP_PORT}/#/${id}?lang=en`
  // Interleave the cube and the scenes, so drift in the machine's speed hits them alike.
  const first: Record<string, number[]> = { cube: [] }
  for (let run = 0; run < FIRST_FRAME_RUNS; run++) {
    first.cube.push(await firstFrame(page, cubeUrl))
    for (const id of SCENE_IDS) (first[id] ??= []).push(await firstFrame(page, sceneUrl(id)))
  }
  const cost: Record<string, { total: number; js: number }> = { cube: await frameCost(page, cubeUrl) }
  for (const id of SCENE_IDS) cost[id] = await frameCost(page, sceneUrl(id))
  const cubeAgain = await frameCost(page, cubeUrl)
  cost.cube = { total: (cost.cube.total + cubeAgain.total) / 2, js: (cost.cube.js + cubeAgain.js) / 2 }
  await context.close()

  const cubeFirst = median(first.cube)
  const pad = (text: string, width: number): string => text.padStart(width)
  console.log('\nLoad, first frame and frame cost against a hello-cube three.js page (same vite, same run)')
  console.log(
    `  ${'page'.padEnd(20)}${pad('JS gzip kB', 11)}${pad('×cube', 7)}${pad('1st frame ms', 13)}${pad('×cube', 7)}` +
      `${pad('frame ms', 10)}${pad('×cube', 7)}${pad('JS ms/frame', 12)}`,
  )
  console.log(
    `  ${'hello cube'.padEnd(20)}${pad(cubeKb.toFixed(1), 11)}${pad('1.00', 7)}${pad(cubeFirst.toFixed(0), 13)}${pad('1.00', 7)}` +
      `${pad(cost.cube.total.toFixed(2), 10)}${pad('1.00', 7)}${pad(cost.cube.js.toFixed(2), 12)}`,
  )
  console.log(
    `  ${'home'.padEnd(20)}${pad(loadKb.home.toFixed(1), 11)}${pad((loadKb.home / cubeKb).toFixed(2), 7)}`,
  )
  for (const id of SCENE_IDS) {
    const ff = median(first[id])
    console.log(
      `  ${('#/' + id).padEnd(20)}${pad(loadKb[id].toFixed(1), 11)}${pad((loadKb[id] / cubeKb).toFixed(2), 7)}` +
        `${pad(ff.toFixed(0), 13)}${pad((ff / cubeFirst).toFixed(2), 7)}` +
        `${pad(cost[id].total.toFixed(2), 10)}${pad((cost[id].total / cost.cube.total).toFixed(2), 7)}` +
        `${pad(cost[id].js.toFixed(2), 12)}`,
    )
  }
  console.log('  goals: load ≤ 1.3×, first frame ≤ 1.5×, frame cost ≤ 2× the hello cube')
} finally {
  stopServers()
}
