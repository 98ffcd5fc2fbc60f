/**
 * Measured error maxima behind the tolerances of the scene tests (issue 15) where no derivation is practical:
 * run `nice -n 10 npx tsx scripts/measure-bounds/scenes.ts [name] [count]` (count defaults to 10⁷) and it prints,
 * for each measured quantity, the maximum error over `count` random and adversarial inputs, against a double-double
 * reference (scripts/measure-bounds/dd.ts; never the code under test). The tests use max × a stated margin.
 */
import { Quaternion, Vector3 } from 'three'
import { angles as anglesCore } from '../../src/math'
import type { AngleKind, Order } from '../../src/math/types'
import { sideQuaternions, reversedOrder } from '../../src/scenes/euler/model'
import { derive, otherName } from '../../src/scenes/gimbal/model'
import {
  ALL_ORDERS,
  DEG,
  TAIT_BRYAN,
  sxyz,
  threeEulerOrientation,
  threeOrientation,
} from '../../tests/gimbal/oracle'
import { Matrix3, Matrix4 } from 'three'
import {
  COMPARED,
  frobeniusDistance,
  moonExact,
  moonMatrix,
  recipeSteps,
  repair as repairMatrix,
  rotationAngleBetween,
  scaledRotation,
} from '../../src/scenes/orthonormalization/model'
import { mulberry32 } from '../../src/math/random'
import { precision } from '../../src/math'
import { mat3, orthonormalize, quat } from '../../src/math'
import { compositionReadout, rotationCircleInto, rotationReadout } from '../../src/scenes/quaternions/model'
import { arcballPoint, rotationBetween } from '../../src/scenes/gimbal/model'
import { createGimbalRings } from '../../src/render/gimbal-rings'
import type { Mesh } from 'three'
import {
  add,
  axisAngleQuat,
  axisQuatDegrees,
  axisQuatDegreesExact,
  dd,
  div,
  mul,
  mulN,
  orientationError,
  qmul,
  rotate,
  sqrt,
  sub,
  toNumber,
  type DD,
  PI as PI_DD,
  type QDD,
} from './dd'

/** A reproducible uniform generator (the orthonormalization model's mulberry32), so a run can be repeated. */
const random = mulberry32(20261215)
const pick = <T>(xs: readonly T[]): T => xs[Math.floor(random() * xs.length)]

/** Like fc.double: uniform over encodings, i.e. any exponent, subnormals included, bounded by |x| ≤ max. */
function anyDouble(max: number): number {
  const e = Math.floor(random() * 1080) - 1075
  const x = (1 + random()) * 2 ** e
  const s = random() < 0.5 ? -1 : 1
  return Math.min(max, x) * s
}
/** Adversarial degree values: the locks (±90°, 0°, ±180°), just beside them, tiny and subnormal values. */
const SPECIAL_DEGREES = [
  0,
  -0,
  90,
  -90,
  180,
  -180,
  45,
  -45,
  135,
  30,
  60,
  1,
  -1,
  89.8,
  5e-324,
  -5e-324,
  1e-300,
  1e-16,
  1e-8,
  90 - 2 ** -46,
  90 + 2 ** -46,
  -90 + 2 ** -46,
  180 - 2 ** -45,
  -180 + 2 ** -45,
  2 ** -45,
  90 - 1e-9,
  179.999999,
]
function degrees(): number {
  const r = random()
  if (r < 0.45) return (random() * 2 - 1) * 180
  if (r < 0.65) return anyDouble(180)
  if (r < 0.8) return pick(SPECIAL_DEGREES)
  // near a special value by a random tiny amount
  return Math.max(-180, Math.min(180, pick(SPECIAL_DEGREES) + anyDouble(1e-3)))
}
/** A triple with its middle angle pushed at the order's lock half of the time. */
function triple(order: Order): [number, number, number] {
  const abc: [number, number, number] = [degrees(), degrees(), degrees()]
  if (random() < 0.5) {
    const lock = anglesCore.isProper(order) ? pick([0, 180, -180, -0]) : pick([90, -90])
    const off = random() < 0.3 ? 0 : anyDouble(1)
    abc[1] = Math.max(-180, Math.min(180, lock + (lock > 0 ? -Math.abs(off) : Math.abs(off))))
  }
  return abc
}

