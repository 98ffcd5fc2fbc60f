/**
 * Advancing the simulation: resumable slices, Brent's cycle detection for (a)'s points and for (b)'s and (d)'s
 * matrices, so that 10 000 orbits or 10⁷ frames at low precision are quick.
 */
import { mat3 as glMat3, vec3 as glVec3 } from 'gl-matrix'
import { frameAngle, rotationYRounded } from './angles'
import {
  SERIES,
  SERIES_COUNT,
  S_ORTHO_B,
  S_ORTHO_D,
  S_RADIUS_A,
  S_RADIUS_B,
  S_RADIUS_C,
  S_RADIUS_D,
  S_SHAPE_A,
  S_SHAPE_B,
  S_SHAPE_C,
  S_SHAPE_D,
} from './history'
import { transformBits, transformFloat32, transformFloat64 } from './kernels'
import { errorsAgainstExact } from './measurement'
import { orthonormalityError, orthonormalizeInPlace } from './repair'
import { transformPointsInto } from './rounding'
import type { AdvanceRequest } from './advance-request'
import { commitAdvance, type AdvancePart, type AdvanceResult } from './advance-result'
import { CENTRE, type MoonMesh } from './mesh'
import { installAdvance, MAX_STORED_CYCLE, MoonSimulation, type Advance } from './simulation'
import {
  iteratePoint,
  multiplyRoundedInto,
  stepPointsBits,
  stepPointsFloat32,
  stepPointsFloat64,
} from './step-kernels'

const _point = new Float64Array(3)

/**
 * The smallest period of a stored cycle whose length L is known to be a period (Brent with a check stride gives a
 * multiple of the true one): the smallest divisor d of L with state(d) = state(0).
 */
function smallestPeriod(buffer: Float64Array, length: number): number {
  for (let d = 1; d < length; d++) {
    if (length % d !== 0) continue
    const q = 3 * d
    if (buffer[q] === buffer[0] && buffer[q + 1] === buffer[1] && buffer[q + 2] === buffer[2]) return d
  }
  return length
}

/** How many frame-major point-steps one step of a point run alone costs (measured: 4–8; the larger is safe). */
const SINGLE_POINT_COST = 8

/** Cycle checks for (a) every this many frames: often enough to find short cycles soon, rarely enough to cost nothing. */
const CYCLE_CHECK_FRAMES = 64

/**
 * One advance from the simulation's frame to `target`, in resumable slices (run(units) does about `units`
 * point-steps and returns true when finished). It works on copies and commits when it finishes.
 *
 * (a) runs frame-major over the points still "active". Every CYCLE_CHECK_FRAMES frames Brent's cycle detection
 * looks at each point (the points do not interact); a point seen to repeat is parked, and at the end its state at
 * the target (and at the sampled frames) is read off its stored cycle. That is what makes 10 000 orbits or 10⁷
 * frames at low precision quick. A point that overflows is parked as lost. (b) and (d) only carry R from frame to
 * frame; their points (and (c)'s) are computed at the frames that are looked at: the sampled frames and the last one.
 * The results are the same as running the slide's loops frame by frame (the tests check it bit for bit).
 *
 * A job may do a part only (`part`): the points [from, to) of (a), and the matrices or not. The points do not
 * interact, so two parts run side by side (in two workers) and their results merge (mergeAdvanceResults) into the
 * whole job's, bit for bit.
 */
