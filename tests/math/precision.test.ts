/** Lower-precision arithmetic: roundToBits, makeRounder, spacing, and the rounded matrix loops. */
import fc from 'fast-check'
import { describe, expect, it } from 'vitest'
import { precision } from '../../src/math'
import { Ry, real } from './helpers'

/** A reference rounding by bit manipulation (independent of Veltkamp's split): round-to-nearest-even on the float64 bits. */
function roundBitsRef(x: number, bits: number): number {
  if (!Number.isFinite(x) || x === 0 || bits === 52) return x
  const buf = new DataView(new ArrayBuffer(8))
  buf.setFloat64(0, x)
  const u = buf.getBigUint64(0)
  const drop = BigInt(52 - bits)
  const mask = (1n << drop) - 1n
  const rest = u & mask
  const half = 1n << (drop - 1n)
  let kept = u >> drop
  if (rest > half || (rest === half && (kept & 1n) === 1n)) kept += 1n // carries into the exponent correctly
  buf.setBigUint64(0, kept << drop)
  return buf.getFloat64(0)
}
const normal = fc.oneof(
  real(-1e6, 1e6),
  fc.double({ min: -1e30, max: 1e30, noNaN: true }),
  fc.double({ min: -1e-30, max: 1e-30, noNaN: true }),
)
/** Values exactly halfway between two k-bit numbers: the ties, where "to even" matters. */
const tie = (bits: number) =>
  fc
    .tuple(
      fc.integer({ min: 1, max: 2 ** Math.min(bits, 30) - 1 }),
      fc.integer({ min: -60, max: 60 }),
      fc.boolean(),
    )
    .map(([m, e, neg]) => {
      const x = (2 ** bits + m + 0.5) * 2 ** (e - bits) // significand (1.m + half a unit) · 2^e
      return neg ? -x : x
    })

describe('precision.roundToBits', () => {
  it('23 bits equals Math.fround in the float32 normal range, ties included', () => {
    fc.assert(
      fc.property(fc.oneof(normal, tie(23)), (x) => {
        fc.pre(x === 0 || (Math.abs(x) >= 2 ** -126 && Math.abs(x) < 3.4e38))
        expect(precision.roundToBits(x, 23)).toBe(Math.fround(x))
        expect(precision.makeRounder(23)(x)).toBe(Math.fround(x))
      }),
      { numRuns: 5000 },
    )
  })
  it('every bits 4…52 equals round-to-nearest-even on the bit pattern (ties included)', () => {
    fc.assert(
      fc.property(fc.integer({ min: 4, max: 52 }), fc.oneof(normal, tie(10)), (bits, x) => {
        fc.pre(x === 0 || Math.abs(x) >= 2 ** -1022) // float64 subnormals: documented as not exact
        const want = roundBitsRef(x, bits)
        expect(precision.roundToBits(x, bits)).toBe(want)
        expect(precision.makeRounder(bits)(x)).toBe(want)
      }),
      { numRuns: 5000 },
    )
    for (const bits of [4, 10, 17, 30, 51]) {
      fc.assert(
        fc.property(tie(bits), (x) => {
          expect(precision.roundToBits(x, bits)).toBe(roundBitsRef(x, bits))
        }),
        { numRuns: 300 },
      )
    }
  })
  it('52 bits is the identity; results have at most bits+1 significant bits and are idempotent', () => {
    fc.assert(
      fc.property(fc.integer({ min: 4, max: 52 }), normal, (bits, x) => {
        fc.pre(x === 0 || Math.abs(x) >= 2 ** -1022)
        expect(precision.roundToBits(x, 52)).toBe(x)
        const r = precision.roundToBits(x, bits)
        expect(precision.roundToBits(r, bits)).toBe(r)
        if (r !== 0) expect(Math.abs(r - x)).toBeLessThanOrEqual(precision.spacing(x, bits) / 2)
      }),
      { numRuns: 3000 },
    )
  })
  it('huge and tiny values (beyond float32) keep the k-bit rounding, with float64 exponents', () => {
    for (const x of [1.2345678901234567e300, -9.87654321e-300, 1.7976931348623157e308, 2 ** -1000 * 1.3]) {
      expect(precision.roundToBits(x, 10)).toBe(roundBitsRef(x, 10))
      expect(precision.makeRounder(23)(x)).toBe(roundBitsRef(x, 23))
    }
    expect(precision.roundToBits(-0, 10)).toBe(-0)
  })
  it('float16-like 10 bits: 1 + 2^-11 is a tie that rounds to 1; 1 + 3·2^-11 rounds up to 1 + 2^-9', () => {
    expect(precision.roundToBits(1 + 2 ** -11, 10)).toBe(1)
    expect(precision.roundToBits(1 + 3 * 2 ** -11, 10)).toBe(1 + 2 ** -9)
    expect(precision.roundToBits(2049, 10)).toBe(2048) // 2049 = 2^11 + 1: ties to even
    expect(precision.roundToBits(2051, 10)).toBe(2052)
  })
})

