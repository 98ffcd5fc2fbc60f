/**
 * 3-vectors `[x, y, z]` (float64). The value-returning functions check their input (RangeError for
 * NaN, ±Infinity or too-short arrays) and return a new `number[]`.
 */
import { assertFinite, assertFiniteNumber, unitVector } from './check'
import type { Vec3, Writable } from './types'

/** The vector `[x, y, z]`. */
export function create(x = 0, y = 0, z = 0): Vec3 {
  return [x, y, z]
}

/** a + b. */
export function add(a: ArrayLike<number>, b: ArrayLike<number>): Vec3 {
  assertFinite(a, 3, 'vec3.add', 'a')
  assertFinite(b, 3, 'vec3.add', 'b')
  return [a[0] + b[0], a[1] + b[1], a[2] + b[2]]
}

/** a − b. */
export function sub(a: ArrayLike<number>, b: ArrayLike<number>): Vec3 {
  assertFinite(a, 3, 'vec3.sub', 'a')
  assertFinite(b, 3, 'vec3.sub', 'b')
  return [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

/** λ v. */
export function scale(v: ArrayLike<number>, lambda: number): Vec3 {
  assertFinite(v, 3, 'vec3.scale', 'v')
  assertFiniteNumber(lambda, 'vec3.scale', 'lambda')
  return [lambda * v[0], lambda * v[1], lambda * v[2]]
}

/** The dot product a·b. */
export function dot(a: ArrayLike<number>, b: ArrayLike<number>): number {
  assertFinite(a, 3, 'vec3.dot', 'a')
  assertFinite(b, 3, 'vec3.dot', 'b')
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

/** The cross product a × b (right-handed: x × y = z). */
export function cross(a: ArrayLike<number>, b: ArrayLike<number>): Vec3 {
  assertFinite(a, 3, 'vec3.cross', 'a')
  assertFinite(b, 3, 'vec3.cross', 'b')
  return crossInto([0, 0, 0], a, b)
}

/**
 * out = a × b, allocation-free; `out` may be `a` or `b`. Unchecked: NaN/±Infinity propagate to `out`.
 */
export function crossInto<T extends Writable>(out: T, a: ArrayLike<number>, b: ArrayLike<number>): T {
  const ax = a[0],
    ay = a[1],
    az = a[2]
  const bx = b[0],
    by = b[1],
    bz = b[2]
  out[0] = ay * bz - az * by
  out[1] = az * bx - ax * bz
  out[2] = ax * by - ay * bx
  return out
}

/** The Euclidean length ‖v‖ (computed as √(x² + y² + z²); components must stay below ~1e154). */
export function length(v: ArrayLike<number>): number {
  assertFinite(v, 3, 'vec3.length', 'v')
  return Math.sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2])
}

/** ‖a − b‖. */
export function distance(a: ArrayLike<number>, b: ArrayLike<number>): number {
  assertFinite(a, 3, 'vec3.distance', 'a')
  assertFinite(b, 3, 'vec3.distance', 'b')
  const dx = a[0] - b[0],
    dy = a[1] - b[1],
    dz = a[2] - b[2]
  return Math.sqrt(dx * dx + dy * dy + dz * dz)
}

/** v / ‖v‖. RangeError for the zero vector (it has no direction) and for NaN/±Infinity. */
export function normalize(v: ArrayLike<number>): Vec3 {
  assertFinite(v, 3, 'vec3.normalize', 'v')
  return unitVector(v[0], v[1], v[2], 'vec3.normalize: the zero vector has no direction')
}
