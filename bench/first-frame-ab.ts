/**
 * First frame, A/B: two builds of the app and the hello cube, loaded interleaved in one run (the bench's firstFrame()
 * logic: about:blank, then the page, then window.animationLab.firstFrameAt()), medians of the runs. With DIAG=1 it
 * also lists, per scene, the shader programs at the first frame (name, cache key, the materials that use each) and
 * where the time before it went (script fetch, WebGL calls by kind). Not part of `npm run bench`.
 *
 *   npx tsx bench/first-frame-ab.ts <cubeDir> <runs> <scene,scene,…|all> <build dir> <build dir> …
 */
import { createServer } from 'node:http'
import { existsSync, readdirSync, readFileSync, statSync } from 'node:fs'
import { extname, join } from 'node:path'
import { chromium, type Page } from '@playwright/test'
import { CHROMIUM_ARGS, findChromium } from '../tests/browser/chromium'
import { SCENE_IDS } from '../tests/browser/scene-ids'

const PORT = 4442
const [cubeDir, runsArg, scenesArg, ...dirs] = process.argv.slice(2)
const RUNS = Number(runsArg)
const SCENES = scenesArg === 'all' ? [...SCENE_IDS] : scenesArg.split(',')
const BUILDS = dirs.map((_, i) => String.fromCharCode(97 + i))
const ROUTE: Record<string, string> = { quaternions: 'quaternions?part=rotation' }
const DIAG = process.env.DIAG === '1'
const TYPES: Record<string, string> = {
  '.html': 'text/html',
  '.js': 'text/javascript',
  '.css': 'text/css',
  '.woff2': 'font/woff2',
  '.png': 'image/png',
  '.svg': 'image/svg+xml',
  '.json': 'application/json',
}
const roots: Record<string, string> = { cube: cubeDir }
dirs.forEach((dir, i) => (roots[BUILDS[i]] = dir))
const server = createServer((request, response) => {
  const url = new URL(request.url ?? '/', 'http://x')
  const [, key, ...rest] = url.pathname.split('/')
  let path = join(roots[key] ?? '/nonexistent', ...rest)
  if (existsSync(path) && statSync(path).isDirectory()) path = join(path, 'index.html')
  if (!existsSync(path)) {
    response.writeHead(404).end()
    return
  }
  response.writeHead(200, { 'content-type': TYPES[extname(path)] ?? 'application/octet-stream' })
  response.end(readFileSync(path))
}).listen(PORT, '127.0.0.1')

const median = (values: number[]): number => [...values].sort((a, b) => a - b)[Math.floor(values.length / 2)]

