import { defineConfig } from '@playwright/test'
import { CHROMIUM_TEST_ARGS, findChromium } from './tests/browser/chromium'

// Overridable so that several people (or helpers) can test at once on one machine:
// PW_PORT=4181 DIST_DIR=/tmp/dist-x npx playwright test tests/browser/x.spec.ts
// The tests run the test build (npm run build:test: the app plus its test hook, window.animationLab), and the
// SCORM packages built the same way (npm run build:scorm:test); users get dist/ and dist-scorm/, without it.
const PORT = Number(process.env.PW_PORT ?? 4173)
const DIST_DIR = process.env.DIST_DIR ?? 'dist-test'
process.env.SCORM_DIR ??= 'dist-scorm-test'
/** Specs that read the first frame's timing and programs: run alone, after the others. */
const FRAME_TIMING = ['**/first-frame.spec.ts']

function chromiumOrExit(): string {
  try {
    return findChromium()
  } catch (error) {
    console.error((error as Error).message) // one clear line, no stack trace
    process.exit(1)
  }
}

export default defineConfig({
  testDir: 'tests/browser',
  // Both cores (issue 23): the spec files run in two workers, one file to a worker at a time. What measures the
  // first frame is the project `alone`, which npm run test:browser runs after the others, so that software WebGL
  // has the machine to itself.
  // PW_WORKERS=1 (or --workers=1) runs everything in one worker, as on a machine shared with others.
  workers: Number(process.env.PW_WORKERS ?? 2),
  projects: [
    { name: 'parallel', testMatch: '**/*.spec.ts', testIgnore: FRAME_TIMING },
    { name: 'alone', testMatch: FRAME_TIMING, workers: 1 },
  ],
  timeout: 60_000,
  expect: { timeout: 15_000 },
  retries: process.env.CI ? 1 : 0,
  reporter: [['list']],
  use: {
    baseURL: `http://127.0.0.1:${PORT}/`,
    viewport: { width: 1280, height: 720 },
    launchOptions: { executablePath: chromiumOrExit(), args: CHROMIUM_TEST_ARGS },
    serviceWorkers: 'block',
    // Screenshots to look at are taken with SCREENSHOTS=1 (tests/browser/fixtures.ts screenshot); a failure gets one.
    screenshot: 'only-on-failure',
  },
  // Playwright starts the preview server in its own process group and kills the group afterwards.
  webServer: {
    command: `npx vite preview --host 127.0.0.1 --port ${PORT} --strictPort --bypass-lock --outDir ${DIST_DIR}`,
    url: `http://127.0.0.1:${PORT}/`,
    reuseExistingServer: false,
    timeout: 60_000,
  },
})
