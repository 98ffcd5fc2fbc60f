/**
 * The moon simulation against the lecture's pseudocode run literally, frame by frame (written here with the math
 * core's rounding arithmetic and gl-matrix, not with the scene's kernels), against closed forms, and against the
 * digest's claims (DIGEST §1).
 */
import fc from 'fast-check'
import { describe, expect, it } from 'vitest'
import { orthonormalize } from '../../src/math'
import {
  createMoonMesh,
  ErrorHistory,
  MoonSimulation,
  orthonormalizeInPlace,
  type SimulationSettings,
} from '../../src/scenes/moon/model'
import { settings, small } from './fixtures'
import { DEG, literal, ry } from './literal'

const U = 2 ** -53 // float64's unit roundoff (Higham's u; tests/math/helpers.ts)
const U32 = 2 ** -24 // float32's
/**
 * Worst-case growth per frame of a rotated point (method (a), P′ = Rdy·P) and of the carried matrix (method (b),
 * R′ = R·Rdy), both at the moon's 5°/frame, first order in the unit roundoff u of the storage:
 * - Rdy's four non-trivial entries are within 1 ulp (< 2u·|entry|) of cos 5° and sin 5° (and the angle fl(5·DEG) within
 *   2u·5° of 5°): ‖ΔRdy‖₂ ≤ ‖ΔRdy‖_F ≤ 2u·√(2c² + 2s²) + 2u·5·DEG ≤ 2√2u + 0.18u.
 * - (a): each new coordinate is a 2-term sum c·x ± s·z (γ₂·(|c||x| + |s||z|) ≤ √2γ₂·|P|), so |ΔP| grows by
 *   ≤ (√2γ₂ + 2√2u + 0.18u)·|P| ≤ 5.9u·|P| a frame (rotations keep the earlier error's length).
 * - (b): ‖R·ΔRdy‖_F ≤ ‖ΔRdy‖_F, and the product's entries are 2-term sums (the zeros of Rdy add nothing) with
 *   |R||Rdy| ≤ 1 entrywise: ‖rounding‖_F ≤ 3γ₂. So ‖ΔR‖_F grows by ≤ 3γ₂ + 3.1u ≤ 9.2u a frame; the points R·P add
 *   γ₃·√3·|P| once.
 */
const A_PER_FRAME = 5.9
const B_PER_FRAME = 9.2
/** Mesh points are at most 1.2 from the origin (orbit radius 1, moon radius 0.2); errors are relative to r = 1. */
const P_MAX = 1.2
const moon = createMoonMesh()

/**
 * The three heaviest tests here (1000 float32 orbits, the periodicity search, 10⁷ 4-bit frames) took 0.8–1.0 s each on
 * a quiet 2-core machine and 1.1–1.3 s with a second test process on the other core (measured with vitest, issue 15);
 * a load average of 12 slows them ~4×, to ~5 s, right at vitest's 5 s default. 20 s is 3× over that and 15× over
 * their usual time.
 */
const HEAVY_TIMEOUT_MS = 20_000

