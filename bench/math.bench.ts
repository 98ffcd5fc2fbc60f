/**
 * `npm run bench -- math`: the math core's hot-loop functions side by side with gl-matrix (float64 arrays) and
 * three.js. Baseline (first row, 1.00×) is our out-parameter variant; then our value-returning function, gl-matrix,
 * three.js. Each candidate works through the same 1024 random inputs, pre-converted to its own conventions
 * ([x, y, z, w] quaternions, column-major matrices), so conversion is not timed.
 */
import * as gl from 'gl-matrix'
import * as THREE from 'three'
import { angles, quat } from '../src/math'
import { compare } from './harness'

// gl-matrix's array type is a global setting: float64 for this file, restored at the end for other bench files.
const previousArrayType = gl.glMatrix.ARRAY_TYPE
gl.glMatrix.setMatrixArrayType(Array)

const N = 1024 // inputs, cycled (a power of two, so i & MASK picks one)
const MASK = N - 1
let seed = 12345
function random(): number {
  seed = (seed * 16807) % 2147483647 // Park–Miller, so every run measures the same inputs
  return seed / 2147483647
}
function unitQuat(): number[] {
  const q = [random() - 0.5, random() - 0.5, random() - 0.5, random() - 0.5]
  const n = Math.hypot(...q)
  return q.map((x) => x / n)
}

// Our inputs, in our conventions
const qa = Array.from({ length: N }, unitQuat)
const qb = Array.from({ length: N }, unitQuat)
const points = Array.from({ length: N }, () => [random() * 10 - 5, random() * 10 - 5, random() * 10 - 5])
const mats = qa.map((q) => quat.toMat3(q))
const abcs = Array.from({ length: N }, () => [random() * 6 - 3, random() * 3 - 1.5, random() * 6 - 3])
const ts = Array.from({ length: N }, () => random())

// The same inputs for gl-matrix: [x, y, z, w], column-major
const glA = qa.map((q) => gl.quat.fromValues(q[1], q[2], q[3], q[0]))
const glB = qb.map((q) => gl.quat.fromValues(q[1], q[2], q[3], q[0]))
const glP = points.map((p) => gl.vec3.fromValues(p[0], p[1], p[2]))
const glM = mats.map((m) => gl.mat3.fromValues(m[0], m[3], m[6], m[1], m[4], m[7], m[2], m[5], m[8]))
const glDeg = abcs.map((abc) => abc.map((x) => (x * 180) / Math.PI)) // its fromEuler takes degrees

// …and for three.js
const thA = qa.map((q) => new THREE.Quaternion(q[1], q[2], q[3], q[0]))
const thB = qb.map((q) => new THREE.Quaternion(q[1], q[2], q[3], q[0]))
const thP = points.map((p) => new THREE.Vector3(p[0], p[1], p[2]))
const thM = mats.map((m) =>
  new THREE.Matrix4().set(m[0], m[1], m[2], 0, m[3], m[4], m[5], 0, m[6], m[7], m[8], 0, 0, 0, 0, 1),
)
// our 'euler' 'xyz' is three's intrinsic 'XYZ' with the angles named by axis (the same here)
const thE = abcs.map((abc) => new THREE.Euler(abc[0], abc[1], abc[2], 'XYZ'))

// Outputs, reused
const out4 = [0, 0, 0, 0]
const out3 = [0, 0, 0]
const out9 = new Array<number>(9).fill(0)
const glOut4 = gl.quat.create()
const glOut3 = gl.vec3.create()
const glOut9 = gl.mat3.create()
const thQ = new THREE.Quaternion()
const thV = new THREE.Vector3()
const thMat = new THREE.Matrix4()

// Bind every function once: a call through a module namespace (`quat.multiplyInto`, `gl.quat.multiply`) may not be
// inlined, and bundlers flatten those namespaces anyway. Every candidate's loop is its own function literal, so each
// call site sees one callee (closures from one literal would share their type feedback and go megamorphic).
const {
  multiplyInto,
  multiply,
  rotateInto,
  rotate,
  toMat3Into,
  toMat3,
  fromMat3Into,
  fromMat3,
  slerpInto,
  slerp,
} = quat
const { toQuatInto, toQuat } = angles
const glMultiply = gl.quat.multiply,
  glTransformQuat = gl.vec3.transformQuat,
  glFromQuat = gl.mat3.fromQuat,
  glFromMat3 = gl.quat.fromMat3,
  glSlerp = gl.quat.slerp,
  glFromEuler = gl.quat.fromEuler

// Many short interleaved rounds rather than the default 7 × 60 ms: the median then survives a busy machine.
const options = { rounds: 41, roundMs: 25 }

compare(
  'quat multiply (Hamilton product a·b)',
  [
    {
      name: 'ours multiplyInto',
      run: (n) => {
        let s = 0
        for (let i = 0; i < n; i++) {
          const k = i & MASK
          s += multiplyInto(out4, qa[k], qb[k])[0]
        }
        return s
      },
    },
    {
      name: 'ours multiply',
      run: (n) => {
        let s = 0
        for (let i = 0; i < n; i++) {
          const k = i & MASK
          s += multiply(qa[k], qb[k])[0]
        }
        return s
      },
    },
    {
      name: 'gl-matrix quat.multiply',
      run: (n) => {
        let s = 0
        for (let i = 0; i < n; i++) {
          const k = i & MASK
          s += glMultiply(glOut4, glA[k], glB[k])[3]
        }
        return s
      },
    },
    {
      name: 'three multiplyQuaternions',
      run: (n) => {
        let s = 0
        for (let i = 0; i < n; i++) {
          const k = i & MASK
          s += thQ.multiplyQuaternions(thA[k], thB[k]).w
        }
        return s
      },
    },
  ],
  options,
)