/** The exact orientation of the angles (degrees) for the order and kind: fixed q3·q2·q1, Euler q1·q2·q3. */
function exactOrientation(abc: readonly number[], order: string, kind: AngleKind, scale = [1, 1, 1]): QDD {
  const q = [0, 1, 2].map((n) =>
    scale[n] === 1 ? axisQuatDegrees(order[n], abc[n]) : axisQuatDegreesDD(order[n], abc[n], scale[n]),
  )
  return kind === 'fixed' ? qmul(qmul(q[2], q[1]), q[0]) : qmul(qmul(q[0], q[1]), q[2])
}
/** The exact turn by degrees·f (the product taken exactly). */
function axisQuatDegreesDD(axis: string, degreesValue: number, f: number): QDD {
  return axisQuatDegreesExact(axis, mulN(dd(degreesValue), f))
}

type Report = Record<string, number>
function bump(report: Report, key: string, value: number): void {
  if (!(value <= (report[key] ?? -1))) report[key] = Number.isNaN(value) ? Infinity : value
}
function print(name: string, count: number, report: Report): void {
  console.log(`${name}: ${count} inputs`)
  for (const [key, value] of Object.entries(report))
    console.log(`  ${key.padEnd(44)} max ${value.toPrecision(4)}`)
}

const KINDS: AngleKind[] = ['fixed', 'euler']

/** Prints the maxima so far every 10⁶ inputs (a long run can be read before it ends). */
function progress(name: string, i: number, report: Report): void {
  if ((i + 1) % 1_000_000 === 0) print(`${name} (so far)`, i + 1, report)
}

/** Orientations from three angles in degrees: three.js and src, against the exact quaternion. */
function orient(count: number): void {
  const report: Report = {}
  for (let i = 0; i < count; i++) {
    const order = pick(ALL_ORDERS) as Order
    const kind = pick(KINDS)
    const abc = triple(order)
    const exact = exactOrientation(abc, order, kind)
    bump(
      report,
      'three axis product (threeOrientation)',
      orientationError(sxyz(threeOrientation(abc, order, kind)), exact),
    )
    if ((TAIT_BRYAN as readonly string[]).includes(order))
      bump(
        report,
        'three Euler (threeEulerOrientation)',
        orientationError(sxyz(threeEulerOrientation(abc, order, kind)), exact),
      )
    bump(
      report,
      'src gimbal derive().quaternion',
      orientationError(derive({ angles: abc, order, kind }).quaternion, exact),
    )
    if (kind === 'euler') {
      const sides = sideQuaternions(abc, order, 3)
      bump(report, 'src euler sideQuaternions(…, 3).local', orientationError(sides.local, exact))
      bump(report, 'src euler sideQuaternions(…, 3).global', orientationError(sides.global, exact))
    }
    // Angles back from the orientation (without the scene's 1e-9° rounding, derived separately), re-formed by three.
    const q = sxyz(threeOrientation(abc, order, kind))
    const back = Array.from(anglesCore.fromQuat(q, order, kind), (r) => r / DEG)
    bump(
      report,
      'three(fromQuat(three(abc))) [degrees unrounded]',
      orientationError(sxyz(threeOrientation(back, order, kind)), exact),
    )
    // Another name: otherName, and the oracle's own Tait–Bryan identity (angles up to 360°).
    bump(
      report,
      'three(otherName(abc))',
      orientationError(sxyz(threeOrientation(otherName(abc, order), order, kind)), exact),
    )
    if ((TAIT_BRYAN as readonly string[]).includes(order))
      bump(
        report,
        'three(a + 180, 180 − b, c + 180)',
        orientationError(
          sxyz(threeOrientation([abc[0] + 180, 180 - abc[1], abc[2] + 180], order, kind)),
          exact,
        ),
      )
  }
  print('orient', count, report)
}

