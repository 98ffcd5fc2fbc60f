/**
 * Corners of the math core that the mutation run (docs/mutation.md) found untested: inputs at the ends of the
 * float64 range, ties and branches of documented choices, and the length of what an `…Into` function writes.
 * Each expected value is a closed form, an exact rational, or the documented choice written out by hand.
 */
import fc from 'fast-check'
import { describe, expect, it } from 'vitest'
import { angles, axisAngle, orthonormalize, precision, quat, vec3 } from '../../src/math'
import { PARALLEL_TOLERANCE } from '../../src/math/orthonormalize'
import { U, axisArb, fromMat3Bound, measured, real } from './helpers'

const MIN = Number.MIN_VALUE // 2⁻¹⁰⁷⁴, the smallest subnormal

describe('axisAngle.fromQuat at the ends of the float64 range', () => {
  it('a quaternion of size 1e100 with zero components: 2·atan2(2, 1) about x', () => {
    // |v| = 2e100 and s = 1e100 are exact, so the angle is 2·atan2(2e100, 1e100) = 2·atan(2); fdlibm's atan2 is
    // within 1 ulp and atan(2) ∈ [1, 2) has ulp 2⁻⁵², doubled (exactly) to 2⁻⁵¹: 2 ulps of the result are 2⁻⁵⁰.
    const r = axisAngle.fromQuat([1e100, 2e100, 0, 0])
    expect(r.axis).toEqual([1, 0, 0])
    expect(Math.abs(r.angle - 2 * Math.atan(2))).toBeLessThanOrEqual(2 ** -50)
  })
  it('a subnormal quaternion keeps its angle and axis, for each axis (3·2⁻¹⁰⁷⁴ and 4·2⁻¹⁰⁷⁴: 2·atan2(4, 3))', () => {
    // The exact power-of-two rescale keeps the ratio 4 : 3, so the angle is 2·atan2(4, 3) within atan2's ulp
    // (2·atan2(4, 3) ≈ 1.85 ∈ [1, 2): ulp 2⁻⁵², one ulp of atan2 doubled, plus the rounding of the reference: 2⁻⁵⁰).
    for (let axis = 0; axis < 3; axis++) {
      const q = [3 * MIN, 0, 0, 0]
      q[1 + axis] = 4 * MIN
      const r = axisAngle.fromQuat(q)
      const e = [0, 0, 0]
      e[axis] = 1
      expect(r.axis).toEqual(e)
      expect(Math.abs(r.angle - 2 * Math.atan2(4, 3))).toBeLessThanOrEqual(2 ** -50)
    }
  })
})

describe('axisAngle.interpolate', () => {
  it('with axes of any length: the same turn as with their unit vectors (in the plane, kφ from A1)', () => {
    // interpolate normalizes each axis as v/hypot(v), bit for bit what vec3.normalize does for these sizes, so the
    // unit axes below are the ones it works with, and the bounds measured for unit axes (basics.test.ts) apply.
    const angleOf = (u: ArrayLike<number>, v: ArrayLike<number>) =>
      Math.atan2(vec3.length(vec3.cross(u, v)), vec3.dot(u, v))
    fc.assert(
      fc.property(axisArb, axisArb, real(0.01, 100), real(0.01, 100), real(0, 1), (d1, d2, l1, l2, k) => {
        const A1 = vec3.scale(d1, l1),
          A2 = vec3.scale(d2, l2)
        const a1 = vec3.normalize(A1),
          a2 = vec3.normalize(A2)
        const phi = angleOf(a1, a2)
        fc.pre(phi > 1e-3 && phi < Math.PI - 1e-3)
        const r = axisAngle.interpolate(A1, 0.2, A2, 1.4, k)
        expect(Math.abs(vec3.dot(r.axis, vec3.cross(a1, a2)))).toBeLessThanOrEqual(
          measured('interpolatePlane'),
        )
        expect(Math.abs(angleOf(r.axis, a1) - k * phi)).toBeLessThanOrEqual(measured('interpolateTurn'))
      }),
    )
  })
  it('parallel axes: the axis stays put, exactly the first axis normalized (not a rotated copy of it)', () => {
    // A direction whose rounded unit vector has length 1 + 2⁻⁵², so that anything done to it on the way shows.
    const A = [1 / 7, 1 / 3, 9]
    const r = axisAngle.interpolate(A, 0.5, vec3.scale(A, 2), 1.5, 0.25)
    expect(r.axis).toEqual(vec3.normalize(A))
    expect(r.angle).toBe(0.75)
  })
  it('opposite axes: B = Â1 × e with e the coordinate axis least aligned with A1 (on a tie, the first of x, y, z)', () => {
    // Halfway (k = ½, φ = π) the axis is B̂ × Â1 = (Â1 × e) × Â1 / |Â1 × e| = (e − (e·Â1) Â1) / |…|.
    // Error: the reference has a dot product (γ₃), a scaled difference (2u) and a normalization (3u); the code a
    // normalization of each axis and of B (3u each), two cross products (γ₂ each, on unit vectors) and
    // cos(fl(π)/2) ≈ 6.1e-17 < u in front of Â1: about 17u in all, 32u with a margin of two.
    const cases: [number[], number][] = [
      [[1, 2, 3], 0],
      [[2, 1, 3], 1],
      [[3, 2, 1], 2],
      [[2, 3, 1], 2],
      [[-1, 1, 2], 0], // |x| = |y|: x
      [[1, 2, -1], 0], // |x| = |z|: x
      [[2, 1, -1], 1], // |y| = |z|: y
    ]
    for (const [A, least] of cases) {
      const a = vec3.normalize(A)
      const e = [0, 0, 0]
      e[least] = 1
      const want = vec3.normalize(vec3.sub(e, vec3.scale(a, vec3.dot(e, a))))
      const r = axisAngle.interpolate(A, 1, vec3.scale(A, -1), 1, 0.5)
      for (let i = 0; i < 3; i++) expect(Math.abs(r.axis[i] - want[i])).toBeLessThanOrEqual(32 * U)
    }
  })
})

