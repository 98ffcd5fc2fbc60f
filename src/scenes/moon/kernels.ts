/**
 * The hot loops of the moon simulation: P′ = M·P over many points and frames, at float64, float32 (Math.fround)
 * or a k-bit mantissa (Veltkamp splitting), rounding after every multiplication and addition in the order
 * ((m0·x + m1·y) + m2·z), as the math core's precision.applyMat3Into (the tests check them bit for bit).
 *
 * One copy per precision, written out, so that nothing in the inner loop depends on a call being inlined (V8
 * inlines the splits of a small function only: one loop a function). Frame-major loops (all points, then the next
 * frame) let the CPU overlap independent points: a single point's frames form a dependency chain that runs several
 * times slower. For float32 and k bits, a matrix with the zeros of a rotation about y (Rdy, and (b)'s R, always) has
 * its own loop without the roundings of exact zeros (zerosOfRotationY): 7 roundings a point instead of 15.
 * Allocation-free; matrices row-major. Speed: bench/moon.bench.ts. The loops of an advance (many frames, and R ← R·Rdy)
 * are in step-kernels.ts, which loads after the scene's first frame; this file keeps one frame's transform.
 */
import { precision } from '../../math'

/**
 * The k-bit fast path computes split(v) = c − (c − v), c = C·v, which is literally the math core's rounder
 * (precision.makeRounder) for 2^−960 ≤ |v| < 2^960 or v = 0. These ranges keep every value of a step in there:
 * with every nonzero |m| in [2^−58, 2^50] and every nonzero coordinate in [2^−850, 2^900],
 * - above: |m·x| ≤ 2^950, and a sum of three rounded products is below 3·2^950·(1 + 2^−5)² < 2^952;
 * - below: a nonzero rounded product is ≥ 2^−908 (rounding is monotone and 2^−908 is representable), so a k-bit
 *   number, a multiple of q = 2^(−908−k); sums of multiples of q and their roundings stay multiples of q, so every
 *   nonzero value is ≥ q ≥ 2^−959 (k ≤ 51).
 * Outside them (a matrix that has grown or shrunk, points near overflow, ±Infinity, NaN) the kernels call the rounder.
 */
const COORD_MAX = 2 ** 900
const COORD_MIN = 2 ** -850
const ENTRY_MAX = 2 ** 50
const ENTRY_MIN = 2 ** -58

/** v rounded to the precision of the splitting constant C = 2^(52 − k) + 1 (Veltkamp 1968; Dekker 1971). */
/** @internal Shared with step-kernels.ts. */
export function split(v: number, C: number): number {
  const c = C * v
  return c - (c - v)
}

/** @internal Shared with step-kernels.ts. */
export function inFastRange(x: number, y: number, z: number): boolean {
  const ax = Math.abs(x),
    ay = Math.abs(y),
    az = Math.abs(z)
  // Two tests on the usual path (the sum bounds each term; NaN fails both), the zeros apart.
  return (
    ax + ay + az <= COORD_MAX &&
    ((ax >= COORD_MIN && ay >= COORD_MIN && az >= COORD_MIN) ||
      ((ax === 0 || ax >= COORD_MIN) && (ay === 0 || ay >= COORD_MIN) && (az === 0 || az >= COORD_MIN)))
  )
}

/**
 * Every point of `points` is in the k-bit loops' fast range. For points that do not change, such as the initial
 * points that (b) and (c) transform every frame, the caller can check once and pass `checked` to transformBits.
 */
export function pointsInFastRange(points: Float64Array): boolean {
  for (let i = 0; i + 2 < points.length; i += 3) {
    if (!inFastRange(points[i], points[i + 1], points[i + 2])) return false
  }
  return true
}

/** Every entry of the 3×3 matrix m is 0 or in [ENTRY_MIN, ENTRY_MAX] (NaN and ±Infinity are not). */
/** @internal Shared with step-kernels.ts. */
export function entriesInFastRange(m: Float64Array): boolean {
  for (let i = 0; i < 9; i++) {
    const a = Math.abs(m[i])
    if (!(a === 0 || (a >= ENTRY_MIN && a <= ENTRY_MAX))) return false
  }
  return true
}

/**
 * m has the zeros of a rotation about y: m1 = m3 = m5 = m7 = 0 (either sign). R keeps them frame after frame, and
 * so does the repair: (b)'s matrix and Rdy always have them. The product of a zero entry is ±0 (or NaN) whatever the
 * rounding, and adding it to a rounded number is exact, so those roundings can be left out without changing a bit.
 */
/** @internal Shared with step-kernels.ts. */
export function zerosOfRotationY(m: Float64Array): boolean {
  return m[1] === 0 && m[3] === 0 && m[5] === 0 && m[7] === 0
}

const _v = new Float64Array(3)