/** The Euler scene's part-way sides, and the test's three.js construction of them, against the exact product. */
function sides(count: number): void {
  const report: Report = {}
  const UNIT: Record<string, Vector3> = {
    x: new Vector3(1, 0, 0),
    y: new Vector3(0, 1, 0),
    z: new Vector3(0, 0, 1),
  }
  for (let i = 0; i < count; i++) {
    const order = pick(ALL_ORDERS) as Order
    const abc = triple(order)
    const r = random()
    const fraction = r < 0.1 ? 0 : r < 0.2 ? 1 : r < 0.3 ? Math.abs(anyDouble(1)) : random()
    const step = random() < 0.5 ? 2 : 3
    const f = step === 2 ? [1, fraction, 0] : [1, 1, fraction]
    const local = exactOrientation(abc, order, 'euler', f)
    const global = exactOrientation([abc[2], abc[1], abc[0]], reversedOrder(order), 'fixed', f)
    const s = sideQuaternions(abc, order, step - 1 + fraction)
    bump(report, 'src sideQuaternions(step − 1 + f).local', orientationError(s.local, local))
    bump(report, 'src sideQuaternions(step − 1 + f).global', orientationError(s.global, global))
    // The test's construction: the turned local axis, turned by angle·f, times the orientation before.
    const before = sideQuaternions(abc, order, step - 1).local
    const beforeThree = new Quaternion(before[1], before[2], before[3], before[0])
    const axis = UNIT[order[step - 1]].clone().applyQuaternion(beforeThree)
    const turn = new Quaternion().setFromAxisAngle(axis, abc[step - 1] * fraction * DEG)
    bump(
      report,
      'three turned-axis construction (local)',
      orientationError(sxyz(turn.multiply(beforeThree)), local),
    )
    const globalBefore = sideQuaternions(abc, order, step - 1).global
    const globalTurn = new Quaternion().setFromAxisAngle(
      UNIT[order[3 - step]],
      abc[3 - step] * fraction * DEG,
    )
    const expectedGlobal = globalTurn.multiply(
      new Quaternion(globalBefore[1], globalBefore[2], globalBefore[3], globalBefore[0]),
    )
    bump(report, 'three global-axis construction (global)', orientationError(sxyz(expectedGlobal), global))
  }
  print('sides', count, report)
}

/** Largest |a[i] − b[i]| against a dd reference. */
function maxErr(a: ArrayLike<number>, b: readonly DD[]): number {
  let m = 0
  for (let i = 0; i < b.length; i++) {
    const e = Math.abs(toNumber(sub(dd(a[i]), b[i])))
    m = Number.isNaN(e) ? Infinity : Math.max(m, e)
  }
  return m
}
/** The exact rotation matrix (row-major) of a unit dd quaternion. */
function matrixOf(q: QDD): DD[] {
  const [s, x, y, z] = q
  const two = (a: DD, b: DD): DD => mulN(mul(a, b), 2)
  const one = dd(1)
  return [
    sub(one, add(two(y, y), two(z, z))),
    sub(two(x, y), two(s, z)),
    add(two(x, z), two(s, y)),
    add(two(x, y), two(s, z)),
    sub(one, add(two(x, x), two(z, z))),
    sub(two(y, z), two(s, x)),
    sub(two(x, z), two(s, y)),
    add(two(y, z), two(s, x)),
    sub(one, add(two(x, x), two(y, y))),
  ]
}
/** The test files' domains: components in [−10, 10] (fc.double: any exponent too), angles in [−2π, 2π], points /5. */
function component(): number {
  const r = random()
  if (r < 0.5) return (random() * 2 - 1) * 10
  if (r < 0.75) return anyDouble(10)
  return pick([0, 10, -10, 1, -1, 1e-3, 5e-324, 1e-300, 1e-8, 2 ** -30])
}
function direction(): number[] {
  for (;;) {
    const v = [component(), component(), component()]
    if (random() < 0.1) v[Math.floor(random() * 3)] = pick([10, -10, 1])
    if (Math.hypot(...v) > 1e-3) return v
  }
}
function turnAngle(): number {
  const r = random()
  if (r < 0.6) return (random() * 2 - 1) * 2 * Math.PI
  if (r < 0.8) return anyDouble(2 * Math.PI)
  return pick([0, Math.PI, -Math.PI, 2 * Math.PI, -2 * Math.PI, Math.PI / 2, 5e-324, Math.PI - 2 ** -50])
}
function point(): number[] {
  return [component() / 5, component() / 5, component() / 5]
}
function threeRotate(axis: number[], theta: number, p: number[]): number[] {
  const v = new Vector3(p[0], p[1], p[2]).applyAxisAngle(
    new Vector3(axis[0], axis[1], axis[2]).normalize(),
    theta,
  )
  return [v.x, v.y, v.z]
}

