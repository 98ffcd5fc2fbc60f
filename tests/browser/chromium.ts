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