/** Installed before the page's scripts: timing of WebGL calls, and three's devtools hook for scenes and renderers. */
function instrument(): void {
  const w = window as unknown as Record<string, unknown>
  const stats: Record<string, { n: number; ms: number }> = {}
  w.__ffStats = stats
  const scenes: unknown[] = []
  const renderers: unknown[] = []
  w.__ffScenes = scenes
  w.__ffRenderers = renderers
  const hook = new EventTarget()
  hook.addEventListener('observe', (event) => {
    const detail = (event as CustomEvent).detail as { isScene?: boolean; isWebGLRenderer?: boolean }
    if (detail?.isScene) {
      scenes.push(detail)
      ;((w.__ffMarks ??= []) as string[]).push(`scene ${Math.round(performance.now())}`)
    } else if (detail?.isWebGLRenderer) {
      renderers.push(detail)
      ;((w.__ffMarks ??= []) as string[]).push(`renderer ${Math.round(performance.now())}`)
      const r = detail as unknown as { render: (...a: unknown[]) => unknown }
      const render = r.render
      r.render = function (this: unknown, ...args: unknown[]) {
        const start = performance.now()
        const result = render.apply(this, args)
        const list = (w.__ffRenders ??= []) as string[]
        if (list.length < 12) list.push(`${Math.round(start)}+${Math.round(performance.now() - start)}`)
        return result
      }
    }
  })
  w.__THREE_DEVTOOLS__ = hook
  const proto = WebGL2RenderingContext.prototype as unknown as Record<string, (...args: unknown[]) => unknown>
  const wrap = (name: string, kind: string): void => {
    const original = proto[name]
    proto[name] = function (this: unknown, ...args: unknown[]) {
      const start = performance.now()
      const result = original.apply(this, args)
      const s = (stats[kind] ??= { n: 0, ms: 0 })
      s.n++
      s.ms = Math.round((s.ms + performance.now() - start) * 10) / 10
      return result
    }
  }
  for (const name of ['compileShader', 'shaderSource', 'attachShader', 'createProgram'])
    wrap(name, 'compile (compileShader etc.)')
  wrap('linkProgram', 'linkProgram')
  wrap('getProgramParameter', 'getProgramParameter')
  wrap('getShaderParameter', 'getShaderParameter')
  wrap('getProgramInfoLog', 'info logs')
  wrap('getShaderInfoLog', 'info logs')
  wrap('getActiveUniform', 'uniforms/attributes')
  wrap('getActiveAttrib', 'uniforms/attributes')
  wrap('getUniformLocation', 'uniforms/attributes')
  wrap('getAttribLocation', 'uniforms/attributes')
  for (const name of ['drawElements', 'drawArrays', 'drawElementsInstanced', 'drawArraysInstanced'])
    wrap(name, 'draw')
  for (const name of ['texImage2D', 'texSubImage2D', 'texStorage2D', 'generateMipmap']) wrap(name, 'textures')
  for (const name of ['bufferData', 'bufferSubData']) wrap(name, 'buffers')
  wrap('getContext', 'getContext')
  const canvasGetContext = HTMLCanvasElement.prototype.getContext
  HTMLCanvasElement.prototype.getContext = function (this: HTMLCanvasElement, ...args: unknown[]) {
    const start = performance.now()
    const result = (canvasGetContext as (...a: unknown[]) => unknown).apply(this, args)
    if (args[0] === 'webgl2') {
      const s = (stats['getContext(webgl2)'] ??= { n: 0, ms: 0 })
      s.n++
      s.ms += performance.now() - start
      w.__ffContextAt = start
    }
    return result
  } as typeof canvasGetContext
}

interface Load {
  ms: number
  /** CPU time (ms) of every browser process from the navigation to the first frame: the work, whatever the load. */
  cpu: number
  diag?: unknown
}

/** utime + stime, in ms, summed over this script's descendant processes (the browser's). */
function browserCpu(): number {
  const parent = new Map<number, number>()
  const ticks = new Map<number, number>()
  for (const name of readdirSync('/proc')) {
    if (!/^[0-9]+$/.test(name)) continue
    try {
      const stat = readFileSync(`/proc/${name}/stat`, 'utf8')
      const fields = stat.slice(stat.lastIndexOf(')') + 2).split(' ')
      parent.set(Number(name), Number(fields[1]))
      ticks.set(Number(name), Number(fields[11]) + Number(fields[12]))
    } catch {
      // gone
    }
  }
  let sum = 0
  for (const [pid, t] of ticks) {
    for (let p = parent.get(pid); p !== undefined && p > 1; p = parent.get(p)) {
      if (p === process.pid) {
        sum += t
        break
      }
    }
  }
  return sum * 10 // USER_HZ 100
}

async function firstFrame(page: Page, url: string): Promise<Load> {
  await page.goto('about:blank')
  await new Promise((r) => setTimeout(r, 150))
  const cpu0 = browserCpu()
  await page.goto(url)
  await page.waitForFunction(() => (window.animationLab?.firstFrameAt() ?? 0) > 0, undefined, {
    timeout: 60_000,
  })
  const cpu = browserCpu() - cpu0
  const ms = await page.evaluate(() => window.animationLab!.firstFrameAt())
  if (!DIAG) return { ms, cpu }
  const diag = await page.evaluate(() => {
    const w = window as unknown as Record<string, unknown>
    const at = window.animationLab!.firstFrameAt()
    const resources = performance
      .getEntriesByType('resource')
      .filter((e) => (e as PerformanceResourceTiming).responseEnd <= at)
      .map((e) => `${e.name.split('/').pop()} ${Math.round((e as PerformanceResourceTiming).responseEnd)}`)
    type Mat = { type: string; name?: string; side: number; transparent: boolean; vertexColors: boolean }
    type Node = { type: string; name: string; material?: Mat | Mat[]; visible: boolean }
    type Prog = { name: string; cacheKey: string; usedTimes: number }
    const renderer = (w.__ffRenderers as { info: { programs: Prog[] }; properties: unknown }[])[0]
    const programs = renderer?.info.programs ?? []
    // Which materials use which program: three keeps it in renderer.properties (material → currentProgram).
    const props = renderer?.properties as { get(m: unknown): { currentProgram?: Prog } }
    const uses = new Map<Prog, string[]>()
    for (const scene of w.__ffScenes as { traverse(f: (n: Node) => void): void }[]) {
      scene.traverse((node) => {
        const materials = node.material
          ? Array.isArray(node.material)
            ? node.material
            : [node.material]
          : []
        for (const m of materials) {
          const program = props.get(m).currentProgram
          const label = `${node.type}${node.name ? ':' + node.name : ''}/${m.type}${m.side === 2 ? ' DS' : m.side === 1 ? ' BS' : ''}${m.transparent ? ' T' : ''}${m.vertexColors ? ' VC' : ''}`
          if (!program) continue
          const list = uses.get(program) ?? []
          if (!list.includes(label)) list.push(label)
          uses.set(program, list)
        }
      })
    }
    return {
      at: Math.round(at),
      contextAt: Math.round((w.__ffContextAt as number) ?? 0),
      marks: w.__ffMarks,
      renders: w.__ffRenders,
      stats: w.__ffStats,
      resources,
      programs: programs.map((p) => ({
        name: p.name,
        key: p.cacheKey.slice(0, 300),
        uses: uses.get(p) ?? [],
      })),
    }
  })
  return { ms, cpu, diag }
}

