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
 * Allocation-free; matrices row-major. Speed: bench/moon.bench.ts.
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
function split(v: number, C: number): number {
  const c = C * v
  return c - (c - v)
}

function inFastRange(x: number, y: number, z: number): boolean {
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
function entriesInFastRange(m: Float64Array): boolean {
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
function zerosOfRotationY(m: Float64Array): boolean {
  return m[1] === 0 && m[3] === 0 && m[5] === 0 && m[7] === 0
}

const _v = new Float64Array(3)

/** The points `active[0..count)` of `a` (3 numbers a point), each advanced `frames` times by P ← M·P, float64. */
export function stepPointsFloat64(
  a: Float64Array,
  active: Int32Array,
  count: number,
  m: Float64Array,
  frames: number,
): void {
  const m0 = m[0],
    m1 = m[1],
    m2 = m[2],
    m3 = m[3],
    m4 = m[4],
    m5 = m[5],
    m6 = m[6],
    m7 = m[7],
    m8 = m[8]
  for (let f = 0; f < frames; f++) {
    for (let k = 0; k < count; k++) {
      const i = 3 * active[k]
      const x = a[i],
        y = a[i + 1],
        z = a[i + 2]
      a[i] = m0 * x + m1 * y + m2 * z
      a[i + 1] = m3 * x + m4 * y + m5 * z
      a[i + 2] = m6 * x + m7 * y + m8 * z
    }
  }
}

/** The same in float32. */
export function stepPointsFloat32(
  a: Float64Array,
  active: Int32Array,
  count: number,
  m: Float64Array,
  frames: number,
): void {
  if (zerosOfRotationY(m)) {
    stepPointsFloat32RotationY(a, active, count, m, frames)
    return
  }
  const r = Math.fround
  const m0 = m[0],
    m1 = m[1],
    m2 = m[2],
    m3 = m[3],
    m4 = m[4],
    m5 = m[5],
    m6 = m[6],
    m7 = m[7],
    m8 = m[8]
  for (let f = 0; f < frames; f++) {
    for (let k = 0; k < count; k++) {
      const i = 3 * active[k]
      const x = a[i],
        y = a[i + 1],
        z = a[i + 2]
      a[i] = r(r(r(m0 * x) + r(m1 * y)) + r(m2 * z))
      a[i + 1] = r(r(r(m3 * x) + r(m4 * y)) + r(m5 * z))
      a[i + 2] = r(r(r(m6 * x) + r(m7 * y)) + r(m8 * z))
    }
  }
}

/** The same with a k-bit mantissa (C = 2^(52 − k) + 1); outside the safe range through the math core's rounder. */
export function stepPointsBits(
  a: Float64Array,
  active: Int32Array,
  count: number,
  m: Float64Array,
  frames: number,
  C: number,
  round: (x: number) => number,
): void {
  const m0 = m[0],
    m1 = m[1],
    m2 = m[2],
    m3 = m[3],
    m4 = m[4],
    m5 = m[5],
    m6 = m[6],
    m7 = m[7],
    m8 = m[8]
  const fast = entriesInFastRange(m)
  if (fast && zerosOfRotationY(m)) {
    stepPointsBitsRotationY(a, active, count, m, frames, C, round)
    return
  }
  for (let f = 0; f < frames; f++) {
    for (let k = 0; k < count; k++) {
      const i = 3 * active[k]
      const x = a[i],
        y = a[i + 1],
        z = a[i + 2]
      if (fast && inFastRange(x, y, z)) {
        a[i] = split(split(split(m0 * x, C) + split(m1 * y, C), C) + split(m2 * z, C), C)
        a[i + 1] = split(split(split(m3 * x, C) + split(m4 * y, C), C) + split(m5 * z, C), C)
        a[i + 2] = split(split(split(m6 * x, C) + split(m7 * y, C), C) + split(m8 * z, C), C)
      } else {
        _v[0] = x
        _v[1] = y
        _v[2] = z
        precision.applyMat3Into(_v, m, _v, round)
        a[i] = _v[0]
        a[i + 1] = _v[1]
        a[i + 2] = _v[2]
      }
    }
  }
}

/** stepPointsFloat32 for a matrix with the zeros of Ry (see zerosOfRotationY). */
function stepPointsFloat32RotationY(
  a: Float64Array,
  active: Int32Array,
  count: number,
  m: Float64Array,
  frames: number,
): void {
  const r = Math.fround
  const m0 = m[0],
    m1 = m[1],
    m2 = m[2],
    m3 = m[3],
    m4 = m[4],
    m5 = m[5],
    m6 = m[6],
    m7 = m[7],
    m8 = m[8]
  for (let f = 0; f < frames; f++) {
    for (let k = 0; k < count; k++) {
      const i = 3 * active[k]
      const z = a[i + 2],
        y = a[i + 1],
        x = a[i]
      a[i + 2] = r(r(m6 * x) + m7 * y + r(m8 * z))
      a[i + 1] = m3 * x + r(m4 * y) + m5 * z
      a[i] = r(r(m0 * x) + m1 * y + r(m2 * z))
    }
  }
}

/** stepPointsBits for a matrix with the zeros of Ry and entries in the fast range. */
function stepPointsBitsRotationY(
  a: Float64Array,
  active: Int32Array,
  count: number,
  m: Float64Array,
  frames: number,
  C: number,
  round: (x: number) => number,
): void {
  const m0 = m[0],
    m1 = m[1],
    m2 = m[2],
    m3 = m[3],
    m4 = m[4],
    m5 = m[5],
    m6 = m[6],
    m7 = m[7],
    m8 = m[8]
  for (let f = 0; f < frames; f++) {
    for (let k = 0; k < count; k++) {
      const i = 3 * active[k]
      const z = a[i + 2],
        y = a[i + 1],
        x = a[i]
      if (inFastRange(x, y, z)) {
        a[i + 2] = split(split(m6 * x, C) + m7 * y + split(m8 * z, C), C)
        a[i + 1] = m3 * x + split(m4 * y, C) + m5 * z
        a[i] = split(split(m0 * x, C) + m1 * y + split(m2 * z, C), C)
      } else transformPointRounded(a, i, m, a, round)
    }
  }
}

// The one-frame transforms, out = M·P for every point of `points` (out may be points; points.length a multiple of 3).
// Each loop runs backwards and reads a point's last coordinate first: V8 then keeps one bounds check a point, not six
// (bench/moon.bench.ts: the forward loop ran at 0.8× the hand-inlined one, this one at 1.1×).

/** out = M·P, float64. */
export function transformFloat64(out: Float64Array, m: Float64Array, points: Float64Array): void {
  const m0 = m[0],
    m1 = m[1],
    m2 = m[2],
    m3 = m[3],
    m4 = m[4],
    m5 = m[5],
    m6 = m[6],
    m7 = m[7],
    m8 = m[8]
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
  const m0 = m[0],
    m1 = m[1],
    m2 = m[2],
    m3 = m[3],
    m4 = m[4],
    m5 = m[5],
    m6 = m[6],
    m7 = m[7],
    m8 = m[8]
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

/** transformBits for a matrix with the zeros of Ry and entries in the fast range (one loop a function: V8 inlines
 * the splits of a small function only). */
function transformBitsRotationY(
  out: Float64Array,
  m: Float64Array,
  points: Float64Array,
  C: number,
  round: (x: number) => number,
  checked: boolean,
): void {
  const m0 = m[0],
    m1 = m[1],
    m2 = m[2],
    m3 = m[3],
    m4 = m[4],
    m5 = m[5],
    m6 = m[6],
    m7 = m[7],
    m8 = m[8]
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
function transformBitsDense(
  out: Float64Array,
  m: Float64Array,
  points: Float64Array,
  C: number,
  round: (x: number) => number,
  checked: boolean,
): void {
  const m0 = m[0],
    m1 = m[1],
    m2 = m[2],
    m3 = m[3],
    m4 = m[4],
    m5 = m[5],
    m6 = m[6],
    m7 = m[7],
    m8 = m[8]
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
function transformPointRounded(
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

// out = a·b for row-major 3×3 matrices, rounding as precision.multiplyMat3Into (out may be a or b).

export function multiplyFloat64(out: Float64Array, a: Float64Array, b: Float64Array): void {
  const a00 = a[0],
    a01 = a[1],
    a02 = a[2],
    a10 = a[3],
    a11 = a[4],
    a12 = a[5],
    a20 = a[6],
    a21 = a[7],
    a22 = a[8]
  const b00 = b[0],
    b01 = b[1],
    b02 = b[2],
    b10 = b[3],
    b11 = b[4],
    b12 = b[5],
    b20 = b[6],
    b21 = b[7],
    b22 = b[8]
  out[0] = a00 * b00 + a01 * b10 + a02 * b20
  out[1] = a00 * b01 + a01 * b11 + a02 * b21
  out[2] = a00 * b02 + a01 * b12 + a02 * b22
  out[3] = a10 * b00 + a11 * b10 + a12 * b20
  out[4] = a10 * b01 + a11 * b11 + a12 * b21
  out[5] = a10 * b02 + a11 * b12 + a12 * b22
  out[6] = a20 * b00 + a21 * b10 + a22 * b20
  out[7] = a20 * b01 + a21 * b11 + a22 * b21
  out[8] = a20 * b02 + a21 * b12 + a22 * b22
}

export function multiplyFloat32(out: Float64Array, a: Float64Array, b: Float64Array): void {
  const r = Math.fround
  const a00 = a[0],
    a01 = a[1],
    a02 = a[2],
    a10 = a[3],
    a11 = a[4],
    a12 = a[5],
    a20 = a[6],
    a21 = a[7],
    a22 = a[8]
  const b00 = b[0],
    b01 = b[1],
    b02 = b[2],
    b10 = b[3],
    b11 = b[4],
    b12 = b[5],
    b20 = b[6],
    b21 = b[7],
    b22 = b[8]
  out[0] = r(r(r(a00 * b00) + r(a01 * b10)) + r(a02 * b20))
  out[1] = r(r(r(a00 * b01) + r(a01 * b11)) + r(a02 * b21))
  out[2] = r(r(r(a00 * b02) + r(a01 * b12)) + r(a02 * b22))
  out[3] = r(r(r(a10 * b00) + r(a11 * b10)) + r(a12 * b20))
  out[4] = r(r(r(a10 * b01) + r(a11 * b11)) + r(a12 * b21))
  out[5] = r(r(r(a10 * b02) + r(a11 * b12)) + r(a12 * b22))
  out[6] = r(r(r(a20 * b00) + r(a21 * b10)) + r(a22 * b20))
  out[7] = r(r(r(a20 * b01) + r(a21 * b11)) + r(a22 * b21))
  out[8] = r(r(r(a20 * b02) + r(a21 * b12)) + r(a22 * b22))
}

/**
 * k bits; entries in the fast range keep every product within [2^−116, 2^100] and so every value in the rounder's
 * fast range (the argument above, with products for coordinates). Otherwise through the math core.
 */
export function multiplyBits(
  out: Float64Array,
  a: Float64Array,
  b: Float64Array,
  C: number,
  round: (x: number) => number,
): void {
  if (!entriesInFastRange(a) || !entriesInFastRange(b)) {
    precision.multiplyMat3Into(out, a, b, round)
    return
  }
  const a00 = a[0],
    a01 = a[1],
    a02 = a[2],
    a10 = a[3],
    a11 = a[4],
    a12 = a[5],
    a20 = a[6],
    a21 = a[7],
    a22 = a[8]
  const b00 = b[0],
    b01 = b[1],
    b02 = b[2],
    b10 = b[3],
    b11 = b[4],
    b12 = b[5],
    b20 = b[6],
    b21 = b[7],
    b22 = b[8]
  out[0] = split(split(split(a00 * b00, C) + split(a01 * b10, C), C) + split(a02 * b20, C), C)
  out[1] = split(split(split(a00 * b01, C) + split(a01 * b11, C), C) + split(a02 * b21, C), C)
  out[2] = split(split(split(a00 * b02, C) + split(a01 * b12, C), C) + split(a02 * b22, C), C)
  out[3] = split(split(split(a10 * b00, C) + split(a11 * b10, C), C) + split(a12 * b20, C), C)
  out[4] = split(split(split(a10 * b01, C) + split(a11 * b11, C), C) + split(a12 * b21, C), C)
  out[5] = split(split(split(a10 * b02, C) + split(a11 * b12, C), C) + split(a12 * b22, C), C)
  out[6] = split(split(split(a20 * b00, C) + split(a21 * b10, C), C) + split(a22 * b20, C), C)
  out[7] = split(split(split(a20 * b01, C) + split(a21 * b11, C), C) + split(a22 * b21, C), C)
  out[8] = split(split(split(a20 * b02, C) + split(a21 * b12, C), C) + split(a22 * b22, C), C)
}

/**
 * One point (x, y, z) = p[0..3) advanced `count` frames, storing the state after frame i at store[3i..3i+3) when
 * `store` is given (for a point's cycle). A single point is a dependency chain, several times slower a step than
 * the frame-major loops: use this only where it must be.
 */
export function iteratePoint(
  p: Float64Array,
  m: Float64Array,
  count: number,
  store: Float64Array | null,
  mode: 0 | 1 | 2,
  C: number,
  round: (x: number) => number,
): void {
  const m0 = m[0],
    m1 = m[1],
    m2 = m[2],
    m3 = m[3],
    m4 = m[4],
    m5 = m[5],
    m6 = m[6],
    m7 = m[7],
    m8 = m[8]
  const r = Math.fround
  const fast = mode === 2 && entriesInFastRange(m)
  let x = p[0],
    y = p[1],
    z = p[2]
  for (let i = 1; i <= count; i++) {
    let nx: number, ny: number, nz: number
    if (mode === 0) {
      nx = m0 * x + m1 * y + m2 * z
      ny = m3 * x + m4 * y + m5 * z
      nz = m6 * x + m7 * y + m8 * z
    } else if (mode === 1) {
      nx = r(r(r(m0 * x) + r(m1 * y)) + r(m2 * z))
      ny = r(r(r(m3 * x) + r(m4 * y)) + r(m5 * z))
      nz = r(r(r(m6 * x) + r(m7 * y)) + r(m8 * z))
    } else if (fast && inFastRange(x, y, z)) {
      nx = split(split(split(m0 * x, C) + split(m1 * y, C), C) + split(m2 * z, C), C)
      ny = split(split(split(m3 * x, C) + split(m4 * y, C), C) + split(m5 * z, C), C)
      nz = split(split(split(m6 * x, C) + split(m7 * y, C), C) + split(m8 * z, C), C)
    } else {
      _v[0] = x
      _v[1] = y
      _v[2] = z
      precision.applyMat3Into(_v, m, _v, round)
      nx = _v[0]
      ny = _v[1]
      nz = _v[2]
    }
    x = nx
    y = ny
    z = nz
    if (store !== null) {
      store[3 * i] = x
      store[3 * i + 1] = y
      store[3 * i + 2] = z
    }
  }
  p[0] = x
  p[1] = y
  p[2] = z
}
