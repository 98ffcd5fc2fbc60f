/**
 * Measures the largest rounding error of the tests/math properties whose bound is not derived by hand (acos/atan2
 * chains, two libraries' formulas side by side, compound round trips), over N random and adversarial inputs each
 * (default N = 10⁷; 180° turns, tiny angles, nearly equal and nearly opposite pairs, axis-aligned and equal-magnitude
 * components, components spread over 2⁻⁶⁰…2⁶⁰ and subnormal ones, gimbal lock and 1e-2 from it). Each line prints the
 * maximum in units of u = 2⁻⁵³, after dividing by the scale the test's bound uses (e.g. |p|, or 1/sin θ where the
 * oracle's formula is ill-conditioned), so a test bound is `margin × max × u × scale`.
 *
 *   nice -n 10 npx tsx scripts/measure-bounds/math.ts [name …] [--n=N] [--seed=S]
 *
 * The references are closed forms that hold exactly in real arithmetic (the residual of a property, or a second,
 * independent library computing the same function); none is the tested code's output taken as the truth.
 */
import { angles, axisAngle, mat3, orthonormalize, quat, type AngleKind, type Order } from '../../src/math'
import { R, det, mul, mulVec, norm, transposed } from '../../tests/math/helpers'
import {
  THREE,
  fromGlQuat,
  fromThreeEuler,
  fromThreeMatrix4,
  fromThreeQuat,
  gl,
  glMat3,
  toGlQuat,
  toThreeEuler,
  toThreeMatrix4,
  toThreeQuat,
} from '../../tests/math/oracles'

const U = 2 ** -53
const args = process.argv.slice(2)
const N = Number(args.find((a) => a.startsWith('--n='))?.slice(4) ?? 1e7)
let seed = Number(args.find((a) => a.startsWith('--seed='))?.slice(7) ?? 20261215) >>> 0
const only = args.filter((a) => !a.startsWith('--'))

