/**
 * The unit-test configuration of vite.config.ts, narrowed to the math core's tests: what mutation testing
 * (stryker.config.mjs) runs for each mutant of src/math, so that no mutant waits for the scenes' tests.
 * The test files share one module graph (no isolation): each mutant's run imports three.js, gl-matrix and the core
 * once, not once per test file. The tests keep no state between files (fast-check's global seed is set once, in
 * tests/setup.ts), and Stryker switches mutants at run time through a global, so sharing changes no result.
 * fast-check is the capped one of ./fast-check-capped.ts (at most 100 cases a property; see there why).
 */
import { fileURLToPath } from 'node:url'
import { defineConfig } from 'vitest/config'
import projectConfig from '../../vite.config'

export default defineConfig((env) => {
  const config = projectConfig(env)
  return {
    ...config,
    resolve: { alias: { 'fast-check': fileURLToPath(new URL('./fast-check-capped.ts', import.meta.url)) } },
    test: { ...config.test, include: ['tests/math/**/*.test.ts'], isolate: false },
  }
})
