/**
 * The rotation part's derived numbers (pure: no DOM, no three.js): q p q⁻¹, its double cover and the lecture's
 * matrix, the composition of two rotations, and the circle a point turns on. The scene's first frame shows them;
 * model.ts (the algebra) re-exports them.
 */
import { mat3, quat, vec3, type Mat3, type Quat, type Vec3 } from '../../math'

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
function sandwich(q: ArrayLike<number>, p: ArrayLike<number>): Quat {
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
