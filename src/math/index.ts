/**
 * The math core of Animation Lab: every formula of the lecture "Programowanie animacji" (K. Gdawiec) as pure
 * TypeScript in float64. No three.js, no gl-matrix, no DOM. See docs/math.md.
 *
 * ```ts
 * import { quat, mat3, angles, axisAngle, orthonormalize, vec3, precision } from './src/math'
 * ```
 * Conventions: Quat = [s, x, y, z]; Vec3 = [x, y, z]; Mat3 = 9 numbers row-major (m[3*row + col]) acting on column
 * vectors (p' = M p); radians; inputs are any ArrayLike<number>; outputs are plain arrays (or the `out` you pass).
 */
export * as vec3 from './vec3'
export * as mat3 from './mat3'
export * as quat from './quat'
export * as angles from './angles'
export * as axisAngle from './axisAngle'
export * as precision from './precision'
export { orthonormalize } from './orthonormalize'
export { DEG, toRadians, toDegrees } from './units'
export type { OrthonormalizeOptions } from './orthonormalize'
export type { Vec3, Quat, Mat3, Order, AngleKind, Writable } from './types'
export type { Rounder } from './precision'
