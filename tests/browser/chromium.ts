/**
 * Finds a Chromium for the browser tests: CHROME_PATH, then Debian's /usr/bin/chromium, then
 * Playwright's own download (`npx playwright install chromium`, where the network allows it).
 * Where none exists, it stops with one line saying how to get one.
 */
import { existsSync } from 'node:fs'
import { chromium } from '@playwright/test'

export function findChromium(): string {
  const candidates = [process.env.CHROME_PATH, '/usr/bin/chromium', '/usr/bin/chromium-browser']
  for (const candidate of candidates) if (candidate && existsSync(candidate)) return candidate
  try {
    const bundled = chromium.executablePath()
    if (bundled && existsSync(bundled)) return bundled
  } catch {
    // Playwright has no browser of its own here.
  }
  throw new Error(
    'No Chromium found: set CHROME_PATH, or install one (Debian: apt-get install -y chromium; elsewhere: npx playwright install chromium).',
  )
}

/** These give WebGL2 through SwiftShader in headless Chromium, with no network traffic of its own. */
export const CHROMIUM_ARGS = [
  '--no-sandbox',
  '--use-angle=swiftshader',
  '--enable-unsafe-swiftshader',
  '--disable-background-networking',
  '--disable-component-update',
  '--disable-sync',
  '--no-first-run',
  '--disable-quic',
]

/**
 * The tests' flags: those above, with the page rasterized and composited on the CPU. Debian's chromium turns GPU
 * rasterization on (/etc/chromium.d), and under SwiftShader both it and GPU compositing run every page frame through
 * the software GL that WebGL already loads. On the CPU instead, a run of four scene spec files took 50–51 s against
 * 59–61 s, in two workers, with every test passing. WebGL itself still runs on SwiftShader. The bench keeps
 * CHROMIUM_ARGS, so that its figures stay comparable with earlier runs.
 */
export const CHROMIUM_TEST_ARGS = [
  ...CHROMIUM_ARGS,
  '--disable-gpu-rasterization',
  '--disable-gpu-compositing',
]
