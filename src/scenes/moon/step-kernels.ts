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

/** The splitting constant of the k-bit product below, so that its rounder is one function, made once. */
let _splitter = 1
const splitBySplitter = (v: number): number => split(v, _splitter)

/**
 * out = a·b (row-major 3×3) rounded as precision.multiplyMat3Into(out, a, b, r.round), bit for bit: float64 is the
 * math core's plain product, float32 rounds with Math.fround, and k bits with entries in the fast range round by
 * Veltkamp splitting, which equals r.round there (kernels.ts): entries in the fast range keep every product within
 * [2^−116, 2^100]. One product a frame (R ← R·Rdy), so a call a rounding costs nothing worth a copy of the loop.
 * Allocation-free; out may be a or b.
 */
export function multiplyRoundedInto(
  out: Float64Array,
  a: Float64Array,
  b: Float64Array,
  r: Rounding,
): Float64Array {
  if (r.mode === 0) return mat3.multiplyInto(out, a, b)
  if (r.mode === 2 && entriesInFastRange(a) && entriesInFastRange(b)) {
    _splitter = r.splitter
    return precision.multiplyMat3Into(out, a, b, splitBySplitter)
  }
  // float32 (r.round is Math.fround), or k bits outside the fast range.
  return precision.multiplyMat3Into(out, a, b, r.round)
}
