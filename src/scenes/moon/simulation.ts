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
import { mat3, precision } from '../../math'
import {
  iteratePoint,
  stepPointsBits,
  stepPointsFloat32,
  stepPointsFloat64,
  transformBits,
  transformFloat32,
  transformFloat64,
} from './kernels'

export type PrecisionKind = 'float64' | 'float32' | 'bits'
export type MethodId = 'a' | 'b' | 'c' | 'd'
export const METHODS: readonly MethodId[] = ['a', 'b', 'c', 'd']
/** The methods that carry a matrix from frame to frame (and so have ‖RᵀR − I‖ and det R to show). */
export const MATRIX_METHODS = ['b', 'd'] as const
export type MatrixMethodId = (typeof MATRIX_METHODS)[number]
export type RepairBy = 'rows' | 'columns'

export interface SimulationSettings {
  precision: PrecisionKind
  /** Explicit mantissa bits when precision = 'bits' (4…52; float32 has 23, float64 52). */
  bits: number
  /** The rotation per frame, in degrees (the lecture: 5). */
  stepDegrees: number
  /** Repair every N frames (0 = never): orthonormalize R in (b) and (d), re-project (a)'s points. */
  repairEvery: number
  repairBy: RepairBy
}

export const DEFAULT_SETTINGS: Readonly<SimulationSettings> = {
  precision: 'float64',
  bits: 8,
  stepDegrees: 5,
  repairEvery: 0,
  repairBy: 'rows',
}

// ---------------------------------------------------------------------------------------------------------------
// The moon mesh
// ---------------------------------------------------------------------------------------------------------------

export interface MoonMesh {
  /** Point 0 is the moon's centre; the others are its surface. 3 numbers a point. */
  readonly points: Float64Array
  readonly pointCount: number
  /** Triangles over the points (indices, 3 a triangle; the centre is in none), counter-clockwise seen from outside. */
  readonly triangles: Uint32Array
  readonly orbitRadius: number
  readonly moonRadius: number
}

/** Index of the moon's centre in every point array. */
export const CENTRE = 0

/**
 * A latitude-longitude sphere about (r, 0, 0) with poles on ±y: 2 + (rings − 1)·segments surface points and the
 * centre. The defaults give 2523 points ("a few thousand").
 */
export function createMoonMesh(orbitRadius = 1, moonRadius = 0.2, rings = 36, segments = 72): MoonMesh {
  const surface = 2 + (rings - 1) * segments
  const pointCount = 1 + surface
  const points = new Float64Array(3 * pointCount)
  points[0] = orbitRadius
  const set = (i: number, x: number, y: number, z: number): void => {
    points[3 * i] = orbitRadius + x
    points[3 * i + 1] = y
    points[3 * i + 2] = z
  }
  const north = 1
  const south = pointCount - 1
  set(north, 0, moonRadius, 0)
  set(south, 0, -moonRadius, 0)
  const ringStart = (k: number): number => 2 + (k - 1) * segments // first point of ring k (1…rings−1)
  for (let k = 1; k < rings; k++) {
    const polar = (Math.PI * k) / rings
    const y = moonRadius * Math.cos(polar)
    const radius = moonRadius * Math.sin(polar)
    for (let s = 0; s < segments; s++) {
      const azimuth = (2 * Math.PI * s) / segments
      set(ringStart(k) + s, radius * Math.cos(azimuth), y, radius * Math.sin(azimuth))
    }
  }
  const triangles: number[] = []
  for (let s = 0; s < segments; s++) {
    const t = (s + 1) % segments
    // Around the poles. Seen from outside (from +y at the north pole), azimuth s → s+1 turns from x toward z,
    // which is clockwise seen from +y, so the fan is (pole, t, s).
    triangles.push(north, ringStart(1) + t, ringStart(1) + s)
    triangles.push(south, ringStart(rings - 1) + s, ringStart(rings - 1) + t)
    for (let k = 1; k < rings - 1; k++) {
      const a = ringStart(k) + s,
        b = ringStart(k) + t,
        c = ringStart(k + 1) + s,
        d = ringStart(k + 1) + t
      triangles.push(a, b, c, b, d, c)
    }
  }
  return { points, pointCount, triangles: Uint32Array.from(triangles), orbitRadius, moonRadius }
}

