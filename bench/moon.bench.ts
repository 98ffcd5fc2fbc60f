/**
 * The moon scene's loops (src/scenes/moon/simulation.ts), in steps·points per second, side by side with the same
 * loop written with gl-matrix and with a hand-inlined Float64Array loop (the practical limit, the baseline).
 * One iteration = one frame of all 2523 points. The step is 0.37° so that (a)'s rounded orbits do not turn
 * periodic during the run (at 5° they do, and then (a) skips ahead along its cycle: not a fair speed).
 *
 * Reading the ratios: a candidate whose factory runs once (the baseline, (c), (d)) lets V8 compile its closure with
 * the arrays as constants (function-context specialisation); (a) and (b), built for three precisions, share one
 * closure and do not get that. (c) runs the same kernel as (b) and shows the difference (≈1.7× against ≈1.1×).
 */
import { glMatrix, mat3 as glMat3, vec3 as glVec3 } from 'gl-matrix'
import { mat3 } from '../src/math'
import {
  createMoonMesh,
  MoonSimulation,
  multiplyRoundedInto,
  pointsInFastRange,
  rotationYRounded,
  rounding,
  runAdvanceRequest,
  transformPointsInto,
  type PrecisionKind,
  type SimulationSettings,
} from '../src/scenes/moon/model'
import { advanceRequest } from '../src/scenes/moon/advance-request'
import { advanceParts } from '../src/scenes/moon/advance-result'
import { compare, type Candidate } from './harness'

const STEP = 0.37
const mesh = createMoonMesh()
const n = mesh.pointCount
const rdy = mat3.rotationY((STEP * Math.PI) / 180)

/** Hand-inlined: P′ = Rdy·P′ over a Float64Array, every frame. */
function baseline(): Candidate {
  const points = new Float64Array(mesh.points)
  const [m0, m1, m2, m3, m4, m5, m6, m7, m8] = rdy
  return {
    name: 'hand-inlined Float64Array (a)',
    run(frames) {
      for (let f = 0; f < frames; f++) {
        for (let i = 0; i < points.length; i += 3) {
          const x = points[i],
            y = points[i + 1],
            z = points[i + 2]
          points[i] = m0 * x + m1 * y + m2 * z
          points[i + 1] = m3 * x + m4 * y + m5 * z
          points[i + 2] = m6 * x + m7 * y + m8 * z
        }
      }
      return points[0]
    },
  }
}

/** The same loop with gl-matrix: vec3.forEach(…, vec3.transformMat3, Rdy) every frame, float64 storage. */
function glMatrixLoop(): Candidate {
  glMatrix.setMatrixArrayType(Array)
  const points = new Float64Array(mesh.points)
  const m = glMat3.fromValues(rdy[0], rdy[3], rdy[6], rdy[1], rdy[4], rdy[7], rdy[2], rdy[5], rdy[8])
  return {
    name: 'gl-matrix vec3.forEach (a)',
    run(frames) {
      for (let f = 0; f < frames; f++) glVec3.forEach(points, 0, 0, 0, glVec3.transformMat3 as never, m)
      return points[0]
    },
  }
}

function methodA(kind: PrecisionKind, bits = 8): Candidate {
  const sim = new MoonSimulation(
    { precision: kind, bits, stepDegrees: STEP, repairEvery: 0, repairBy: 'rows' },
    mesh,
  )
  return {
    name: `scene (a) ${kind === 'bits' ? `${bits} bits` : kind}`,
    run(frames) {
      sim.advanceNow(sim.frame + frames, { record: false })
      return sim.pointsA[0]
    },
  }
}

/** (b) as the slide runs it, with the scene's kernels: P′ = R·P for every point, then R = R·Rdy, every frame. */
function methodB(kind: PrecisionKind, bits = 8): Candidate {
  const r = rounding(kind, bits)
  const initial = Float64Array.from(mesh.points, r.round)
  const checked = pointsInFastRange(initial) // once, as MoonSimulation does
  const out = new Float64Array(initial.length)
  const R = Float64Array.from(mat3.identity())
  const step = rotationYRounded(new Float64Array(9), (STEP * Math.PI) / 180, r)
  return {
    name: `scene (b) ${kind === 'bits' ? `${bits} bits` : kind}`,
    run(frames) {
      for (let f = 0; f < frames; f++) {
        transformPointsInto(out, R, initial, r, checked)
        multiplyRoundedInto(R, R, step, r)
      }
      return out[0]
    },
  }
}

