/**
 * The quaternion lab's derived numbers (pure: no DOM, no three.js): the product worked step by step as the
 * slide works it, the i, j, k table, the calculator's other operations, the rotation q p q⁻¹ and composition.
 * The arithmetic itself is the math core's; this module only arranges the intermediate numbers for display.
 */
import { mat3, quat, vec3, type Mat3, type Quat, type Vec3 } from '../../math'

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
export type Maybe<T> = { ok: true; value: T } | { ok: false; reason: 'zero' }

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

/** Everything the rotation part shows for q = [cos θ/2, sin θ/2 · v̂] and p = [0, p] (lecture). */
export interface RotationReadout {
  axis: Vec3
  thetaRadians: number
  q: Quat
  /** −q: the same rotation (the double cover). */
  negativeQ: Quat
  inverseQ: Quat
  pure: Quat
  /** q p q⁻¹: p turned by θ about v̂. */
  rotated: Vec3
  /** q⁻¹ p q: p turned by −θ. */
  rotatedInverse: Vec3
  /** (−q) p (−q)⁻¹: the same point as q p q⁻¹. */
  rotatedByNegative: Vec3
  /** The lecture's matrix of q (|q| = 1). */
  matrix: Mat3
  /** R p: the same point again, through the matrix. */
  matrixTimesPoint: Vec3
}

/** The full product q p q⁻¹ as quaternions (two Hamilton products), the way the slide writes it. */
export function sandwich(q: ArrayLike<number>, p: ArrayLike<number>): Quat {
  return quat.multiply(quat.multiply(q, [0, p[0], p[1], p[2]]), quat.inverse(q))
}

export function rotationReadout(
  axis: ArrayLike<number>,
  thetaRadians: number,
  point: ArrayLike<number>,
): RotationReadout {
  const unitAxis = vec3.normalize(axis)
  const q = quat.fromAxisAngle(unitAxis, thetaRadians)
  const negativeQ = quat.negate(q)
  const inverseQ = quat.inverse(q)
  const pure: Quat = [0, point[0], point[1], point[2]]
  const rotatedFull = sandwich(q, point)
  const rotatedInverseFull = quat.multiply(quat.multiply(inverseQ, pure), q)
  const rotatedByNegativeFull = sandwich(negativeQ, point)
  const matrix = quat.toMat3(q)
  return {
    axis: unitAxis,
    thetaRadians,
    q,
    negativeQ,
    inverseQ,
    pure,
    rotated: rotatedFull.slice(1),
    rotatedInverse: rotatedInverseFull.slice(1),
    rotatedByNegative: rotatedByNegativeFull.slice(1),
    matrix,
    matrixTimesPoint: mat3.apply(matrix, point),
  }
}

/** The lecture's cost of composing two rotations: q2·q1 takes 16 multiplications, R2·R1 (3×3) takes 27. */
export const QUATERNION_PRODUCT_MULTIPLICATIONS = 4 * 4
export const MATRIX_PRODUCT_MULTIPLICATIONS = 3 * 3 * 3

export interface CompositionReadout {
  q1: Quat
  q2: Quat
  /** q2 q1: q1 first, then q2. */
  composed: Quat
  /** q1 q2: q2 first, then q1 (the other order). */
  composedOtherOrder: Quat
  /** q1 p q1⁻¹ */
  afterFirst: Vec3
  /** q2 (q1 p q1⁻¹) q2⁻¹: the two rotations in turn. */
  inTurn: Vec3
  /** (q2 q1) p (q2 q1)⁻¹: the same point in one go. */
  inOneGo: Vec3
  /** q2 p q2⁻¹, then q1: the other order. */
  otherOrder: Vec3
  /** R2 R1 p through matrices: the same point as inOneGo. */
  throughMatrices: Vec3
}

export function compositionReadout(
  q1: ArrayLike<number>,
  q2: ArrayLike<number>,
  point: ArrayLike<number>,
): CompositionReadout {
  const composed = quat.compose(q1, q2)
  const composedOtherOrder = quat.compose(q2, q1)
  const afterFirst = sandwich(q1, point).slice(1)
  return {
    q1: Array.from(q1),
    q2: Array.from(q2),
    composed,
    composedOtherOrder,
    afterFirst,
    inTurn: sandwich(q2, afterFirst).slice(1),
    inOneGo: sandwich(composed, point).slice(1),
    otherOrder: sandwich(composedOtherOrder, point).slice(1),
    throughMatrices: mat3.apply(mat3.multiply(quat.toMat3(q2), quat.toMat3(q1)), point),
  }
}

/** The rotation part's numbers: q p q⁻¹ (θ about the axis), the composition with q₂ (θ₂ about axis2), and the verdict. */
export interface RotationLab {
  rotation: RotationReadout
  composition: CompositionReadout
  /** Whether q₂q₁ and q₁q₂ move the point to different places. */
  orderMatters: boolean
}

export function rotationLab(input: {
  axis: ArrayLike<number>
  thetaRadians: number
  point: ArrayLike<number>
  axis2: ArrayLike<number>
  theta2Radians: number
}): RotationLab {
  const rotation = rotationReadout(input.axis, input.thetaRadians, input.point)
  const composition = compositionReadout(
    rotation.q,
    quat.fromAxisAngle(input.axis2, input.theta2Radians),
    input.point,
  )
  const { inOneGo, otherOrder } = composition
  const apart = Math.hypot(inOneGo[0] - otherOrder[0], inOneGo[1] - otherOrder[1], inOneGo[2] - otherOrder[2])
  // 1e-9: far below what the screen shows (4 decimals), far above float64 noise (~1e-16).
  return { rotation, composition, orderMatters: apart > 1e-9 }
}

/**
 * The circle a point moves on when it turns about a unit axis through the origin: its centre c = (p·â)â, radius
 * r = ‖p − c‖, and the in-plane basis u = (p − c)/r, w = â × u, so that the point at angle α is
 * c + r(cos α·u + sin α·w) (α = 0 is p itself, and positive α turns counter-clockwise seen from the axis tip,
 * like q p q⁻¹ for θ > 0). Writes into `out` (9 numbers: c, u, w) and returns r; r = 0 means p is on the axis.
 */
export function rotationCircleInto(
  out: Float64Array | number[],
  unitAxis: ArrayLike<number>,
  p: ArrayLike<number>,
): number {
  const ax = unitAxis[0],
    ay = unitAxis[1],
    az = unitAxis[2]
  const along = ax * p[0] + ay * p[1] + az * p[2]
  const cx = along * ax,
    cy = along * ay,
    cz = along * az
  const dx = p[0] - cx,
    dy = p[1] - cy,
    dz = p[2] - cz
  const r = Math.sqrt(dx * dx + dy * dy + dz * dz)
  out[0] = cx
  out[1] = cy
  out[2] = cz
  if (r < 1e-9) {
    // On the axis: no circle (1e-9 of a unit-sized scene is far below a pixel).
    out.fill(0, 3)
    return 0
  }
  const ux = dx / r,
    uy = dy / r,
    uz = dz / r
  out[3] = ux
  out[4] = uy
  out[5] = uz
  out[6] = ay * uz - az * uy
  out[7] = az * ux - ax * uz
  out[8] = ax * uy - ay * ux
  return r
}

/** Display rounding for unit-sized results: float64 leaves ~1e-16 of noise where the exact value is 0. */
export const DISPLAY_ZERO = 1e-12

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
