/**
 * The moon on its orbit (lecture, "Akumulacja błędów zaokrągleń"; Parent, ch. 2): the earth at the origin, the moon
 * starting at (r, 0, 0)ᵀ and turning a fixed step per frame about the y axis, computed three ways, plus a fourth:
 *
 * - (a) rotate the points incrementally:          P′ = Rdy·P′ every frame;
 * - (b) update the matrix incrementally:          P′ = R·P, then R = R·Rdy;
 * - (c) build the matrix afresh for each frame:   R = Ry(n·step), P′ = R·P;
 * - (d) (b) written the way WebGL code usually is: gl-matrix on Float32Array storage.
 *
 * (a), (b), (c) run at a chosen precision: float64, float32 (Math.fround) or an emulated k-bit mantissa
 * (precision.roundToBits), rounding after every multiplication and addition, as a machine of that precision without
 * fused multiply-add would. (d) is always float32: gl-matrix computes each entry in float64 and rounds only when it
 * stores into its Float32Array, which is what real code does.
 *
 * Conventions: points are Float64Array triples (x, y, z); (a)-(c) matrices are row-major like the math core, (d)'s
 * are gl-matrix's column-major. Angles in degrees only at the edge (`stepDegrees`); radians inside.
 * (c) keeps its angle as an integer count of steps n, so y = n·step is exact for integer steps and never accumulates;
 * the slide's `y = y + 5` in floating point would itself drift at low precision (DIGEST §1).
 *
 * Nothing here touches three.js or the DOM. Hot loops allocate nothing.
 */
import { mat3 as glMat3, vec3 as glVec3 } from 'gl-matrix'
import { DEG, mat3 } from '../../math'
import { frameAngle, rotationYRounded } from './angles'
import { ErrorHistory, SERIES } from './history'
import { errorsAgainstExact, type Measurement } from './measurement'
import { createMoonMesh, type MoonMesh } from './mesh'
import { determinant, orthonormalityError } from './repair'
import { pointsInFastRange, rounding, transformPointsInto, type Rounding } from './rounding'
import { MATRIX_METHODS, type MatrixMethodId, type MethodId, type SimulationSettings } from './settings'

/**
 * Samples kept for the plot: enough for a smooth curve across a 1000 px plot; it also bounds the work a long
 * advance spends on samples (each costs O(points) for (b), (c), (d)).
 */
const HISTORY_CAPACITY = 512

/** Beyond this a point's cycle is not stored (3 doubles a frame); the point is then simply iterated. */
export const MAX_STORED_CYCLE = 1 << 17

/**
 * Advancing lives in advance.ts (with its kernels), which the scene loads after its first frame: frame 0 needs no
 * advancing. Loading advance.ts installs its AdvanceJob here (model.ts loads it, so whatever imports the model, as
 * the tests and the benchmark do, can advance at once); until then advance() throws.
 */
let Job: AdvanceJobClass | null = null

/** An advance in progress (advance.ts's AdvanceJob): it works on copies and commits when it finishes. */
export interface Advance {
  readonly start: number
  readonly target: number
  readonly done: boolean
  /** How far it has got, 0…1. */
  readonly progress: number
  /** Does about `units` point-steps; true when finished. */
  run(units: number): boolean
}

type AdvanceJobClass = new (sim: MoonSimulation, target: number, record: boolean) => Advance

/** What an advance of (a) keeps per point. */
export interface PointScratch {
  /** Indices of the points still iterated, frame-major. */
  active: Int32Array
  /** The frame at which a point was parked (−1: still active). */
  parkedAt: Float64Array
  /** A parked point's cycle length in frames (a multiple of its period), or 0 if it was lost to overflow. */
  cycle: Float64Array
  /** Brent's tortoise, power (0: not armed; Infinity: gave up) and lambda, per point. */
  tortoise: Float64Array
  brentPower: Float64Array
  brentLambda: Float64Array
}

/** @internal Called by advance.ts as it loads. */
export function installAdvance(job: AdvanceJobClass): void {
  Job = job
}