// ---- random numbers (mulberry32, two draws for 53 bits) ----
function u32(): number {
  seed = (seed + 0x6d2b79f5) >>> 0
  let t = seed
  t = Math.imul(t ^ (t >>> 15), t | 1)
  t ^= t + Math.imul(t ^ (t >>> 7), t | 61)
  return (t ^ (t >>> 14)) >>> 0
}
const rnd = () => (u32() * 2 ** 21 + (u32() >>> 11)) * 2 ** -53
const uni = (a: number, b: number) => a + (b - a) * rnd()
const sign = () => (u32() & 1 ? 1 : -1)
const pick = <T>(xs: readonly T[]): T => xs[u32() % xs.length]
/** A component of extreme size: 2^(−60…60), or subnormal, or zero. */
function wild(): number {
  const c = u32() % 8
  if (c === 0) return 0
  if (c === 1) return sign() * (1 + (u32() % 1000)) * Number.MIN_VALUE
  return sign() * (1 + rnd()) * 2 ** uni(-60, 60)
}
const unitize = (q: number[]) => {
  const n = Math.hypot(...q)
  return q.map((x) => x / n) // as unitQuatArb and axisArb do
}
/** A unit quaternion, as unitQuatArb makes them (x/hypot), half of them from an adversarial family. */
function unitQuat(): number[] {
  const c = u32() % 12
  let q: number[]
  if (c < 6) q = [uni(-1, 1), uni(-1, 1), uni(-1, 1), uni(-1, 1)]
  else if (c === 6)
    q = [sign() * pick([0, 1e-8, 1e-12, 1e-300, 5e-324]) * rnd(), uni(-1, 1), uni(-1, 1), uni(-1, 1)] // 180°
  else if (c === 7) {
    const e = pick([1e-4, 1e-8, 1e-12, 1e-16, 1e-300])
    q = [sign(), e * uni(-1, 1), e * uni(-1, 1), e * uni(-1, 1)] // tiny angle
  } else if (c === 8)
    q = [0, 1, 2, 3].map(() => (u32() % 3 === 0 ? 0 : pick([1, -1, 0.5, uni(-1, 1)]))) // axis-aligned
  else if (c === 9)
    q = [0, 1, 2, 3].map(() => sign() * (0.5 + (u32() % 5) * U)) // equal magnitudes
  else if (c === 10) {
    // spread over 2⁻⁶⁰…2⁶⁰ (or subnormal), rescaled by a power of 2 (exactly) so that the largest is in [½, 1): the
    // tests' arbitraries keep |q| ≥ 0.1 before normalizing
    q = [wild(), wild(), wild(), wild()]
    const big = Math.max(...q.map(Math.abs))
    if (big === 0) return unitQuat()
    const e = Math.floor(Math.log2(big)) + 1
    q = q.map((x) => x * 2 ** Math.min(1000, -e) * 2 ** Math.max(0, -e - 1000))
  } else q = [uni(-1, 1), uni(-1, 1), uni(-1, 1), uni(-1, 1)].map((x, i) => (i === u32() % 4 ? x : x * 1e-9))
  if (!(Math.hypot(...q) > 0) || !q.every(Number.isFinite)) return unitQuat()
  return unitize(q)
}
/** Any non-zero quaternion in the tests' range (entries in [−10, 10]). */
function anyQuat(): number[] {
  const q = unitQuat()
  const k = uni(0.1, 17)
  return q.map((x) => x * k)
}
/** A second unit quaternion: random, or nearly equal / nearly opposite / orthogonal to a. */
function partner(a: number[]): number[] {
  const c = u32() % 6
  if (c < 2) return unitQuat()
  const e = pick([0.5, 1e-2, 1e-4, 1e-8, 1e-12, 1e-15])
  const rel = unitize([1, e * uni(-1, 1), e * uni(-1, 1), e * uni(-1, 1)])
  let b = quat.multiply(a, c === 5 ? [0, ...unitize([uni(-1, 1), uni(-1, 1), uni(-1, 1)])] : rel)
  if (c === 4) b = b.map((x) => -x)
  return unitize(b)
}
function vec3(): number[] {
  const c = u32() % 10
  if (c === 0) return [wild(), wild(), wild()]
  if (c === 1) return [0, 1, 2].map(() => (u32() % 2 ? 0 : uni(-10, 10)))
  return [uni(-10, 10), uni(-10, 10), uni(-10, 10)]
}
function axis(): number[] {
  for (;;) {
    const v =
      u32() % 5 === 0
        ? [0, 1, 2].map(() => (u32() % 2 ? 0 : uni(-1, 1)))
        : [uni(-1, 1), uni(-1, 1), uni(-1, 1)]
    if (Math.hypot(...v) > 0.1) return unitize(v)
  }
}
function angle(): number {
  const c = u32() % 8
  if (c === 0) return pick([0, Math.PI, -Math.PI, Math.PI / 2, -Math.PI / 2])
  if (c === 1) return sign() * pick([1e-8, 1e-300, Math.PI - 1e-9, Math.PI / 2 - 1e-9]) * (0.5 + rnd())
  return uni(-Math.PI, Math.PI)
}
const tVal = () => pick([0, 1, 0.5, rnd(), rnd(), rnd(), 1e-9, 1 - 1e-9])

const maxAbs = (a: ArrayLike<number>, b: ArrayLike<number>) => {
  let d = 0
  for (let i = 0; i < a.length; i++) d = Math.max(d, Math.abs(a[i] - b[i]))
  return d
}
const pm = (a: ArrayLike<number>, b: ArrayLike<number>) =>
  Math.min(
    maxAbs(a, b),
    maxAbs(
      a,
      Array.from(b, (x) => -x),
    ),
  )
const wrap = (d: number) => {
  const r = d % (2 * Math.PI)
  return Math.abs(r > Math.PI ? r - 2 * Math.PI : r < -Math.PI ? r + 2 * Math.PI : r)
}

