/**
 * `npx tsx scripts/screenshots.ts <dist> <out> <route> [width×height …]`: screenshots of one address of a
 * build, at each size, for looking at (not a test). Serves <dist> on a free port of 127.0.0.1.
 * Example: npx tsx scripts/screenshots.ts dist screenshots 'gimbal?lang=pl&lecture=1' 1024x768 1920x1080
 */
import { spawn } from 'node:child_process'
import { mkdirSync } from 'node:fs'
import { chromium } from '@playwright/test'
import { CHROMIUM_ARGS, findChromium } from '../tests/browser/chromium'

const [dist = 'dist', out = 'screenshots', route = '', ...sizes] = process.argv.slice(2)
const port = 4400 + Math.floor(Math.random() * 400)
mkdirSync(out, { recursive: true })
const server = spawn(
  'npx',
  [
    'vite',
    'preview',
    '--outDir',
    dist,
    '--host',
    '127.0.0.1',
    '--port',
    String(port),
    '--strictPort',
    '--bypass-lock',
  ],
  { detached: true, stdio: 'ignore' },
)
try {
  for (let i = 0; i < 100; i++) {
    try {
      if ((await fetch(`http://127.0.0.1:${port}/`)).ok) break
    } catch {
      await new Promise((r) => setTimeout(r, 200))
    }
  }
  const browser = await chromium.launch({ executablePath: findChromium(), args: CHROMIUM_ARGS })
  for (const size of sizes.length ? sizes : ['1280x720']) {
    const [width, height] = size.split('x').map(Number)
    const page = await browser.newPage({ viewport: { width, height } })
    page.on('console', (m) => m.type() === 'error' && console.log('console error:', m.text().slice(0, 200)))
    await page.goto(`http://127.0.0.1:${port}/#/${route}`)
    await page.waitForFunction(() => document.body.dataset.ready === 'true', undefined, { timeout: 30_000 })
    await page.waitForTimeout(800)
    await page.evaluate(() => window.animationLab?.renderNow())
    const file = `${out}/${route.replace(/[^a-z0-9=&-]+/gi, '_').slice(0, 80)}-${size}.png`
    await page.screenshot({ path: file })
    console.log(file)
    await page.close()
  }
  await browser.close()
} finally {
  process.kill(-server.pid!, 'SIGTERM')
}
