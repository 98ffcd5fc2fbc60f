/**
 * The orthonormalization scene's logic (lecture, "Ortonormalizacja"), without three.js or DOM.
 *
 * Where the matrix comes from (typed in, the moon's R after N frames, a rotation with non-uniform scale), how it is
 * perturbed (seeded noise, reproducible from the URL), the lecture's recipe one step at a time, and the numbers
 * the scene shows: ‖MᵀM − I‖, det, the difference between the rows and the columns results, and how far a repair
 * is from the rotation we know the matrix should be.
 *
 * The repair itself is the math core's `orthonormalize()`; the step-by-step walk below exists so a student can see
 * each line of the recipe act, and the tests check that its last step equals `orthonormalize()`.
 */
import { mulberry32 } from '../../math/random'
import { DEG, angles, mat3, orthonormalize, precision, quat, vec3 } from '../../math'
import { PARALLEL_TOLERANCE } from '../../math/orthonormalize'
import type { Mat3 } from '../../math'

export type By = 'rows' | 'columns'
export type Method = 'lecture' | 'slide-literal' | 'gram-schmidt'
export type ScaleMode = 'unit' | 'first' | 'mean'
/** R·S: the non-uniform scale S is applied first, then the rotation R. S·R: the rotation first. */
export type Composition = 'RS' | 'SR'
export type Source = 'grid' | 'moon' | 'scaled'

/** The simulation settings: what M is and how it is repaired (state.ts adds the view's, and the URL codec). */
export interface RecipeSettings {
  source: Source
  /** A, row-major, for source 'grid'. */
  matrix: number[]
  /** For source 'moon': frames of R = R·Rdy, and the mantissa bits of its arithmetic. */
  frames: number
  bits: number
  /** For source 'scaled': fixed x-y-z angles in degrees, the scale factors, and the order. */
  anglesDeg: number[]
  scale: number[]
  composition: Composition
  /** M = A + noise·E(seed). */
  noise: number
  seed: number
  by: By
  method: Method
  lengthMode: ScaleMode
  /** Steps of the recipe done: 0 (M itself) … 3 (repaired). */
  step: number
}

/** The moon's step on the slides: 5° per frame about y (lecture, "Akumulacja błędów zaokrągleń"). */
const MOON_STEP_DEGREES = 5

// ----- seeded noise -----

/** Nine numbers uniform in [−1, 1), the same for the same seed. */
export function noiseMatrix(seed: number): Mat3 {
  const random = mulberry32(seed)
  return Array.from({ length: 9 }, () => 2 * random() - 1)
}

/** M + ε·E(seed): every entry moves by at most ε. */
export function perturb(m: ArrayLike<number>, amplitude: number, seed: number): Mat3 {
  const noise = noiseMatrix(seed)
  return Array.from({ length: 9 }, (_, i) => m[i] + amplitude * noise[i])
}

// ----- where the matrix comes from -----

/**
 * The lecture's method (b) for `frames` frames: R = I; repeat { R = R·Rdy } with every operation rounded to a float
 * with `bits` mantissa bits (23: float32, as Math.fround; 52: float64). Rdy is rounded too, as a program would
 * store it. A local loop (scenes never import each other), on the math core's rounding.
 */
export function moonMatrix(frames: number, bits: number, stepDegrees = MOON_STEP_DEGREES): Mat3 {
  const round = bits === precision.FLOAT32_BITS ? precision.fround : precision.makeRounder(bits)
  const step = precision.roundArrayInto(new Array<number>(9), mat3.rotationY(stepDegrees * DEG), round)
  const r = mat3.identity()
  for (let frame = 0; frame < frames; frame++) precision.multiplyMat3Into(r, r, step, round)
  return r
}

/** Where the moon should be after `frames` frames: Ry(frames·step), the angle reduced mod 360° (method (c)). */
export function moonExact(frames: number, stepDegrees = MOON_STEP_DEGREES): Mat3 {
  return mat3.rotationY(((frames * stepDegrees) % 360) * DEG)
}

/** The rotation of fixed angles x-y-z in degrees: R = Rz(γ)·Ry(β)·Rx(α). */
export function rotationFromDegrees(anglesDeg: ArrayLike<number>): Mat3 {
  return angles.toMat3([anglesDeg[0] * DEG, anglesDeg[1] * DEG, anglesDeg[2] * DEG], 'xyz', 'fixed')
}

/** diag(s). */
function scaleMatrix(s: ArrayLike<number>): Mat3 {
  return [s[0], 0, 0, 0, s[1], 0, 0, 0, s[2]]
}

/** A rotation with a non-uniform scale: R·S (scale first) or S·R (rotation first). */
export function scaledRotation(
  anglesDeg: ArrayLike<number>,
  s: ArrayLike<number>,
  composition: Composition,
): Mat3 {
  const r = rotationFromDegrees(anglesDeg)
  return composition === 'RS' ? mat3.multiply(r, scaleMatrix(s)) : mat3.multiply(scaleMatrix(s), r)
}