// ---- the measurements: each fills `m` with maxima (in u, after its scale) ----
type Max = Record<string, number>
const measurements: Record<string, { what: string; sample: (m: Max) => void }> = {}
function def(name: string, what: string, sample: (m: Max) => void) {
  measurements[name] = { what, sample }
}
let current: unknown[] = []
const worst: Record<string, unknown[]> = {}
/** Records the sample's inputs with `inputs(...)`, so that the worst case can be printed. */
const inputs = (...xs: unknown[]) => {
  current = xs
}
const put = (m: Max, k: string, v: number) => {
  if (!(v <= (m[k] ?? 0))) {
    m[k] = Number.isNaN(v) ? Infinity : v
    worst[k] = current
  }
}

def('oracle-rotate', '|three/gl − ours| / (u·|p|), unit q', (m) => {
  const q = unitQuat(),
    p = vec3()
  inputs(q, p)
  const np = Math.hypot(...p)
  if (np < 1e-300) return
  const ours = quat.rotate(q, p)
  const t = new THREE.Vector3(p[0], p[1], p[2]).applyQuaternion(toThreeQuat(q))
  put(m, 'three', maxAbs([t.x, t.y, t.z], ours) / (U * np))
  put(m, 'gl', maxAbs(gl.vec3.transformQuat(gl.vec3.create(), p, toGlQuat(q)) as number[], ours) / (U * np))
})
def('oracle-fromMat3', '±|three/gl − ours| / u on M = toMat3(q), unit q', (m) => {
  const M = quat.toMat3(unitQuat())
  const ours = quat.fromMat3(M)
  put(
    m,
    'three',
    pm(fromThreeQuat(new THREE.Quaternion().setFromRotationMatrix(toThreeMatrix4(M))), ours) / U,
  )
  put(m, 'gl', pm(fromGlQuat(gl.quat.fromMat3(gl.quat.create(), glMat3(M))), ours) / U)
})
def('oracle-slerp', '±|three/gl − ours| · sin θ / u, |a·b| < 0.999 (θ = acos|a·b|)', (m) => {
  const a = unitQuat()
  let b = partner(a)
  let d = quat.dot(a, b)
  if (Math.abs(d) >= 0.999) {
    // nearly equal pairs are excluded by the test: push them to the edge instead
    b = unitize(quat.multiply(a, [Math.cos(0.0448), ...axis().map((x) => x * Math.sin(0.0448))]))
    d = quat.dot(a, b)
    if (Math.abs(d) >= 0.999) return
  }
  // as the test: skip |a·b| within rounding of 0, where the libraries may disagree on flipping b (both are right)
  if (Math.abs(d) <= 16 * U) return
  const t = tVal()
  inputs(a, b, t)
  const ours = quat.slerp(a, b, t)
  const s = Math.sqrt(1 - d * d)
  // ± : for a·b within rounding of 0 the libraries may take the other sign of b (the same rotation)
  put(
    m,
    'three',
    (pm(fromThreeQuat(new THREE.Quaternion().slerpQuaternions(toThreeQuat(a), toThreeQuat(b), t)), ours) *
      s) /
      U,
  )
  put(m, 'gl', (pm(fromGlQuat(gl.quat.slerp(gl.quat.create(), toGlQuat(a), toGlQuat(b), t)), ours) * s) / U)
})
def(
  'oracle-angle',
  '|three angleTo − ours| · sin(θ/2) / u and |gl getAngle − ours| · sin θ / u, θ in (1e-3, π − 1e-3)',
  (m) => {
    const a = unitQuat(),
      b =
        u32() % 4 === 0
          ? unitize(quat.multiply(a, [Math.cos(uni(5e-4, 1e-2)), ...axis().map((x) => x * 1e-2)]))
          : partner(a)
    inputs(a, b)
    const ours = quat.angleBetween(a, b)
    if (!(ours > 1e-3 && ours < Math.PI - 1e-3)) return
    put(m, 'three', (Math.abs(toThreeQuat(a).angleTo(toThreeQuat(b)) - ours) * Math.sin(ours / 2)) / U)
    put(m, 'gl', (Math.abs(gl.quat.getAngle(toGlQuat(a), toGlQuat(b)) - ours) * Math.sin(ours)) / U)
  },
)
def('oracle-rotationAxis', '|three makeRotationAxis / gl fromRotation − mat3.rotationAxis| / u', (m) => {
  const ax = axis(),
    th = angle()
  const ours = mat3.rotationAxis(ax, th)
  put(
    m,
    'three',
    maxAbs(
      fromThreeMatrix4(new THREE.Matrix4().makeRotationAxis(new THREE.Vector3(ax[0], ax[1], ax[2]), th)),
      ours,
    ) / U,
  )
  const g = gl.mat4.fromRotation(gl.mat4.create(), th, ax)
  put(m, 'gl', maxAbs([g[0], g[4], g[8], g[1], g[5], g[9], g[2], g[6], g[10]], ours) / U)
})
const TB = angles.TAIT_BRYAN_ORDERS as Order[]
function tbAngles(order: Order): number[] {
  const c = u32() % 6
  const b =
    c === 0
      ? sign() * (Math.PI / 2 - pick([0, 1e-9, 1e-2, 1e-5]) * rnd())
      : c === 1
        ? pick([0, Math.PI / 2, -Math.PI / 2])
        : uni(-Math.PI / 2, Math.PI / 2)
  void order
  return [angle(), b, angle()]
}
def(
  'oracle-euler',
  "three Euler/gl fromEuler vs angles.toMat3/toQuat 'euler' (Tait–Bryan), and 'fixed' reversed, / u",
  (m) => {
    const order = pick(TB),
      abc = tbAngles(order)
    const ours = angles.toMat3(abc, order, 'euler')
    put(
      m,
      'three-mat',
      maxAbs(fromThreeMatrix4(new THREE.Matrix4().makeRotationFromEuler(toThreeEuler(abc, order))), ours) / U,
    )
    const q = angles.toQuat(abc, order, 'euler')
    put(
      m,
      'three-quat',
      pm(fromThreeQuat(new THREE.Quaternion().setFromEuler(toThreeEuler(abc, order))), q) / U,
    )
    const reversed = [...order].reverse().join('') as Order
    put(m, 'fixed-reversed', maxAbs(angles.toMat3([abc[2], abc[1], abc[0]], reversed, 'fixed'), ours) / U)
    const byAxis: Record<string, number> = {}
    for (let n = 0; n < 3; n++) byAxis[order[n]] = (abc[n] * 180) / Math.PI
    put(
      m,
      'gl-quat',
      pm(fromGlQuat(gl.quat.fromEuler(gl.quat.create(), byAxis.x, byAxis.y, byAxis.z, order as never)), q) /
        U,
    )
  },
)
def(
  'oracle-euler-from',
  '|three setFromRotationMatrix − angles.fromMat3| · sin(distance) / u, distance > 1e-2',
  (m) => {
    const order = pick(TB),
      abc = tbAngles(order)
    const dist = angles.gimbalLock(abc, order, 'euler').distance
    if (!(dist > 1e-2)) return
    const M = angles.toMat3(abc, order, 'euler')
    const ours = angles.fromMat3(M, order, 'euler')
    const e = new THREE.Euler().setFromRotationMatrix(
      toThreeMatrix4(M),
      order.toUpperCase() as THREE.EulerOrder,
    )
    const th = fromThreeEuler(e, order)
    put(m, 'three', (Math.max(...[0, 1, 2].map((i) => wrap(th[i] - ours[i]))) * Math.sin(dist)) / U)
  },
)
def(
  'rotate-props',
  'quat.rotate properties (unit q): |‖qp‖ − ‖p‖|, (qp·qr − p·r), scale, compose, inverse; / (u·|p|) etc.',
  (m) => {
    const q = unitQuat(),
      p = vec3(),
      r = vec3()
    const np = Math.hypot(...p),
      nr = Math.hypot(...r)
    if (np < 1e-300 || nr < 1e-300) return
    const qp = quat.rotate(q, p),
      qr = quat.rotate(q, r)
    put(m, 'norm /(u|p|)', Math.abs(norm(qp) - np) / (U * np))
    const dot = (x: number[], y: number[]) => x[0] * y[0] + x[1] * y[1] + x[2] * y[2]
    put(m, 'dot /(u|p||r|)', Math.abs(dot(qp, qr) - dot(p, r)) / (U * np * nr))
    put(m, 'negate (exact?) /(u|p|)', maxAbs(quat.rotate(quat.negate(q), p), qp) / (U * np))
    const k = pick([0.01, 100, uni(0.01, 100), 2 ** uni(-6, 6)])
    put(m, 'scale /(u|p|)', maxAbs(quat.rotate(quat.scale(q, k), p), qp) / (U * np))
    const q2 = unitQuat()
    const two = quat.rotate(q2, qp)
    put(m, 'compose /(u|p|)', maxAbs(quat.rotate(quat.compose(q, q2), p), two) / (U * np))
  },
)
def(
  'rotate-inverse',
  'fromAxisAngle q: rotateInverse(q, rotate(q, p)) − p and rotateInverse(q, p) − rotate(q(−θ), p), / (u·|p|)',
  (m) => {
    const ax = axis(),
      th = angle(),
      p = vec3()
    const np = Math.hypot(...p)
    if (np < 1e-300) return
    const q = quat.fromAxisAngle(ax, th)
    put(m, 'undo', maxAbs(quat.rotateInverse(q, quat.rotate(q, p)), p) / (U * np))
    put(
      m,
      'minus theta',
      maxAbs(quat.rotateInverse(q, p), quat.rotate(quat.fromAxisAngle(ax, -th), p)) / (U * np),
    )
  },
)
def('toMat3-props', 'any q: |MᵀM − I|, |det M − 1| / u; |M p − rotate(q, p)| / (u·|p|)', (m) => {
  const q = anyQuat(),
    p = vec3()
  const M = quat.toMat3(q)
  const I = [1, 0, 0, 0, 1, 0, 0, 0, 1]
  put(m, 'MtM-I', maxAbs(mul(transposed(M), M), I) / U)
  put(m, 'det-1', Math.abs(det(M) - 1) / U)
  const np = Math.hypot(...p)
  if (np > 1e-300) put(m, 'Mp', maxAbs(mulVec(M, p), quat.rotate(q, p)) / (U * np))
})
def(
  'fromAxisAngle-props',
  'axis k·â, k in [0.1, 10]: |‖q‖ − 1|, |rotate(q, â) − â|, |toMat3(q) − rotationAxis(â, θ)| / u',
  (m) => {
    const ax = axis(),
      th = angle(),
      k = uni(0.1, 10)
    const q = quat.fromAxisAngle(
      ax.map((x) => k * x),
      th,
    )
    put(m, 'norm-1', Math.abs(norm(q) - 1) / U)
    put(m, 'axis fixed', maxAbs(quat.rotate(q, ax), ax) / U)
    put(m, 'toMat3 vs R_B', maxAbs(quat.toMat3(q), mat3.rotationAxis(ax, th)) / U)
  },
)
def(
  'slerp-props',
  'unit a, b: |‖q‖ − 1|, endpoint t = 1, constant speed residuals, a (a⁻¹b)^t, long way / u',
  (m) => {
    const a = unitQuat(),
      b = partner(a),
      t1 = tVal(),
      t2 = tVal()
    inputs(a, b, t1, t2)
    const q1 = quat.slerp(a, b, t1),
      q2 = quat.slerp(a, b, t2)
    put(m, 'norm-1', Math.abs(norm(q1) - 1) / U)
    put(m, 't=1 vs ±b', pm(quat.slerp(a, b, 1), b) / U)
    const total = quat.angleBetween(a, b)
    put(m, 'speed q1q2', Math.abs(quat.angleBetween(q1, q2) - Math.abs(t2 - t1) * total) / U)
    put(m, 'speed a q1', Math.abs(quat.angleBetween(a, q1) - t1 * total) / U)
    let rel = quat.multiply(quat.conjugate(a), b)
    if (rel[0] < 0) rel = quat.negate(rel)
    const v = Math.hypot(rel[1], rel[2], rel[3])
    const half = Math.atan2(v, rel[0])
    const power =
      v === 0
        ? [1, 0, 0, 0]
        : [Math.cos(t1 * half), ...rel.slice(1).map((x) => (x / v) * Math.sin(t1 * half))]
    put(m, 'a(a⁻¹b)^t', pm(q1, quat.multiply(a, power)) / U)
    if (quat.dot(a, b) < -0.01) {
      const shortMid = quat.slerp(a, b, 0.5),
        longMid = quat.slerp(a, b, 0.5, { shortest: false })
      put(m, 'short mid', Math.abs(quat.angleBetween(a, shortMid) - total / 2) / U)
      put(
        m,
        'long mid',
        Math.abs(quat.angleBetween(a, longMid) - Math.min(Math.PI - total / 2, total / 2 + Math.PI)) / U,
      )
      put(m, 'long t=1 vs b', maxAbs(quat.slerp(a, b, 1, { shortest: false }), b) / U)
    }
  },
)
def(
  'axisAngle-props',
  'unit q: |‖axis‖ − 1|, angleBetween(toQuat(fromQuat(q)), q), |toMat3(fromMat3(M)) − M| / u',
  (m) => {
    const q = unitQuat()
    const a = axisAngle.fromQuat(q)
    put(m, 'axis norm-1', Math.abs(Math.hypot(...a.axis) - 1) / U)
    put(m, 'toQuat∘fromQuat angle', quat.angleBetween(axisAngle.toQuat(a.axis, a.angle), q) / U)
    const M = quat.toMat3(q)
    const b = axisAngle.fromMat3(M)
    put(m, 'toMat3∘fromMat3', maxAbs(axisAngle.toMat3(b.axis, b.angle), M) / U)
  },
)
const KINDS: AngleKind[] = ['fixed', 'euler']
def(
  'angles-props',
  'all 24 conventions: toMat3 vs the product of R_i, vs toMat3(toQuat), round trips · sin(distance) / u',
  (m) => {
    const order = pick(angles.ORDERS as Order[]),
      kind = pick(KINDS)
    const proper = angles.isProper(order)
    const c = u32() % 4
    const lockB = proper ? pick([0, Math.PI]) : pick([Math.PI / 2, -Math.PI / 2])
    const b =
      c === 0
        ? lockB + (lockB > 0 ? -1 : 1) * pick([0, 1e-9, 1e-3, 1e-2, 1e-5]) * (0.5 + rnd())
        : proper
          ? uni(0, Math.PI)
          : uni(-Math.PI / 2, Math.PI / 2)
    const abc = [angle(), b, angle()]
    const M = angles.toMat3(abc, order, kind)
    const [m1, m2, m3] = [R(order[0], abc[0]), R(order[1], abc[1]), R(order[2], abc[2])]
    put(m, 'toMat3 vs ΠR', maxAbs(M, kind === 'euler' ? mul(m1, m2, m3) : mul(m3, m2, m1)) / U)
    const q = angles.toQuat(abc, order, kind)
    put(m, 'toMat3 vs quat', maxAbs(quat.toMat3(q), M) / U)
    const { distance } = angles.gimbalLock(abc, order, kind)
    if (distance > 1e-3) {
      const back = angles.fromMat3(M, order, kind)
      const fq = angles.fromQuat(q, order, kind)
      const d = (x: number[]) => Math.max(...[0, 1, 2].map((i) => wrap(x[i] - abc[i])))
      put(m, 'fromMat3 · sin(dist)', (d(back) * Math.sin(distance)) / U)
      put(
        m,
        'fromQuat · sin(dist)',
        (Math.max(d(fq), d(angles.fromQuat(quat.negate(q), order, kind))) * Math.sin(distance)) / U,
      )
    }
    // any angles: the matrix of the returned branch
    const any = [uni(-10, 10), uni(-10, 10), uni(-10, 10)]
    const Ma = angles.toMat3(any, order, kind)
    const backA = angles.fromMat3(Ma, order, kind)
    const dA = angles.gimbalLock(any, order, kind).distance
    if (dA >= angles.GIMBAL_LOCK_EPSILON)
      put(m, 'any: toMat3(fromMat3)', maxAbs(angles.toMat3(backA, order, kind), Ma) / U)
  },
)

