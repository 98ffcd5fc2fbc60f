/**
 * The cheaper drawing of src/render: sphereGrid (a sphere's meridians and parallels only) and bakeLambert (Lambert
 * shading of flat faces baked into vertex colours).
 */
import { describe, expect, it } from 'vitest'
import {
  AmbientLight,
  BoxGeometry,
  DirectionalLight,
  EdgesGeometry,
  Float32BufferAttribute,
  SphereGeometry,
  Vector3,
  WireframeGeometry,
} from 'three'
import { bakeLambert, lightsOf } from '../../src/render/bake-lambert'
import { sphereGrid } from '../../src/render/sphere-grid'

describe('sphereGrid', () => {
  for (const [w, h] of [
    [24, 12],
    [18, 9],
  ] as const) {
    it(`${w} × ${h}: w meridians of h segments and h − 1 parallels of w, nothing else`, () => {
      const grid = sphereGrid(1, w, h)
      const position = grid.getAttribute('position')
      const segments = position.count / 2
      expect(segments).toBe(w * h + (h - 1) * w)
      // Each segment joins two neighbours of the lattice: the same longitude (a meridian; a pole has every
      // longitude) and adjacent latitudes, or the same latitude and adjacent longitudes.
      const a = new Vector3()
      const b = new Vector3()
      const latitudeStep = Math.PI / h
      const longitudeStep = (2 * Math.PI) / w
      // A classification, not an error bound: is an angle a multiple of the step? The stored points are float32
      // (2⁻²⁴ relative), which moves acos(y) by at most 2⁻²⁴/sin(latitude) ≤ 2.3e-7 rad on the rings nearest the
      // poles (sin ≥ sin 15°), and atan2 by less; a point off the lattice is at least half a step (≥ 0.13 rad)
      // away. Any threshold between the two gives the same verdict; 1e-5 rad sits well inside.
      const onLattice = (angle: number, step: number): boolean =>
        Math.abs(angle / step - Math.round(angle / step)) * step < 1e-5
      for (let i = 0; i < position.count; i += 2) {
        a.fromBufferAttribute(position, i)
        b.fromBufferAttribute(position, i + 1)
        const latA = Math.acos(Math.max(-1, Math.min(1, a.y)))
        const latB = Math.acos(Math.max(-1, Math.min(1, b.y)))
        expect(onLattice(latA, latitudeStep) && onLattice(latB, latitudeStep)).toBe(true)
        const pole = latA < 1e-5 || latB < 1e-5 || Math.PI - latA < 1e-5 || Math.PI - latB < 1e-5
        const lonA = Math.atan2(a.z, a.x)
        const lonB = Math.atan2(b.z, b.x)
        const sameLongitude = pole || onLattice(Math.abs(lonA - lonB), 2 * Math.PI)
        const sameLatitude = Math.abs(latA - latB) < 1e-5
        if (sameLatitude) expect(onLattice(Math.abs(lonA - lonB), longitudeStep)).toBe(true)
        else {
          expect(sameLongitude).toBe(true)
          expect(Math.round(Math.abs(latA - latB) / latitudeStep)).toBe(1)
        }
      }
    })
  }

  // A segment as its two ends rounded to 1e-6 (the points are float32 of values ≤ 1.7: 2⁻²³·1.7 ≈ 2e-7 apart at most
  // between two roundings of one point, and distinct lattice points are ≥ 0.2 apart), ends sorted; `s` counts segments.
  const segmentKey = (p: ArrayLike<number>, s: number): string => {
    const end = (k: number): string =>
      [p[k], p[k + 1], p[k + 2]].map((v) => (Math.round(v * 1e6) / 1e6 + 0).toFixed(6)).join(',')
    return [end(6 * s), end(6 * s + 3)].sort().join(' ')
  }
  const segmentKeys = (p: ArrayLike<number>): string[] =>
    Array.from({ length: p.length / 6 }, (_, s) => segmentKey(p, s)).sort()

  // The oracle: three's EdgesGeometry of the same SphereGeometry keeps exactly the grid lines (a quad of the UV
  // sphere is planar, so its diagonal turns by 0° up to rounding, ~1e-7 rad; a grid line turns by ≥ 1.96° for
  // w ≤ 24, h ≤ 12), at a threshold between the two (0.5°). The two must hold the same segments.
  for (const [w, h] of [
    [24, 12],
    [18, 9],
  ] as const) {
    it(`${w} × ${h}: the same segments as three's EdgesGeometry of SphereGeometry(r, ${w}, ${h})`, () => {
      const radius = 1.7
      const ours = segmentKeys(sphereGrid(radius, w, h).getAttribute('position').array)
      const sphere = new SphereGeometry(radius, w, h)
      const theirs = segmentKeys(new EdgesGeometry(sphere, 0.5).getAttribute('position').array)
      expect(ours).toEqual(theirs)
    })
  }

  // Every other line (lineEvery 2): the oracle is again three's EdgesGeometry of SphereGeometry(r, 24, 12),
  // kept where a segment lies on an even meridian or an even parallel. Its points are put on the lattice by
  // their own angles, three's parametrization inverted: colatitude θ = acos(y/r), longitude φ = atan2(z, −x)
  // (SphereGeometry puts a point at (−r·cos φ·sin θ, r·cos θ, r·sin φ·sin θ)). Both steps are 15° (0.26 rad),
  // π/12 and 2π/24. On the rings (sin θ ≥ sin 15°) float32 points of values ≤ 1.7 move the angles by at most
  // 2.3e-7 rad; at a pole y/r rounds to ±1 (clamped, so θ is exact) and its longitude is not used. Rounding
  // to the nearest step cannot pick a wrong line.
  it('24 × 12, every other line: the segments of the full grid on even meridians and parallels, nothing else', () => {
    const radius = 1.7
    const colatitudeStep = Math.PI / 12
    const longitudeStep = (2 * Math.PI) / 24
    const lattice = (p: ArrayLike<number>, k: number): { j: number; i: number } => {
      const theta = Math.acos(Math.max(-1, Math.min(1, p[k + 1] / radius)))
      const phi = Math.atan2(p[k + 2], -p[k])
      return { j: Math.round(theta / colatitudeStep), i: ((Math.round(phi / longitudeStep) % 24) + 24) % 24 }
    }
    const all = new EdgesGeometry(new SphereGeometry(radius, 24, 12), 0.5).getAttribute('position').array
    const expected: string[] = []
    for (let s = 0; s < all.length / 6; s++) {
      const a = lattice(all, 6 * s)
      const b = lattice(all, 6 * s + 3)
      // A parallel's segment keeps its colatitude; a meridian's changes it, and its longitude is the non-pole end's.
      const onEven = a.j === b.j ? a.j % 2 === 0 : (a.j === 0 || a.j === 12 ? b : a).i % 2 === 0
      if (onEven) expected.push(segmentKey(all, s))
    }
    const ours = segmentKeys(sphereGrid(radius, 24, 12, 2).getAttribute('position').array)
    expect(ours).toEqual(expected.sort())
    // 12 meridians of 12 segments and 5 parallels of 24: under half of the 552 segments of the full grid.
    expect(ours.length).toBe(12 * 12 + 5 * 24)
  })

  it('refuses a lineEvery that is not a whole number dividing both segment counts', () => {
    // 5 divides neither 24 nor 12; 8 divides 24 but not 12 (its one parallel, at 120°, would not be evenly spaced from the poles).
    for (const lineEvery of [0, -2, 1.5, 5, 8, Number.NaN, Number.POSITIVE_INFINITY])
      expect(() => sphereGrid(1, 24, 12, lineEvery), String(lineEvery)).toThrow(RangeError)
    expect(sphereGrid(1, 24, 12, 3).getAttribute('position').count / 2).toBe(8 * 12 + 3 * 24)
  })

  it('has fewer segments than the wireframe it replaces (24 × 12: the quads’ diagonals are gone)', () => {
    const wireframe = new WireframeGeometry(new SphereGeometry(1, 24, 12)).getAttribute('position').count / 2
    const grid = sphereGrid(1, 24, 12).getAttribute('position').count / 2
    // Every quad away from the poles had one diagonal: (h − 2)·w of them.
    expect(wireframe - grid).toBeGreaterThanOrEqual((12 - 2) * 24)
  })
})