function methodC(): Candidate {
  const r = rounding('float64', 52)
  const out = new Float64Array(mesh.points.length)
  const R = new Float64Array(9)
  let frame = 0
  return {
    name: 'scene (c) float64',
    run(frames) {
      for (let f = 0; f < frames; f++, frame++) {
        rotationYRounded(R, (((frame * STEP) % 360) * Math.PI) / 180, r)
        transformPointsInto(out, R, mesh.points, r)
      }
      return out[0]
    },
  }
}

function methodD(): Candidate {
  const initial = Float32Array.from(mesh.points)
  const out = new Float32Array(initial.length)
  const R = new Float32Array([1, 0, 0, 0, 1, 0, 0, 0, 1])
  const step = new Float32Array([rdy[0], rdy[3], rdy[6], rdy[1], rdy[4], rdy[7], rdy[2], rdy[5], rdy[8]])
  return {
    name: 'scene (d) gl-matrix float32',
    run(frames) {
      for (let f = 0; f < frames; f++) {
        out.set(initial)
        glVec3.forEach(out, 0, 0, 0, glVec3.transformMat3 as never, R)
        glMat3.multiply(R, R, step)
      }
      return out[0]
    },
  }
}

const results = compare(
  `moon: one frame of ${n} points (ratio to the hand-inlined float64 loop)`,
  [
    baseline(),
    glMatrixLoop(),
    methodA('float64'),
    methodB('float64'),
    methodC(),
    methodD(),
    methodA('float32'),
    methodB('float32'),
    methodA('bits', 8),
    methodB('bits', 8),
  ],
  { unit: 'step·point', workPerIteration: n },
)

// The goals (issue 15): (b) in float64 ≥ 0.9× the hand-inlined loop; the emulated precisions within 2× of the same
// method in float64 (ratio ≥ 0.5), from the same run.
const rate = (name: string): number => results.find((r) => r.name === name)?.opsPerSecond ?? NaN
const goals: [string, number, number][] = [
  ['(b) float64 / hand-inlined', rate('scene (b) float64') / rate(results[0].name), 0.9],
]
for (const method of ['a', 'b']) {
  for (const kind of ['float32', '8 bits']) {
    const name = `(${method}) ${kind} / (${method}) float64`
    goals.push([name, rate(`scene (${method}) ${kind}`) / rate(`scene (${method}) float64`), 0.5])
  }
}
console.log('\n  goal                            ratio   goal   ')
for (const [name, ratio, goal] of goals) {
  const verdict = ratio >= goal ? 'pass' : 'FAIL'
  console.log(`  ${name.padEnd(30)}  ${ratio.toFixed(2)}×  ≥ ${goal}×  ${verdict}`)
}

// ----- The tour's long runs (issue 27): the whole advance on one thread against its two parts, as the workers run
// them (each part timed alone, in CPU time; on two cores the slower part is the wall time, plus the workers' start).
const TOUR_RUNS: [string, SimulationSettings, number][] = [
  ['step 5: float64, 72 000', tourSettings('float64'), 72_000],
  ['step 6: float32, 72 000', tourSettings('float32'), 72_000],
  ['step 7: float32, 720 000', tourSettings('float32'), 720_000],
]
function tourSettings(precision: PrecisionKind): SimulationSettings {
  return { precision, bits: 8, stepDegrees: 5, repairEvery: 0, repairBy: 'rows' }
}
const cpuMs = (run: () => void): number => {
  const start = process.cpuUsage()
  run()
  const used = process.cpuUsage(start)
  return (used.user + used.system) / 1000
}
const parts = advanceParts(n, 2)
console.log(
  '\n  tour run                    one thread   part 1   part 2 (+ matrices)   slower part / one thread',
)
for (const [name, settings, frames] of TOUR_RUNS) {
  const rounds = 3
  const whole: number[] = []
  const byPart: number[][] = [[], []]
  for (let round = 0; round < rounds; round++) {
    whole.push(cpuMs(() => new MoonSimulation(settings, mesh).advanceNow(frames)))
    parts.forEach((part, i) => {
      const request = advanceRequest(new MoonSimulation(settings, mesh), frames, part)
      byPart[i].push(cpuMs(() => runAdvanceRequest(request)))
    })
  }
  const median = (values: number[]): number =>
    [...values].sort((a, b) => a - b)[Math.floor(values.length / 2)]
  const [one, first, second] = [median(whole), median(byPart[0]), median(byPart[1])]
  console.log(
    `  ${name.padEnd(26)}  ${one.toFixed(0).padStart(7)} ms  ${first.toFixed(0).padStart(4)} ms  ${second
      .toFixed(0)
      .padStart(4)} ms                  ${(Math.max(first, second) / one).toFixed(2)}×`,
  )
}
