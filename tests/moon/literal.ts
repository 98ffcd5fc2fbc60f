/**
 * The slides' pseudocode for the moon (DIGEST §1), run literally, frame by frame, with the math core's rounding
 * arithmetic and gl-matrix, not with the scene's kernels: the oracle of the simulation's tests.
 */
import { mat3 as glMat3, vec3 as glVec3 } from 'gl-matrix'
import { orthonormalize, precision } from '../../src/math'
import type { MoonMesh, SimulationSettings } from '../../src/scenes/moon/model'

export const DEG = Math.PI / 180

/** The slide's Ry(θ), written out here: [cos 0 sin; 0 1 0; −sin 0 cos]. */
export function ry(theta: number): number[] {
  const c = Math.cos(theta),
    s = Math.sin(theta)
  return [c, 0, s, 0, 1, 0, -s, 0, c]
}

function rounderFor(s: SimulationSettings): (x: number) => number {
  if (s.precision === 'float64') return (x) => x
  if (s.precision === 'float32') return Math.fround
  return precision.makeRounder(s.bits)
}

/** Methods (a), (b), (c), (d) exactly as the slides' pseudocode, one frame at a time. */
export function literal(mesh: MoonMesh, s: SimulationSettings, frames: number) {
  const round = rounderFor(s)
  const initial = Array.from(mesh.points, round)
  const n = mesh.pointCount
  const rdy = ry(s.stepDegrees * DEG).map(round)
  // (a)
  const a = initial.slice()
  const lengths = Array.from({ length: n }, (_, i) =>
    Math.hypot(initial[3 * i], initial[3 * i + 1], initial[3 * i + 2]),
  )
  // (b)
  let R = [1, 0, 0, 0, 1, 0, 0, 0, 1]
  // (d) gl-matrix, column-major Float32Array
  const D = glMat3.create()
  const c = Math.cos(s.stepDegrees * DEG),
    sn = Math.sin(s.stepDegrees * DEG)
  const rdyD = glMat3.fromValues(c, 0, -sn, 0, 1, 0, sn, 0, c)
  const p = [0, 0, 0]
  for (let frame = 1; frame <= frames; frame++) {
    for (let i = 0; i < n; i++) {
      precision.applyMat3Into(p, rdy, a.slice(3 * i, 3 * i + 3), round)
      a[3 * i] = p[0]
      a[3 * i + 1] = p[1]
      a[3 * i + 2] = p[2]
    }
    R = precision.multiplyMat3Into(new Array(9), R, rdy, round)
    glMat3.multiply(D, D, rdyD)
    if (s.repairEvery > 0 && frame % s.repairEvery === 0) {
      for (let i = 0; i < n; i++) {
        const length = Math.hypot(a[3 * i], a[3 * i + 1], a[3 * i + 2])
        const k = lengths[i] / length
        for (let j = 0; j < 3; j++) a[3 * i + j] = round(a[3 * i + j] * k)
      }
      R = orthonormalize(R, { by: s.repairBy }).map(round)
      const rowMajorD = [0, 1, 2].flatMap((row) => [D[row], D[3 + row], D[6 + row]])
      const repaired = orthonormalize(rowMajorD, { by: s.repairBy })
      for (let row = 0; row < 3; row++)
        for (let col = 0; col < 3; col++) D[3 * col + row] = repaired[3 * row + col]
    }
  }
  const b = new Array(3 * n)
  for (let i = 0; i < n; i++) {
    precision.applyMat3Into(p, R, initial.slice(3 * i, 3 * i + 3), round)
    b.splice(3 * i, 3, ...p)
  }
  const Rc = ry(((frames * s.stepDegrees) % 360) * DEG).map(round)
  const cPoints = new Array(3 * n)
  for (let i = 0; i < n; i++) {
    precision.applyMat3Into(p, Rc, initial.slice(3 * i, 3 * i + 3), round)
    cPoints.splice(3 * i, 3, ...p)
  }
  const dPoints = Float32Array.from(mesh.points)
  glVec3.forEach(dPoints, 0, 0, 0, glVec3.transformMat3 as never, D)
  return { a, R, b, c: cPoints, D, d: dPoints }
}