/** tests/quaternions/algebra: q p q⁻¹ and its relatives, and three.js's, against the exact rotation. */
function rotation(count: number): void {
  const report: Report = {}
  for (let i = 0; i < count; i++) {
    const axis = direction()
    const theta = turnAngle()
    const p = point()
    const q = axisAngleQuat(axis, theta)
    const qi = axisAngleQuat(axis, -theta)
    const exact = rotate(q, p)
    const r = rotationReadout(axis, theta, p)
    bump(report, 'src rotated (q p q⁻¹)', maxErr(r.rotated, exact))
    bump(report, 'src rotatedInverse (q⁻¹ p q)', maxErr(r.rotatedInverse, rotate(qi, p)))
    bump(report, 'src rotatedByNegative', maxErr(r.rotatedByNegative, exact))
    bump(report, 'src matrixTimesPoint', maxErr(r.matrixTimesPoint, exact))
    bump(report, 'three applyAxisAngle', maxErr(threeRotate(axis, theta, p), exact))
    bump(report, 'three applyAxisAngle (−θ)', maxErr(threeRotate(axis, -theta, p), rotate(qi, p)))
    const m = matrixOf(q)
    bump(report, 'src matrix (toMat3)', maxErr(r.matrix, m))
    const e = new Matrix4().makeRotationFromQuaternion(
      new Quaternion(r.q[1], r.q[2], r.q[3], r.q[0]),
    ).elements
    bump(
      report,
      'three makeRotationFromQuaternion(src q)',
      maxErr([e[0], e[4], e[8], e[1], e[5], e[9], e[2], e[6], e[10]], m),
    )
    // The circle p moves on (its test draws it with the test's own cos/sin).
    const unit = axis.map((c) => c / Math.hypot(...axis))
    const circle = new Float64Array(9)
    const radius = rotationCircleInto(circle, unit, p)
    if (radius > 1e-6) {
      const at = (alpha: number): number[] =>
        [0, 1, 2].map(
          (k) => circle[k] + radius * (Math.cos(alpha) * circle[3 + k] + Math.sin(alpha) * circle[6 + k]),
        )
      bump(report, 'circle at(0) − p', maxErr(at(0), p.map(dd)))
      bump(report, 'circle at(θ)', maxErr(at(theta), exact))
      bump(report, 'circle at(−θ)', maxErr(at(-theta), rotate(qi, p)))
    }
    progress('rotation', i, report)
  }
  print('rotation', count, report)
}

