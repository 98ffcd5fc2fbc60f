/**
 * An advance's outcome as plain data (typed arrays and numbers, so that a worker can post it), how parts of one
 * advance merge, and how the outcome is committed to the simulation. Pure: no DOM.
 *
 * The points of (a) do not interact: an advance splits into parts, each with a range of points, and one of them also
 * carries the matrices of (b), (d) and the points of (b), (c), (d) at the sampled frames. Merged, the parts give
 * the whole advance's numbers bit for bit: each point's state is its own, the shape error of (a) is a maximum over
 * the points (order does not change a maximum; a NaN, an overflow, wins as it does in one job), and the radius error of
 * (a) is the moon's centre's (point 0), which one part holds.
 */
import { SERIES_COUNT, S_RADIUS_A, S_SHAPE_A } from './history'
import { CENTRE } from './mesh'
import type { MoonSimulation } from './simulation'

/** Which part of an advance a job does: the points [from, to) of (a), and the matrices (b), (d) or not. */
export interface AdvancePart {
  readonly from: number
  readonly to: number
  readonly matrices: boolean
}

/**
 * The share of the points that go to the part without the matrices: the matrices (R ← R·Rdy a frame for (b) and
 * (d), and the sampled frames' points of (b), (c), (d)) cost about what a tenth of (a)'s points do (the tour's runs
 * in bench/moon.bench.ts, which times the two parts).
 */
const SHARE_WITHOUT_MATRICES = 0.55

/** An advance of `pointCount` points in `count` parts (1 or 2): the matrices with the last. */
export function advanceParts(pointCount: number, count: 1 | 2): AdvancePart[] {
  if (count === 1) return [{ from: 0, to: pointCount, matrices: true }]
  const split = Math.round(pointCount * SHARE_WITHOUT_MATRICES)
  return [
    { from: 0, to: split, matrices: false },
    { from: split, to: pointCount, matrices: true },
  ]
}

export interface AdvanceResult {
  readonly start: number
  readonly target: number
  readonly part: AdvancePart
  /** (a)'s points at the target: those of the part's range (the others as they were at the start). */
  readonly pointsA: Float64Array
  /** (b)'s and (d)'s R at the target (at the start in a part without the matrices). */
  readonly matrixB: Float64Array
  readonly matrixD: Float32Array
  readonly overflow: { readonly a: number | null; readonly b: number | null; readonly d: number | null }
  /** The longest period of a point of (a) seen to repeat, and whether every point of the part was. */
  readonly longestCycle: number
  readonly allPeriodic: boolean
  readonly periodB: number | null
  readonly periodD: number | null
  readonly sampleFrames: Float64Array
  /** SERIES_COUNT values a sampled frame. */
  readonly sampleValues: Float64Array
}

const earliest = (x: number | null, y: number | null): number | null =>
  x === null ? y : y === null ? x : Math.min(x, y)

/** The parts of one advance (disjoint point ranges covering all the points; one with the matrices) as one result. */
export function mergeAdvanceResults(parts: readonly AdvanceResult[]): AdvanceResult {
  const withMatrices = parts.find((p) => p.part.matrices)
  const withCentre = parts.find((p) => p.part.from <= CENTRE && CENTRE < p.part.to)
  if (!withMatrices || !withCentre)
    throw new Error('mergeAdvanceResults: no part has the matrices or the centre')
  const pointsA = new Float64Array(withMatrices.pointsA.length)
  const sampleValues = new Float64Array(withMatrices.sampleValues)
  let overflowA: number | null = null
  let from = Infinity,
    to = -Infinity
  for (const p of parts) {
    pointsA.set(p.pointsA.subarray(3 * p.part.from, 3 * p.part.to), 3 * p.part.from)
    overflowA = earliest(overflowA, p.overflow.a)
    from = Math.min(from, p.part.from)
    to = Math.max(to, p.part.to)
  }
  for (let row = 0; row < sampleValues.length; row += SERIES_COUNT) {
    let worst = 0
    for (const p of parts) {
      const e = p.sampleValues[row + S_SHAPE_A]
      if (worst === worst && !(e <= worst)) worst = e // as the job keeps it: a NaN sticks
    }
    sampleValues[row + S_SHAPE_A] = worst
    sampleValues[row + S_RADIUS_A] = withCentre.sampleValues[row + S_RADIUS_A]
  }
  return {
    ...withMatrices,
    part: { from, to, matrices: true },
    pointsA,
    overflow: { ...withMatrices.overflow, a: overflowA },
    longestCycle: Math.max(...parts.map((p) => p.longestCycle)),
    allPeriodic: parts.every((p) => p.allPeriodic),
    sampleValues,
  }
}

/** Makes `result` (of a whole advance, or merged parts) the simulation's state, and records its samples. */
export function commitAdvance(sim: MoonSimulation, result: AdvanceResult): void {
  sim.pointsA.set(result.pointsA)
  sim.matrixB.set(result.matrixB)
  sim.matrixD.set(result.matrixD)
  sim.frame = result.target
  sim.overflow.a = result.overflow.a
  sim.overflow.b = result.overflow.b
  sim.overflow.d = result.overflow.d
  if (result.target > result.start && result.allPeriodic && result.longestCycle > 0)
    sim.periodicity.a = result.longestCycle
  if (result.periodB !== null) sim.periodicity.b = result.periodB
  if (result.periodD !== null) sim.periodicity.d = result.periodD
  const row = new Float64Array(SERIES_COUNT)
  for (let j = 0; j < result.sampleFrames.length; j++) {
    for (let s = 0; s < SERIES_COUNT; s++) row[s] = result.sampleValues[j * SERIES_COUNT + s]
    sim.history.push(result.sampleFrames[j], row)
  }
}
