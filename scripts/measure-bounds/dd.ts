/**
 * Double-double arithmetic (a value is hi + lo, |lo| ≤ ulp(hi)/2, about 106 bits), the accurate reference for
 * scripts/measure-bounds: error-free transformations (Knuth's two-sum, Dekker's two-product with Veltkamp
 * splitting), and sin/cos by argument reduction and Taylor series, good to ~1e-31 for |x| ≤ 1000.
 * Never used by src or by the tests at run time.
 */
export type DD = [number, number]

export function dd(x: number): DD {
  return [x, 0]
}
function twoSum(a: number, b: number): DD {
  const s = a + b
  const bb = s - a
  return [s, a - (s - bb) + (b - bb)]
}
function quickTwoSum(a: number, b: number): DD {
  const s = a + b
  return [s, b - (s - a)]
}
const SPLIT = 134217729 // 2^27 + 1
function split(a: number): DD {
  // scale huge values so a·SPLIT cannot overflow
  if (Math.abs(a) > 6.69692879491417e299) {
    const s = split(a * 2 ** -28)
    return [s[0] * 2 ** 28, s[1] * 2 ** 28]
  }
  const t = SPLIT * a
  const hi = t - (t - a)
  return [hi, a - hi]
}
function twoProd(a: number, b: number): DD {
  const p = a * b
  const [ah, al] = split(a)
  const [bh, bl] = split(b)
  return [p, ah * bh - p + ah * bl + al * bh + al * bl]
}
export function add(a: DD, b: DD): DD {
  const s = twoSum(a[0], b[0])
  const t = twoSum(a[1], b[1])
  let r = quickTwoSum(s[0], s[1] + t[0])
  r = quickTwoSum(r[0], r[1] + t[1])
  return r
}
export function neg(a: DD): DD {
  return [-a[0], -a[1]]
}
export function sub(a: DD, b: DD): DD {
  return add(a, neg(b))
}
export function mul(a: DD, b: DD): DD {
  const p = twoProd(a[0], b[0])
  return quickTwoSum(p[0], p[1] + (a[0] * b[1] + a[1] * b[0]))
}
export function mulN(a: DD, b: number): DD {
  const p = twoProd(a[0], b)
  return quickTwoSum(p[0], p[1] + a[1] * b)
}
export function div(a: DD, b: DD): DD {
  const q1 = a[0] / b[0]
  let r = sub(a, mulN(b, q1))
  const q2 = r[0] / b[0]
  r = sub(r, mulN(b, q2))
  const q3 = r[0] / b[0]
  return add(quickTwoSum(q1, q2), dd(q3))
}
export function sqrt(a: DD): DD {
  if (a[0] <= 0) return [0, 0]
  const x = Math.sqrt(a[0])
  // one Newton step in dd: x + (a − x²)/(2x)
  const r = sub(a, twoProd(x, x))
  return quickTwoSum(x, r[0] / (2 * x))
}
export function toNumber(a: DD): number {
  return a[0] + a[1]
}

export const PI: DD = [3.141592653589793, 1.2246467991473532e-16]
const HALF_PI: DD = [1.5707963267948966, 6.123233995736766e-17]

/** 1/((2n)(2n + 1)) and 1/((2n − 1)(2n)) in dd, the Taylor series' step factors. */
const SIN_STEP: DD[] = []
const COS_STEP: DD[] = []
for (let n = 1; n <= 14; n++) {
  SIN_STEP[n] = div(dd(1), dd(2 * n * (2 * n + 1)))
  COS_STEP[n] = div(dd(1), dd((2 * n - 1) * 2 * n))
}