/** tests/quaternions/algebra: composition in turn, in one go and through matrices, against the exact R2 R1 p. */
function composition(count: number): void {
  const report: Report = {}
  for (let i = 0; i < count; i++) {
    const [a1, a2] = [direction(), direction()]
    const [t1, t2] = [turnAngle(), turnAngle()]
    const p = point()
    const q1 = axisAngleQuat(a1, t1)
    const q2 = axisAngleQuat(a2, t2)
    const exact = rotate(qmul(q2, q1), p)
    const c = compositionReadout(rotationReadout(a1, t1, p).q, rotationReadout(a2, t2, p).q, p)
    bump(report, 'src inTurn', maxErr(c.inTurn, exact))
    bump(report, 'src inOneGo', maxErr(c.inOneGo, exact))
    bump(report, 'src throughMatrices', maxErr(c.throughMatrices, exact))
    bump(report, 'src otherOrder', maxErr(c.otherOrder, rotate(qmul(q1, q2), p)))
    bump(report, 'three in turn (R2 R1 p)', maxErr(threeRotate(a2, t2, threeRotate(a1, t1, p)), exact))
    bump(
      report,
      'three in turn (R1 R2 p)',
      maxErr(threeRotate(a1, t1, threeRotate(a2, t2, p)), rotate(qmul(q1, q2), p)),
    )
    progress('composition', i, report)
  }
  print('composition', count, report)
}

/** The exact 3D orthonormalization of rows m1, m2 (det > 0): r1 = m1/|m1|, r3 = m1×m2/|m1×m2|, r2 = r3 × r1. */
function exactFrame(m: number[], by: 'rows' | 'columns'): DD[] {
  const v = (k: number): DD[] =>
    by === 'rows' ? [0, 1, 2].map((j) => dd(m[3 * k + j])) : [0, 1, 2].map((j) => dd(m[3 * j + k]))
  const cross = (a: DD[], b: DD[]): DD[] => [
    sub(mul(a[1], b[2]), mul(a[2], b[1])),
    sub(mul(a[2], b[0]), mul(a[0], b[2])),
    sub(mul(a[0], b[1]), mul(a[1], b[0])),
  ]
  const unit = (a: DD[]): DD[] => {
    const n = sqrt(add(add(mul(a[0], a[0]), mul(a[1], a[1])), mul(a[2], a[2])))
    return a.map((x) => div(x, n))
  }
  const r1 = unit(v(0))
  const r3 = unit(cross(v(0), v(1)))
  const r2 = cross(r3, r1)
  const rows = [r1, r2, r3]
  return by === 'rows' ? rows.flat() : [0, 1, 2].flatMap((i) => rows.map((r) => r[i]))
}
function frobenius(a: ArrayLike<number>, b: readonly DD[]): number {
  let s = 0
  for (let i = 0; i < 9; i++) s += toNumber(sub(dd(a[i]), b[i])) ** 2
  return Math.sqrt(s)
}

/** tests/orthonormalization: the lecture's recipe and Gram–Schmidt on entries k/1000 in [−2, 2], |det| > 1e-3. */
function ortho(count: number): void {
  const report: Report = {}
  const entry = (): number => Math.round((random() * 2 - 1) * 2000) / 1000
  let done = 0
  while (done < count) {
    let m = Array.from({ length: 9 }, entry)
    const r = random()
    if (r < 0.5) {
      // adversarial: the second row (or column) nearly parallel to the first, the third large, |det| just above 1e-3
      const k = (random() * 2 - 1) * 2
      const tiny = () => Math.round((random() * 2 - 1) * 3) / 1000
      const byRows = random() < 0.5
      const rowsOf = [0, 1, 2].map((i) => [0, 1, 2].map((j) => (byRows ? m[3 * i + j] : m[3 * j + i])))
      rowsOf[1] = rowsOf[0].map((x) => Math.max(-2, Math.min(2, Math.round(k * x * 1000) / 1000 + tiny())))
      if (random() < 0.5) rowsOf[2] = rowsOf[2].map((x) => (x < 0 ? -2 : 2))
      m = byRows ? rowsOf.flat() : [0, 1, 2].flatMap((i) => rowsOf.map((row) => row[i]))
    }
    const det = mat3.determinant(m)
    if (!(Math.abs(det) > 1e-3)) continue
    progress('ortho', done, report)
    done++
    for (const by of ['rows', 'columns'] as const) {
      const lecture = orthonormalize(m, { by, method: 'lecture' })
      const gs = orthonormalize(m, { by, method: 'gram-schmidt' })
      if (det > 0) {
        const exact = exactFrame(m, by)
        bump(report, 'lecture: Frobenius to the exact frame', frobenius(lecture, exact))
        bump(report, 'gram-schmidt: Frobenius to the exact frame', frobenius(gs, exact))
        bump(report, 'statistic |lecture − gs|_F (det > 0)', Math.hypot(...lecture.map((x, j) => x - gs[j])))
      } else {
        bump(report, 'statistic |det(gs) + 1| (det < 0)', Math.abs(mat3.determinant(gs) + 1))
        bump(report, 'statistic |det(lecture) − 1| (det < 0)', Math.abs(mat3.determinant(lecture) - 1))
      }
    }
  }
  print('ortho', count, report)
}

