// Mutation testing of the math core (issue 23): `npm run test:mutation`. Stryker changes src/math one small
// edit at a time (a + for a −, a < for a <=, a dropped statement…) and runs the tests of tests/math that cover
// the edit; a mutant that no test notices is a gap in the tests, or an edit that changes nothing
// (docs/mutation.md lists those). Not part of `npm test`: a full run takes tens of minutes on two cores.
import { tmpdir } from 'node:os'
import { join } from 'node:path'

// The same fast-check seed as CI (tests/setup.ts), so that two runs judge the same mutant alike and an
// incremental rerun can trust the last one. FC_SEED=… on the command line still wins.
process.env.FC_SEED ??= '20261215'

/** @type {import('@stryker-mutator/api/core').PartialStrykerOptions} */
export default {
  mutate: ['src/math/**/*.ts'],
  testRunner: 'vitest',
  // Only the math core's own tests, and of those only the files that import the mutated module.
  vitest: { configFile: 'tests/math/vitest.config.ts', related: true },
  // Each mutant runs only the tests that reached its code in the first (unmutated) run.
  coverageAnalysis: 'perTest',
  // Two test processes: the machine has two cores (and shares them; 1 on a busy day: --concurrency 1).
  concurrency: 2,
  // A static mutant (a module-level constant, the orders' table of angles.ts) runs every test of tests/math, since
  // no test can be told apart by what it covers: 11% of the mutants but two thirds of the time. Left out here;
  // docs/mutation.md says how many there are. MUTATE_STATIC=1 tests them too (the CLI has no way to turn the flag off).
  ignoreStatic: process.env.MUTATE_STATIC !== '1',
  // A rerun tests only the mutants whose code or covering tests changed since the last one.
  incremental: true,
  incrementalFile: 'reports/stryker-incremental.json',
  reporters: ['clear-text', 'progress', 'html', 'json'],
  htmlReporter: { fileName: 'reports/mutation/index.html' },
  jsonReporter: { fileName: 'reports/mutation/mutation.json' },
  clearTextReporter: { allowColor: false, reportTests: false, reportMutants: true, reportScoreTable: true },
  // Below 90% the command fails (issue 23 asks for at least 90% on src/math).
  thresholds: { high: 95, low: 90, break: 90 },
  // The sandbox copy of the project lives outside it, so that lint and git never see a half-mutated copy.
  tempDirName: join(tmpdir(), 'animation-lab-stryker'),
  ignorePatterns: [
    'dist',
    'dist-single',
    'dist-scorm',
    'test-results',
    'playwright-report',
    'reports',
    'docs',
    'bench',
    'scripts',
    '.stryker-tmp',
  ],
  // A loaded machine slows the tests a few times over; a mutant that loops forever still ends at this bound.
  timeoutMS: 20_000,
}