// ----- the recipe, one step at a time -----

export interface RecipeOptions {
  by: By
  method: Method
  scale: ScaleMode
}

function vectorsOf(m: ArrayLike<number>, by: By): number[][] {
  return by === 'rows' ? [0, 1, 2].map((i) => mat3.row(m, i)) : [0, 1, 2].map((j) => mat3.column(m, j))
}

function matrixOf(v: number[][], by: By): Mat3 {
  return by === 'rows' ? mat3.fromRows(v[0], v[1], v[2]) : mat3.fromColumns(v[0], v[1], v[2])
}

/** The recipe's length L: 1, the first vector's length, or the mean of the three (the slide's "L"). */
function recipeLength(lengths: readonly number[], mode: RecipeOptions['scale']): number {
  return mode === 'unit' ? 1 : mode === 'first' ? lengths[0] : (lengths[0] + lengths[1] + lengths[2]) / 3
}

/**
 * The matrices after 0, 1, 2 and 3 steps (index = number of steps done). Lecture, on rows (columns alike):
 * 1. row1 := normalize(row1); 2. row3 := normalize(row1 × row2); 3. row2 := normalize(row3 × row1).
 * 'slide-literal' takes step 3 as printed, row1 × row3 = −row2 (det −1: the erratum). Gram–Schmidt:
 * 1. row1 := normalize(row1); 2. row2 := normalize(row2 − (row2·row1) row1); 3. row3 := normalize(row3 − its parts
 * along rows 1 and 2). A uniform-scale mode gives each new vector the length L (the first vector's, or the mean)
 * instead of 1. RangeError (from vec3.normalize or here) for a zero or degenerate vector.
 */
export function recipeSteps(m: ArrayLike<number>, options: RecipeOptions): Mat3[] {
  const v = vectorsOf(m, options.by)
  const lengths = v.map((u) => vec3.length(u))
  const length = recipeLength(lengths, options.scale)
  /** u / |u|, with the math core's relative parallel test: `reference` is |u| if the vectors were not parallel. */
  const unit = (u: number[], reference = 0): number[] => {
    const n = vec3.length(u)
    if (!(n > PARALLEL_TOLERANCE * reference) || !(n > 0) || !Number.isFinite(n))
      throw new RangeError('recipeSteps: a zero vector, or two (nearly) parallel ones')
    return vec3.scale(u, 1 / n)
  }
  const e: number[][] = v.map((u) => [...u])
  const done = new Set<number>()
  const steps: Mat3[] = [matrixOf(v, options.by)]
  /** The replaced vectors get the length L; the others are still the input's. */
  const current = (): Mat3 =>
    matrixOf(
      e.map((u, i) => (done.has(i) ? vec3.scale(u, length) : u)),
      options.by,
    )
  // Step 1 is the same in every method.
  e[0] = unit(v[0])
  done.add(0)
  steps.push(current())
  if (options.method === 'gram-schmidt') {
    e[1] = unit(vec3.sub(v[1], vec3.scale(e[0], vec3.dot(v[1], e[0]))), lengths[1])
    done.add(1)
    steps.push(current())
    let w = vec3.sub(v[2], vec3.scale(e[0], vec3.dot(v[2], e[0])))
    w = vec3.sub(w, vec3.scale(e[1], vec3.dot(w, e[1])))
    e[2] = unit(w, lengths[2])
    done.add(2)
    steps.push(current())
  } else {
    e[2] = unit(vec3.cross(e[0], v[1]), lengths[1])
    done.add(2)
    steps.push(current())
    // The erratum: the slide's row1 × row3 is −row2; row3 × row1 is +row2.
    e[1] = unit(options.method === 'lecture' ? vec3.cross(e[2], e[0]) : vec3.cross(e[0], e[2]))
    done.add(1)
    steps.push(current())
  }
  return steps
}

// ----- the numbers -----

/** ‖A − B‖_F. */
export function frobeniusDistance(a: ArrayLike<number>, b: ArrayLike<number>): number {
  let sum = 0
  for (let i = 0; i < 9; i++) sum += (a[i] - b[i]) ** 2
  return Math.sqrt(sum)
}

/** The rows' (or columns') lengths. */
function vectorLengths(m: ArrayLike<number>, by: By): number[] {
  return vectorsOf(m, by).map((u) => vec3.length(u))
}

/**
 * ‖(M/L)ᵀ(M/L) − I‖_F: the orthonormality error once the uniform scale L is taken out (L = 1 for the unit repairs;
 * the uniform-scale variants promise L times a rotation).
 */
export function orthonormalityErrorScaled(m: ArrayLike<number>, length: number): number {
  return mat3.orthonormalityError(Array.from({ length: 9 }, (_, i) => m[i] / length))
}

