/**
 * fast-check draws new random cases on every run, which is how it finds the rare input (it found
 * the subnormal-axis bug in src/math). In CI the seed is fixed, so that a landing does not hinge
 * on the luck of one draw; set FC_SEED to replay a failure a local run printed. `npm run test:seeds`
 * (scripts/test-seeds.ts) sweeps many seeds in one vitest process and passes each as the provided
 * value `fcSeed`.
 */
import fc from 'fast-check'
import { beforeEach, inject, type TaskMeta } from 'vitest'

declare module 'vitest' {
  export interface ProvidedContext {
    fcSeed?: number
  }
  interface TaskMeta {
    /** Set when the test ran a fast-check property (the seed sweep reruns only those). */
    fastCheck?: boolean
  }
}

const provided = inject('fcSeed')
const seed = process.env.FC_SEED
  ? Number(process.env.FC_SEED)
  : provided !== undefined
    ? provided
    : process.env.CI
      ? 20261215
      : undefined
if (provided === undefined) {
  if (seed !== undefined) fc.configureGlobal({ seed })
} else {
  // In the sweep, mark each test that runs a property, so that later seeds skip the tests no seed can change.
  let meta: TaskMeta | undefined
  beforeEach((ctx) => {
    meta = ctx.task.meta
  })
  fc.configureGlobal({
    seed,
    beforeEach: () => {
      if (meta) meta.fastCheck = true
    },
  })
}
