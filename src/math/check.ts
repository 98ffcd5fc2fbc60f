/**
 * Input validation shared by the value-returning functions. (The `…Into` hot-loop variants skip it;
 * see each function's JSDoc for what they do with bad input.)
 * @internal
 */

/**
 * Throws a RangeError unless `a` has at least `n` entries and the first `n` are finite numbers.
 * @param fn the public function's name, for the message (e.g. `'quat.normalize'`)
 * @param what the parameter's name, for the message
 */
export function assertFinite(a: ArrayLike<number>, n: number, fn: string, what: string): void {
  // Fast path: x·0 is 0 for every finite number and NaN for NaN, ±Infinity and undefined (a missing entry).
  if (a != null && a.length >= n) {
    let z = 0
    for (let i = 0; i < n; i++) z += a[i] * 0
    if (z === 0) return
  }
  if (a == null || a.length < n) {
    throw new RangeError(`${fn}: ${what} must have at least ${n} numbers (got ${a == null ? a : a.length})`)
  }
  for (let i = 0; i < n; i++) {
    const v = a[i]
    if (typeof v !== 'number' || !Number.isFinite(v)) {
      throw new RangeError(`${fn}: ${what}[${i}] is ${String(v)}; every entry must be a finite number`)
    }
  }
}

/** Throws a RangeError unless `x` is a finite number. */
export function assertFiniteNumber(x: number, fn: string, what: string): void {
  if (typeof x !== 'number' || !Number.isFinite(x)) {
    throw new RangeError(`${fn}: ${what} is ${String(x)}; it must be a finite number`)
  }
}

/** Wraps an angle from atan2 (in [−π, π]) into (−π, π]: only −π itself moves (to π). */
export function wrapAtan2(angle: number): number {
  return angle === -Math.PI ? Math.PI : angle + 0 // `+ 0` turns −0 into +0
}

/**
 * Below this, a vector's largest component is scaled up by TINY_RESCALE before the vector is
 * normalized. With subnormal components (below 2⁻¹⁰²²) the norm itself keeps only a few bits, so
 * v/‖v‖ can miss unit length by 40% (fast-check found [0, 5e-324, 5e-324] → (0, 1, 1)).
 * Scaling by a power of two is exact, so normal inputs are untouched and tiny ones become normal.
 */
const TINY_COMPONENT = 2 ** -900
const TINY_RESCALE = 2 ** 900

/** The exact power-of-two factor that brings a vector whose largest |component| is `largest` out of the subnormal range. */
export function tinyRescale(largest: number): number {
  return largest < TINY_COMPONENT ? TINY_RESCALE : 1
}

/** The unit vector along (x, y, z), exact-scaled first if tiny; throws `message` for the zero vector. */
export function unitVector(x: number, y: number, z: number, message: string): [number, number, number] {
  const k = tinyRescale(Math.max(Math.abs(x), Math.abs(y), Math.abs(z)))
  const xs = x * k,
    ys = y * k,
    zs = z * k
  const n = Math.hypot(xs, ys, zs)
  if (n === 0) throw new RangeError(message)
  return [xs / n, ys / n, zs / n]
}

/**
 * The checked arguments of a rotation by θ about `axis` (quat.fromAxisAngle, mat3.rotationAxis): the unit axis.
 * RangeError from `fn` for NaN or ±Infinity in either, and for the zero axis.
 */
export function unitRotationAxis(
  axis: ArrayLike<number>,
  theta: number,
  fn: string,
): [number, number, number] {
  assertFinite(axis, 3, fn, 'axis')
  assertFiniteNumber(theta, fn, 'theta')
  return unitVector(axis[0], axis[1], axis[2], `${fn}: the zero vector is not a rotation axis`)
}
