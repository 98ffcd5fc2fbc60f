/**
 * A tiny side-by-side benchmark harness.
 *
 * Every candidate of one comparison runs in the same process, interleaved round by round,
 * so machine noise hits them alike; we report the median of the rounds and the ratio of
 * each candidate's throughput to the baseline's. Absolute numbers vary by up to 50% between
 * runs on this kind of machine; the ratios are what to read.
 *
 * Time is the process's own CPU time (process.cpuUsage), not the wall clock, so other jobs on
 * the machine do not count against a candidate; the candidates here are single-threaded.
 */

export interface Candidate {
  name: string
  /** Runs the work `iterations` times; returns something so the work cannot be optimised away. */
  run: (iterations: number) => unknown
}

export interface ComparisonResult {
  name: string
  opsPerSecond: number
  ratioToBaseline: number
}

/**
 * Keeps results alive so the JIT cannot drop the work: exported, so no engine can prove the writes unread.
 * @public
 */
export let sink: unknown = 0
function consume(value: unknown): void {
  sink = value
}

/** Milliseconds of CPU time spent by this process in `candidate.run(iterations)`. */
function timeOnce(candidate: Candidate, iterations: number): number {
  const start = process.cpuUsage()
  consume(candidate.run(iterations))
  const used = process.cpuUsage(start)
  return (used.user + used.system) / 1000
}

/** Picks an iteration count so that one round takes about `targetMs`. */
function calibrate(candidate: Candidate, targetMs: number): number {
  let iterations = 1
  for (;;) {
    const ms = timeOnce(candidate, iterations)
    if (ms >= targetMs / 4 || iterations > 1e9)
      return Math.max(1, Math.round((iterations * targetMs) / Math.max(ms, 1e-3)))
    iterations *= 4
  }
}

function median(values: number[]): number {
  const sorted = [...values].sort((a, b) => a - b)
  return sorted[Math.floor(sorted.length / 2)]
}

/**
 * Measures every candidate side by side and prints a table of ratios.
 * The first candidate is the baseline; `unit` names what one iteration is (e.g. "op", "step·point").
 */
export function compare(
  title: string,
  candidates: Candidate[],
  options: { rounds?: number; roundMs?: number; unit?: string; workPerIteration?: number } = {},
): ComparisonResult[] {
  const rounds = options.rounds ?? 7
  const roundMs = options.roundMs ?? 60
  const unit = options.unit ?? 'op'
  const work = options.workPerIteration ?? 1
  for (const c of candidates) timeOnce(c, 1000) // warm up the JIT
  const iterations = candidates.map((c) => calibrate(c, roundMs))
  const samples: number[][] = candidates.map(() => [])
  for (let round = 0; round < rounds; round++) {
    candidates.forEach((c, i) => {
      const ms = timeOnce(c, iterations[i])
      samples[i].push((iterations[i] * work * 1000) / ms)
    })
  }
  const rates = samples.map(median)
  const results = candidates.map((c, i) => ({
    name: c.name,
    opsPerSecond: rates[i],
    ratioToBaseline: rates[i] / rates[0],
  }))
  printTable(title, results, unit)
  return results
}

function printTable(title: string, results: ComparisonResult[], unit: string): void {
  const nameWidth = Math.max(...results.map((r) => r.name.length), 9)
  console.log(`\n${title}`)
  console.log(`  ${'candidate'.padEnd(nameWidth)}  ${(unit + '/s').padStart(14)}  ratio`)
  for (const r of results) {
    const rate = r.opsPerSecond.toExponential(3).padStart(14)
    console.log(`  ${r.name.padEnd(nameWidth)}  ${rate}  ${r.ratioToBaseline.toFixed(2)}×`)
  }
}