/** out = M·P, float64. */
export function transformFloat64(out: Float64Array, m: Float64Array, points: Float64Array): void {
  const [m0, m1, m2, m3, m4, m5, m6, m7, m8] = m
  for (let i = points.length - 1; i >= 2; i -= 3) {
    const z = points[i],
      y = points[i - 1],
      x = points[i - 2]
    out[i] = m6 * x + m7 * y + m8 * z
    out[i - 1] = m3 * x + m4 * y + m5 * z
    out[i - 2] = m0 * x + m1 * y + m2 * z
  }
}

/** out = M·P, float32 (Math.fround); for a matrix with the zeros of Ry, without the roundings that change nothing. */
export function transformFloat32(out: Float64Array, m: Float64Array, points: Float64Array): void {
  const r = Math.fround
  const [m0, m1, m2, m3, m4, m5, m6, m7, m8] = m
  if (zerosOfRotationY(m)) {
    for (let i = points.length - 1; i >= 2; i -= 3) {
      const z = points[i],
        y = points[i - 1],
        x = points[i - 2]
      out[i] = r(r(m6 * x) + m7 * y + r(m8 * z))
      out[i - 1] = m3 * x + r(m4 * y) + m5 * z
      out[i - 2] = r(r(m0 * x) + m1 * y + r(m2 * z))
    }
    return
  }
  for (let i = points.length - 1; i >= 2; i -= 3) {
    const z = points[i],
      y = points[i - 1],
      x = points[i - 2]
    out[i] = r(r(r(m6 * x) + r(m7 * y)) + r(m8 * z))
    out[i - 1] = r(r(r(m3 * x) + r(m4 * y)) + r(m5 * z))
    out[i - 2] = r(r(r(m0 * x) + r(m1 * y)) + r(m2 * z))
  }
}

/**
 * out = M·P with a k-bit mantissa (C = 2^(52 − k) + 1); outside the fast ranges through the math core's rounder.
 * `checked`: the caller knows pointsInFastRange(points).
 */
export function transformBits(
  out: Float64Array,
  m: Float64Array,
  points: Float64Array,
  C: number,
  round: (x: number) => number,
  checked = false,
): void {
  if (!entriesInFastRange(m)) {
    for (let i = points.length - 1; i >= 2; i -= 3) transformPointRounded(out, i - 2, m, points, round)
  } else if (zerosOfRotationY(m)) transformBitsRotationY(out, m, points, C, round, checked)
  else transformBitsDense(out, m, points, C, round, checked)
}

/** One loop of transformBits, for a matrix with entries in the fast range. */
type TransformBitsLoop = (
  out: Float64Array,
  m: Float64Array,
  points: Float64Array,
  C: number,
  round: (x: number) => number,
  checked: boolean,
) => void

/** transformBits for a matrix with the zeros of Ry and entries in the fast range (one loop a function: V8 inlines
 * the splits of a small function only). */
const transformBitsRotationY: TransformBitsLoop = (out, m, points, C, round, checked) => {
  const [m0, m1, m2, m3, m4, m5, m6, m7, m8] = m
  for (let i = points.length - 1; i >= 2; i -= 3) {
    const z = points[i],
      y = points[i - 1],
      x = points[i - 2]
    if (checked || inFastRange(x, y, z)) {
      out[i] = split(split(m6 * x, C) + m7 * y + split(m8 * z, C), C)
      out[i - 1] = m3 * x + split(m4 * y, C) + m5 * z
      out[i - 2] = split(split(m0 * x, C) + m1 * y + split(m2 * z, C), C)
    } else transformPointRounded(out, i - 2, m, points, round)
  }
}

/** transformBits for a matrix with entries in the fast range. */
const transformBitsDense: TransformBitsLoop = (out, m, points, C, round, checked) => {
  const [m0, m1, m2, m3, m4, m5, m6, m7, m8] = m
  for (let i = points.length - 1; i >= 2; i -= 3) {
    const z = points[i],
      y = points[i - 1],
      x = points[i - 2]
    if (checked || inFastRange(x, y, z)) {
      out[i] = split(split(split(m6 * x, C) + split(m7 * y, C), C) + split(m8 * z, C), C)
      out[i - 1] = split(split(split(m3 * x, C) + split(m4 * y, C), C) + split(m5 * z, C), C)
      out[i - 2] = split(split(split(m0 * x, C) + split(m1 * y, C), C) + split(m2 * z, C), C)
    } else transformPointRounded(out, i - 2, m, points, round)
  }
}

/** The point at points[i..i+3) through the math core (the slow path of the k-bit loops). */
/** @internal Shared with step-kernels.ts. */
export function transformPointRounded(
  out: Float64Array,
  i: number,
  m: Float64Array,
  points: Float64Array,
  round: (x: number) => number,
): void {
  _v[0] = points[i]
  _v[1] = points[i + 1]
  _v[2] = points[i + 2]
  precision.applyMat3Into(_v, m, _v, round)
  out[i] = _v[0]
  out[i + 1] = _v[1]
  out[i + 2] = _v[2]
}