describe('bakeLambert', () => {
  // The stage's lights (src/render/stage.ts): ambient 1.2, sun 2.2 from (3, 5, 4), fill 0.8 from (−4, −2, −3).
  const ambient = new AmbientLight(0xffffff, 1.2)
  const sun = new DirectionalLight(0xffffff, 2.2)
  sun.position.set(3, 5, 4)
  const fill = new DirectionalLight(0xffffff, 0.8)
  fill.position.set(-4, -2, -3)
  const lights = lightsOf([ambient, sun, fill])

  it('gives each face of a box c/π · (ambient + Σ max(0, n·l) E), worked by hand', () => {
    const box = bakeLambert(new BoxGeometry(), lights)
    const color = box.getAttribute('color')
    const normal = box.getAttribute('normal')
    // n · l for the six face normals, from l = (3, 5, 4)/√50 and (−4, −2, −3)/√29.
    const s50 = Math.sqrt(50)
    const s29 = Math.sqrt(29)
    const expected = (n: Vector3): number =>
      (1.2 +
        2.2 * Math.max(0, (3 * n.x + 5 * n.y + 4 * n.z) / s50) +
        0.8 * Math.max(0, (-4 * n.x - 2 * n.y - 3 * n.z) / s29)) /
      Math.PI
    const n = new Vector3()
    for (let i = 0; i < color.count; i++) {
      n.fromBufferAttribute(normal, i)
      const value = expected(n)
      // The bake's float64 arithmetic (normalize, three dot products and sums, a product and a quotient: under 20
      // operations, γ₂₀ < 20·2⁻⁵³ relative) is far below the float32 storage's half-ulp, 2⁻²⁴ relative; the
      // expected value's own float64 rounding is of the bake's size.
      const bound = value * (2 ** -24 + 40 * 2 ** -53)
      expect(Math.abs(color.getX(i) - value)).toBeLessThanOrEqual(bound)
      expect(Math.abs(color.getY(i) - value)).toBeLessThanOrEqual(bound)
      expect(Math.abs(color.getZ(i) - value)).toBeLessThanOrEqual(bound)
    }
  })

  it('multiplies an existing vertex colour', () => {
    const white = bakeLambert(new BoxGeometry(), lights).getAttribute('color')
    const painted = new BoxGeometry()
    const count = painted.getAttribute('position').count
    painted.setAttribute('color', new Float32BufferAttribute(new Float32Array(count * 3).fill(0.5), 3))
    const baked = bakeLambert(painted, lights).getAttribute('color')
    // 0.5·x is exact in binary, and float32(0.5·x) = 0.5·float32(x) away from underflow.
    for (let i = 0; i < count; i++) expect(baked.getX(i)).toBe(0.5 * white.getX(i))
  })
})