if (args.includes('--check')) {
  for (let i = 0; i < 1e5; i++) {
    const q = unitQuat()
    if (Math.abs(Math.hypot(...q) - 1) > 1e-15) {
      console.log(q, Math.hypot(...q))
      break
    }
  }
}
def(
  'interpolate',
  'axisAngle.interpolate(a1, 0.2, a2, 1.4, k), φ in (1e-3, π − 1e-3): |axis·B|, |∠(axis, a1) − kφ|, |angle − (0.2 + 1.2k)| / u',
  (m) => {
    const a1 = axis(),
      a2 = u32() % 4 === 0 ? unitize(a1.map((x) => x + pick([1e-3, 2e-3, 1]) * uni(-1, 1))) : axis(),
      k = tVal()
    inputs(a1, a2, k)
    const dot = (x: number[], y: number[]) => x[0] * y[0] + x[1] * y[1] + x[2] * y[2]
    const cross = (x: number[], y: number[]) => [
      x[1] * y[2] - x[2] * y[1],
      x[2] * y[0] - x[0] * y[2],
      x[0] * y[1] - x[1] * y[0],
    ]
    const phi = Math.atan2(Math.hypot(...cross(a1, a2)), dot(a1, a2))
    if (!(phi > 1e-3 && phi < Math.PI - 1e-3)) return
    const r = axisAngle.interpolate(a1, 0.2, a2, 1.4, k)
    put(m, '|axis·B|', Math.abs(dot(r.axis, cross(a1, a2))) / U)
    put(
      m,
      'turned kφ (atan2)',
      Math.abs(Math.atan2(Math.hypot(...cross(r.axis, a1)), dot(r.axis, a1)) - k * phi) / U,
    )
    put(m, 'angle', Math.abs(r.angle - (0.2 + 1.2 * k)) / U)
  },
)
def('spherical', 'fromSpherical(λ, φ) vs Ry(λ)·fromSpherical(0, φ), toSpherical back: / u', (m) => {
  const lon = pick([Math.PI, -Math.PI, 0, uni(-Math.PI, Math.PI), uni(-Math.PI, Math.PI)]),
    lat = pick([1.5, -1.5, 0, uni(-1.5, 1.5), uni(-1.5, 1.5)])
  const a = axisAngle.fromSpherical(lon, lat)
  put(m, 'Ry', maxAbs(a, mulVec(mat3.rotationY(lon), axisAngle.fromSpherical(0, lat))) / U)
  const back = axisAngle.toSpherical(a)
  put(m, 'latitude', Math.abs(back.latitude - lat) / U)
  if (lon > -Math.PI) put(m, 'longitude', Math.abs(back.longitude - lon) / U)
})
def(
  'orthonormalize',
  'noisy rotation (entries ± 1e-3): orthonormalityError, |det − 1| (|det + 1| slide-literal), idempotence / u',
  (m) => {
    const e = pick([1e-3, 1e-3, 1e-6, 1e-9, 0])
    const M = quat.toMat3(unitQuat()).map((x) => x + e * uni(-1, 1))
    for (const by of ['rows', 'columns'] as const) {
      for (const method of ['lecture', 'gram-schmidt'] as const) {
        const r = orthonormalize(M, { by, method })
        put(m, 'orthonormalityError', mat3.orthonormalityError(r) / U)
        put(m, 'det-1', Math.abs(det(r) - 1) / U)
      }
      put(m, 'slide-literal det+1', Math.abs(det(orthonormalize(M, { by, method: 'slide-literal' })) + 1) / U)
    }
    const r = orthonormalize(M)
    put(m, 'idempotent', maxAbs(orthonormalize(r), r) / U)
    put(
      m,
      'rotationAxis orthonormalityError',
      mat3.orthonormalityError(mat3.rotationAxis(axis(), angle())) / U,
    )
  },
)
def(
  'angles-lock',
  'at the lock and 1e-9 away (all 24 conventions): toMat3(fromMat3(M)) − M, |b − b̂|, angles (1e-9 away), quaternion round trip / u',
  (m) => {
    const order = pick(angles.ORDERS as Order[]),
      kind = pick(KINDS)
    const proper = angles.isProper(order)
    const lock = proper ? pick([0, Math.PI]) : pick([Math.PI / 2, -Math.PI / 2])
    const off = pick([0, 1e-9, -1e-9, 1e-13])
    const b =
      proper && lock === 0
        ? Math.abs(off)
        : lock === Math.PI
          ? lock - Math.abs(off)
          : lock + (lock > 0 ? -Math.abs(off) : Math.abs(off))
    const abc = [
      u32() % 8 === 0 ? pick([0, Math.PI, -Math.PI]) : uni(-Math.PI, Math.PI),
      b,
      u32() % 8 === 0 ? pick([0, Math.PI, -Math.PI]) : uni(-Math.PI, Math.PI),
    ]
    inputs(order, kind, abc)
    const M = angles.toMat3(abc, order, kind)
    const back = angles.fromMat3(M, order, kind)
    put(m, 'matrix', maxAbs(angles.toMat3(back, order, kind), M) / U)
    // b = 0 (proper orders): the ratio is 0/0; record the absolute error there instead (0 means exact)
    const rel = (x: number) => (b === 0 ? 0 : Math.abs(x - b) / (U * Math.abs(b)))
    put(m, 'b / |b|', rel(back[1]))
    if (b === 0) put(m, 'b at 0 (absolute)', Math.abs(back[1]) / U)
    if (off !== 0) put(m, 'angles 1e-9 away', Math.max(...[0, 1, 2].map((i) => wrap(back[i] - abc[i]))) / U)
    const q = angles.toQuat(abc, order, kind)
    const bq = angles.fromQuat(q, order, kind)[1]
    put(m, 'b via quat / |b|', rel(bq))
    if (b === 0) put(m, 'b via quat at 0 (absolute)', Math.abs(bq) / U)
    const qBack = angles.toQuat(angles.fromQuat(q, order, kind), order, kind)
    put(m, 'quat ±', pm(qBack, q) / U)
    put(m, 'quat angleBetween', quat.angleBetween(qBack, q) / U)
  },
)