/** [sin x, cos x] in dd for |x| up to ~1e3 (reduction by k·π/2 with π/2 in dd: error ~|k|·1e-33). */
export function sinCos(x: DD): [DD, DD] {
  const k = Math.round(toNumber(x) / HALF_PI[0])
  const r = sub(x, mulN(HALF_PI, k))
  // Taylor series for |r| ≤ π/4 + tiny: terms fall below 1e-33 by n = 27
  const r2 = mul(r, r)
  let term: DD = r
  let s: DD = r
  let c: DD = dd(1)
  let cterm: DD = dd(1)
  for (let n = 1; n <= 14; n++) {
    term = neg(mul(mul(term, r2), SIN_STEP[n]))
    s = add(s, term)
    cterm = neg(mul(mul(cterm, r2), COS_STEP[n]))
    c = add(c, cterm)
  }
  switch (((k % 4) + 4) % 4) {
    case 0:
      return [s, c]
    case 1:
      return [c, neg(s)]
    case 2:
      return [neg(s), neg(c)]
    default:
      return [neg(c), s]
  }
}

/** A quaternion [s, x, y, z] in dd. */
export type QDD = [DD, DD, DD, DD]

export function qmul(a: QDD, b: QDD): QDD {
  const [as, ax, ay, az] = a
  const [bs, bx, by, bz] = b
  return [
    sub(sub(sub(mul(as, bs), mul(ax, bx)), mul(ay, by)), mul(az, bz)),
    sub(add(add(mul(as, bx), mul(ax, bs)), mul(ay, bz)), mul(az, by)),
    add(add(sub(mul(as, by), mul(ax, bz)), mul(ay, bs)), mul(az, bx)),
    add(sub(add(mul(as, bz), mul(ax, by)), mul(ay, bx)), mul(az, bs)),
  ]
}

/** The exact unit quaternion of a turn by `degrees` (a double, taken exactly) about the axis 'x', 'y' or 'z'. */
export function axisQuatDegrees(axis: string, degrees: number): QDD {
  const half = div(mulN(PI, degrees), dd(360))
  const [s, c] = sinCos(half)
  const z = dd(0)
  return axis === 'x' ? [c, s, z, z] : axis === 'y' ? [c, z, s, z] : [c, z, z, s]
}

/** The exact unit quaternion of a turn by `radians` (a double, taken exactly) about the unit vector along `axis`. */
export function axisAngleQuat(axis: ArrayLike<number>, radians: number): QDD {
  const a = [dd(axis[0]), dd(axis[1]), dd(axis[2])]
  const n = sqrt(add(add(mul(a[0], a[0]), mul(a[1], a[1])), mul(a[2], a[2])))
  const [s, c] = sinCos(mulN(dd(radians), 0.5))
  const f = div(s, n)
  return [c, mul(a[0], f), mul(a[1], f), mul(a[2], f)]
}

/** q p q* for a unit dd quaternion q and a double point p: the exactly rotated point (to dd precision). */
export function rotate(q: QDD, p: ArrayLike<number>): [DD, DD, DD] {
  const pq: QDD = [dd(0), dd(p[0]), dd(p[1]), dd(p[2])]
  const conj: QDD = [q[0], neg(q[1]), neg(q[2]), neg(q[3])]
  const r = qmul(qmul(q, pq), conj)
  return [r[1], r[2], r[3]]
}

/**
 * The 2-norm distance from the direction of a double quaternion a (normalized in dd) to ±b (a unit dd quaternion):
 * the error of `a` as an orientation, linear in the error (unlike 1 − |a·b|).
 */
export function orientationError(a: ArrayLike<number>, b: QDD): number {
  const ad = [dd(a[0]), dd(a[1]), dd(a[2]), dd(a[3])]
  let n2 = dd(0)
  for (const x of ad) n2 = add(n2, mul(x, x))
  const n = sqrt(n2)
  let plus = 0
  let minus = 0
  for (let i = 0; i < 4; i++) {
    const ai = div(ad[i], n)
    const p = toNumber(sub(ai, b[i]))
    const m = toNumber(add(ai, b[i]))
    plus += p * p
    minus += m * m
  }
  return Math.sqrt(Math.min(plus, minus))
}

/** The exact unit quaternion of a turn by `degrees` (a dd value) about the axis 'x', 'y' or 'z'. */
export function axisQuatDegreesExact(axis: string, degrees: DD): QDD {
  const half = div(mul(PI, degrees), dd(360))
  const [s, c] = sinCos(half)
  const z = dd(0)
  return axis === 'x' ? [c, s, z, z] : axis === 'y' ? [c, z, s, z] : [c, z, z, s]
}
