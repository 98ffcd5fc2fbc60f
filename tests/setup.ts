/**
 * fast-check draws new random cases on every run, which is how it finds the rare input (it found
 * the subnormal-axis bug in src/math). In CI the seed is fixed, so that a landing does not hinge
 * on the luck of one draw; set FC_SEED to replay a failure a local run printed.
 */
import fc from 'fast-check'

const seed = process.env.FC_SEED ? Number(process.env.FC_SEED) : process.env.CI ? 20261215 : undefined
if (seed !== undefined) fc.configureGlobal({ seed })
