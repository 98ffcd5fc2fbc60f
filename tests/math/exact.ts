/**
 * Exact rational arithmetic on float64 values (BigInt numerator/denominator), used as a high-precision reference:
 * every finite double is a dyadic rational, so sums, products and quotients of doubles can be computed exactly and
 * rounded once at the end.
 */
export class Q {
  constructor(
    readonly num: bigint,
    readonly den: bigint,
  ) {}
  static of(x: number): Q {
    if (!Number.isFinite(x)) throw new RangeError('exact: not finite')
    if (x === 0) return new Q(0n, 1n)
    let e = 0
    let m = x
    while (!Number.isInteger(m)) {
      m *= 2 // exact: doubling a double only changes the exponent
      e++
    }
    return new Q(BigInt(m), 1n << BigInt(e))
  }
  add(o: Q | number): Q {
    const b = typeof o === 'number' ? Q.of(o) : o
    return new Q(this.num * b.den + b.num * this.den, this.den * b.den).reduce()
  }
  sub(o: Q | number): Q {
    const b = typeof o === 'number' ? Q.of(o) : o
    return this.add(new Q(-b.num, b.den))
  }
  mul(o: Q | number): Q {
    const b = typeof o === 'number' ? Q.of(o) : o
    return new Q(this.num * b.num, this.den * b.den).reduce()
  }
  div(o: Q | number): Q {
    const b = typeof o === 'number' ? Q.of(o) : o
    if (b.num === 0n) throw new RangeError('exact: division by zero')
    const sign = b.num < 0n ? -1n : 1n
    return new Q(sign * this.num * b.den, sign * b.num * this.den).reduce()
  }
  private reduce(): Q {
    const g = gcd(this.num < 0n ? -this.num : this.num, this.den)
    return g > 1n ? new Q(this.num / g, this.den / g) : this
  }
  /** The nearest double, to within ~2^-200 relative (ample for a reference). */
  /** The nearest float64 (ties to even), also for subnormal results: the exact value rounded once. */
  toNumber(): number {
    if (this.num === 0n) return 0
    const n = this.num < 0n ? -this.num : this.num
    // e = ⌊log₂(n/den)⌋: the bit lengths give it or one more
    let e = n.toString(2).length - this.den.toString(2).length
    if (e >= 0 ? n < this.den << BigInt(e) : n << BigInt(-e) < this.den) e--
    // 53 significant bits, or the fixed quantum 2⁻¹⁰⁷⁴ below 2⁻¹⁰²²
    const shift = e < -1022 ? 1074 : 52 - e
    const a = shift >= 0 ? n << BigInt(shift) : n
    const b = shift >= 0 ? this.den : this.den << BigInt(-shift)
    let m = a / b
    const r2 = 2n * (a - m * b)
    if (r2 > b || (r2 === b && (m & 1n) === 1n)) m++
    const x = Number(m) * 2 ** -shift // m ≤ 2⁵³ and a power of 2: exact
    return this.num < 0n ? -x : x
  }
}
function gcd(a: bigint, b: bigint): bigint {
  while (b !== 0n) [a, b] = [b, a % b]
  return a
}
/** Σ products, exactly. */
export function dotQ(a: (Q | number)[], b: (Q | number)[]): Q {
  let s = new Q(0n, 1n)
  for (let i = 0; i < a.length; i++) {
    const x = typeof a[i] === 'number' ? Q.of(a[i] as number) : (a[i] as Q)
    s = s.add(x.mul(b[i] as Q | number))
  }
  return s
}
