/**
 * The unit-test configuration of vite.config.ts, narrowed to the math core's tests: what mutation testing
 * (stryker.config.mjs) runs for each mutant of src/math, so that no mutant waits for the scenes' tests.
 */
import { defineConfig } from 'vitest/config'
import projectConfig from '../../vite.config'

export default defineConfig((env) => {
  const config = projectConfig(env)
  return { ...config, test: { ...config.test, include: ['tests/math/**/*.test.ts'] } }
})