describe('the moon mesh', () => {
  it('is a sphere of a few thousand points about (r, 0, 0), the centre first', () => {
    expect(moon.pointCount).toBe(2523)
    expect(Array.from(moon.points.slice(0, 3))).toEqual([1, 0, 0])
    for (let i = 1; i < moon.pointCount; i++) {
      const d = Math.hypot(moon.points[3 * i] - 1, moon.points[3 * i + 1], moon.points[3 * i + 2])
      // x = fl(1 + ρ cos φ) is within 1.2u, and x − 1 is exact (Sterbenz); y = 0.2 cos θ and ρ cos φ, ρ sin φ carry
      // ≤ 3u and 6u relative (1-ulp cos/sin, the products), on values ≤ 0.2; hypot adds 1 ulp (2u) of 0.2.
      expect(Math.abs(d - 0.2)).toBeLessThanOrEqual(1.2 * U + 6 * U * 0.2 + 2 * U * 0.2)
    }
  })

  it('has outward-facing triangles over every surface point', () => {
    const used = new Set<number>()
    const P = moon.points
    for (let t = 0; t < moon.triangles.length; t += 3) {
      const [i, j, k] = [moon.triangles[t], moon.triangles[t + 1], moon.triangles[t + 2]]
      ;[i, j, k].forEach((v) => used.add(v))
      const u = [P[3 * j] - P[3 * i], P[3 * j + 1] - P[3 * i + 1], P[3 * j + 2] - P[3 * i + 2]]
      const v = [P[3 * k] - P[3 * i], P[3 * k + 1] - P[3 * i + 1], P[3 * k + 2] - P[3 * i + 2]]
      const normal = [u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]]
      const out = [P[3 * i] - 1, P[3 * i + 1], P[3 * i + 2]]
      expect(normal[0] * out[0] + normal[1] * out[1] + normal[2] * out[2]).toBeGreaterThan(0)
    }
    expect(used.has(0)).toBe(false)
    expect(used.size).toBe(moon.pointCount - 1)
  })

  it('draws the same sphere over every second ring and point: outward, closed, a quarter of the triangles', () => {
    const P = moon.points
    const T = moon.drawnTriangles
    const used = new Set<number>()
    const edges = new Map<string, number>()
    for (let t = 0; t < T.length; t += 3) {
      const [i, j, k] = [T[t], T[t + 1], T[t + 2]]
      ;[i, j, k].forEach((v) => used.add(v))
      const u = [P[3 * j] - P[3 * i], P[3 * j + 1] - P[3 * i + 1], P[3 * j + 2] - P[3 * i + 2]]
      const v = [P[3 * k] - P[3 * i], P[3 * k + 1] - P[3 * i + 1], P[3 * k + 2] - P[3 * i + 2]]
      const normal = [u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]]
      const out = [P[3 * i] - 1, P[3 * i + 1], P[3 * i + 2]]
      expect(normal[0] * out[0] + normal[1] * out[1] + normal[2] * out[2]).toBeGreaterThan(0)
      for (const [a, b] of [
        [i, j],
        [j, k],
        [k, i],
      ])
        edges.set(`${a},${b}`, (edges.get(`${a},${b}`) ?? 0) + 1)
    }
    // Closed and consistently wound: every directed edge once, and its reverse once.
    for (const [edge, count] of edges) {
      expect(count).toBe(1)
      const [a, b] = edge.split(',')
      expect(edges.get(`${b},${a}`)).toBe(1)
    }
    // The default mesh: 36 rings of 72 points → 18 of 36 (17 rings of points between the poles).
    expect(used.size).toBe(2 + 17 * 36)
    for (const point of used) {
      if (point === 1 || point === moon.pointCount - 1) continue
      const ring = Math.floor((point - 2) / 72) + 1
      expect(ring % 2).toBe(0)
      expect(((point - 2) % 72) % 2).toBe(0)
    }
    // Two pole fans of 36 and 16 bands of 36 quads of two: 1224, against 2·72 + 34·72·2 = 5040 in the full mesh.
    expect(T.length / 3).toBe(2 * 36 + 16 * 36 * 2)
    expect(moon.triangles.length / 3).toBe(2 * 72 + 34 * 72 * 2)
  })
})

describe('the simulation equals the slides’ loops run frame by frame', () => {
  const check = (s: SimulationSettings, frames: number, chunks: number[]): void => {
    const sim = new MoonSimulation(s, small)
    // In several advances, each in small slices, as the scene runs it.
    for (const target of [...chunks.filter((c) => c < frames), frames]) {
      const job = sim.advance(target)
      while (!job.run(7));
    }
    const ref = literal(small, s, frames)
    expect(Array.from(sim.pointsA)).toEqual(ref.a)
    expect(Array.from(sim.matrixB)).toEqual(ref.R)
    expect(Array.from(sim.pointsB())).toEqual(ref.b)
    expect(Array.from(sim.pointsC())).toEqual(ref.c)
    expect(Array.from(sim.matrixD)).toEqual(Array.from(ref.D))
    expect(Array.from(sim.pointsD())).toEqual(Array.from(ref.d))
  }

  it('at 5°/frame in float64, float32 and 8 bits, past the point where (a) turns periodic', () => {
    check(settings(), 3000, [1, 100])
    check(settings({ precision: 'float32' }), 2000, [500])
    check(settings({ precision: 'bits', bits: 8 }), 20_000, [17, 1000])
    // The skipping along a stored cycle was used (otherwise this test would not test it).
    const sim = new MoonSimulation(settings({ precision: 'bits', bits: 8 }), small)
    sim.advanceNow(20_000)
    expect(sim.periodicity.a).not.toBeNull()
  })

  it('for random precisions, steps, lengths and repairs', () => {
    fc.assert(
      fc.property(
        fc.constantFrom<SimulationSettings['precision']>('float64', 'float32', 'bits'),
        fc.integer({ min: 4, max: 30 }),
        fc.constantFrom(5, 1, 7.5, 0.37, 30, 120),
        fc.integer({ min: 0, max: 1500 }),
        fc.constantFrom(0, 0, 1, 7, 64),
        fc.constantFrom<SimulationSettings['repairBy']>('rows', 'columns'),
        fc.integer({ min: 0, max: 1500 }),
        (kind, bits, step, frames, repairEvery, repairBy, chunk) => {
          check(settings({ precision: kind, bits, stepDegrees: step, repairEvery, repairBy }), frames, [
            chunk,
          ])
        },
      ),
      { numRuns: 40 },
    )
  })
})