// ---------------------------------------------------------------------------------------------------------------
// Rounding
// ---------------------------------------------------------------------------------------------------------------

/** How a loop rounds: 0 not at all (float64), 1 Math.fround (float32), 2 k bits by Veltkamp splitting. */
export type RoundingMode = 0 | 1 | 2

export interface Rounding {
  readonly mode: RoundingMode
  readonly bits: number
  /** Veltkamp's splitting constant 2^(52 − bits) + 1 (mode 2). */
  readonly splitter: number
  /** The same rounding as a function (for the code that is not hot). */
  readonly round: (x: number) => number
  /** The relative rounding unit u = 2^−(bits+1): half the gap between 1 and the next number. */
  readonly unit: number
}

export function rounding(kind: PrecisionKind, bits: number): Rounding {
  if (kind === 'float64' || (kind === 'bits' && bits === precision.FLOAT64_BITS)) {
    return { mode: 0, bits: 52, splitter: 1, round: (x) => x, unit: 2 ** -53 }
  }
  if (kind === 'float32') return { mode: 1, bits: 23, splitter: 1, round: Math.fround, unit: 2 ** -24 }
  const round = precision.makeRounder(bits) // RangeError for bits outside 4…52
  return { mode: 2, bits, splitter: 2 ** (52 - bits) + 1, round, unit: 2 ** -(bits + 1) }
}

/**
 * out[i] = M·P[i] for every point (row-major M), rounding after every multiplication and addition:
 * ((m0·x + m1·y) + m2·z), each step rounded, as precision.applyMat3Into (the tests check it bit for bit).
 * Allocation-free; out may be points. The point loop is the kernel of (a) applied once to every point.
 */
export function transformPointsInto(
  out: Float64Array,
  m: ArrayLike<number>,
  points: Float64Array,
  r: Rounding,
): Float64Array {
  const matrix = _matrix
  for (let i = 0; i < 9; i++) matrix[i] = m[i]
  if (r.mode === 0) transformFloat64(out, matrix, points)
  else if (r.mode === 1) transformFloat32(out, matrix, points)
  else transformBits(out, matrix, points, r.splitter, r.round)
  return out
}

const _matrix = new Float64Array(9)

// ---------------------------------------------------------------------------------------------------------------
// Angles and the exact reference
// ---------------------------------------------------------------------------------------------------------------

const DEG = Math.PI / 180

/**
 * The exact angle of frame n in radians, reduced to [0, 2π): (n·step mod 360)·π/180. For an integer step, n·step is
 * exact in float64 up to 2^53, so frame 10⁷ is as exact as frame 1.
 */
export function frameAngle(frame: number, stepDegrees: number): number {
  return ((frame * stepDegrees) % 360) * DEG
}

/** out = Ry(θ) row-major, rounded entry by entry (the matrix a machine of that precision would hold). */
export function rotationYRounded(out: Float64Array, theta: number, r: Rounding): Float64Array {
  mat3.rotationYInto(out, theta)
  for (let i = 0; i < 9; i++) out[i] = r.round(out[i])
  return out
}

// ---------------------------------------------------------------------------------------------------------------
// Repair
// ---------------------------------------------------------------------------------------------------------------

const _ortho = new Float64Array(9)

/**
 * The lecture's repair of a rigid transform, in place and allocation-free, in float64 (then stored at the working
 * precision by the caller): row1 := n(row1); row3 := n(row1 × row2); row2 := n(row3 × row1) — row3 × row1, not the
 * slide's row1 × row3, which gives −row2 and det −1 (DIGEST §2, erratum). On columns: the same on Mᵀ.
 * Returns false (m unchanged) when m has a NaN, ±Infinity, a zero or parallel row: there is nothing to repair.
 * TODO: use math core once it has an allocation-free orthonormalizeInto (checked against `orthonormalize` in tests).
 */