/** tests/gimbal/model arcball: rotationBetween(from, to) applied to from by three.js lands on to. */
function arcball(count: number): void {
  const report: Report = {}
  const coordinate = (): number => {
    const r = random()
    if (r < 0.5) return (random() * 2 - 1) * 1.5
    if (r < 0.8) return anyDouble(1.5)
    return pick([0, 1, -1, 1.5, -1.5, Math.SQRT1_2, 0.6, 0.8])
  }
  for (let i = 0; i < count; i++) {
    const [x0, y0] = [coordinate(), coordinate()]
    let [x1, y1] = [coordinate(), coordinate()]
    const r = random()
    if (r < 0.1) [x1, y1] = [x0, y0]
    else if (r < 0.2) [x1, y1] = [-x0, -y0]
    else if (r < 0.3) [x1, y1] = [-x0 + anyDouble(1e-6), -y0 + anyDouble(1e-6)]
    else if (r < 0.4) [x1, y1] = [x0 + anyDouble(1e-6), y0 + anyDouble(1e-6)]
    const from = arcballPoint(x0, y0)
    const to = arcballPoint(x1, y1)
    const q = rotationBetween(from, to)
    const moved = new Vector3(...from).applyQuaternion(new Quaternion(q[1], q[2], q[3], q[0]))
    bump(report, '|moved − to| (exact: ≤ ||from| − |to||)', moved.distanceTo(new Vector3(...to)))
    bump(report, '||q| − 1|', Math.abs(quat.norm(q) - 1))
    progress('arcball', i, report)
  }
  print('arcball', count, report)
}

/** tests/gimbal/rings: the mount's world orientation, and the lock and rest statistics (closed forms 1 and 0). */
function rings(count: number): void {
  const report: Report = {}
  const FRAMES = ['gimbal-outer', 'gimbal-middle', 'gimbal-inner']
  const g = createGimbalRings('xyz', 'fixed')
  const meshes = (): Mesh[] => {
    const out: Mesh[] = []
    g.object.traverse((node) => {
      if (node.name.startsWith('ring-')) out[FRAMES.indexOf(node.parent!.name)] = node as Mesh
    })
    return out
  }
  const normal = (m: Mesh): Vector3 =>
    new Vector3(0, 0, 1).applyQuaternion(m.getWorldQuaternion(new Quaternion()))
  let order: Order = 'xyz'
  let kind: AngleKind = 'fixed'
  for (let i = 0; i < count; i++) {
    // a new nesting every 1000 inputs (setNesting rebuilds the rings)
    if (i % 1000 === 0) {
      order = pick(ALL_ORDERS) as Order
      kind = pick(KINDS)
      g.setNesting(order, kind)
    }
    const abc = triple(order)
    g.setAngles(abc.map((a) => a * DEG))
    const exact = exactOrientation(abc, order, kind)
    bump(
      report,
      'mount world quaternion',
      orientationError(sxyz(g.mount.getWorldQuaternion(new Quaternion())), exact),
    )
    if (i % 16 === 0) {
      // at the lock exactly, the first and third angles random: |n0·n1| = 1 and |axis0·axis2| = 1
      const lock = anglesCore.isProper(order) ? pick([0, 180]) : pick([90, -90])
      g.setAngles([abc[0] * DEG, lock * DEG, abc[2] * DEG])
      const ms = meshes()
      bump(report, 'lock: 1 − |n0·n1|', Math.abs(1 - Math.abs(normal(ms[0]).dot(normal(ms[1])))))
      bump(report, 'lock: 1 − |axis0·axis2|', Math.abs(1 - Math.abs(g.axisWorld(0).dot(g.axisWorld(2)))))
      if ((TAIT_BRYAN as readonly string[]).includes(order)) {
        g.setAngles([0, 0, 0])
        const n = meshes().map(normal)
        bump(
          report,
          'rest: |ni·nj|',
          Math.max(Math.abs(n[0].dot(n[1])), Math.abs(n[1].dot(n[2])), Math.abs(n[0].dot(n[2]))),
        )
      }
      // a ring's axis stays put when its own angle changes (xyz fixed in the test; any order here)
      g.setAngles(abc.map((a) => a * DEG))
      const ring = Math.floor(random() * 3)
      const before = g.axisWorld(ring).clone()
      const moved = abc.map((a) => a * DEG)
      moved[g.nesting.angleIndex[ring]] += turnAngle()
      g.setAngles(moved)
      bump(report, 'own angle: |axis after − axis before|', g.axisWorld(ring).distanceTo(before))
    }
    progress('rings', i, report)
  }
  g.dispose()
  print('rings', count, report)
}