def(
  'angleBetween-known',
  'unit a, b = a·[cos ε/2, sin ε/2·ê] (the product rounded, so b carries u-sized absolute errors): |angleBetween(a, b) − ε| / u',
  (m) => {
    const a = unitQuat()
    const e = axis()
    const eps = pick([
      uni(0, Math.PI),
      uni(0, 1e-3),
      Math.PI - uni(0, 1e-6),
      10 ** uni(-12, 0),
      10 ** uni(-300, -12),
    ])
    if (!(eps > 0)) return
    inputs(a, e, eps)
    const b = quat.multiply(a, [Math.cos(eps / 2), ...e.map((x) => x * Math.sin(eps / 2))])
    put(m, 'absolute', Math.abs(quat.angleBetween(a, b) - eps) / U)
  },
)

// ---- run ----
const names = only.length ? only : Object.keys(measurements)
for (const name of names) {
  const meas = measurements[name]
  if (!meas) {
    console.error(`unknown measurement ${name}; known: ${Object.keys(measurements).join(', ')}`)
    process.exit(2)
  }
  const m: Max = {}
  for (let i = 0; i < N; i++) {
    current = []
    meas.sample(m)
  }
  console.log(`${name} (${meas.what}), N = ${N}:`)
  for (const [k, v] of Object.entries(m))
    console.log(
      `  ${k}: ${v.toPrecision(4)} u${args.includes('--worst') && worst[k].length ? `   at ${JSON.stringify(worst[k])}` : ''}`,
    )
}