try {
  const browser = await chromium.launch({
    executablePath: findChromium(),
    args: CHROMIUM_ARGS,
    headless: true,
  })
  const page = await browser.newPage({ viewport: { width: 1280, height: 720 } })
  // tsx names functions with __name(), which the page does not have.
  if (DIAG) await page.addInitScript({ content: `var __name = (f) => f; (${instrument.toString()})()` })
  const base = `http://127.0.0.1:${PORT}`
  const url = (build: string, id: string): string => {
    const route = ROUTE[id] ?? id
    return `${base}/${build}/#/${route}${route.includes('?') ? '&' : '?'}lang=en`
  }
  // A warm-up load of each page, not counted: the browser's first loads pay its own start-up.
  await firstFrame(page, `${base}/cube/`)
  for (const build of BUILDS) await firstFrame(page, url(build, SCENES[0]))
  const results: Record<string, Load[]> = { cube: [] }
  for (let run = 0; run < RUNS; run++) {
    results.cube.push(await firstFrame(page, `${base}/cube/`))
    for (const id of SCENES) {
      // Alternate which build goes first, so a drift within a run hits both.
      const order = run % 2 === 0 ? BUILDS : [...BUILDS].reverse()
      for (const build of order)
        (results[`${build}:${id}`] ??= []).push(await firstFrame(page, url(build, id)))
    }
  }
  await browser.close()
  const cube = median(results.cube.map((r) => r.ms))
  const cubeCpu = median(results.cube.map((r) => r.cpu))
  console.log(`cube ${cube.toFixed(0)} ms (runs ${results.cube.map((r) => r.ms.toFixed(0)).join(' ')})`)
  console.log(
    `cube CPU ${cubeCpu.toFixed(0)} ms (runs ${results.cube.map((r) => r.cpu.toFixed(0)).join(' ')})`,
  )
  console.log(
    `${'scene'.padEnd(28)}` +
      BUILDS.map(
        (b) => `${(b + ' ms').padStart(7)}${(b + ' ×').padStart(7)}${(b + ' cpu×').padStart(7)}`,
      ).join(''),
  )
  for (const id of SCENES) {
    const cells = BUILDS.map((b) => {
      const ms = median(results[`${b}:${id}`].map((r) => r.ms))
      const cpu = median(results[`${b}:${id}`].map((r) => r.cpu))
      return `${ms.toFixed(0).padStart(7)}${(ms / cube).toFixed(2).padStart(7)}${(cpu / cubeCpu).toFixed(2).padStart(7)}`
    })
    console.log(`${id.padEnd(28)}${cells.join('')}`)
  }
  BUILDS.forEach((b, i) => console.log(`${b}: ${dirs[i]}`))
  if (DIAG) {
    for (const id of SCENES)
      for (const build of BUILDS) {
        console.log(`\n=== ${build}:${id} (last run)`)
        console.log(JSON.stringify(results[`${build}:${id}`].at(-1)!.diag, null, 1))
      }
  }
} finally {
  server.close()
}
