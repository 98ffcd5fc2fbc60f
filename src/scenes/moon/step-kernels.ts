/**
 * The hot loops that advance the simulation (advance.ts): many frames of P ← M·P (frame-major over the points, and
 * one point at a time), and R ← R·Rdy, at each precision, as kernels.ts describes. They load with advance.ts, after
 * the scene's first frame; the transforms the first frame needs stay in kernels.ts.
 */
import { mat3, precision } from '../../math'
import { entriesInFastRange, inFastRange, split, transformPointRounded, zerosOfRotationY } from './kernels'
import type { Rounding } from './rounding'

const _v = new Float64Array(3)

/** A frame-major loop: the points `active[0..count)` of `a` (3 numbers a point), each advanced `frames` times by P ← M·P. */
type StepPoints = (
  a: Float64Array,
  active: Int32Array,
  count: number,
  m: Float64Array,
  frames: number,
) => void
/** The same with a k-bit mantissa: C = 2^(52 − k) + 1, and the math core's rounder outside the fast range. */
type StepPointsBits = (
  a: Float64Array,
  active: Int32Array,
  count: number,
  m: Float64Array,
  frames: number,
  C: number,
  round: (x: number) => number,
) => void

/** The points `active[0..count)` of `a` (3 numbers a point), each advanced `frames` times by P ← M·P, float64. */
export const stepPointsFloat64: StepPoints = (a, active, count, m, frames) => {
  const [m0, m1, m2, m3, m4, m5, m6, m7, m8] = m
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
export const stepPointsFloat32: StepPoints = (a, active, count, m, frames) => {
  if (zerosOfRotationY(m)) {
    stepPointsFloat32RotationY(a, active, count, m, frames)
    return
  }
  const r = Math.fround
  const [m0, m1, m2, m3, m4, m5, m6, m7, m8] = m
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
export const stepPointsBits: StepPointsBits = (a, active, count, m, frames, C, round) => {
  const [m0, m1, m2, m3, m4, m5, m6, m7, m8] = m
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
      } else transformPointRounded(a, i, m, a, round)
    }
  }
}

/** stepPointsFloat32 for a matrix with the zeros of Ry (see zerosOfRotationY). */
const stepPointsFloat32RotationY: StepPoints = (a, active, count, m, frames) => {
  const r = Math.fround
  const [m0, m1, m2, m3, m4, m5, m6, m7, m8] = m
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
const stepPointsBitsRotationY: StepPointsBits = (a, active, count, m, frames, C, round) => {
  const [m0, m1, m2, m3, m4, m5, m6, m7, m8] = m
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
  const [m0, m1, m2, m3, m4, m5, m6, m7, m8] = m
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

/**
 * out = a·b (row-major 3×3) rounded as precision.multiplyMat3Into(out, a, b, r.round), bit for bit: each entry
 * ((a_i0·b_0j + a_i1·b_1j) + a_i2·b_2j), every product and sum rounded. float64 is the math core's plain product,
 * float32 rounds with Math.fround, and k bits with entries in the fast range round by Veltkamp splitting, which equals
 * r.round there (kernels.ts): entries in the fast range keep every product within [2^−116, 2^100]. One product a
 * frame (R ← R·Rdy), 720 000 of them in the tour's longest run: written out, with the rounding inlined, it costs a
 * fifth of the math core's loop through a rounding function. Allocation-free; out may be a or b.
 */
export function multiplyRoundedInto(
  out: Float64Array,
  a: Float64Array,
  b: Float64Array,
  r: Rounding,
): Float64Array {
  if (r.mode === 0) return mat3.multiplyInto(out, a, b)
  if (r.mode === 1) return multiplyFloat32Into(out, a, b)
  if (entriesInFastRange(a) && entriesInFastRange(b)) return multiplyBitsInto(out, a, b, r.splitter)
  // k bits outside the fast range.
  return precision.multiplyMat3Into(out, a, b, r.round)
}

function multiplyFloat32Into(out: Float64Array, a: Float64Array, b: Float64Array): Float64Array {
  const f = Math.fround
  // Indexed, not destructured: destructuring a typed array runs its iterator, on every call.
  const a0 = a[0],
    a1 = a[1],
    a2 = a[2],
    a3 = a[3],
    a4 = a[4],
    a5 = a[5],
    a6 = a[6],
    a7 = a[7],
    a8 = a[8]
  const b0 = b[0],
    b1 = b[1],
    b2 = b[2],
    b3 = b[3],
    b4 = b[4],
    b5 = b[5],
    b6 = b[6],
    b7 = b[7],
    b8 = b[8]
  out[0] = f(f(f(a0 * b0) + f(a1 * b3)) + f(a2 * b6))
  out[1] = f(f(f(a0 * b1) + f(a1 * b4)) + f(a2 * b7))
  out[2] = f(f(f(a0 * b2) + f(a1 * b5)) + f(a2 * b8))
  out[3] = f(f(f(a3 * b0) + f(a4 * b3)) + f(a5 * b6))
  out[4] = f(f(f(a3 * b1) + f(a4 * b4)) + f(a5 * b7))
  out[5] = f(f(f(a3 * b2) + f(a4 * b5)) + f(a5 * b8))
  out[6] = f(f(f(a6 * b0) + f(a7 * b3)) + f(a8 * b6))
  out[7] = f(f(f(a6 * b1) + f(a7 * b4)) + f(a8 * b7))
  out[8] = f(f(f(a6 * b2) + f(a7 * b5)) + f(a8 * b8))
  return out
}

/** The same with a k-bit mantissa (C = 2^(52 − k) + 1), for entries in the fast range. */
function multiplyBitsInto(out: Float64Array, a: Float64Array, b: Float64Array, C: number): Float64Array {
  // Indexed, not destructured: destructuring a typed array runs its iterator, on every call.
  const a0 = a[0],
    a1 = a[1],
    a2 = a[2],
    a3 = a[3],
    a4 = a[4],
    a5 = a[5],
    a6 = a[6],
    a7 = a[7],
    a8 = a[8]
  const b0 = b[0],
    b1 = b[1],
    b2 = b[2],
    b3 = b[3],
    b4 = b[4],
    b5 = b[5],
    b6 = b[6],
    b7 = b[7],
    b8 = b[8]
  out[0] = split(split(split(a0 * b0, C) + split(a1 * b3, C), C) + split(a2 * b6, C), C)
  out[1] = split(split(split(a0 * b1, C) + split(a1 * b4, C), C) + split(a2 * b7, C), C)
  out[2] = split(split(split(a0 * b2, C) + split(a1 * b5, C), C) + split(a2 * b8, C), C)
  out[3] = split(split(split(a3 * b0, C) + split(a4 * b3, C), C) + split(a5 * b6, C), C)
  out[4] = split(split(split(a3 * b1, C) + split(a4 * b4, C), C) + split(a5 * b7, C), C)
  out[5] = split(split(split(a3 * b2, C) + split(a4 * b5, C), C) + split(a5 * b8, C), C)
  out[6] = split(split(split(a6 * b0, C) + split(a7 * b3, C), C) + split(a8 * b6, C), C)
  out[7] = split(split(split(a6 * b1, C) + split(a7 * b4, C), C) + split(a8 * b7, C), C)
  out[8] = split(split(split(a6 * b2, C) + split(a7 * b5, C), C) + split(a8 * b8, C), C)
  return out
}
