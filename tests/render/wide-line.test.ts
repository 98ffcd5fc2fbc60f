import { describe, expect, it } from 'vitest'
import { QUAD_VERTICES, WideLineGeometry, WideLineMaterial } from '../../src/render/wide-line'

/** n points along a helix (no two alike), as [x0, y0, z0, x1, …]. */
const helix = (n: number): Float32Array =>
  Float32Array.from({ length: 3 * n }, (_, i) => {
    const k = Math.floor(i / 3)
    return [Math.cos(k / 7), Math.sin(k / 7), k / 50][i % 3]
  })

/** The polyline's points as the geometry holds them: each segment's start, then the last segment's end. */
function vertices(geometry: WideLineGeometry): number[][] {
  const start = geometry.getAttribute('instanceStart')
  const end = geometry.getAttribute('instanceEnd')
  const out: number[][] = []
  for (let s = 0; s < geometry.segments; s++) {
    const v = s * QUAD_VERTICES
    out.push([start.getX(v), start.getY(v), start.getZ(v)])
  }
  const last = (geometry.segments - 1) * QUAD_VERTICES
  out.push([end.getX(last), end.getY(last), end.getZ(last)])
  return out
}

const point = (points: Float32Array, i: number): number[] => Array.from(points.subarray(3 * i, 3 * i + 3))
/** Indices drawn per segment: LineSegmentsGeometry's quad, 6 triangles. */
const PER_SEGMENT = 18

describe('WideLineGeometry drawn through every step-th point', () => {
  it('keeps every step-th point and the last, whether or not the step divides the count', () => {
    for (const [count, step] of [
      [97, 2],
      [98, 2],
      [121, 3],
      [5, 1],
      [2, 2],
    ]) {
      const points = helix(count)
      const geometry = new WideLineGeometry().setPositions(points, step)
      const kept = [...Array(count).keys()].filter((i) => i % step === 0 || i === count - 1)
      expect(vertices(geometry), `${count} points, step ${step}`).toEqual(kept.map((i) => point(points, i)))
      expect(geometry.segments).toBe(kept.length - 1)
    }
  })

  it('draws up to point k: through the last kept point at or before it, and all of it at the last point', () => {
    const geometry = new WideLineGeometry().setPositions(helix(98), 2)
    const drawnSegments = (k: number): number => {
      geometry.pointsDrawn = k
      return geometry.drawRange.count / PER_SEGMENT
    }
    // Kept points 0, 2, …, 96, 97: up to point k the polyline reaches kept point 2·⌊k/2⌋.
    expect([0, 1, 2, 3, 50, 95, 96].map(drawnSegments)).toEqual([0, 0, 1, 1, 25, 47, 48])
    expect(drawnSegments(97)).toBe(geometry.segments)
    expect(geometry.segments).toBe(49)
  })

  it('draws every point with the default step, as before', () => {
    const points = helix(10)
    const geometry = new WideLineGeometry().setPositions(points)
    expect(vertices(geometry)).toEqual([...Array(10).keys()].map((i) => point(points, i)))
    geometry.pointsDrawn = 4
    expect(geometry.drawRange.count).toBe(4 * PER_SEGMENT)
  })
})

/**
 * The material hands its colour to the shader in the canvas's sRGB, and the shader writes it as it is: the bytes on the
 * screen are the hex colour's own. three's round trip (sRGB hex → linear → sRGB, in float64 with the exponent 0.41666
 * for 1/2.4) moves a channel by under 1e−5 (1.055 · Δp / (e · p) ≈ 6.2e−6 of the exponent, a few ulps besides), far
 * from the half step of 1/510 where a byte would round differently.
 */
describe('WideLineMaterial colour', () => {
  it('is the hex colour as sRGB bytes, with no conversion left to the fragment shader', () => {
    for (const hex of [0x7b2cbf, 0x1f5fbf, 0xc2410c, 0x010203, 0xfefdfc]) {
      const material = new WideLineMaterial({ color: hex, linewidth: 2 })
      const diffuse = material.uniforms.diffuse.value as { r: number; g: number; b: number }
      const bytes = [(hex >> 16) & 255, (hex >> 8) & 255, hex & 255]
      ;[diffuse.r, diffuse.g, diffuse.b].forEach((value, c) => {
        expect(Math.abs(value - bytes[c] / 255)).toBeLessThan(1e-5)
      })
      expect(material.fragmentShader).not.toMatch(/colorspace_fragment|tonemapping_fragment/)
    }
  })
})

describe('WideLineMaterial', () => {
  // three.js keys a compiled program by the shader text, the defines and the material's parameters
  // (WebGLPrograms.getProgramCacheKey): dashed and solid lines must differ only in their uniforms' values.
  it('gives dashed and solid lines the same shaders and defines, the dashes in a uniform', () => {
    const solid = new WideLineMaterial({ color: 0x1f5fbf, linewidth: 6 })
    const dashed = new WideLineMaterial({
      color: 0x1f5fbf,
      linewidth: 2.5,
      dashed: { dashSize: 0.08, gapSize: 0.06 },
      transparent: true,
      opacity: 0.8,
    })
    expect(dashed.vertexShader).toBe(solid.vertexShader)
    expect(dashed.fragmentShader).toBe(solid.fragmentShader)
    expect(dashed.defines).toEqual(solid.defines)
    expect(dashed.customProgramCacheKey()).toBe(solid.customProgramCacheKey())
    expect([solid.index0AttributeName, dashed.index0AttributeName]).toEqual(['position', 'position'])
    expect([solid.uniforms.dashed.value, dashed.uniforms.dashed.value]).toEqual([false, true])
    expect([dashed.uniforms.dashSize.value, dashed.uniforms.gapSize.value]).toEqual([0.08, 0.06])
  })
})
