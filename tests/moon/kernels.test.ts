/**
 * The moon's hot loops (src/scenes/moon/kernels.ts and the dispatch in rounding.ts) against a plain reference written
 * here: one point at a time through the math core's precision.applyMat3Into and precision.multiplyMat3Into with the
 * math core's rounder (precision.makeRounder, itself checked against roundToBits in tests/math). Bit for bit
 * (Object.is, so −0 ≠ +0), for every precision kind, on the moon over a few hundred frames of (a), (b) and (c), and on
 * random points and matrices over the whole float64 range (huge, tiny, subnormal, ±0, ±Infinity, NaN), where the
 * kernels must leave their fast paths.
 */
import fc from 'fast-check'
import { describe, expect, it } from 'vitest'
import { precision } from '../../src/math'
import {
  iteratePoint,
  stepPointsBits,
  stepPointsFloat32,
  stepPointsFloat64,
} from '../../src/scenes/moon/step-kernels'
import {
  createMoonMesh,
  multiplyRoundedInto,
  rounding,
  transformPointsInto,
  type PrecisionKind,
  type Rounding,
} from '../../src/scenes/moon/model'

type Round = (x: number) => number

/** The precisions checked: float64, float32, and k bits from the coarsest to float64 itself. */
const KINDS: ReadonlyArray<readonly [PrecisionKind, number]> = [
  ['float64', 52],
  ['float32', 23],
  ['bits', 4],
  ['bits', 8],
  ['bits', 10],
  ['bits', 23],
  ['bits', 30],
  ['bits', 51],
  ['bits', 52],
]

/** The reference's rounding, from the math core alone (not from the scene's `rounding`). */
function referenceRound(kind: PrecisionKind, bits: number): Round {
  if (kind === 'float64') return (x) => x
  if (kind === 'float32') return Math.fround
  return precision.makeRounder(bits)
}

/** out = M·P, point by point, with the math core. */
function referenceTransform(m: ArrayLike<number>, points: ArrayLike<number>, round: Round): number[] {
  const out: number[] = []
  const p = [0, 0, 0]
  for (let i = 0; i < points.length; i += 3) {
    precision.applyMat3Into(p, m, [points[i], points[i + 1], points[i + 2]], round)
    out.push(p[0], p[1], p[2])
  }
  return out
}

/** The first index where a and b differ as Object.is sees it, or −1. */
function firstDifference(a: ArrayLike<number>, b: ArrayLike<number>): number {
  if (a.length !== b.length) return Math.min(a.length, b.length)
  for (let i = 0; i < a.length; i++) if (!Object.is(a[i], b[i])) return i
  return -1
}

function expectSameBits(actual: ArrayLike<number>, expected: ArrayLike<number>, what: string): void {
  const i = firstDifference(actual, expected)
  const detail = i < 0 ? '' : `${what}: index ${i}: ${actual[i]} instead of ${expected[i]}`
  expect(detail).toBe('')
}

/** The kernel behind each mode, one step of (a) over the points `active`. */
function stepPoints(
  a: Float64Array,
  active: Int32Array,
  count: number,
  m: Float64Array,
  frames: number,
  r: Rounding,
): void {
  if (r.mode === 0) stepPointsFloat64(a, active, count, m, frames)
  else if (r.mode === 1) stepPointsFloat32(a, active, count, m, frames)
  else stepPointsBits(a, active, count, m, frames, r.splitter, r.round)
}

const mesh = createMoonMesh()
const DEG = Math.PI / 180
/**
 * Each case took 0.3–1.8 s (vitest, a load average of 13–15 on 2 cores, issue 15's loaded machine); 10 s is over 5×
 * that.
 */
const TIMEOUT_MS = 10_000

