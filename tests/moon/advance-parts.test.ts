/**
 * The moon's long runs off the main thread (issue 27): an advance split into parts over the points, each run as a
 * worker runs it (a request copied as postMessage copies it, runAdvanceRequest, the reply copied back), merges
 * into the numbers of the slides' loops run frame by frame (tests/moon/literal.ts), and into the same history,
 * overflow and periodicity as one advance on the main thread.
 */
import fc from 'fast-check'
import { describe, expect, it } from 'vitest'
import { advanceRequest } from '../../src/scenes/moon/advance-request'
import {
  advanceParts,
  commitAdvance,
  mergeAdvanceResults,
  type AdvancePart,
  type AdvanceResult,
} from '../../src/scenes/moon/advance-result'
import {
  createMoonMesh,
  MoonSimulation,
  runAdvanceRequest,
  SERIES_COUNT,
  S_RADIUS_A,
  S_SHAPE_A,
  S_SHAPE_B,
  type MoonMesh,
  type SimulationSettings,
} from '../../src/scenes/moon/model'
import { settings, small } from './fixtures'
import { literal } from './literal'

/** Advances `sim` to `target` in `parts`, each through a request and a reply copied as a worker's messages are. */
function advanceInParts(sim: MoonSimulation, target: number, parts: AdvancePart[]): void {
  const results = parts.map((part) => {
    const request = structuredClone(advanceRequest(sim, target, part))
    const progress: number[] = []
    const result = structuredClone(runAdvanceRequest(request, (p) => progress.push(p)))
    // Progress only moves forward, and stays within 0…1.
    for (let i = 1; i < progress.length; i++) expect(progress[i]).toBeGreaterThanOrEqual(progress[i - 1])
    for (const p of progress) expect(p >= 0 && p <= 1).toBe(true)
    return result
  })
  commitAdvance(sim, mergeAdvanceResults(results))
}

/** Two parts split at `at` (the matrices with the second), or one part for all (as advanceParts splits, anywhere). */
function split(mesh: MoonMesh, at: number): AdvancePart[] {
  const n = mesh.pointCount
  if (at <= 0 || at >= n) return [{ from: 0, to: n, matrices: true }]
  return [
    { from: 0, to: at, matrices: false },
    { from: at, to: n, matrices: true },
  ]
}

function expectSameState(sim: MoonSimulation, whole: MoonSimulation): void {
  expect(sim.frame).toBe(whole.frame)
  expect(Array.from(sim.pointsA)).toEqual(Array.from(whole.pointsA))
  expect(Array.from(sim.matrixB)).toEqual(Array.from(whole.matrixB))
  expect(Array.from(sim.matrixD)).toEqual(Array.from(whole.matrixD))
  expect(sim.overflow).toEqual(whole.overflow)
  expect(sim.periodicity).toEqual(whole.periodicity)
  expect(sim.history.stride).toBe(whole.history.stride)
  expect(sim.history.length).toBe(whole.history.length)
  const length = sim.history.length
  expect(Array.from(sim.history.frames.subarray(0, length))).toEqual(
    Array.from(whole.history.frames.subarray(0, length)),
  )
  sim.history.values.forEach((series, s) =>
    expect(Array.from(series.subarray(0, length)), `series ${s}`).toEqual(
      Array.from(whole.history.values[s].subarray(0, length)),
    ),
  )
}

