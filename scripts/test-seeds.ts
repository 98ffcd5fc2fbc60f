/**
 * `npm run test:seeds -- N [firstSeed] [--only <path part>]`: runs every test file that uses fast-check with N seeds, in one vitest
 * process (the files are transformed once; each seed is a rerun with the seed passed to tests/setup.ts as the
 * provided value `fcSeed`). Prints each failing test with its seed and fast-check's counterexample, then a summary.
 * Seeds are random 32-bit integers unless firstSeed is given (then firstSeed, firstSeed + 1, …). Replay a failure
 * with `FC_SEED=<seed> npx vitest run <file>`. Not part of `npm test`. Exit code 1 if anything failed.
 */
import { readFileSync, readdirSync, statSync } from 'node:fs'
import { join, relative } from 'node:path'
import { createVitest } from 'vitest/node'

const onlyAt = process.argv.indexOf('--only')
/** `--only <text>`: only the property files whose path contains it (to re-sweep one file after a fix). */
const only = onlyAt > 0 ? process.argv.splice(onlyAt, 2)[1] : ''
const n = Number(process.argv[2] ?? 20)
const first = process.argv[3] === undefined ? undefined : Number(process.argv[3])
if (!(Number.isInteger(n) && n > 0) || (first !== undefined && !Number.isInteger(first))) {
  console.error('usage: npm run test:seeds -- N [firstSeed]')
  process.exit(2)
}

function testFiles(dir: string): string[] {
  return readdirSync(dir).flatMap((f) => {
    const p = join(dir, f)
    return statSync(p).isDirectory() ? testFiles(p) : p.endsWith('.test.ts') ? [p] : []
  })
}
const root = process.cwd()
const files = testFiles(join(root, 'tests'))
  .filter((f) => /from 'fast-check'/.test(readFileSync(f, 'utf8')) && f.includes(only))
  .map((f) => relative(root, f))
  .sort()

const vitest = await createVitest('test', { watch: false, reporters: [{}], silent: true })
const specs = await vitest.globTestSpecifications(files)
console.log(`${files.length} files with fast-check properties, ${n} seeds`)

let propertySpecs = specs
const started = performance.now()
let failedRuns = 0,
  failedTests = 0,
  passedTests = 0
for (let i = 0; i < n; i++) {
  const seed = first !== undefined ? first + i : (Math.random() * 2 ** 32) | 0
  vitest.provide('fcSeed', seed)
  const { testModules, unhandledErrors } = await vitest.runTestSpecifications(i === 0 ? specs : propertySpecs)
  const failures: string[] = []
  for (const m of testModules) {
    if (m.state() === 'failed' && m.errors().length > 0) {
      for (const e of m.errors()) failures.push(`  ${m.moduleId}: ${e.message}`)
    }
    for (const t of m.children.allTests()) {
      const r = t.result()
      if (r.state === 'passed') passedTests++
      if (r.state !== 'failed') continue
      failedTests++
      // fast-check's message (seed, path, counterexample), then the failing assertion it caught
      const msg = (r.errors ?? [])
        .map((e) => {
          const lines = e.message.split('\n').filter((l) => l.trim() !== '' && !l.startsWith('Hint:'))
          const cause = (e as { cause?: { message?: string } }).cause?.message
          return [...lines.slice(0, 4), ...(cause ? cause.split('\n').slice(0, 3) : [])].join('\n      ')
        })
        .join('\n      ')
      failures.push(`  ${relative(root, m.moduleId)} › ${t.fullName}\n      ${msg}`)
    }
  }
  if (i === 0) {
    // After the first seed, run only the tests that ran a property (tests/setup.ts marks them) in those files.
    propertySpecs = testModules.flatMap((m) => {
      const testIds = [...m.children.allTests()].filter((t) => t.meta().fastCheck).map((t) => t.id)
      return testIds.length > 0 ? [m.project.createSpecification(m.moduleId, { testIds })] : []
    })
    const names = propertySpecs.flatMap((s) => s.testIds ?? [])
    console.log(`${names.length} tests run a property; later seeds run only those`)
  }
  for (const e of unhandledErrors) failures.push(`  unhandled: ${String(e)}`)
  if (failures.length > 0) {
    failedRuns++
    console.log(`seed ${seed}: FAILED\n${failures.join('\n')}`)
  } else if ((i + 1) % 10 === 0 || i === n - 1) {
    console.log(`… ${i + 1}/${n} seeds, ${((performance.now() - started) / 1000).toFixed(0)} s`)
  }
}
await vitest.close()
const secs = ((performance.now() - started) / 1000).toFixed(0)
console.log(
  `test:seeds: ${n} seeds × ${files.length} files: ${failedRuns} seeds failed (${failedTests} failed, ` +
    `${passedTests} passed test runs) in ${secs} s`,
)
process.exit(failedRuns > 0 ? 1 : 0)