describe('axisAngle.toSpherical at the poles', () => {
  it('longitude 0 whatever the signs of the zero x and z (atan2(−0, −0) would be −π)', () => {
    for (const [x, z] of [
      [0, 0],
      [-0, 0],
      [0, -0],
      [-0, -0],
    ]) {
      for (const y of [1, -2]) {
        const s = axisAngle.toSpherical([x, y, z])
        expect(s.longitude).toBe(0)
        expect(s.latitude).toBe((Math.sign(y) * Math.PI) / 2)
      }
    }
  })
})

describe('vec3.normalize of a huge vector with zero components', () => {
  it('[1e300, 0, 0] → [1, 0, 0] (no rescale that would overflow)', () => {
    expect(vec3.normalize([1e300, 0, 0])).toEqual([1, 0, 0])
    expect(vec3.normalize([0, -1e300, 0])).toEqual([0, -1, 0])
  })
})

describe('precision at the edges of its paths', () => {
  it('powers of two are representable at every precision, 2⁹⁶⁰ (where the overflow guard starts) included', () => {
    for (let bits = precision.MIN_BITS; bits <= precision.MAX_BITS; bits++) {
      const round = precision.makeRounder(bits)
      for (const x of [2 ** 960, -(2 ** 960), 2 ** 1000, 2 ** -960]) {
        expect(precision.roundToBits(x, bits)).toBe(x)
        expect(round(x)).toBe(x)
      }
    }
  })
  it('spacing just below a power of two, where log2 rounds up to the next integer: 2^(k−1−bits)', () => {
    // x = 2^k(1 − 2⁻⁵³) lies in [2^(k−1), 2^k), so its gap is 2^(k−1−bits); log2(x) = k − 1.6e-16 rounds to k.
    for (const k of [3, 10, 100, -100, 1000]) {
      const x = 2 ** k * (1 - 2 ** -53)
      expect(x).toBeLessThan(2 ** k)
      for (const bits of [52, 23, 10]) expect(precision.spacing(x, bits)).toBe(2 ** (k - 1 - bits))
    }
  })
  it('roundArrayInto, multiplyMat3Into and applyMat3Into write exactly their entries into a plain array', () => {
    const double = (x: number) => 2 * x
    expect(precision.roundArrayInto([7, 7, 7], [1, -2, 3], double)).toEqual([2, -4, 6])
    // [1 2 3; 4 5 6; 7 8 9]·[9 8 7; 6 5 4; 3 2 1] and ·[1, 2, 3], by hand, exact in float64
    const A = [1, 2, 3, 4, 5, 6, 7, 8, 9],
      B = [9, 8, 7, 6, 5, 4, 3, 2, 1]
    const id = (x: number) => x
    expect(precision.multiplyMat3Into(new Array<number>(9).fill(0), A, B, id)).toEqual([
      30, 24, 18, 84, 69, 54, 138, 114, 90,
    ])
    expect(precision.applyMat3Into([0, 0, 0], A, [1, 2, 3], id)).toEqual([14, 32, 50])
    expect(precision.applyMat3Into([0, 0, 0], A, [1, 2, 3], Math.fround)).toEqual([14, 32, 50])
  })
})