/** advance.ts has loaded: MoonSimulation.advance and advanceNow can run. */
export function canAdvance(): boolean {
  return Job !== null
}

/** What is known about the periodicity of the rounded iteration (DIGEST §1: at 5°/frame it becomes periodic). */
export interface Periodicity {
  /** (a): the longest period over all points, in frames, once every point was seen to repeat; null if not (yet). */
  a: number | null
  /** (b), (d): the period of R in frames, once R was seen to repeat; null if not (yet). */
  b: number | null
  d: number | null
}

export interface AdvanceOptions {
  /** Record the errors at the sampled frames into the history (default true; the benchmark turns it off). */
  record?: boolean
}

export class MoonSimulation {
  readonly mesh: MoonMesh
  readonly settings: Readonly<SimulationSettings>
  readonly rounding: Rounding
  frame = 0
  /** The initial points at the working precision (the reference for (a)-(c)) and in float32 (for (d)). */
  readonly initial: Float64Array
  readonly initialFloat32: Float32Array
  /** The initial points are in the k-bit loops' fast range (checked once: (b) and (c) transform them every frame). */
  readonly initialChecked: boolean
  /** |P₀| of every point, for (a)'s re-projection. */
  readonly initialLength: Float64Array
  /** (a)'s points now. */
  readonly pointsA: Float64Array
  /** (b)'s R now (row-major) and Rdy at the working precision. */
  readonly matrixB = new Float64Array(9)
  readonly stepMatrix = new Float64Array(9)
  /** (d)'s R now and its Rdy, gl-matrix column-major Float32Array. */
  readonly matrixD = new Float32Array(9)
  readonly stepMatrixD = new Float32Array(9)
  /** The first frame at which a method's numbers stopped being finite (overflow), or null. */
  readonly overflow: Record<'a' | 'b' | 'd', number | null> = { a: null, b: null, d: null }
  readonly periodicity: Periodicity = { a: null, b: null, d: null }
  readonly history = new ErrorHistory(HISTORY_CAPACITY)
  /** @internal Scratch for the points of (b), (c), (d) at one frame, and for (a)'s stored cycles. */
  readonly scratchPoints: Float64Array
  readonly scratchFloat32: Float32Array
  private readonly scratchMatrix = new Float64Array(9)
  private cycleStore: Float64Array | null = null
  /** @internal Per-point scratch of an advance of (a) (one advance runs at a time). */
  readonly scratchA: PointScratch

  /**
   * @internal Where an advance of (a) stores a point's cycle: 3 MB, allocated when an advance first needs it (the
   * first frame shows frame 0 and needs none), then kept.
   */
  get cycleBuffer(): Float64Array {
    return (this.cycleStore ??= new Float64Array(3 * MAX_STORED_CYCLE))
  }

  constructor(settings: SimulationSettings, mesh: MoonMesh = createMoonMesh()) {
    this.settings = { ...settings }
    this.mesh = mesh
    this.rounding = rounding(settings.precision, settings.bits)
    const n = mesh.points.length
    this.initial = new Float64Array(n)
    for (let i = 0; i < n; i++) this.initial[i] = this.rounding.round(mesh.points[i])
    this.initialChecked = pointsInFastRange(this.initial)
    this.initialFloat32 = Float32Array.from(mesh.points)
    this.initialLength = new Float64Array(mesh.pointCount)
    for (let p = 0; p < mesh.pointCount; p++) {
      this.initialLength[p] = Math.hypot(
        this.initial[3 * p],
        this.initial[3 * p + 1],
        this.initial[3 * p + 2],
      )
    }
    this.pointsA = new Float64Array(this.initial)
    this.scratchPoints = new Float64Array(n)
    this.scratchFloat32 = new Float32Array(n)
    const count = mesh.pointCount
    this.scratchA = {
      active: new Int32Array(count),
      parkedAt: new Float64Array(count),
      cycle: new Float64Array(count),
      tortoise: new Float64Array(3 * count),
      brentPower: new Float64Array(count),
      brentLambda: new Float64Array(count),
    }
    rotationYRounded(this.stepMatrix, settings.stepDegrees * DEG, this.rounding)
    // (d): Rdy as a WebGL program builds it: cos and sin of the step, stored into a Float32Array.
    const c = Math.cos(settings.stepDegrees * DEG),
      s = Math.sin(settings.stepDegrees * DEG)
    glMat3.set(this.stepMatrixD, c, 0, -s, 0, 1, 0, s, 0, c) // column-major: columns (c,0,−s), (0,1,0), (s,0,c)
    this.reset()
  }

