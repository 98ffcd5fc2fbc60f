/**
 * The quaternion lab's derived numbers (pure: no DOM, no three.js): the product worked step by step as the
 * slide works it, the i, j, k table, the calculator's other operations, the rotation q p q⁻¹ and composition.
 * The arithmetic itself is the math core's; this module only arranges the intermediate numbers for display.
 * The rotation part's numbers are in rotation-model.ts (the scene's first frame needs them, not the algebra's).
 */
import { quat, vec3, type Quat, type Vec3 } from '../../math'

export * from './rotation-model'

/**
 * The slide's product [sa, a][sb, b] = [sa·sb − a·b, sa·b + sb·a + a × b], with every intermediate number
 * (lecture, "Kwaterniony": qa = [2, −2i + 3j − 4k], qb = [1, −2i + 5j − 6k]).
 */
export interface ProductSteps {
  a: Quat
  b: Quat
  /** sa·sb */
  scalarProduct: number
  /** The three terms of a·b: ax·bx, ay·by, az·bz. */
  dotTerms: Vec3
  /** a·b */
  dot: number
  /** sa·sb − a·b */
  scalar: number
  /** sa·b */
  saB: Vec3
  /** sb·a */
  sbA: Vec3
  /** a × b, in the slide's determinant form: (ay bz − az by, −(ax bz − az bx), ax by − ay bx) */
  cross: Vec3
  /** sa·b + sb·a + a × b */
  vector: Vec3
  /** [scalar, vector]: the same as quat.multiply(a, b). */
  product: Quat
}

export function productSteps(a: ArrayLike<number>, b: ArrayLike<number>): ProductSteps {
  const av: Vec3 = [a[1], a[2], a[3]]
  const bv: Vec3 = [b[1], b[2], b[3]]
  const dotTerms: Vec3 = [av[0] * bv[0], av[1] * bv[1], av[2] * bv[2]]
  const dot = vec3.dot(av, bv)
  const scalarProduct = a[0] * b[0]
  const saB = vec3.scale(bv, a[0])
  const sbA = vec3.scale(av, b[0])
  const cross = vec3.cross(av, bv)
  const vector = vec3.add(vec3.add(saB, sbA), cross)
  return {
    a: Array.from(a),
    b: Array.from(b),
    scalarProduct,
    dotTerms,
    dot,
    scalar: scalarProduct - dot,
    saB,
    sbA,
    cross,
    vector,
    product: quat.multiply(a, b),
  }
}

/** The units 1, i, j, k as quaternions, in the table's order. */
export const UNIT_NAMES = ['1', 'i', 'j', 'k'] as const
export type UnitName = (typeof UNIT_NAMES)[number]
export const UNIT_QUATERNIONS: Record<UnitName, Quat> = {
  '1': [1, 0, 0, 0],
  i: [0, 1, 0, 0],
  j: [0, 0, 1, 0],
  k: [0, 0, 0, 1],
}

/** A product of two units is ± a unit. */
export interface UnitProduct {
  sign: 1 | -1
  unit: UnitName
}

/** row·column for two units, read off the product of the quaternions (so the table is the math core's Hamilton rule). */
export function unitProduct(row: UnitName, column: UnitName): UnitProduct {
  const product = quat.multiply(UNIT_QUATERNIONS[row], UNIT_QUATERNIONS[column])
  const index = product.findIndex((c) => c !== 0)
  return { sign: product[index] > 0 ? 1 : -1, unit: UNIT_NAMES[index] }
}

export function formatUnitProduct(p: UnitProduct): string {
  return `${p.sign < 0 ? '\u2212' : ''}${p.unit}`
}

/** The calculator's other operations, each either a value or the reason it has none. */
type Maybe<T> = { ok: true; value: T } | { ok: false; reason: 'zero' }

function attempt<T>(compute: () => T): Maybe<T> {
  try {
    return { ok: true, value: compute() }
  } catch {
    return { ok: false, reason: 'zero' }
  }
}

export interface Operations {
  sum: Quat
  difference: Quat
  scaled: Quat
  conjugateA: Quat
  conjugateB: Quat
  normA: number
  normB: number
  /** |qa qb| and |qa||qb| (equal: the norm is multiplicative). */
  normOfProduct: number
  productOfNorms: number
  normSquaredA: number
  normSquaredB: number
  normalizedA: Maybe<Quat>
  normalizedB: Maybe<Quat>
  inverseA: Maybe<Quat>
  inverseB: Maybe<Quat>
  /** qa qa⁻¹ (should be [1, 0, 0, 0]). */
  checkInverseA: Maybe<Quat>
  /** qa qb − qb qa = [0, 2 a × b]: why the two products differ. */
  commutator: Quat
}