describe('precision.spacing', () => {
  it('is 2^(e − bits) for 2^e ≤ |x| < 2^(e+1)', () => {
    expect(precision.spacing(1, 52)).toBe(Number.EPSILON)
    expect(precision.spacing(1, 23)).toBe(2 ** -23)
    expect(precision.spacing(2, 23)).toBe(2 ** -22)
    expect(precision.spacing(1.999999, 23)).toBe(2 ** -23)
    expect(precision.spacing(-1e6, 23)).toBe(0.0625)
    expect(precision.spacing(0, 23)).toBe(0)
    expect(precision.spacing(2 ** 1023, 52)).toBe(2 ** 971)
  })
  it('is the gap to the next representable number above |x| (checked by rounding)', () => {
    fc.assert(
      fc.property(fc.integer({ min: 4, max: 30 }), real(1e-3, 1e9), (bits, x) => {
        const r = precision.roundToBits(x, bits)
        const h = precision.spacing(r, bits)
        expect(precision.roundToBits(r + h, bits)).toBe(r + h)
        expect(precision.roundToBits(r + 0.49 * h, bits)).toBe(r)
      }),
      { numRuns: 2000 },
    )
  })
})

describe('rounded matrix loops', () => {
  it('multiplyMat3Into and applyMat3Into round after every operation, like float32 hardware without FMA', () => {
    const r = Math.fround
    const a = Ry(0.3).map(r),
      b = Ry(1.1).map(r),
      v = [384400, 0.5, -3].map(r)
    const m = precision.multiplyMat3Into(new Array(9), a, b, r)
    for (let i = 0; i < 3; i++) {
      for (let j = 0; j < 3; j++) {
        const want = r(r(r(a[3 * i] * b[j]) + r(a[3 * i + 1] * b[3 + j])) + r(a[3 * i + 2] * b[6 + j]))
        expect(m[3 * i + j]).toBe(want)
      }
    }
    const p = precision.applyMat3Into([0, 0, 0], a, v, r)
    for (let i = 0; i < 3; i++)
      expect(p[i]).toBe(r(r(r(a[3 * i] * v[0]) + r(a[3 * i + 1] * v[1])) + r(a[3 * i + 2] * v[2])))
    // with the identity rounder they are the plain float64 products
    const id = precision.makeRounder(52)
    expect(precision.multiplyMat3Into(new Array(9), a, b, id)[0]).toBe(
      a[0] * b[0] + a[1] * b[3] + a[2] * b[6],
    )
    // out may alias an input
    const a2 = [...a]
    expect(precision.multiplyMat3Into(a2, a2, b, r)).toEqual(m)
    const v2 = [...v]
    expect(precision.applyMat3Into(v2, a, v2, r)).toEqual(p)
  })
  it('the results are representable at the chosen precision', () => {
    const round = precision.makeRounder(12)
    const a = precision.roundArrayInto(new Array(9), Ry(0.7), round)
    const m = precision.multiplyMat3Into(new Array(9), a, a, round)
    for (const x of m) expect(precision.roundToBits(x, 12)).toBe(x)
  })
})