export class AdvanceJob implements Advance {
  readonly start: number
  readonly target: number
  done = false
  private readonly sim: MoonSimulation
  private readonly part: AdvancePart
  /** (a)'s points of this part, a view into nextA (the plain loop runs over them while every one is active). */
  private readonly partA: Float64Array
  private readonly nextA: Float64Array
  private readonly nextB = new Float64Array(9)
  private readonly nextD: Float32Array
  // Sampled frames and the errors at them.
  readonly sampleFrames: Float64Array
  private readonly sampleCos: Float64Array
  private readonly sampleSin: Float64Array
  /** Per sample: SERIES.length values. */
  readonly sampleValues: Float64Array
  private phase: 'a' | 'resolve' | 'matrices' | 'done' = 'a'
  // (a): the frame every active point is at, and the next sample
  private frameA = 0
  private sampleA = 0
  private activeCount = 0
  /** True while no point has been parked: active is 0, 1, 2, … in order. */
  private allActive = true
  /** Next point to resolve in the 'resolve' phase. */
  private resolvePoint = 0
  private longestCycle = 0
  private allPeriodic = true
  private overflowA: number | null
  // (b), (d), frame by frame
  private matrixFrame = 0
  private matrixSample = 0
  private overflowB: number | null
  private overflowD: number | null
  private readonly brentB: BrentState<Float64Array> = newBrent(new Float64Array(9))
  private readonly brentD: BrentState<Float32Array> = newBrent(new Float32Array(9))
  private readonly scratch = new Float64Array(9)
  private readonly scratchE = new Float64Array(2)

  constructor(
    sim: MoonSimulation,
    target: number,
    record: boolean,
    part: AdvancePart = { from: 0, to: sim.mesh.pointCount, matrices: true },
  ) {
    this.sim = sim
    this.part = part
    this.start = sim.frame
    this.target = target
    this.nextA = new Float64Array(sim.pointsA)
    this.partA = this.nextA.subarray(3 * part.from, 3 * part.to)
    this.nextB.set(sim.matrixB)
    this.nextD = new Float32Array(sim.matrixD)
    this.overflowA = sim.overflow.a
    this.overflowB = sim.overflow.b
    this.overflowD = sim.overflow.d
    const stride = record ? sim.history.prepare(target) : 1
    const first = Math.floor(this.start / stride) * stride + stride
    const count = record && target >= first ? Math.floor((target - first) / stride) + 1 : 0
    this.sampleFrames = new Float64Array(count)
    this.sampleCos = new Float64Array(count)
    this.sampleSin = new Float64Array(count)
    for (let j = 0; j < count; j++) {
      const frame = first + j * stride
      this.sampleFrames[j] = frame
      const theta = frameAngle(frame, sim.settings.stepDegrees)
      this.sampleCos[j] = Math.cos(theta)
      this.sampleSin[j] = Math.sin(theta)
    }
    this.sampleValues = new Float64Array(count * SERIES.length)
    this.matrixFrame = this.start
    this.frameA = this.start
    const a = sim.scratchA
    for (let p = part.from; p < part.to; p++) {
      a.active[p - part.from] = p
      a.parkedAt[p] = -1
      a.brentPower[p] = 0 // 0: not armed yet
    }
    this.activeCount = part.to - part.from
    this.resolvePoint = part.from
    if (this.target === this.start) this.phase = part.matrices ? 'matrices' : 'done'
  }

  /** 0…1. */
  get progress(): number {
    if (this.done) return 1
    const span = Math.max(1, this.target - this.start)
    // (a) dominates the work; resolving the parked points and the matrices are quick.
    if (this.phase === 'a') return 0.85 * ((this.frameA - this.start) / span)
    if (this.phase === 'resolve') {
      const { from, to } = this.part
      return 0.85 + 0.1 * ((this.resolvePoint - from) / Math.max(1, to - from))
    }
    return 0.95 + 0.05 * ((this.matrixFrame - this.start) / span)
  }

  /** Does about `units` point-steps; returns true when the job is finished (and committed). */
  run(units: number): boolean {
    let budget = units
    while (!this.done && budget > 0) {
      if (this.phase === 'a') budget -= this.runPoints(budget)
      else if (this.phase === 'resolve') budget -= this.resolveParked(budget)
      else if (this.phase === 'matrices') budget -= this.runMatrices(budget)
      else this.commit()
    }
    return this.done
  }

  // ----- (a) -----