export function operations(a: ArrayLike<number>, b: ArrayLike<number>, lambda: number): Operations {
  const normSquared = (q: ArrayLike<number>): number => q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]
  const inverseA = attempt(() => quat.inverse(a))
  return {
    sum: quat.add(a, b),
    difference: quat.sub(a, b),
    scaled: quat.scale(a, lambda),
    conjugateA: quat.conjugate(a),
    conjugateB: quat.conjugate(b),
    normA: quat.norm(a),
    normB: quat.norm(b),
    normOfProduct: quat.norm(quat.multiply(a, b)),
    productOfNorms: quat.norm(a) * quat.norm(b),
    normSquaredA: normSquared(a),
    normSquaredB: normSquared(b),
    normalizedA: attempt(() => quat.normalize(a)),
    normalizedB: attempt(() => quat.normalize(b)),
    inverseA,
    inverseB: attempt(() => quat.inverse(b)),
    checkInverseA: inverseA.ok ? { ok: true, value: quat.multiply(a, inverseA.value) } : inverseA,
    commutator: quat.sub(quat.multiply(a, b), quat.multiply(b, a)),
  }
}

/** Display rounding for unit-sized results: float64 leaves ~1e-16 of noise where the exact value is 0. */
const DISPLAY_ZERO = 1e-12

export function snap(values: ArrayLike<number>): number[] {
  return Array.from(values, (v) => (Math.abs(v) < DISPLAY_ZERO ? 0 : v))
}

/** Each value, or 0 where it is floating-point noise against `scale` (the size of the operands). */
export function denoiseAll(values: ArrayLike<number>, scale: number): number[] {
  return Array.from(values, (v) => (Number.isFinite(v) && Math.abs(v) < 1e-12 * scale ? 0 : v))
}

/**
 * The product's steps as the screen shows them: the sums (a·b, a × b, the scalar and vector parts) carry
 * rounding noise of the size of |a||b|·10⁻¹⁶, e.g. a × b = (−2,8·10⁻¹⁷, …) for parallel vector parts; it is 0.
 */
export function displaySteps(steps: ProductSteps): ProductSteps {
  const scale = quat.norm(steps.a) * quat.norm(steps.b)
  const clean = (v: ArrayLike<number>): number[] => denoiseAll(v, scale)
  return {
    ...steps,
    dot: clean([steps.dot])[0],
    scalar: clean([steps.scalar])[0],
    cross: clean(steps.cross),
    vector: clean(steps.vector),
    product: clean(steps.product),
  }
}

/** One of the slide's properties, checked on the current qa and qb: its sides, computed separately. */
export interface PropertyCheck {
  id: 'conjugateA' | 'conjugateB' | 'conjugateProduct' | 'normProduct' | 'inverseProduct'
  /** The sides in the formula's order, each a quaternion or a number. */
  sides: (Quat | number)[]
  /** Every side equals the first (to 10⁻⁹ of the operands' size: float64 rounding, nothing more). */
  holds: boolean
}

/**
 * The lecture's properties (Kwaterniony: sprzężenie, norma, odwrotność), each side computed its own way:
 * qq* = q*q = |q|² (for qa and qb; |q|² as the real quaternion [|q|², 0]), (qa qb)* = qb* qa*,
 * |qa qb|² = |qa|²|qb|², (qa qb)⁻¹ = qb⁻¹ qa⁻¹. Every value is cleaned of rounding noise against its operands.
 */
export function propertyChecks(a: ArrayLike<number>, b: ArrayLike<number>): PropertyCheck[] {
  const n2 = (q: ArrayLike<number>): number => q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]
  const agree = (sides: (Quat | number)[], scale: number): boolean => {
    const first = typeof sides[0] === 'number' ? [sides[0], 0, 0, 0] : sides[0]
    return sides.every((side) => {
      const q = typeof side === 'number' ? [side, 0, 0, 0] : side
      return q.every((v, i) => Math.abs(v - first[i]) <= 1e-9 * scale)
    })
  }
  const conjugate = (q: ArrayLike<number>, id: 'conjugateA' | 'conjugateB'): PropertyCheck => {
    const scale = n2(q)
    const sides = [
      denoiseAll(quat.multiply(q, quat.conjugate(q)), scale),
      denoiseAll(quat.multiply(quat.conjugate(q), q), scale),
      quat.norm(q) ** 2,
    ]
    return { id, sides, holds: agree(sides, scale) }
  }
  const ab = quat.multiply(a, b)
  const scale = Math.sqrt(n2(a) * n2(b))
  const conjugateProduct = [
    denoiseAll(quat.conjugate(ab), scale),
    denoiseAll(quat.multiply(quat.conjugate(b), quat.conjugate(a)), scale),
  ]
  const normProduct = [n2(ab), n2(a) * n2(b)]
  const checks: PropertyCheck[] = [
    conjugate(a, 'conjugateA'),
    conjugate(b, 'conjugateB'),
    { id: 'conjugateProduct', sides: conjugateProduct, holds: agree(conjugateProduct, scale) },
    { id: 'normProduct', sides: normProduct, holds: agree(normProduct, scale * scale) },
  ]
  // Both operands are non-zero (the fields refuse the zero quaternion), so both inverses exist.
  const inverseScale = 1 / scale
  const inverseProduct = [
    denoiseAll(quat.inverse(ab), inverseScale),
    denoiseAll(quat.multiply(quat.inverse(b), quat.inverse(a)), inverseScale),
  ]
  checks.push({ id: 'inverseProduct', sides: inverseProduct, holds: agree(inverseProduct, inverseScale) })
  return checks
}