  /** Back to frame 0: R = I, P′ = P. */
  reset(): void {
    this.frame = 0
    this.pointsA.set(this.initial)
    mat3.identity().forEach((v, i) => (this.matrixB[i] = v))
    glMat3.identity(this.matrixD)
    this.overflow.a = this.overflow.b = this.overflow.d = null
    this.periodicity.a = this.periodicity.b = this.periodicity.d = null
    this.history.clear()
    const row = new Float64Array(SERIES.length)
    this.history.push(0, row)
  }

  /** Starts advancing to `target` frames; the job works on copies, so cancelling leaves the simulation as it was. */
  advance(target: number, options: AdvanceOptions = {}): Advance {
    if (!Job) throw new Error('MoonSimulation.advance: advance.ts is not loaded')
    return new Job(this, Math.max(this.frame, Math.floor(target)), options.record ?? true)
  }

  /** Advances synchronously (tests, small steps). */
  advanceNow(target: number, options: AdvanceOptions = {}): void {
    const job = this.advance(target, options)
    while (!job.run(1e9));
  }

  /** (b)'s points at the current frame: P′ = R·P at the working precision. */
  pointsB(out = this.scratchPoints): Float64Array {
    return transformPointsInto(out, this.matrixB, this.initial, this.rounding, this.initialChecked)
  }

  /** (c)'s points at the current frame: R = Ry(n·step), rounded, P′ = R·P. */
  pointsC(out = this.scratchPoints): Float64Array {
    rotationYRounded(this.scratchMatrix, frameAngle(this.frame, this.settings.stepDegrees), this.rounding)
    return transformPointsInto(out, this.scratchMatrix, this.initial, this.rounding, this.initialChecked)
  }

  /** (d)'s points at the current frame, with gl-matrix: vec3.transformMat3 over Float32Array storage. */
  pointsD(out = this.scratchFloat32): Float32Array {
    out.set(this.initialFloat32)
    glVec3.forEach(out, 0, 0, 0, glVec3.transformMat3 as never, this.matrixD)
    return out
  }

  /** (b)'s R and (d)'s R as row-major matrices (for readouts). */
  matrixRowMajor(method: MatrixMethodId, out = new Float64Array(9)): Float64Array {
    if (method === 'b') out.set(this.matrixB)
    else for (let i = 0; i < 3; i++) for (let j = 0; j < 3; j++) out[3 * i + j] = this.matrixD[3 * j + i]
    return out
  }

  /** The readouts at the current frame (O(points) for each method). */
  measure(): Measurement {
    const theta = frameAngle(this.frame, this.settings.stepDegrees)
    const r = this.mesh.orbitRadius
    const e = new Float64Array(2)
    const result: Measurement = {
      frame: this.frame,
      radius: { a: 0, b: 0, c: 0, d: 0 },
      shape: { a: 0, b: 0, c: 0, d: 0 },
      orthonormality: { b: 0, d: 0 },
      determinant: { b: 0, d: 0 },
    }
    const record = (method: MethodId, points: ArrayLike<number>, initial: ArrayLike<number>): void => {
      errorsAgainstExact(points, initial, theta, r, e)
      result.radius[method] = e[0]
      result.shape[method] = e[1]
    }
    record('a', this.pointsA, this.initial)
    record('b', this.pointsB(), this.initial)
    record('c', this.pointsC(), this.initial)
    record('d', this.pointsD(), this.initialFloat32)
    for (const method of MATRIX_METHODS) {
      const m = this.matrixRowMajor(method, this.scratchMatrix)
      result.orthonormality[method] = orthonormalityError(m)
      result.determinant[method] = determinant(m)
    }
    return result
  }
}