describe('closed forms', () => {
  it('(c) at frame n is the exact rotation by n·5° (float64), also at frame 10⁷', () => {
    const sim = new MoonSimulation(settings(), small)
    for (const n of [0, 1, 18, 36, 71, 72, 1e7 + 18]) {
      sim.frame = n // (c) depends on n alone
      const c = sim.pointsC()
      const R = ry(((n * 5) % 360) * DEG)
      for (let i = 0; i < small.pointCount; i++) {
        const [x, y, z] = [small.points[3 * i], small.points[3 * i + 1], small.points[3 * i + 2]]
        // (c) builds the same Ry(((n·5) % 360)·DEG) with the same cos and sin and sums the same products (plus
        // 0·y, which adds nothing): bit for bit the closed form.
        expect(c[3 * i]).toBe(R[0] * x + R[2] * z)
        expect(c[3 * i + 1]).toBe(y)
        expect(c[3 * i + 2]).toBe(R[6] * x + R[8] * z)
      }
    }
    // 90° (18 frames) takes the centre (r, 0, 0) to (0, 0, −r).
    sim.frame = 18
    const c = sim.pointsC()
    // fl(90·DEG) is within 2u·(π/2) = πu of π/2, so cos of it is within πu of 0 and sin within 1 ulp (u below 1) of 1.
    expect(Math.abs(c[0])).toBeLessThanOrEqual(Math.PI * U)
    expect(Math.abs(c[2] + 1)).toBeLessThanOrEqual(U)
  })

  it('after one orbit (72 frames) every method is back at the start, up to its rounding', () => {
    const sim = new MoonSimulation(settings(), moon)
    sim.advanceNow(72)
    const m = sim.measure()
    // Worst-case linear growth over 72 frames (A_PER_FRAME, B_PER_FRAME); (c) at 360° mod 360 = 0 is the identity.
    expect(m.shape.a).toBeLessThanOrEqual(72 * A_PER_FRAME * U * P_MAX)
    expect(m.shape.b).toBeLessThanOrEqual((72 * B_PER_FRAME + 3 * Math.sqrt(3)) * U * P_MAX)
    expect(m.shape.c).toBe(0)
    // (d): gl-matrix computes in float64 and stores float32: each frame rounds R's entries (‖·‖_F ≤ √3·u₃₂) on
    // top of Rdy's float32 entries (≤ √3·u₃₂), and the points are stored once more (u₃₂).
    expect(m.shape.d).toBeLessThanOrEqual((72 * 2 * Math.sqrt(3) + 2) * U32 * P_MAX)
  })
})