function threeRotation(axis: number[], angleDeg: number): number[] {
  const q = new Quaternion().setFromAxisAngle(
    new Vector3(axis[0], axis[1], axis[2]).normalize(),
    angleDeg * DEG,
  )
  const e = new Matrix3().setFromMatrix4(new Matrix4().makeRotationFromQuaternion(q)).elements
  return [e[0], e[3], e[6], e[1], e[4], e[7], e[2], e[5], e[8]]
}

/** tests/orthonormalization repairs of well-conditioned matrices: a rotation, scaled, plus noise ≤ 0.1. */
function repairs(count: number): void {
  const report: Report = {}
  for (let i = 0; i < count; i++) {
    const rot = threeRotation(direction(), (random() * 2 - 1) * 180)
    const s = pick([1, 1, 2, 0.5 + 2.5 * random()])
    const amplitude = pick([0, 0.1, 0.01, random() * 0.1, anyDouble(0.1)])
    const m = rot.map((x) => s * x + amplitude * (random() * 2 - 1))
    // one of each kind per input (all of them, over the inputs)
    {
      const { by, method } = pick(COMPARED)
      const r = repairMatrix(m, by, method, 'unit', null)
      bump(report, 'unit: orthonormalityError', r.orthonormalityError)
      bump(report, 'unit: |det − 1|', Math.abs(r.determinant - 1))
    }
    {
      const scale = pick(['first', 'mean'] as const)
      const r = repairMatrix(m, 'rows', 'lecture', scale, null)
      const lengths = [0, 1, 2].map((k) => Math.hypot(m[3 * k], m[3 * k + 1], m[3 * k + 2]))
      const L = scale === 'first' ? lengths[0] : (lengths[0] + lengths[1] + lengths[2]) / 3
      bump(report, `${scale}: |det/L³ − 1|`, Math.abs(mat3.determinant(r.matrix) / L ** 3 - 1))
      bump(report, `${scale}: orthonormalityError (scaled)`, r.orthonormalityError)
      bump(
        report,
        `${scale}: ||row 3| − L|/L`,
        Math.abs(Math.hypot(r.matrix[6], r.matrix[7], r.matrix[8]) - L) / L,
      )
    }
    {
      const by = pick(['rows', 'columns'] as const)
      const method = pick(['lecture', 'slide-literal', 'gram-schmidt'] as const)
      const scale = pick(['unit', 'first', 'mean'] as const)
      const steps = recipeSteps(m, { by, method, scale })
      bump(
        report,
        'recipeSteps[3] vs orthonormalize (Frobenius)',
        frobeniusDistance(steps[3], orthonormalize(m, { by, method, scale })),
      )
      if (method === 'slide-literal' && scale === 'unit')
        bump(report, 'slide-literal: |det + 1|', Math.abs(mat3.determinant(steps[3]) + 1))
    }
    // Non-uniform scale first (R·S: Gram–Schmidt on columns), rotation first (S·R: rows), a shear first (R·H).
    const abc = [(random() * 2 - 1) * 180, (random() * 2 - 1) * 90, (random() * 2 - 1) * 180]
    const truth = scaledRotation(abc, [1, 1, 1], 'RS')
    const sc = random() < 0.3 ? [2, 1, 0.5] : [0.2 + 3 * random(), 0.2 + 3 * random(), 0.2 + 3 * random()]
    const rs = repairMatrix(scaledRotation(abc, sc, 'RS'), 'columns', 'gram-schmidt', 'unit', truth)
    bump(report, 'R·S, GS columns: Frobenius to R', frobeniusDistance(rs.matrix, truth))
    bump(report, 'R·S, GS columns: angleToTrue', rs.angleToTrue)
    const sr = repairMatrix(scaledRotation(abc, sc, 'SR'), 'rows', 'gram-schmidt', 'unit', truth)
    bump(report, 'S·R, GS rows: Frobenius to R', frobeniusDistance(sr.matrix, truth))
    const shear = [1, random() * 2 - 1, 0, 0, 1, random() * 2 - 1, 0, 0, 1]
    if (random() < 0.3) [shear[1], shear[5]] = [0.6, 0.3]
    const rh = repairMatrix(mat3.multiply(truth, shear), 'columns', 'gram-schmidt', 'unit', truth)
    bump(report, 'R·H, GS columns: Frobenius to R', frobeniusDistance(rh.matrix, truth))
    // rotationAngleBetween of three.js rotations, against the exact angle
    const deg = random() < 0.1 ? pick([30, 25, 90, 180, 1e-6]) : random() * 180
    const axis = direction()
    bump(
      report,
      'rotationAngleBetween(three(axis, d), I) − d·DEG',
      Math.abs(
        rotationAngleBetween(threeRotation(axis, deg), mat3.identity()) -
          toNumber(div(mulN(PI_DD, deg), dd(180))),
      ),
    )
    const d2 = random() * 180
    const between = rotationAngleBetween(threeRotation(axis, deg), threeRotation(axis, d2))
    bump(
      report,
      'rotationAngleBetween(three(a, d1), three(a, d2)) − |Δd|·DEG',
      Math.abs(between - toNumber(div(mulN(PI_DD, Math.abs(deg - d2)), dd(180)))),
    )
    progress('repairs', i, report)
  }
  print('repairs', count, report)
}

