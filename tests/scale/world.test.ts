/**
 * The parked aircraft keeps its paint (issue 15, layout and look flaws: it was drawn all white). The shared
 * aircraft carries its colours in its vertex colours over a white material; the airport bakes it into its
 * landmarks, so each paint colour of the model must be among the landmarks' vertex colours.
 */
import { describe, expect, it } from 'vitest'
import { AmbientLight, Color } from 'three'
import { lightsOf } from '../../src/render/bake-lambert'
import { AIRCRAFT_COLORS } from '../../src/render/aircraft'
import { createAirport } from '../../src/scenes/scale/world'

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