describe('the digest’s claims (DIGEST §1)', () => {
  it('float64: (a) and (b) drift, with a radius error of the order of 1e-14 r (DIGEST §1)', () => {
    const sim = new MoonSimulation(settings(), moon)
    sim.advanceNow(7200) // 100 orbits; the iteration becomes periodic after 11 orbits, so this is also 1000 orbits
    const m = sim.measure()
    // The digest gives an order of magnitude ("of order 1e-14 of r"): within half a decade of it.
    for (const method of ['a', 'b'] as const) {
      expect(Math.abs(m.radius[method])).toBeGreaterThanOrEqual(10 ** -14.5)
      expect(Math.abs(m.radius[method])).toBeLessThan(10 ** -13.5)
    }
    // The shape and ‖RᵀR − I‖ within the worst-case linear growth over 7200 frames (A_PER_FRAME, B_PER_FRAME;
    // ‖RᵀR − I‖_F ≤ 2‖ΔR‖_F + ‖ΔR‖²_F, plus its own 3-term sums, γ₃ each, 9 of them), yet above one frame's rounding:
    // they drift.
    expect(m.shape.a).toBeLessThanOrEqual(7200 * A_PER_FRAME * U * P_MAX)
    expect(m.shape.b).toBeLessThanOrEqual((7200 * B_PER_FRAME + 3 * Math.sqrt(3)) * U * P_MAX)
    expect(m.shape.a).toBeGreaterThan(A_PER_FRAME * U * P_MAX)
    expect(m.orthonormality.b).toBeGreaterThan(B_PER_FRAME * U)
    const e = 7200 * B_PER_FRAME * U
    expect(m.orthonormality.b).toBeLessThanOrEqual(2 * e + e * e + 9 * 3 * U)
  })

  it(
    'float32 after 1000 orbits: measurable drift, ‖RᵀR − I‖ ~ 6e-4 and |P| − r ~ 2e-4 r for (a) and (b); (c) at rounding',
    () => {
      const sim = new MoonSimulation(settings({ precision: 'float32' }), moon)
      sim.advanceNow(72_000)
      const m = sim.measure()
      // The digest gives one significant digit: ‖RᵀR − I‖ ~ 6e-4 for (b), the centre off by about 2e-4 r for (a) and
      // for (b); so [5.5e-4, 6.5e-4) and [1.5e-4, 2.5e-4).
      expect(m.orthonormality.b).toBeGreaterThanOrEqual(5.5e-4)
      expect(m.orthonormality.b).toBeLessThan(6.5e-4)
      for (const method of ['a', 'b'] as const) {
        expect(Math.abs(m.radius[method])).toBeGreaterThanOrEqual(1.5e-4)
        expect(Math.abs(m.radius[method])).toBeLessThan(2.5e-4)
      }
      const u = 2 ** -24
      expect(m.shape.c).toBeLessThan(8 * u * 1.25)
    },
    HEAVY_TIMEOUT_MS,
  )

  it(
    'at 5°/frame the rounded iteration becomes periodic within 10–133 orbits, so the error stops growing',
    () => {
      for (const kind of ['float64', 'float32'] as const) {
        const sim = new MoonSimulation(settings({ precision: kind }), moon)
        sim.advanceNow(20_000)
        const period = sim.periodicity.b
        expect(period).not.toBeNull()
        const early = sim.measure().radius.b
        sim.advanceNow(20_000 + 100 * period!)
        expect(sim.measure().radius.b).toBe(early)
      }
      // (a)'s points are parked on their cycles only when that saves enough work, so the run must be long.
      const sim = new MoonSimulation(settings(), moon)
      sim.advanceNow(100_000)
      const period = sim.periodicity.a
      expect(period).not.toBeNull()
      expect(period! / 72).toBeGreaterThanOrEqual(10)
      expect(period! / 72).toBeLessThanOrEqual(133)
    },
    HEAVY_TIMEOUT_MS,
  )

  it('at 8 bits (a) and (b) drift far beyond rounding while (c) stays within it', () => {
    const sim = new MoonSimulation(settings({ precision: 'bits', bits: 8 }), moon)
    sim.advanceNow(720)
    const m = sim.measure()
    const u = 2 ** -9
    expect(m.shape.a).toBeGreaterThan(20 * u)
    expect(m.shape.b).toBeGreaterThan(20 * u)
    expect(m.shape.c).toBeLessThan(8 * u * 1.25)
    expect(Math.abs(m.radius.c)).toBeLessThan(4 * u)
  })
})