  private recordSampleA(j: number, point: number, x: number, y: number, z: number): void {
    const i = 3 * point
    const init = this.sim.initial
    const c = this.sampleCos[j],
      s = this.sampleSin[j]
    const x0 = init[i],
      y0 = init[i + 1],
      z0 = init[i + 2]
    const dx = x - (c * x0 + s * z0),
      dy = y - y0,
      dz = z - (-s * x0 + c * z0)
    const r = this.sim.mesh.orbitRadius
    const e = Math.sqrt(dx * dx + dy * dy + dz * dz) / r
    const row = j * SERIES_COUNT
    const worst = this.sampleValues[row + S_SHAPE_A]
    if (worst === worst && !(e <= worst)) this.sampleValues[row + S_SHAPE_A] = e // NaN (an overflow) sticks
    if (point === CENTRE) {
      this.sampleValues[row + S_RADIUS_A] = Math.abs(Math.hypot(x, y, z) - this.sim.initialLength[CENTRE]) / r
    }
  }

  /** The first sample after `frame`. */
  private firstSampleAfter(frame: number): number {
    const frames = this.sampleFrames
    if (frames.length === 0 || frame < frames[0]) return 0
    const stride = frames.length > 1 ? frames[1] - frames[0] : 1
    return Math.min(frames.length, Math.floor((frame - frames[0]) / stride) + 1)
  }

  /** Advances the active points frame-major between events (samples, repairs, cycle checks); returns the work. */
  private runPoints(budget: number): number {
    const sim = this.sim
    const a = sim.scratchA
    const next = this.nextA
    const target = this.target
    const repairEvery = sim.settings.repairEvery
    const frames = this.sampleFrames
    const m = sim.stepMatrix
    const r = sim.rounding
    let work = 0
    while (work < budget) {
      const count = this.activeCount
      let f = this.frameA
      if (count === 0 || f >= target) {
        this.phase = 'resolve'
        return work
      }
      // Run to the next event.
      let until = Math.min(target, f + Math.max(1, Math.floor((budget - work) / count)))
      const j = this.sampleA
      if (j < frames.length && frames[j] < until) until = frames[j]
      if (repairEvery > 0) until = Math.min(until, (Math.floor(f / repairEvery) + 1) * repairEvery)
      until = Math.min(until, (Math.floor(f / CYCLE_CHECK_FRAMES) + 1) * CYCLE_CHECK_FRAMES)
      const steps = until - f
      if (this.allActive) {
        // Until a point is parked every point is active, in order: the plain loop, without the index list.
        const part = this.partA
        for (let k = 0; k < steps; k++) {
          if (r.mode === 0) transformFloat64(part, m, part)
          else if (r.mode === 1) transformFloat32(part, m, part)
          else transformBits(part, m, part, r.splitter, r.round)
        }
      } else if (r.mode === 0) stepPointsFloat64(next, a.active, count, m, steps)
      else if (r.mode === 1) stepPointsFloat32(next, a.active, count, m, steps)
      else stepPointsBits(next, a.active, count, m, steps, r.splitter, r.round)
      work += steps * count
      f = this.frameA = until
      if (repairEvery > 0 && f % repairEvery === 0) {
        // Re-project onto each point's sphere |P| = |P₀| (a rotation keeps lengths), in float64, stored rounded.
        for (let k = 0; k < count; k++) {
          const p = a.active[k],
            i = 3 * p
          const length = Math.hypot(next[i], next[i + 1], next[i + 2])
          if (!(length > 0 && length < Infinity)) continue
          const scale = sim.initialLength[p] / length
          next[i] = r.round(next[i] * scale)
          next[i + 1] = r.round(next[i + 1] * scale)
          next[i + 2] = r.round(next[i + 2] * scale)
        }
      }
      if (j < frames.length && frames[j] === f) {
        for (let k = 0; k < count; k++) {
          const p = a.active[k],
            i = 3 * p
          this.recordSampleA(j, p, next[i], next[i + 1], next[i + 2])
        }
        this.sampleA = j + 1
      }
      if (f % CYCLE_CHECK_FRAMES === 0) this.checkPoints(f, repairEvery === 0)
    }
    return work
  }