export function orthonormalizeInPlace(m: Float64Array, by: RepairBy): boolean {
  const a = _ortho
  if (by === 'rows') a.set(m)
  else for (let i = 0; i < 3; i++) for (let j = 0; j < 3; j++) a[3 * i + j] = m[3 * j + i]
  // e1 = n(row1)
  let n1 = Math.hypot(a[0], a[1], a[2])
  if (!(n1 > 0) || !Number.isFinite(n1)) return false
  const e1x = a[0] / n1,
    e1y = a[1] / n1,
    e1z = a[2] / n1
  // e3 = n(e1 × row2)
  let cx = e1y * a[5] - e1z * a[4],
    cy = e1z * a[3] - e1x * a[5],
    cz = e1x * a[4] - e1y * a[3]
  const n3 = Math.hypot(cx, cy, cz)
  if (!(n3 > 0) || !Number.isFinite(n3)) return false
  const e3x = cx / n3,
    e3y = cy / n3,
    e3z = cz / n3
  // e2 = n(e3 × e1)
  cx = e3y * e1z - e3z * e1y
  cy = e3z * e1x - e3x * e1z
  cz = e3x * e1y - e3y * e1x
  n1 = Math.hypot(cx, cy, cz)
  const e2x = cx / n1,
    e2y = cy / n1,
    e2z = cz / n1
  a[0] = e1x
  a[1] = e1y
  a[2] = e1z
  a[3] = e2x
  a[4] = e2y
  a[5] = e2z
  a[6] = e3x
  a[7] = e3y
  a[8] = e3z
  if (by === 'rows') m.set(a)
  else for (let i = 0; i < 3; i++) for (let j = 0; j < 3; j++) m[3 * i + j] = a[3 * j + i]
  return true
}

/** ‖MᵀM − I‖_F, NaN when M is not finite (mat3.orthonormalityError would throw; a readout must not). */
export function orthonormalityError(m: ArrayLike<number>): number {
  for (let i = 0; i < 9; i++) if (!Number.isFinite(m[i])) return NaN
  return mat3.orthonormalityError(m)
}

export function determinant(m: ArrayLike<number>): number {
  for (let i = 0; i < 9; i++) if (!Number.isFinite(m[i])) return NaN
  return mat3.determinant(m)
}

// ---------------------------------------------------------------------------------------------------------------
// Measurements
// ---------------------------------------------------------------------------------------------------------------

/** What the readouts show, relative to r (dimensionless). */
export interface Measurement {
  frame: number
  /** (|C| − |C₀|)/r for the moon's centre C: negative when the orbit shrinks. */
  radius: Record<MethodId, number>
  /** max over the mesh of |P − P_exact|/r, P_exact the exact rotation of the (rounded) initial point. */
  shape: Record<MethodId, number>
  /** ‖RᵀR − I‖_F of the matrix carried from frame to frame. */
  orthonormality: Record<MatrixMethodId, number>
  determinant: Record<MatrixMethodId, number>
}

/** Radius and shape error of `points` against the exact rotation by θ of `initial`, written into out[0], out[1]. */
function errorsAgainstExact(
  points: ArrayLike<number>,
  initial: ArrayLike<number>,
  theta: number,
  r: number,
  out: Float64Array,
): void {
  const c = Math.cos(theta),
    s = Math.sin(theta)
  let worst = 0
  const n = initial.length
  for (let i = 0; i < n; i += 3) {
    const x0 = initial[i],
      y0 = initial[i + 1],
      z0 = initial[i + 2]
    const dx = points[i] - (c * x0 + s * z0),
      dy = points[i + 1] - y0,
      dz = points[i + 2] - (-s * x0 + c * z0)
    const d = dx * dx + dy * dy + dz * dz
    if (!(d <= worst)) {
      worst = d
      if (d !== d) break // NaN wins, so an overflow is never hidden
    }
  }
  const cx = points[0],
    cy = points[1],
    cz = points[2]
  const c0 = Math.hypot(initial[0], initial[1], initial[2])
  out[0] = (Math.hypot(cx, cy, cz) - c0) / r
  out[1] = Math.sqrt(worst) / r
}

