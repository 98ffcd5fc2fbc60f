/**
 * Shared types of the math core.
 *
 * Conventions (written once here, repeated where they bite):
 * - A `Vec3` is `[x, y, z]`.
 * - A `Quat` is `[s, x, y, z]`: the lecture's q = [s, v] (Hamilton, ij = k). Note that three.js and
 *   gl-matrix store `[x, y, z, w]`; the conversion lives on the rendering side (src/render/convert.ts).
 * - A `Mat3` is 9 numbers, row-major (`m[3 * row + col]`), acting on column vectors: p' = M p.
 *   (three.js and gl-matrix store column-major.)
 * - Angles are in radians. Everything is computed in float64.
 * - Inputs are any `ArrayLike<number>` (plain arrays, Float64Array, Float32Array…); the value-returning
 *   functions return plain `number[]`, the `…Into` variants write into the `out` you pass.
 */

/** A 3-vector `[x, y, z]`. */
export type Vec3 = number[]
/** A quaternion `[s, x, y, z]` = s + xi + yj + zk (the lecture's q = [s, v]). */
export type Quat = number[]
/** A 3×3 matrix, 9 numbers, row-major: `m[3 * row + col]`, acting on column vectors (p' = M p). */
export type Mat3 = number[]

/**
 * The 12 axis orders of fixed and Euler angles: 6 Tait–Bryan orders (three different axes) and
 * 6 proper Euler orders (first axis = last axis).
 */
export type Order =
  'xyz' | 'xzy' | 'yxz' | 'yzx' | 'zxy' | 'zyx' | 'xyx' | 'xzx' | 'yxy' | 'yzy' | 'zxz' | 'zyz'

/**
 * `'fixed'`: rotations about the global (fixed, extrinsic) axes, applied in the order written;
 * `'euler'`: rotations about the local (intrinsic) axes, which turn with the object.
 * For order `'xyz'` and angles (a, b, c): fixed gives R = Rz(c)·Ry(b)·Rx(a), Euler gives R = Rx(a)·Ry(b)·Rz(c)
 * (lecture, "Reprezentacja z ustalonymi osiami" and "Kąty Eulera").
 */
export type AngleKind = 'fixed' | 'euler'

/** Any array of numbers you can write into: `number[]`, `Float64Array`, `Float32Array`. Used for `out` parameters. */
export interface Writable {
  [index: number]: number
  readonly length: number
}