  /**
   * At a check frame: parks the points that overflowed, and (without a repair, where the map is the same every
   * frame) runs one step of Brent's cycle detection on each (Brent 1980, "An improved Monte Carlo factorization
   * algorithm"), parking the points seen to repeat.
   */
  private checkPoints(frame: number, detectCycles: boolean): void {
    const a = this.sim.scratchA
    const next = this.nextA
    for (let k = 0; k < this.activeCount; k++) {
      const p = a.active[k],
        i = 3 * p
      const x = next[i],
        y = next[i + 1],
        z = next[i + 2]
      let park = false
      if (!(Math.abs(x) + Math.abs(y) + Math.abs(z) < Infinity)) {
        // Lost to overflow (or NaN): say by which frame, and stop iterating it.
        if (this.overflowA === null || frame < this.overflowA) this.overflowA = frame
        a.cycle[p] = 0
        park = true
      } else if (detectCycles && a.brentPower[p] < Infinity) {
        if (a.brentPower[p] === 0) {
          a.tortoise[i] = x
          a.tortoise[i + 1] = y
          a.tortoise[i + 2] = z
          a.brentPower[p] = 1
          a.brentLambda[p] = 0
        } else {
          const lambda = ++a.brentLambda[p]
          if (x === a.tortoise[i] && y === a.tortoise[i + 1] && z === a.tortoise[i + 2]) {
            const length = lambda * CYCLE_CHECK_FRAMES
            // Storing the cycle runs the point alone (a dependency chain, several times slower a frame than the
            // frame-major loop): worth it only when the frames it saves are many more than the cycle is long.
            if (length <= MAX_STORED_CYCLE && SINGLE_POINT_COST * length < this.target - frame) {
              a.cycle[p] = length
              park = true
            } else a.brentPower[p] = Infinity // keep iterating this one with the others
          } else if (a.brentPower[p] === lambda) {
            a.tortoise[i] = x
            a.tortoise[i + 1] = y
            a.tortoise[i + 2] = z
            a.brentPower[p] *= 2
            a.brentLambda[p] = 0
          }
        }
      }
      if (park) {
        this.allActive = false
        a.parkedAt[p] = frame
        a.active[k] = a.active[this.activeCount - 1]
        this.activeCount--
        k--
      }
    }
  }

  /** Brings the parked points to the target: read off their stored cycles, or lost to overflow. */
  private resolveParked(budget: number): number {
    const sim = this.sim
    const a = sim.scratchA
    const next = this.nextA
    const frames = this.sampleFrames
    const buffer = sim.cycleBuffer
    const r = sim.rounding
    const n = this.part.to
    const target = this.target
    let work = 0
    while (work < budget && this.resolvePoint < n) {
      const p = this.resolvePoint++
      const start = a.parkedAt[p]
      if (start < 0) {
        this.allPeriodic = false // still active at the target: no cycle seen
        continue
      }
      const i = 3 * p
      let length = a.cycle[p]
      const j0 = this.firstSampleAfter(start)
      if (length === 0) {
        this.allPeriodic = false
        for (let j = j0; j < frames.length; j++) this.recordSampleA(j, p, NaN, NaN, NaN)
        work += frames.length - j0 + 1
        continue
      }
      // state(F) = state(start + (F − start) mod L) for every F ≥ start.
      const point = _point
      point[0] = buffer[0] = next[i]
      point[1] = buffer[1] = next[i + 1]
      point[2] = buffer[2] = next[i + 2]
      if (j0 >= frames.length && target - start < length) {
        iteratePoint(point, sim.stepMatrix, target - start, null, r.mode, r.splitter, r.round)
        work += target - start
      } else {
        iteratePoint(point, sim.stepMatrix, length - 1, buffer, r.mode, r.splitter, r.round)
        length = smallestPeriod(buffer, length)
        for (let j = j0; j < frames.length; j++) {
          const q = 3 * ((frames[j] - start) % length)
          this.recordSampleA(j, p, buffer[q], buffer[q + 1], buffer[q + 2])
        }
        const q = 3 * ((target - start) % length)
        point[0] = buffer[q]
        point[1] = buffer[q + 1]
        point[2] = buffer[q + 2]
        work += length + frames.length - j0
      }
      if (length > this.longestCycle) this.longestCycle = length
      next[i] = point[0]
      next[i + 1] = point[1]
      next[i + 2] = point[2]
    }
    if (this.resolvePoint >= n) this.phase = this.part.matrices ? 'matrices' : 'done'
    return Math.max(work, 1)
  }

