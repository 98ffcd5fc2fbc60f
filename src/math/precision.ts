/**
 * Arithmetic at lower precision (lecture, "Akumulacja błędów zaokrągleń" and "Problemy skalowania"): emulate float32
 * (what a GPU and gl-matrix's default Float32Array store) or a binary float with `bits` explicit mantissa bits
 * (bits = 4…52; float16 has 10, float32 23, float64 52), by rounding every result of a float64 operation.
 *
 * The k-bit model has float64's exponent range (no float16/float32 overflow or subnormals): only the mantissa is
 * shortened. In the float32 normal range (2^-126 ≤ |x| ≤ 3.4e38) roundToBits(x, 23) === Math.fround(x).
 */

/** The explicit mantissa bits of float16, float32 and float64. */
export const FLOAT16_BITS = 10
export const FLOAT32_BITS = 23
export const FLOAT64_BITS = 52
/** The range of `bits` accepted: below 4 the "float" is too coarse to rotate anything; 52 is float64 itself. */
export const MIN_BITS = 4
export const MAX_BITS = 52

/** A rounding function: x ↦ the nearest representable number (ties to even). */
export type Rounder = (x: number) => number

/** Rounds to float32, round-to-nearest-even, with float32's range (overflow to ±Infinity, subnormals): Math.fround. */
export const fround: Rounder = Math.fround

function checkBits(bits: number, fn: string): void {
  if (!Number.isInteger(bits) || bits < MIN_BITS || bits > MAX_BITS) {
    throw new RangeError(
      `${fn}: bits must be an integer from ${MIN_BITS} to ${MAX_BITS}, not ${String(bits)}`,
    )
  }
}

// Veltkamp's splitting (Dekker 1971, "A floating-point technique for extending the available precision"):
// with C = 2^s + 1, c = C·x, hi = c − (c − x) is x rounded to nearest on 53 − s significant bits (ties to even in
// binary with round-to-nearest-even arithmetic; Boldo 2006). Exact as long as C·x neither overflows nor leaves the
// float64 normal range, hence the scaling below.
/** Above this |x| (times C ≤ 2^49), C·x could overflow: scale down by 2^SCALE first (exact for powers of two). */
const HUGE = 2 ** 960
/** Below this |x|, C·x and c − x could reach float64 subnormals: scale up first. */
const TINY = 2 ** -960
const SCALE = 2 ** 200

function splitRound(x: number, C: number): number {
  const ax = Math.abs(x)
  if (ax < HUGE && (ax >= TINY || ax === 0)) {
    const c = C * x
    return c - (c - x)
  }
  if (Number.isNaN(x) || !Number.isFinite(x)) return x
  if (ax >= HUGE) return splitRound(x / SCALE, C) * SCALE
  // Float64 results below 2^-1022 are subnormal; multiplying back may round once more (documented, irrelevant here).
  return splitRound(x * SCALE, C) / SCALE
}

/**
 * x rounded to nearest, ties to even, to a binary float with `bits` explicit mantissa bits (bits + 1 significant
 * bits) and float64's exponent range. bits = 52 returns x; bits = 23 equals Math.fround in float32's normal range.
 * NaN and ±Infinity are returned unchanged. RangeError unless bits is an integer in 4…52.
 */
export function roundToBits(x: number, bits: number): number {
  checkBits(bits, 'precision.roundToBits')
  if (bits === FLOAT64_BITS) return x
  return splitRound(x, 2 ** (FLOAT64_BITS - bits) + 1)
}

/**
 * A fast rounding function for `bits` (see {@link roundToBits}): x ↦ roundToBits(x, bits), four flops on the usual
 * path. For bits = 52 it is the identity. RangeError unless bits is an integer in 4…52.
 */
export function makeRounder(bits: number): Rounder {
  checkBits(bits, 'precision.makeRounder')
  if (bits === FLOAT64_BITS) return (x) => x
  const C = 2 ** (FLOAT64_BITS - bits) + 1
  return (x) => {
    const ax = Math.abs(x)
    if (ax < HUGE && (ax >= TINY || ax === 0)) {
      const c = C * x
      return c - (c - x)
    }
    return splitRound(x, C)
  }
}

/**
 * The gap between adjacent representable numbers at x: 2^(e − bits) for 2^e ≤ |x| < 2^(e+1) (the gap just above |x|,
 * "ulp"). float32 (bits 23) at 1e6 m: 0.0625 m; at 1e7 m: 1 m (lecture: at 1000 km 6.25 cm, at 10 000 km 1 m).
 * spacing(0, bits) = 0, since the model has no lower exponent limit. RangeError for NaN/±Infinity or bad bits.
 */
export function spacing(x: number, bits: number): number {
  checkBits(bits, 'precision.spacing')
  if (!Number.isFinite(x)) throw new RangeError(`precision.spacing: x is ${x}; it must be a finite number`)
  const ax = Math.abs(x)
  if (ax === 0) return 0
  let e = Math.floor(Math.log2(ax))
  if (2 ** e > ax) e--
  else if (2 ** (e + 1) <= ax) e++
  return 2 ** (e - bits)
}

/** out[i] = round(a[i]) for every i, allocation-free; `out` may be `a`. */
export function roundArrayInto<T extends { [i: number]: number; readonly length: number }>(
  out: T,
  a: ArrayLike<number>,
  round: Rounder,
): T {
  for (let i = 0; i < a.length; i++) out[i] = round(a[i])
  return out
}

/**
 * out = a·b for row-major 3×3 matrices, rounding after every multiplication and addition, as a k-bit machine without
 * fused multiply-add would: ((a0·b0 + a1·b1) + a2·b2), each step rounded. Inputs should already be representable
 * (round them with {@link roundArrayInto}). Correctly rounded for bits ≤ 24, where float64 has the 2p + 2 bits that
 * rule out double rounding (Figueroa 1995); above that a rare double rounding may differ by one unit.
 * Allocation-free; `out` may be `a` or `b`.
 */
export function multiplyMat3Into<T extends { [i: number]: number; readonly length: number }>(
  out: T,
  a: ArrayLike<number>,
  b: ArrayLike<number>,
  round: Rounder,
): T {
  const r = round
  for (let i = 0; i < 9; i++) {
    _a[i] = a[i]
    _b[i] = b[i]
  }
  for (let row = 0; row < 9; row += 3)
    for (let col = 0; col < 3; col++)
      out[row + col] = r(
        r(r(_a[row] * _b[col]) + r(_a[row + 1] * _b[col + 3])) + r(_a[row + 2] * _b[col + 6]),
      )
  return out
}

/** Copies of multiplyMat3Into's factors, so that `out` may be one of them (module scratch: allocation-free). */
const _a = new Float64Array(9)
const _b = new Float64Array(9)

/** out = M v (row-major M), rounding after every operation as {@link multiplyMat3Into}. Allocation-free; `out` may be `v`. */
export function applyMat3Into<T extends { [i: number]: number; readonly length: number }>(
  out: T,
  m: ArrayLike<number>,
  v: ArrayLike<number>,
  round: Rounder,
): T {
  const x = v[0],
    y = v[1],
    z = v[2]
  const r = round
  out[0] = r(r(r(m[0] * x) + r(m[1] * y)) + r(m[2] * z))
  out[1] = r(r(r(m[3] * x) + r(m[4] * y)) + r(m[5] * z))
  out[2] = r(r(r(m[6] * x) + r(m[7] * y)) + r(m[8] * z))
  return out
}