describe('an advance in parts, as the workers run it', () => {
  it('equals the slides’ loops frame by frame, and one advance here, for random settings and splits', () => {
    fc.assert(
      fc.property(
        fc.constantFrom<SimulationSettings['precision']>('float64', 'float32', 'bits'),
        fc.integer({ min: 4, max: 30 }),
        fc.constantFrom(5, 1, 7.5, 0.37, 120),
        fc.integer({ min: 0, max: 1500 }),
        fc.constantFrom(0, 0, 1, 7, 64),
        fc.integer({ min: 0, max: small.pointCount }),
        fc.integer({ min: 0, max: 1500 }),
        (kind, bits, step, frames, repairEvery, at, before) => {
          const s = settings({ precision: kind, bits, stepDegrees: step, repairEvery })
          const sim = new MoonSimulation(s, small)
          const whole = new MoonSimulation(s, small)
          // From a frame the simulation has reached already (a jump after a seek), as the scene does.
          const start = Math.min(before, frames)
          sim.advanceNow(start)
          whole.advanceNow(start)
          advanceInParts(sim, frames, split(small, at))
          whole.advanceNow(frames)
          const ref = literal(small, s, frames)
          expect(Array.from(sim.pointsA)).toEqual(ref.a)
          expect(Array.from(sim.matrixB)).toEqual(ref.R)
          expect(Array.from(sim.pointsC())).toEqual(ref.c)
          expect(Array.from(sim.matrixD)).toEqual(Array.from(ref.D))
          expectSameState(sim, whole)
        },
      ),
      { numRuns: 40 },
    )
  })

  it('past the frames where points of (a) are parked on their cycles: 8 bits on a small moon, tour step 6’s float32', () => {
    const bits = settings({ precision: 'bits', bits: 8 })
    const sim = new MoonSimulation(bits, small)
    advanceInParts(sim, 20_000, split(small, 9))
    const ref = literal(small, bits, 20_000)
    expect(Array.from(sim.pointsA)).toEqual(ref.a)
    expect(sim.periodicity.a).not.toBeNull() // every point was parked, in both parts
    // The full moon in float32 at 5°: points are seen to repeat from frame 1600 and parked when the frames left are
    // more than 8 cycles (8 · 576): by 8000 frames some are.
    const s = settings({ precision: 'float32' })
    const moon = createMoonMesh()
    const parts = new MoonSimulation(s, moon)
    const whole = new MoonSimulation(s, moon)
    advanceInParts(parts, 8000, advanceParts(moon.pointCount, 2))
    whole.advanceNow(8000)
    expect(whole.scratchA.parkedAt.some((frame) => frame >= 0)).toBe(true)
    expectSameState(parts, whole)
  })
})

describe('merging the parts', () => {
  /** A result of `part` whose sampled rows hold `shapeA` and `radiusA`, and `other` in the other series. */
  const part = (p: AdvancePart, shapeA: number[], radiusA: number[], other: number): AdvanceResult => {
    const sampleValues = new Float64Array(shapeA.length * SERIES_COUNT).fill(other)
    shapeA.forEach((e, j) => {
      sampleValues[j * SERIES_COUNT + S_SHAPE_A] = e
      sampleValues[j * SERIES_COUNT + S_RADIUS_A] = radiusA[j]
    })
    return {
      start: 0,
      target: 10,
      part: p,
      pointsA: new Float64Array(3 * 4).fill(p.from + 1),
      matrixB: new Float64Array(9).fill(p.matrices ? 2 : 0),
      matrixD: new Float32Array(9).fill(p.matrices ? 3 : 0),
      overflow: { a: p.matrices ? 7 : 5, b: p.matrices ? 8 : null, d: null },
      longestCycle: p.matrices ? 72 : 792,
      allPeriodic: p.matrices,
      periodB: p.matrices ? 72 : null,
      periodD: null,
      sampleFrames: Float64Array.from(shapeA, (_, j) => j + 1),
      sampleValues,
    }
  }

  it('takes each part’s points, the largest shape error (a NaN, an overflow, wins), the centre’s radius error', () => {
    const first = part({ from: 0, to: 2, matrices: false }, [0.5, 0.1, NaN], [0.25, 0.125, 0.5], 0)
    const second = part({ from: 2, to: 4, matrices: true }, [0.25, 0.75, 0.5], [9, 9, 9], 4)
    for (const order of [
      [first, second],
      [second, first],
    ]) {
      const merged = mergeAdvanceResults(order)
      expect(Array.from(merged.pointsA)).toEqual([1, 1, 1, 1, 1, 1, 3, 3, 3, 3, 3, 3])
      const column = (s: number) => [0, 1, 2].map((j) => merged.sampleValues[j * SERIES_COUNT + s])
      expect(column(S_SHAPE_A)).toEqual([0.5, 0.75, NaN])
      expect(column(S_RADIUS_A)).toEqual([0.25, 0.125, 0.5]) // point 0, the centre, is in the first part
      expect(column(S_SHAPE_B)).toEqual([4, 4, 4]) // the matrices' part's
      expect(merged.overflow).toEqual({ a: 5, b: 8, d: null })
      expect(merged.longestCycle).toBe(792)
      expect(merged.allPeriodic).toBe(false)
      expect(Array.from(merged.matrixB)).toEqual(new Array(9).fill(2))
      expect(merged.periodB).toBe(72)
    }
  })

  it('refuses parts without the matrices or without the centre', () => {
    const first = part({ from: 0, to: 2, matrices: false }, [0], [0], 0)
    const second = part({ from: 2, to: 4, matrices: true }, [0], [0], 0)
    expect(() => mergeAdvanceResults([first])).toThrow(/matrices/)
    expect(() => mergeAdvanceResults([second])).toThrow(/centre/)
  })
})