describe('vec3.create and vec3.scale', () => {
  it('create: [0, 0, 0] by default, else [x, y, z]', () => {
    expect(vec3.create()).toEqual([0, 0, 0])
    expect(vec3.create(1.5, -2, 3)).toEqual([1.5, -2, 3])
  })
  it('scale: λ times each component (integers, exact)', () => {
    expect(vec3.scale([2, -3, 5], 3)).toEqual([6, -9, 15])
  })
})

describe('quat at |q|² = 2⁻¹⁰²² exactly, the smallest it takes', () => {
  it('[2⁻⁵¹¹, 0, 0, 0] is accepted: |q|² is 2⁻¹⁰²² exactly, a normal number', () => {
    const q = [2 ** -511, 0, 0, 0]
    expect(quat.normalizeInto([0, 0, 0, 0], q)).toEqual([1, 0, 0, 0])
    expect(quat.inverse(q)).toEqual([2 ** 511, -0, -0, -0])
    expect(quat.toMat3Into(new Array<number>(9).fill(7), q)).toEqual([1, 0, 0, 0, 1, 0, 0, 0, 1])
  })
})

describe('quat.fromMat3 at 180° with a tie of opposite signs: the first of x, y, z is the positive one', () => {
  // R = 2nnᵀ − I for a unit n of thirds, written in ninths: the rotation by π about n, whose quaternion is ±[0, n].
  // Two components of n tie in size with opposite signs; the first of them (in x, y, z order) comes out positive.
  // Tolerance as in conventions.test.ts: entries within u of R (a ninth rounded, less 1 exactly), so fromMat3Bound(u),
  // and the reference thirds round by u/2.
  const tol = fromMat3Bound(U) + U / 2
  const rotationByPiAbout = (n: number[]) =>
    [0, 1, 2].flatMap((r) => [0, 1, 2].map((c) => (2 * n[r] * n[c]) / 9 - (r === c ? 1 : 0)))
  const cases: [string, number[]][] = [
    ['x and y tie: n = (2, −2, 1)/3', [2, -2, 1]],
    ['x and z tie: n = (2, −1, −2)/3', [2, -1, -2]],
    ['y and z tie: n = (1, 2, −2)/3', [1, 2, -2]],
  ]
  for (const [name, n] of cases) {
    it(name, () => {
      const q = quat.fromMat3(rotationByPiAbout(n))
      expect(q[0]).toBe(0)
      for (let i = 0; i < 3; i++) expect(Math.abs(q[1 + i] - n[i] / 3)).toBeLessThanOrEqual(tol)
    })
  }
})

describe('quat.slerp with inputs that are not unit', () => {
  it('scaling a and b by powers of two changes no bit of the result (their directions are used)', () => {
    // a and b have |q|² = 1 exactly; 2a and 4b have |q|² = 4 and 16, whose square roots are exact, so normalizing
    // them gives a and b back exactly. a·b = ½ (not orthogonal), and every component is non-zero.
    const a = [0.5, 0.5, 0.5, 0.5],
      b = [0.5, -0.5, 0.5, 0.5]
    for (const t of [0, 0.25, 0.5, 0.8, 1]) {
      const want = quat.slerp(a, b, t)
      expect(quat.slerp([1, 1, 1, 1], [2, -2, 2, 2], t)).toEqual(want)
      expect(quat.slerp([1, 1, 1, 1], b, t)).toEqual(want)
      expect(quat.slerp(a, [2, -2, 2, 2], t)).toEqual(want)
      expect(quat.slerp(a, [0.125, -0.125, 0.125, 0.125], t)).toEqual(want)
    }
  })
  it('and the path is the closed form: [cos, sin] of tθ in the plane of a and b, θ = 60°', () => {
    // cos θ = a·b = ½, so θ = π/3 and q(t) = (sin((1 − t)θ) a + sin(tθ) b) / sin θ. Both sides are a few roundings of
    // numbers ≤ 1 divided by sin θ ≈ 0.87: 16u covers them (the code's measured bound is 10u; the reference's is
    // two sines, a division and a sum, under 6u).
    const a = [0.5, 0.5, 0.5, 0.5],
      b = [0.5, -0.5, 0.5, 0.5]
    const theta = Math.PI / 3
    for (const t of [0.25, 0.5, 0.8]) {
      const wa = Math.sin((1 - t) * theta) / Math.sin(theta),
        wb = Math.sin(t * theta) / Math.sin(theta)
      const got = quat.slerp([1, 1, 1, 1], [2, -2, 2, 2], t)
      for (let i = 0; i < 4; i++)
        expect(Math.abs(got[i] - (wa * a[i] + wb * b[i]))).toBeLessThanOrEqual(16 * U)
    }
  })
})