  // ----- (b), (c), (d) -----

  private runMatrices(budget: number): number {
    const sim = this.sim
    const r = sim.rounding
    const repairEvery = sim.settings.repairEvery
    const n = sim.mesh.pointCount
    let work = 0
    while (work < budget && this.matrixFrame < this.target) {
      // End of frame n: R = R·Rdy (b at the working precision, d with gl-matrix), then the repair if it is due.
      // Once a matrix has overflowed it stays NaN: no need to keep multiplying it.
      if (this.overflowB === null) multiplyRoundedInto(this.nextB, this.nextB, sim.stepMatrix, r)
      if (this.overflowD === null) glMat3.multiply(this.nextD, this.nextD, sim.stepMatrixD)
      this.matrixFrame++
      const f = this.matrixFrame
      work += 1
      if (repairEvery > 0 && f % repairEvery === 0) {
        if (orthonormalizeInPlace(this.nextB, sim.settings.repairBy)) {
          for (let i = 0; i < 9; i++) this.nextB[i] = r.round(this.nextB[i])
        }
        for (let i = 0; i < 3; i++)
          for (let jj = 0; jj < 3; jj++) this.scratch[3 * i + jj] = this.nextD[3 * jj + i]
        if (orthonormalizeInPlace(this.scratch, sim.settings.repairBy)) {
          for (let i = 0; i < 3; i++)
            for (let jj = 0; jj < 3; jj++) this.nextD[3 * jj + i] = this.scratch[3 * i + jj]
        }
      }
      if (this.overflowB === null && !finite9(this.nextB)) this.overflowB = f
      if (this.overflowD === null && !finite9(this.nextD)) this.overflowD = f
      if (repairEvery === 0 || f % repairEvery === 0) {
        // An overflowed matrix no longer changes (it is not multiplied any more): that is not a period.
        if (this.overflowB === null) brentStep(this.brentB, this.nextB, repairEvery > 0 ? repairEvery : 1)
        if (this.overflowD === null) brentStep(this.brentD, this.nextD, repairEvery > 0 ? repairEvery : 1)
      }
      if (this.matrixSample < this.sampleFrames.length && this.sampleFrames[this.matrixSample] === f) {
        this.recordSampleMatrices(this.matrixSample, f)
        this.matrixSample++
        work += 3 * n
      }
    }
    if (this.matrixFrame >= this.target) this.phase = 'done'
    return Math.max(work, 1)
  }

  private recordSampleMatrices(j: number, frame: number): void {
    const sim = this.sim
    const r = sim.rounding
    const theta = frameAngle(frame, sim.settings.stepDegrees)
    const row = j * SERIES_COUNT
    const values = this.sampleValues
    const e = this.scratchE
    const orbit = sim.mesh.orbitRadius
    const out = sim.scratchPoints
    // (b)
    transformPointsInto(out, this.nextB, sim.initial, r, sim.initialChecked)
    errorsAgainstExact(out, sim.initial, theta, orbit, e)
    values[row + S_SHAPE_B] = e[1]
    values[row + S_RADIUS_B] = Math.abs(e[0])
    values[row + S_ORTHO_B] = orthonormalityError(this.nextB)
    // (c)
    rotationYRounded(this.scratch, theta, r)
    transformPointsInto(out, this.scratch, sim.initial, r, sim.initialChecked)
    errorsAgainstExact(out, sim.initial, theta, orbit, e)
    values[row + S_SHAPE_C] = e[1]
    values[row + S_RADIUS_C] = Math.abs(e[0])
    // (d)
    const outD = sim.scratchFloat32
    outD.set(sim.initialFloat32)
    glVec3.forEach(outD, 0, 0, 0, glVec3.transformMat3 as never, this.nextD)
    errorsAgainstExact(outD, sim.initialFloat32, theta, orbit, e)
    values[row + S_SHAPE_D] = e[1]
    values[row + S_RADIUS_D] = Math.abs(e[0])
    for (let i = 0; i < 3; i++)
      for (let jj = 0; jj < 3; jj++) this.scratch[3 * i + jj] = this.nextD[3 * jj + i]
    values[row + S_ORTHO_D] = orthonormalityError(this.scratch)
  }