describe('the moon’s kernels equal one point at a time through the math core, bit for bit', () => {
  it.each(KINDS)(
    'on the moon, (a), (b), (c) over 300 frames: %s %i bits',
    (kind, bits) => {
      const round = referenceRound(kind, bits)
      const r = rounding(kind, bits)
      const step = 0.37 * DEG
      const c = Math.cos(step),
        s = Math.sin(step)
      const rdy = [c, 0, s, 0, 1, 0, -s, 0, c].map(round)
      const initial = Array.from(mesh.points, round)
      // (a) in place, all points; (b) R = R·Rdy and P′ = R·P; (c) P′ = Ry(n·step)·P.
      let refA = initial
      let refR = [1, 0, 0, 0, 1, 0, 0, 0, 1]
      const a = Float64Array.from(initial)
      const R = Float64Array.from(refR)
      const initialArray = Float64Array.from(initial)
      const rdyArray = Float64Array.from(rdy)
      const out = new Float64Array(initial.length)
      for (let frame = 1; frame <= 300; frame++) {
        refA = referenceTransform(rdy, refA, round)
        transformPointsInto(a, rdyArray, a, r)
        refR = precision.multiplyMat3Into(new Array<number>(9), refR, rdy, round)
        multiplyRoundedInto(R, R, rdyArray, r)
        expectSameBits(R, refR, `(b) R at frame ${frame}`)
        if (frame % 50 === 0) {
          expectSameBits(a, refA, `(a) at frame ${frame}`)
          transformPointsInto(out, R, initialArray, r)
          expectSameBits(out, referenceTransform(refR, initial, round), `(b) at frame ${frame}`)
          const theta = (frame * 0.37 * DEG) % (2 * Math.PI)
          const rc = [Math.cos(theta), 0, Math.sin(theta), 0, 1, 0, -Math.sin(theta), 0, Math.cos(theta)].map(
            round,
          )
          transformPointsInto(out, Float64Array.from(rc), initialArray, r)
          expectSameBits(out, referenceTransform(rc, initial, round), `(c) at frame ${frame}`)
        }
      }
      // (a) through the index-list kernel (the points still active after some were parked) and one point alone.
      const active = Int32Array.from({ length: 700 }, (_, k) => (k * 7) % mesh.pointCount)
      const b = Float64Array.from(initial)
      stepPoints(b, active, active.length, rdyArray, 20, r)
      let expected = initial.slice()
      for (let f = 0; f < 20; f++) {
        for (const p of active) {
          const q = referenceTransform(rdy, expected.slice(3 * p, 3 * p + 3), round)
          expected.splice(3 * p, 3, ...q)
        }
      }
      expectSameBits(b, expected, '(a) over an index list')
      const point = Float64Array.from(initial.slice(30, 33))
      const store = new Float64Array(3 * 41)
      iteratePoint(point, rdyArray, 40, store, r.mode, r.splitter, r.round)
      expected = initial.slice(30, 33)
      for (let f = 1; f <= 40; f++) {
        expected = referenceTransform(rdy, expected, round)
        expectSameBits(store.subarray(3 * f, 3 * f + 3), expected, `one point, frame ${f}`)
      }
      expectSameBits(point, expected, 'one point at the end')
    },
    TIMEOUT_MS,
  )

  /** Any float64: ordinary, huge, tiny, subnormal, ±0, ±Infinity, NaN (fast-check's double covers them all). */
  const anyDouble = fc.oneof(
    fc.double(),
    fc.double({ min: -2, max: 2, noNaN: true }),
    fc.constantFrom(0, -0, 1, -1, Infinity, -Infinity, NaN, 2 ** 900, 2 ** -850, 2 ** 50, 2 ** -58, 5e-324),
  )
  /** Matrix entries as rotations have them, or anything. */
  const entry = fc.oneof(fc.double({ min: -1, max: 1, noNaN: true }), anyDouble)
  const matrix = fc.array(entry, { minLength: 9, maxLength: 9 })
  const points = fc
    .array(anyDouble, { minLength: 3, maxLength: 90 })
    .map((a) => a.slice(0, a.length - (a.length % 3)))
  const kind = fc.constantFrom(...KINDS)

  it(
    'on any points and matrices, also outside the fast paths’ ranges',
    () => {
      fc.assert(
        fc.property(kind, matrix, matrix, points, ([k, bits], m0, m1, p0) => {
          const round = referenceRound(k, bits)
          const r = rounding(k, bits)
          // Inputs as the simulation holds them: representable at the working precision.
          const m = m0.map(round),
            n = m1.map(round),
            p = p0.map(round)
          const mArray = Float64Array.from(m)
          const out = new Float64Array(p.length)
          expectSameBits(
            transformPointsInto(out, mArray, Float64Array.from(p), r),
            referenceTransform(m, p, round),
            'M·P',
          )
          const inPlace = Float64Array.from(p)
          expectSameBits(
            transformPointsInto(inPlace, mArray, inPlace, r),
            referenceTransform(m, p, round),
            'M·P in place',
          )
          const product = multiplyRoundedInto(new Float64Array(9), mArray, Float64Array.from(n), r)
          expectSameBits(product, precision.multiplyMat3Into(new Array<number>(9), m, n, round), 'M·N')
          const count = p.length / 3
          const stepped = Float64Array.from(p)
          const active = Int32Array.from({ length: count }, (_, i) => count - 1 - i)
          stepPoints(stepped, active, count, mArray, 2, r)
          expectSameBits(
            stepped,
            referenceTransform(m, referenceTransform(m, p, round), round),
            'M·M·P, listed',
          )
          if (count > 0) {
            const point = Float64Array.from(p.slice(0, 3))
            iteratePoint(point, mArray, 2, null, r.mode, r.splitter, r.round)
            const twice = referenceTransform(m, referenceTransform(m, p.slice(0, 3), round), round)
            expectSameBits(point, twice, 'M·M·P, one point')
          }
        }),
        { numRuns: 2000 },
      )
    },
    TIMEOUT_MS,
  )
})
