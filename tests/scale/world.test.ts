import { describe, expect, it } from 'vitest'
import { AmbientLight, Color } from 'three'
import { lightsOf } from '../../src/render/bake-lambert'
import { AIRCRAFT_COLORS } from '../../src/render/aircraft'
import { createAirport, grass } from '../../src/scenes/scale/world'

/**
 * The grass: the 4 km square of the world, with holes under the apron (box 120 × 60 m centred at (0, −10)) and the
 * runway (2000 × 45 m centred at (0, −75)), 5 m inside their edges. The expected figures come from that layout, not
 * from the code. Every coordinate is a multiple of 0.5 m below 2^12, so float32 holds it exactly and the areas below
 * (sums of at most a few thousand multiples of 0.125 m², under 2^53 · 0.125) are exact in float64: equality, no tolerance.
 */
const SQUARE = 4000
const APRON_HOLE = { x0: -55, x1: 55, z0: -35, z1: 15 }
const RUNWAY_HOLE = { x0: -995, x1: 995, z0: -92.5, z1: -57.5 }
const HOLES = [APRON_HOLE, RUNWAY_HOLE]

function triangles(): number[][] {
  const p = grass(0x00ff00).getAttribute('position').array as Float32Array
  const out: number[][] = []
  for (let i = 0; i < p.length; i += 9) out.push([...p.slice(i, i + 9)])
  return out
}

/** Twice the signed area of the triangle seen from above (+y down onto the x–z plane), positive if it faces up. */
const upArea2 = (t: number[]): number => (t[5] - t[2]) * (t[6] - t[0]) - (t[3] - t[0]) * (t[8] - t[2])

/** How many triangles cover the point (x, z), edges excluded (the points tested lie off every edge). */
function cover(all: number[][], x: number, z: number): number {
  let n = 0
  for (const t of all) {
    const s = [0, 3, 6].map((a) => {
      const b = (a + 3) % 9
      return (t[b + 2] - t[a + 2]) * (x - t[a]) - (t[b] - t[a]) * (z - t[a + 2])
    })
    if (s.every((v) => v > 0) || s.every((v) => v < 0)) n++
  }
  return n
}

describe('the grass has holes under the apron and the runway', () => {
  const all = triangles()
  it('lies flat at y = 0 and faces up', () => {
    for (const t of all) {
      expect([t[1], t[4], t[7]]).toEqual([0, 0, 0])
      expect(upArea2(t)).toBeGreaterThan(0)
    }
  })
  it('covers the square less the holes: 4000² − 110 · 50 − 1990 · 35 m²', () => {
    const area = all.reduce((sum, t) => sum + upArea2(t) / 2, 0)
    expect(area).toBe(SQUARE * SQUARE - 110 * 50 - 1990 * 35)
  })
  it('covers each point just outside a hole once and none just inside, nor any hole centre', () => {
    for (const h of HOLES) {
      const zm = (h.z0 + h.z1) / 2
      const xm = h.x0 + 0.37 // off the 100 m grid lines
      expect(cover(all, (h.x0 + h.x1) / 2 + 0.1, zm)).toBe(0)
      for (const [x, z, inside] of [
        [h.x0 - 0.01, zm, false],
        [h.x0 + 0.01, zm, true],
        [h.x1 + 0.01, zm, false],
        [h.x1 - 0.01, zm, true],
        [xm, h.z0 - 0.01, false],
        [xm, h.z0 + 0.01, true],
        [xm, h.z1 + 0.01, false],
        [xm, h.z1 - 0.01, true],
      ] as const)
        expect(cover(all, x, z), `(${x}, ${z})`).toBe(inside ? 0 : 1)
    }
    // Between the holes (the grass strip between the apron and the runway) and far out.
    expect(cover(all, 12.3, -45.1)).toBe(1)
    expect(cover(all, 1999.3, -1999.9)).toBe(1)
  })
})

/**
 * The parked aircraft keeps its paint (issue 15, layout and look flaws: it was drawn all white). The shared
 * aircraft carries its colours in its vertex colours over a white material; the airport bakes it into its
 * landmarks, so each paint colour of the model must be among the landmarks' vertex colours.
 */
describe('the airport’s parked aircraft', () => {
  it('is painted in the aircraft’s colours, not white', () => {
    const airport = createAirport(lightsOf([new AmbientLight(0xffffff, 1)]))
    const colors = airport.landmarks.mesh.geometry.getAttribute('color').array
    const present = new Set<string>()
    // Float32 vertex colours of Color.setHex's linear values: compare them rounded to float32 as stored.
    const key = (r: number, g: number, b: number): string => [r, g, b].map((v) => Math.fround(v)).join(',')
    for (let i = 0; i < colors.length; i += 3) present.add(key(colors[i], colors[i + 1], colors[i + 2]))
    for (const [name, hex] of Object.entries(AIRCRAFT_COLORS)) {
      const c = new Color(hex)
      expect(present.has(key(c.r, c.g, c.b)), name).toBe(true)
    }
    airport.dispose()
  })
})