  /**
   * What the job computed, as plain data (a worker posts it); once run() has returned true, it is also what
   * was committed to the simulation.
   */
  result(): AdvanceResult {
    return {
      start: this.start,
      target: this.target,
      part: this.part,
      pointsA: this.nextA,
      matrixB: this.nextB,
      matrixD: this.nextD,
      overflow: { a: this.overflowA, b: this.overflowB, d: this.overflowD },
      longestCycle: this.longestCycle,
      allPeriodic: this.allPeriodic,
      periodB: this.brentB.period,
      periodD: this.brentD.period,
      sampleFrames: this.sampleFrames,
      sampleValues: this.sampleValues,
    }
  }

  private commit(): void {
    commitAdvance(this.sim, this.result())
    this.phase = 'done'
    this.done = true
  }
}

function finite9(m: ArrayLike<number>): boolean {
  for (let i = 0; i < 9; i++) if (!Number.isFinite(m[i])) return false
  return true
}

interface BrentState<T extends Float64Array | Float32Array> {
  armed: boolean
  tortoise: T
  power: number
  lambda: number
  /** The period in frames, once found. */
  period: number | null
}

function newBrent<T extends Float64Array | Float32Array>(tortoise: T): BrentState<T> {
  return { armed: false, tortoise, power: 1, lambda: 0, period: null }
}

/**
 * One step of Brent's cycle detection (Brent 1980) on a matrix state, called at block boundaries: the tortoise
 * jumps to the hare at powers of two; the hare meets it after exactly one period.
 */
function brentStep<T extends Float64Array | Float32Array>(state: BrentState<T>, m: T, block: number): void {
  if (state.period !== null) return
  if (!state.armed) {
    state.armed = true
    state.tortoise.set(m)
    state.power = 1
    state.lambda = 0
    return
  }
  state.lambda++
  let same = true
  for (let i = 0; i < 9; i++) {
    if (m[i] !== state.tortoise[i]) {
      same = false
      break
    }
  }
  if (same) state.period = state.lambda * block
  else if (state.power === state.lambda) {
    state.tortoise.set(m)
    state.power *= 2
    state.lambda = 0
  }
}

/** Point-steps between two progress reports (about 10 ms of work). */
const REPORT_UNITS = 1_000_000

/** Runs a request to its end, telling `progress` how far it got now and then. */
export function runAdvanceRequest(
  request: AdvanceRequest,
  progress: (fraction: number) => void = () => {},
): AdvanceResult {
  const points = request.mesh.points
  const mesh: MoonMesh = {
    points,
    pointCount: points.length / 3,
    triangles: new Uint32Array(0),
    drawnTriangles: new Uint32Array(0),
    orbitRadius: request.mesh.orbitRadius,
    moonRadius: request.mesh.moonRadius,
  }
  const sim = new MoonSimulation(request.settings, mesh)
  sim.frame = request.frame
  sim.pointsA.set(request.pointsA)
  sim.matrixB.set(request.matrixB)
  sim.matrixD.set(request.matrixD)
  Object.assign(sim.overflow, request.overflow)
  sim.history.stride = request.stride
  const job = new AdvanceJob(sim, request.target, true, request.part)
  while (!job.run(REPORT_UNITS)) progress(job.progress)
  return job.result()
}

installAdvance(AdvanceJob)