compare(
  'rotate a point (q p q⁻¹)',
  [
    {
      name: 'ours rotateInto',
      run: (n) => {
        let s = 0
        for (let i = 0; i < n; i++) {
          const k = i & MASK
          s += rotateInto(out3, qa[k], points[k])[0]
        }
        return s
      },
    },
    {
      name: 'ours rotate',
      run: (n) => {
        let s = 0
        for (let i = 0; i < n; i++) {
          const k = i & MASK
          s += rotate(qa[k], points[k])[0]
        }
        return s
      },
    },
    {
      name: 'gl-matrix vec3.transformQuat',
      run: (n) => {
        let s = 0
        for (let i = 0; i < n; i++) {
          const k = i & MASK
          s += glTransformQuat(glOut3, glP[k], glA[k])[0]
        }
        return s
      },
    },
    {
      name: 'three applyQuaternion',
      run: (n) => {
        let s = 0
        for (let i = 0; i < n; i++) {
          const k = i & MASK
          s += thV.copy(thP[k]).applyQuaternion(thA[k]).x
        }
        return s
      },
    },
  ],
  options,
)

compare(
  'quaternion → rotation matrix',
  [
    {
      name: 'ours toMat3Into',
      run: (n) => {
        let s = 0
        for (let i = 0; i < n; i++) {
          const k = i & MASK
          s += toMat3Into(out9, qa[k])[1]
        }
        return s
      },
    },
    {
      name: 'ours toMat3',
      run: (n) => {
        let s = 0
        for (let i = 0; i < n; i++) {
          const k = i & MASK
          s += toMat3(qa[k])[1]
        }
        return s
      },
    },
    {
      name: 'gl-matrix mat3.fromQuat',
      run: (n) => {
        let s = 0
        for (let i = 0; i < n; i++) {
          const k = i & MASK
          s += glFromQuat(glOut9, glA[k])[1]
        }
        return s
      },
    },
    {
      name: 'three makeRotationFromQuaternion (4×4)',
      run: (n) => {
        let s = 0
        for (let i = 0; i < n; i++) {
          const k = i & MASK
          s += thMat.makeRotationFromQuaternion(thA[k]).elements[1]
        }
        return s
      },
    },
  ],
  options,
)

compare(
  'rotation matrix → quaternion',
  [
    {
      name: 'ours fromMat3Into',
      run: (n) => {
        let s = 0
        for (let i = 0; i < n; i++) {
          const k = i & MASK
          s += fromMat3Into(out4, mats[k])[0]
        }
        return s
      },
    },
    {
      name: 'ours fromMat3',
      run: (n) => {
        let s = 0
        for (let i = 0; i < n; i++) {
          const k = i & MASK
          s += fromMat3(mats[k])[0]
        }
        return s
      },
    },
    {
      name: 'gl-matrix quat.fromMat3',
      run: (n) => {
        let s = 0
        for (let i = 0; i < n; i++) {
          const k = i & MASK
          s += glFromMat3(glOut4, glM[k])[3]
        }
        return s
      },
    },
    {
      name: 'three setFromRotationMatrix',
      run: (n) => {
        let s = 0
        for (let i = 0; i < n; i++) {
          const k = i & MASK
          s += thQ.setFromRotationMatrix(thM[k]).w
        }
        return s
      },
    },
  ],
  options,
)

compare(
  'slerp (shorter arc)',
  [
    {
      name: 'ours slerpInto',
      run: (n) => {
        let s = 0
        for (let i = 0; i < n; i++) {
          const k = i & MASK
          s += slerpInto(out4, qa[k], qb[k], ts[k])[0]
        }
        return s
      },
    },
    {
      name: 'ours slerp',
      run: (n) => {
        let s = 0
        for (let i = 0; i < n; i++) {
          const k = i & MASK
          s += slerp(qa[k], qb[k], ts[k])[0]
        }
        return s
      },
    },
    {
      name: 'gl-matrix quat.slerp',
      run: (n) => {
        let s = 0
        for (let i = 0; i < n; i++) {
          const k = i & MASK
          s += glSlerp(glOut4, glA[k], glB[k], ts[k])[3]
        }
        return s
      },
    },
    {
      name: 'three slerpQuaternions',
      run: (n) => {
        let s = 0
        for (let i = 0; i < n; i++) {
          const k = i & MASK
          s += thQ.slerpQuaternions(thA[k], thB[k], ts[k]).w
        }
        return s
      },
    },
  ],
  options,
)

compare(
  "Euler angles → quaternion (intrinsic 'xyz')",
  [
    {
      name: 'ours angles.toQuatInto',
      run: (n) => {
        let s = 0
        for (let i = 0; i < n; i++) {
          const k = i & MASK
          s += toQuatInto(out4, abcs[k], 'xyz', 'euler')[0]
        }
        return s
      },
    },
    {
      name: 'ours angles.toQuat',
      run: (n) => {
        let s = 0
        for (let i = 0; i < n; i++) {
          const k = i & MASK
          s += toQuat(abcs[k], 'xyz', 'euler')[0]
        }
        return s
      },
    },
    {
      name: 'gl-matrix quat.fromEuler (degrees)',
      run: (n) => {
        let s = 0
        for (let i = 0; i < n; i++) {
          const k = i & MASK
          const d = glDeg[k]
          s += glFromEuler(glOut4, d[0], d[1], d[2], 'xyz')[3]
        }
        return s
      },
    },
    {
      name: 'three setFromEuler',
      run: (n) => {
        let s = 0
        for (let i = 0; i < n; i++) {
          const k = i & MASK
          s += thQ.setFromEuler(thE[k]).w
        }
        return s
      },
    },
  ],
  options,
)

gl.glMatrix.setMatrixArrayType(previousArrayType as never)