describe('repair', () => {
  it('the local orthonormalization equals the math core’s, bit for bit, on rows and on columns', () => {
    fc.assert(
      fc.property(
        fc.array(fc.double({ min: -1, max: 1, noNaN: true }), { minLength: 9, maxLength: 9 }),
        (noise) => {
          const m = ry(0.3).map((v, i) => v + 0.05 * noise[i])
          for (const by of ['rows', 'columns'] as const) {
            const mine = Float64Array.from(m)
            expect(orthonormalizeInPlace(mine, by)).toBe(true)
            expect(Array.from(mine)).toEqual(orthonormalize(m, { by }))
          }
        },
      ),
    )
    const zero = Float64Array.from([0, 0, 0, 0, 1, 0, 0, 0, 1])
    expect(orthonormalizeInPlace(zero, 'rows')).toBe(false)
    expect(Array.from(zero)).toEqual([0, 0, 0, 0, 1, 0, 0, 0, 1])
    expect(orthonormalizeInPlace(Float64Array.from([NaN, 0, 0, 0, 1, 0, 0, 0, 1]), 'rows')).toBe(false)
  })

  it('brings ‖RᵀR − I‖ down to rounding level and keeps (a) on its sphere', () => {
    const bits = 10
    const u = 2 ** -(bits + 1)
    const drifting = new MoonSimulation(settings({ precision: 'bits', bits }), moon)
    drifting.advanceNow(700)
    const repaired = new MoonSimulation(settings({ precision: 'bits', bits, repairEvery: 10 }), moon)
    repaired.advanceNow(700)
    const before = drifting.measure()
    const after = repaired.measure()
    expect(before.orthonormality.b).toBeGreaterThan(50 * u)
    expect(after.orthonormality.b).toBeLessThan(6 * u)
    expect(Math.abs(after.determinant.b - 1)).toBeLessThan(6 * u)
    expect(Math.abs(after.radius.a)).toBeLessThan(4 * u)
    expect(Math.abs(before.radius.a)).toBeGreaterThan(10 * u)
  })
})

describe('long runs', () => {
  it(
    '4 bits for 10⁷ frames: finite values or a reported overflow, never a silent NaN',
    () => {
      const sim = new MoonSimulation(settings({ precision: 'bits', bits: 4 }), createMoonMesh(1, 0.2, 3, 4))
      const job = sim.advance(1e7)
      let slices = 0
      while (!job.run(200_000)) slices++
      expect(slices).toBeGreaterThan(10) // it was cut into slices, so the page can stay responsive
      expect(sim.frame).toBe(1e7)
      const m = sim.measure()
      for (const method of ['a', 'b'] as const) {
        const finite = Number.isFinite(m.shape[method])
        expect(finite || (sim.overflow[method] !== null && sim.overflow[method]! < 1e7)).toBe(true)
      }
      expect(Number.isFinite(m.shape.c)).toBe(true)
      expect(Number.isFinite(m.shape.d)).toBe(true)
    },
    HEAVY_TIMEOUT_MS,
  )

  it('the history stays bounded, on multiples of a power-of-two stride, in order', () => {
    const history = new ErrorHistory(64)
    const row = new Float64Array(10)
    for (const last of [10, 100, 1000, 123_457]) {
      const stride = history.prepare(last)
      const from = history.length ? history.frames[history.length - 1] : 0
      for (let f = Math.ceil((from + 1) / stride) * stride; f <= last; f += stride)
        history.push(f, row.fill(f))
      expect(history.length).toBeLessThanOrEqual(64)
      expect(Math.log2(history.stride) % 1).toBe(0)
      for (let i = 0; i < history.length; i++) {
        expect(history.frames[i] % history.stride).toBe(0)
        if (i > 0) expect(history.frames[i]).toBeGreaterThan(history.frames[i - 1])
        expect(history.values[3][i]).toBe(history.frames[i])
      }
      expect(history.frames[history.length - 1]).toBeGreaterThan(last - 2 * history.stride)
    }
  })

  it('a cancelled advance leaves the simulation as it was', () => {
    const sim = new MoonSimulation(settings({ precision: 'float32' }), small)
    sim.advanceNow(100)
    const before = Array.from(sim.pointsA)
    const job = sim.advance(100_000)
    job.run(1000) // then dropped
    expect(sim.frame).toBe(100)
    expect(Array.from(sim.pointsA)).toEqual(before)
  })
})