// ---------------------------------------------------------------------------------------------------------------
// Error history (bounded, downsampled)
// ---------------------------------------------------------------------------------------------------------------

/** The plotted series, in order: |radius error| and shape error per method, ‖RᵀR − I‖ for (b) and (d). */
export const SERIES = [
  'shapeA',
  'shapeB',
  'shapeC',
  'shapeD',
  'orthoB',
  'orthoD',
  'radiusA',
  'radiusB',
  'radiusC',
  'radiusD',
] as const
export type SeriesId = (typeof SERIES)[number]
const S_SHAPE_A = 0,
  S_SHAPE_B = 1,
  S_SHAPE_C = 2,
  S_SHAPE_D = 3,
  S_ORTHO_B = 4,
  S_ORTHO_D = 5,
  S_RADIUS_A = 6,
  S_RADIUS_B = 7,
  S_RADIUS_C = 8,
  S_RADIUS_D = 9
const SERIES_COUNT = SERIES.length

/**
 * Errors against the frame number with bounded memory however long the scene runs: samples are kept at frames that
 * are multiples of `stride`; when the frames would outgrow the capacity the stride doubles and every other sample goes.
 */
export class ErrorHistory {
  stride = 1
  length = 0
  readonly frames: Float64Array
  readonly values: Float64Array[]

  constructor(readonly capacity = 1024) {
    this.frames = new Float64Array(capacity)
    this.values = SERIES.map(() => new Float64Array(capacity))
  }

  clear(): void {
    this.stride = 1
    this.length = 0
  }

  /** Makes room for samples up to `lastFrame`; returns the stride the new samples must use. */
  prepare(lastFrame: number): number {
    while (Math.floor(lastFrame / this.stride) >= this.capacity) {
      const stride = this.stride * 2
      let kept = 0
      for (let i = 0; i < this.length; i++) {
        if (this.frames[i] % stride !== 0) continue
        this.frames[kept] = this.frames[i]
        for (const series of this.values) series[kept] = series[i]
        kept++
      }
      this.length = kept
      this.stride = stride
    }
    return this.stride
  }

  /** Adds a sample (frames must increase; ignored if the frame is not a multiple of the stride or there is no room). */
  push(frame: number, row: ArrayLike<number>): void {
    if (frame % this.stride !== 0 || this.length >= this.capacity) return
    if (this.length > 0 && frame <= this.frames[this.length - 1]) return
    this.frames[this.length] = frame
    for (let s = 0; s < this.values.length; s++) this.values[s][this.length] = row[s]
    this.length++
  }

  /** Drops the samples after `frame` (stepping back). */
  truncate(frame: number): void {
    while (this.length > 0 && this.frames[this.length - 1] > frame) this.length--
  }
}

// ---------------------------------------------------------------------------------------------------------------
// The simulation
// ---------------------------------------------------------------------------------------------------------------

/**
 * Samples kept for the plot: enough for a smooth curve across a 1000 px plot; it also bounds the work a long
 * advance spends on samples (each costs O(points) for (b), (c), (d)).
 */
export const HISTORY_CAPACITY = 512

/** Beyond this a point's cycle is not stored (3 doubles a frame); the point is then simply iterated. */
export const MAX_STORED_CYCLE = 1 << 17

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

const _point = new Float64Array(3)

export class MoonSimulation {
  readonly mesh: MoonMesh
  readonly settings: Readonly<SimulationSettings>
  readonly rounding: Rounding
  frame = 0
  /** The initial points at the working precision (the reference for (a)-(c)) and in float32 (for (d)). */
  readonly initial: Float64Array
  readonly initialFloat32: Float32Array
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
  readonly cycleBuffer: Float64Array
  /** @internal Per-point scratch of an advance of (a) (one advance runs at a time). */
  readonly scratchA: PointScratch

