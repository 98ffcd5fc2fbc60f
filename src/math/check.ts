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
