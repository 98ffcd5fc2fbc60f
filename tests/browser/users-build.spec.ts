/**
 * The build users get (npm run build, dist/) has no test hook: no `window.animationLab`, none of its code in
 * the shipped JavaScript, and it marks its first frame with the standard User Timing call instead. The other
 * browser tests run the test build (dist-test/, npm run build:test), which is the same app plus the hook.
 */
import { existsSync, readdirSync, readFileSync } from 'node:fs'
import { join } from 'node:path'
import { test, expect } from './fixtures'
import { startStaticServer } from './static-server'

const USERS_BUILD = 'dist'

test.skip(!existsSync(join(USERS_BUILD, 'index.html')), 'run npm run build first (npm run test:browser does)')

test("the users' build ships no trace of the test hook", () => {
  const scripts = readdirSync(join(USERS_BUILD, 'assets')).filter((name) => name.endsWith('.js'))
  expect(scripts.length).toBeGreaterThan(0)
  for (const name of scripts) {
    const code = readFileSync(join(USERS_BUILD, 'assets', name), 'utf8')
    expect(code.includes('animationLab'), name).toBe(false)
    // three.js's own forceContextLoss() calls the extension's loseContext(); the hook's would be beside firstFrameAt.
    if (!name.startsWith('three-')) expect(code.includes('loseContext'), name).toBe(false)
  }
})

test("the users' build marks its first frame with performance.mark('first-frame')", async ({ page }) => {
  const server = await startStaticServer(USERS_BUILD)
  try {
    await page.goto(`${server.origin}/#/axis-angle?lang=en`)
    await page.waitForFunction(() => document.body.dataset.ready === 'true')
    const marks = await page.evaluate(() =>
      performance.getEntriesByName('first-frame', 'mark').map((mark) => mark.startTime),
    )
    expect(marks).toHaveLength(1)
    expect(marks[0]).toBeGreaterThan(0)
    expect(await page.evaluate(() => 'animationLab' in window)).toBe(false)
  } finally {
    await server.close()
  }
})
