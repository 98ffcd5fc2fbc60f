/**
 * fast-check as the mutation run sees it (tests/math/vitest.config.ts aliases 'fast-check' to this file): the same
 * library, but every property runs at most CAPPED_RUNS cases, fast-check's own default, where a test asks for up
 * to 5000. Each mutant reruns the tests that reach it, so the heaviest properties would otherwise take most of a
 * run's time. The seed is fixed (stryker.config.mjs), so the cases are the same in every run; a mutant the capped
 * properties miss could only be caught by more cases, so the score this gives is a lower bound of the full suite's.
 * `npm test` never loads this file.
 */
import * as fastCheck from '../../node_modules/fast-check/lib/fast-check.js'

export * from '../../node_modules/fast-check/lib/fast-check.js'

export const CAPPED_RUNS = 100

export const assert: typeof fastCheck.assert = ((property: never, params?: { numRuns?: number }) =>
  fastCheck.assert(property, {
    ...params,
    numRuns: Math.min(params?.numRuns ?? CAPPED_RUNS, CAPPED_RUNS),
  } as never)) as typeof fastCheck.assert

export default { ...fastCheck, assert }