  constructor(settings: SimulationSettings, mesh: MoonMesh = createMoonMesh()) {
    this.settings = { ...settings }
    this.mesh = mesh
    this.rounding = rounding(settings.precision, settings.bits)
    const n = mesh.points.length
    this.initial = new Float64Array(n)
    for (let i = 0; i < n; i++) this.initial[i] = this.rounding.round(mesh.points[i])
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
    this.cycleBuffer = new Float64Array(3 * MAX_STORED_CYCLE)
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
  advance(target: number, options: AdvanceOptions = {}): AdvanceJob {
    return new AdvanceJob(this, Math.max(this.frame, Math.floor(target)), options.record ?? true)
  }

  /** Advances synchronously (tests, small steps). */
  advanceNow(target: number, options: AdvanceOptions = {}): void {
    const job = this.advance(target, options)
    while (!job.run(1e9));
  }

  /** (b)'s points at the current frame: P′ = R·P at the working precision. */
  pointsB(out = this.scratchPoints): Float64Array {
    return transformPointsInto(out, this.matrixB, this.initial, this.rounding)
  }

  /** (c)'s points at the current frame: R = Ry(n·step), rounded, P′ = R·P. */
  pointsC(out = this.scratchPoints): Float64Array {
    rotationYRounded(this.scratchMatrix, frameAngle(this.frame, this.settings.stepDegrees), this.rounding)
    return transformPointsInto(out, this.scratchMatrix, this.initial, this.rounding)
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
 */
export class AdvanceJob {
  readonly start: number
  readonly target: number
  done = false
  private readonly sim: MoonSimulation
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

  constructor(sim: MoonSimulation, target: number, record: boolean) {
    this.sim = sim
    this.start = sim.frame
    this.target = target
    this.nextA = new Float64Array(sim.pointsA)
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
    for (let p = 0; p < sim.mesh.pointCount; p++) {
      a.active[p] = p
      a.parkedAt[p] = -1
      a.brentPower[p] = 0 // 0: not armed yet
    }
    this.activeCount = sim.mesh.pointCount
    if (this.target === this.start) this.phase = 'matrices'
  }

  /** 0…1. */
  get progress(): number {
    if (this.done) return 1
    const span = Math.max(1, this.target - this.start)
    // (a) dominates the work; resolving the parked points and the matrices are quick.
    if (this.phase === 'a') return 0.85 * ((this.frameA - this.start) / span)
    if (this.phase === 'resolve') return 0.85 + 0.1 * (this.resolvePoint / this.sim.mesh.pointCount)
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
        for (let k = 0; k < steps; k++) {
          if (r.mode === 0) transformFloat64(next, m, next)
          else if (r.mode === 1) transformFloat32(next, m, next)
          else transformBits(next, m, next, r.splitter, r.round)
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
    const n = sim.mesh.pointCount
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
    if (this.resolvePoint >= n) this.phase = 'matrices'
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
      if (this.overflowB === null) precision.multiplyMat3Into(this.nextB, this.nextB, sim.stepMatrix, r.round)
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
    transformPointsInto(out, this.nextB, sim.initial, r)
    errorsAgainstExact(out, sim.initial, theta, orbit, e)
    values[row + S_SHAPE_B] = e[1]
    values[row + S_RADIUS_B] = Math.abs(e[0])
    values[row + S_ORTHO_B] = orthonormalityError(this.nextB)
    // (c)
    rotationYRounded(this.scratch, theta, r)
    transformPointsInto(out, this.scratch, sim.initial, r)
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

  private commit(): void {
    const sim = this.sim
    sim.pointsA.set(this.nextA)
    sim.matrixB.set(this.nextB)
    sim.matrixD.set(this.nextD)
    sim.frame = this.target
    sim.overflow.a = this.overflowA
    sim.overflow.b = this.overflowB
    sim.overflow.d = this.overflowD
    if (this.target > this.start && this.allPeriodic && this.longestCycle > 0)
      sim.periodicity.a = this.longestCycle
    if (this.brentB.period !== null) sim.periodicity.b = this.brentB.period
    if (this.brentD.period !== null) sim.periodicity.d = this.brentD.period
    const row = new Float64Array(SERIES.length)
    for (let j = 0; j < this.sampleFrames.length; j++) {
      for (let s = 0; s < SERIES.length; s++) row[s] = this.sampleValues[j * SERIES.length + s]
      sim.history.push(this.sampleFrames[j], row)
    }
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
