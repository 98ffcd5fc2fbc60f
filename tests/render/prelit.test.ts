/**
 * toOutputColors (src/render/prelit.ts): the vertex colours PrelitMaterial draws as they are must be what three's
 * per-fragment conversion would give, sRGB's transfer function (IEC 61966-2-1) applied to the linear colour; and it
 * refuses geometry where a per-vertex conversion would not be the per-fragment one.
 */
import { BoxGeometry, BufferGeometry, Color, Float32BufferAttribute } from 'three'
import { describe, expect, it } from 'vitest'
import { toOutputColors } from '../../src/render/prelit'

/** IEC 61966-2-1's encoding of a linear value. */
const srgbOf = (x: number): number => (x <= 0.0031308 ? 12.92 * x : 1.055 * x ** (1 / 2.4) - 0.055)

/**
 * three.js's shader and Color both raise to 0.41666 instead of 1/2.4 (Δp = 1/2.4 − 0.41666 ≈ 6.67e−6): the encoding
 * differs by 1.055 · x^p · |ln x| · Δp, at most 1.055 · Δp / (e · p) ≈ 6.2e−6 (its maximum is at x = e^(−1/p)); the
 * float32 attribute adds half an ulp of a number ≤ 1 (3e−8). Either is far below half a step of an 8-bit channel.
 */
const TOLERANCE = (1.055 * (1 / 2.4 - 0.41666)) / (Math.E * 0.41666) + 2 ** -25

/** A non-indexed geometry of triangles, each of one colour (linear values). */
function triangles(colors: readonly (readonly [number, number, number])[]): BufferGeometry {
  const geometry = new BufferGeometry()
  geometry.setAttribute('position', new Float32BufferAttribute(new Float32Array(9 * colors.length), 3))
  geometry.setAttribute(
    'color',
    new Float32BufferAttribute(
      colors.flatMap((c) => [...c, ...c, ...c]),
      3,
    ),
  )
  return geometry
}

describe('toOutputColors', () => {
  it('encodes each linear value as sRGB does, on both sides of the linear segment', () => {
    const values = [0, 0.001, 0.0031308, 0.004, 0.02, 0.0907, 0.18, 0.5, 0.73, 1]
    const geometry = toOutputColors(triangles(values.map((v) => [v, v / 2, 1 - v] as const)))
    const color = geometry.getAttribute('color')
    values.forEach((v, t) => {
      for (let k = 0; k < 3; k++) {
        const i = 3 * t + k
        expect(Math.abs(color.getX(i) - srgbOf(v))).toBeLessThanOrEqual(TOLERANCE)
        expect(Math.abs(color.getY(i) - srgbOf(v / 2))).toBeLessThanOrEqual(TOLERANCE)
        expect(Math.abs(color.getZ(i) - srgbOf(1 - v))).toBeLessThanOrEqual(TOLERANCE)
      }
    })
  })

  it('gives a colour written in hex (sRGB) back as its hex bytes', () => {
    const hexes = [0x7da95a, 0xc4c7cb, 0x4b4f55, 0xf7f7f2, 0x202428, 0x010203]
    const linear = hexes.map((hex) => {
      const c = new Color(hex) // three's working space: linear
      return [c.r, c.g, c.b] as const
    })
    const color = toOutputColors(triangles(linear)).getAttribute('color')
    hexes.forEach((hex, t) => {
      const bytes = [(hex >> 16) & 255, (hex >> 8) & 255, hex & 255]
      const out = [color.getX(3 * t), color.getY(3 * t), color.getZ(3 * t)]
      out.forEach((value, c) => expect(Math.round(255 * value)).toBe(bytes[c]))
    })
  })

  it('refuses a triangle whose vertices differ in colour, and indexed geometry', () => {
    const mixed = triangles([[0.2, 0.2, 0.2]])
    mixed.getAttribute('color').setX(2, 0.3)
    expect(() => toOutputColors(mixed)).toThrow(/different colours/)
    const box = new BoxGeometry()
    box.setAttribute('color', new Float32BufferAttribute(new Float32Array(3 * 24), 3))
    expect(() => toOutputColors(box)).toThrow(/indexed/)
  })
})