describe('quat.nlerp picks the hemisphere by the sign of a·b', () => {
  const a = [0.5, 0.5, 0.5, 0.5]
  it('a·b < 0 from a single large component of b (each component in turn): b is flipped', () => {
    // b = (1, 1, 1, 1) with one entry set to −9: a·b = −3/√84 < 0, so the midpoint is along â − b̂.
    // Error: b̂ (3u), the difference (u), the blend (2u) and the normalization (3u) on each side, for vectors of
    // length ≥ 1: 16u with a margin.
    for (let i = 1; i < 4; i++) {
      const b = [1, 1, 1, 1]
      b[i] = -9
      const bn = b.map((x) => x / Math.sqrt(84))
      const d = a.map((x, k) => x - bn[k])
      const len = Math.hypot(...d)
      const got = quat.nlerp(a, b, 0.5)
      for (let k = 0; k < 4; k++) expect(Math.abs(got[k] - d[k] / len)).toBeLessThanOrEqual(16 * U)
    }
  })
  it('a·b = 0 exactly: no flip (the flip is for a·b < 0 only), the midpoint is (a + b)/√2', () => {
    const got = quat.nlerp(a, [0.5, -0.5, 0.5, -0.5], 0.5)
    // a + b = [1, 0, 1, 0]: halved and normalized, √½ twice; √½ itself rounds by u/2, the code's blend by 3u at most.
    for (const [k, want] of [Math.SQRT1_2, 0, Math.SQRT1_2, 0].entries())
      expect(Math.abs(got[k] - want)).toBeLessThanOrEqual(4 * U)
  })
})

describe('angles at exactly GIMBAL_LOCK_EPSILON from the lock: not locked (the lock is strictly below it)', () => {
  const eps = angles.GIMBAL_LOCK_EPSILON
  it('gimbalLock: distance ε is not locked, the next double below is', () => {
    expect(angles.gimbalLock([0, eps, 0], 'zxz', 'euler')).toEqual({
      distance: eps,
      nearest: 0,
      locked: false,
    })
    const below = eps * (1 - 2 ** -53)
    expect(angles.gimbalLock([0, below, 0], 'zxz', 'euler').locked).toBe(true)
  })
  it('fromMat3: with cos b (Tait–Bryan) or sin b (proper) exactly ε, c is read from the matrix, not set to 0', () => {
    // ε·(cos ½, sin ½) rounded has hypot exactly ε (checked). For Euler x-y-z row 0 of R is cos b·[cos c, −sin c, ·]
    // (R = Rx(a)Ry(b)Rz(c)), so c = atan2(sin c, cos c) of those two entries; for Euler z-x-z row 2 is
    // sin b·[sin c, cos c, ·]. The entries are ε·cos ½ and ε·sin ½ rounded (relative u each), atan2 adds an ulp:
    // c within 4u of ½.
    const c0 = 0.5
    const p = eps * Math.cos(c0),
      q = eps * Math.sin(c0)
    expect(Math.hypot(p, q)).toBe(eps)
    const tb = angles.toMat3([0.3, Math.PI / 2 - eps, c0], 'xyz', 'euler')
    tb[0] = p
    tb[1] = -q
    expect(Math.abs(angles.fromMat3(tb, 'xyz', 'euler')[2] - c0)).toBeLessThanOrEqual(4 * U)
    const proper = angles.toMat3([0.3, eps, c0], 'zxz', 'euler')
    proper[6] = q
    proper[7] = p
    expect(Math.abs(angles.fromMat3(proper, 'zxz', 'euler')[2] - c0)).toBeLessThanOrEqual(4 * U)
  })
})

describe('orthonormalize at exactly PARALLEL_TOLERANCE', () => {
  it('a residual of exactly 8ε of the lengths counts as parallel; one ulp more does not', () => {
    // Row 1 = x, row 2 = (1, y, 0) with y = 8ε = 2⁻⁴⁹: row 1 × row 2 = (0, 0, y), |row 2| = hypot(1, 2⁻⁴⁹) = 1
    // (rounded: 2⁻⁹⁹ is below half an ulp of 1), so the residual is exactly PARALLEL_TOLERANCE times the lengths.
    const y = PARALLEL_TOLERANCE
    expect(y).toBe(2 ** -49)
    for (const method of ['lecture', 'gram-schmidt'] as const) {
      expect(() => orthonormalize([1, 0, 0, 1, y, 0, 0, 0, 1], { method })).toThrow(/parallel/)
      const m = orthonormalize([1, 0, 0, 1, y * (1 + 2 ** -52), 0, 0, 0, 1], { method })
      expect(m).toEqual([1, 0, 0, 0, 1, 0, 0, 0, 1])
    }
  })
})