/**
 * The angle (radians) of the rotation that takes b to a, for two rotations (det > 0), after removing a uniform scale:
 * via quaternions (quat.angleBetween, accurate near 0). NaN if either is a reflection or singular.
 */
export function rotationAngleBetween(a: ArrayLike<number>, b: ArrayLike<number>): number {
  const da = mat3.determinant(a)
  const db = mat3.determinant(b)
  if (!(da > 0) || !(db > 0)) return NaN
  const sa = Math.cbrt(da)
  const sb = Math.cbrt(db)
  const qa = quat.fromMat3(Array.from({ length: 9 }, (_, i) => a[i] / sa))
  const qb = quat.fromMat3(Array.from({ length: 9 }, (_, i) => b[i] / sb))
  return quat.angleBetween(qa, qb)
}

export interface Repair {
  by: By
  method: Method
  matrix: Mat3
  /** ‖RᵀR − I‖_F of the result divided by the length its rows were given (0 up to rounding for every method). */
  orthonormalityError: number
  determinant: number
  /** The angle to the rotation the matrix should be, where it is known; NaN otherwise or for a reflection. */
  angleToTrue: number
}

/** Repairs m with the math core; `truth` (a rotation) gives each result's angle to it. */
export function repair(
  m: ArrayLike<number>,
  by: By,
  method: Method,
  scale: ScaleMode,
  truth: Mat3 | null,
): Repair {
  const matrix = orthonormalize(m, { by, method, scale })
  const lengths = vectorLengths(m, by)
  const length =
    scale === 'unit' ? 1 : scale === 'first' ? lengths[0] : (lengths[0] + lengths[1] + lengths[2]) / 3
  return {
    by,
    method,
    matrix,
    orthonormalityError: orthonormalityErrorScaled(matrix, length),
    determinant: mat3.determinant(matrix),
    angleToTrue: truth ? rotationAngleBetween(matrix, truth) : NaN,
  }
}

/** The four repairs the scene's table compares: the lecture's recipe and Gram–Schmidt, on rows and on columns. */
export const COMPARED: readonly { by: By; method: Method }[] = [
  { by: 'rows', method: 'lecture' },
  { by: 'columns', method: 'lecture' },
  { by: 'rows', method: 'gram-schmidt' },
  { by: 'columns', method: 'gram-schmidt' },
]

/** A typed A counts as a rotation (and so as the "true R" for the angle column) within this orthonormality error. */
const ROTATION_TOLERANCE = 1e-6

/** The last moon matrix, so that changing the noise or the method does not rerun up to 100 000 frames. */
let moonCache: { frames: number; bits: number; matrix: Mat3 } | null = null
function cachedMoonMatrix(frames: number, bits: number): Mat3 {
  if (!moonCache || moonCache.frames !== frames || moonCache.bits !== bits) {
    moonCache = { frames, bits, matrix: moonMatrix(frames, bits) }
  }
  return moonCache.matrix
}

/** Everything the scene shows, computed from its state. */
export interface Derived {
  /** The source matrix A (before noise) and the rotation it should be, if known. */
  a: Mat3
  truth: Mat3 | null
  /** M = A + ε·E. */
  m: Mat3
  steps: Mat3[] | null
  shown: Mat3
  /** The length the chosen repair gives its vectors. */
  length: number
  rows: Repair | null
  columns: Repair | null
  all: (Repair | null)[]
}

export function derive(state: RecipeSettings): Derived {
  let a: Mat3
  let truth: Mat3 | null
  if (state.source === 'moon') {
    a = cachedMoonMatrix(state.frames, state.bits)
    truth = moonExact(state.frames)
  } else if (state.source === 'scaled') {
    a = scaledRotation(state.anglesDeg, state.scale, state.composition)
    truth = rotationFromDegrees(state.anglesDeg)
  } else {
    a = [...state.matrix]
    truth = mat3.orthonormalityError(a) < ROTATION_TOLERANCE && mat3.determinant(a) > 0 ? a : null
  }
  const m = perturb(a, state.noise, state.seed)
  const tryOr = <T>(f: () => T): T | null => {
    try {
      return f()
    } catch {
      return null // a zero or degenerate row/column: shown as a message, never thrown
    }
  }
  const steps = tryOr(() => recipeSteps(m, { by: state.by, method: state.method, scale: state.lengthMode }))
  const lengths = vectorLengths(m, state.by)
  const length = recipeLength(lengths, state.lengthMode)
  return {
    a,
    truth,
    m,
    steps,
    shown: steps ? steps[state.step] : m,
    length,
    rows: tryOr(() => repair(m, 'rows', state.method, state.lengthMode, truth)),
    columns: tryOr(() => repair(m, 'columns', state.method, state.lengthMode, truth)),
    all: COMPARED.map(({ by, method }) => tryOr(() => repair(m, by, method, state.lengthMode, truth))),
  }
}
