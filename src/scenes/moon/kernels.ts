/**
 * The hot loops of the moon simulation: P′ = M·P over many points and frames, at float64, float32 (Math.fround)
 * or a k-bit mantissa (Veltkamp splitting), rounding after every multiplication and addition in the order
 * ((m0·x + m1·y) + m2·z), as the math core's precision.applyMat3Into (the tests check them bit for bit).
 *
 * One copy per precision, written out, so that nothing in the inner loop depends on a call being inlined.
 * Frame-major loops (all points, then the next frame) let the CPU overlap independent points: a single point's
 * frames form a dependency chain that runs several times slower. Allocation-free; matrices row-major.
 */
import { precision } from '../../math'

/** Coordinates in this range (or 0) keep every product and sum of a step where Veltkamp splitting is exact. */
const FAST_MAX = 2 ** 900
const FAST_MIN = 2 ** -900

/** v rounded to the precision of the splitting constant C = 2^(52 − k) + 1 (Veltkamp 1968; Dekker 1971). */
function split(v: number, C: number): number {
  const c = C * v
  return c - (c - v)
}

function inFastRange(x: number, y: number, z: number): boolean {
  const ax = Math.abs(x),
    ay = Math.abs(y),
    az = Math.abs(z)
  return (
    (ax === 0 || (ax >= FAST_MIN && ax <= FAST_MAX)) &&
    (ay === 0 || (ay >= FAST_MIN && ay <= FAST_MAX)) &&
    (az === 0 || (az >= FAST_MIN && az <= FAST_MAX))
  )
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
  for (let f = 0; f < frames; f++) {
    for (let k = 0; k < count; k++) {
      const i = 3 * active[k]
      const x = a[i],
        y = a[i + 1],
        z = a[i + 2]
      if (inFastRange(x, y, z)) {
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

/** out = M·P for every point of `points` (one frame, all points), float64. */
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
  for (let i = 0; i < points.length; i += 3) {
    const x = points[i],
      y = points[i + 1],
      z = points[i + 2]
    out[i] = m0 * x + m1 * y + m2 * z
    out[i + 1] = m3 * x + m4 * y + m5 * z
    out[i + 2] = m6 * x + m7 * y + m8 * z
  }
}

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
  for (let i = 0; i < points.length; i += 3) {
    const x = points[i],
      y = points[i + 1],
      z = points[i + 2]
    out[i] = r(r(r(m0 * x) + r(m1 * y)) + r(m2 * z))
    out[i + 1] = r(r(r(m3 * x) + r(m4 * y)) + r(m5 * z))
    out[i + 2] = r(r(r(m6 * x) + r(m7 * y)) + r(m8 * z))
  }
}

export function transformBits(
  out: Float64Array,
  m: Float64Array,
  points: Float64Array,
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
  for (let i = 0; i < points.length; i += 3) {
    const x = points[i],
      y = points[i + 1],
      z = points[i + 2]
    if (inFastRange(x, y, z)) {
      out[i] = split(split(split(m0 * x, C) + split(m1 * y, C), C) + split(m2 * z, C), C)
      out[i + 1] = split(split(split(m3 * x, C) + split(m4 * y, C), C) + split(m5 * z, C), C)
      out[i + 2] = split(split(split(m6 * x, C) + split(m7 * y, C), C) + split(m8 * z, C), C)
    } else {
      _v[0] = x
      _v[1] = y
      _v[2] = z
      precision.applyMat3Into(_v, m, _v, round)
      out[i] = _v[0]
      out[i + 1] = _v[1]
      out[i + 2] = _v[2]
    }
  }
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
    } else if (inFastRange(x, y, z)) {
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