/** The moon's float32 R (lecture method (b)), repaired (rows, lecture), at every frame of the first 1000 orbits. */
function moonRepair(): void {
  const report: Report = {}
  const round = precision.fround
  const step = precision.roundArrayInto(new Array<number>(9), mat3.rotationY(5 * DEG), round)
  const r = mat3.identity()
  for (let frame = 1; frame <= 72_000; frame++) {
    precision.multiplyMat3Into(r, r, step, round)
    const rep = repairMatrix(r, 'rows', 'lecture', 'unit', moonExact(frame))
    bump(report, 'float32 R repaired: angleToTrue', rep.angleToTrue)
    bump(report, 'float32 R repaired: orthonormalityError', rep.orthonormalityError)
    bump(report, 'float32 R: orthonormalityError', mat3.orthonormalityError(r))
    if (frame === 20_000)
      console.log('  frame 20000 equals moonMatrix:', frobeniusDistance(r, moonMatrix(20000, 23)) === 0)
  }
  print('moon-repair (every frame 1…72000)', 72000, report)
}

const MEASURES: Record<string, (count: number) => void> = {
  orient,
  sides,
  rotation,
  composition,
  ortho,
  arcball,
  rings,
  repairs,
  'moon-repair': moonRepair,
}
const [name, countArg] = process.argv.slice(2)
const count = countArg ? Number(countArg) : 1e7
for (const [key, run] of Object.entries(MEASURES)) if (!name || name === key) run(count)
