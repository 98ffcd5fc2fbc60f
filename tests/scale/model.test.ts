import { describe, expect, it } from 'vitest'
import { Matrix4, Vector3 } from 'three'
import {
  distanceFromSlider,
  float32Spacing,
  formatLength,
  largestCoordinate,
  sliderFromDistance,
  vertexError,
  writeVertexBuffer,
} from '../../src/scenes/scale/model'

describe('float32 spacing (lecture: 6.25 cm at 1 000 km, 1 m at 10 000 km)', () => {
  it('has the lecture’s values', () => {
    expect(float32Spacing(1e6)).toBe(0.0625)
    expect(float32Spacing(1e7)).toBe(1)
    expect(float32Spacing(1)).toBe(2 ** -23)
  })
  it('is the gap Math.fround sees: x + spacing is the next float32, x + spacing/4 rounds back to x', () => {
    for (const x of [1, 1234.5, 1e6, 3.3e6, 1e7]) {
      const x32 = Math.fround(x)
      const s = float32Spacing(x32)
      expect(Math.fround(x32 + s)).toBe(x32 + s)
      expect(Math.fround(x32 + s / 4)).toBe(x32)
    }
  })
})

describe('the log slider', () => {
  it('spans 1 m … 10 000 km and round-trips', () => {
    expect(distanceFromSlider(0)).toBe(1)
    expect(distanceFromSlider(7)).toBe(1e7)
    expect(distanceFromSlider(6)).toBe(1e6) // 10 ** 6: exact
    // 10 ** 3.7 within 1 ulp (2u relative) moves log10 by ≤ 2u/ln 10; log10 adds 1 ulp of 3.7 (≤ 2u·3.7).
    const u = 2 ** -53
    expect(Math.abs(sliderFromDistance(distanceFromSlider(3.7)) - 3.7)).toBeLessThanOrEqual(
      (2 * u) / Math.LN10 + 2 * u * 3.7,
    )
    expect(sliderFromDistance(1e9)).toBe(7)
  })
})

describe('formatLength', () => {
  it('prints the readout’s lengths in both languages', () => {
    expect(formatLength(0.0625, 'en')).toBe('6.25 cm')
    expect(formatLength(0.0625, 'pl')).toBe('6,25 cm')
    expect(formatLength(1, 'en')).toBe('1 m')
    expect(formatLength(1e6, 'en')).toBe('1000 km') // grouped only from five digits
    expect(formatLength(1e7, 'pl')).toBe('10\u202f000 km')
    expect(formatLength(2.5e-7, 'en')).toBe('250 nm')
    expect(formatLength(0, 'en')).toBe('0 m')
    expect(formatLength(NaN, 'en')).toBe('—')
  })
  it('keeps the digits of a measured value that moves: 0.0699… and 0.066 m both read with two digits', () => {
    expect(formatLength(0.06996, 'en', 2, 'keep')).toBe('7.0 cm')
    expect(formatLength(0.066, 'pl', 2, 'keep')).toBe('6,6 cm')
    expect(formatLength(0.06996, 'en', 2)).toBe('7 cm') // exact lengths ("1 m") keep their short form
  })
})

// A person-sized box of vertices (local, metres) and a camera a few metres away, built with three.js.
const local = new Float32Array(
  Array.from({ length: 200 }, (_, i) => [
    0.2 * Math.sin(i),
    1.8 * ((i * 0.618) % 1),
    0.2 * Math.cos(3 * i),
  ]).flat(),
)
function cameraMatrices(origin: Vector3, remedy: boolean): { modelView: number[]; view: number[] } {
  const camera = new Matrix4().lookAt(new Vector3(0.6, 1.6, 3.2), new Vector3(0, 1, 0), new Vector3(0, 1, 0))
  camera.setPosition(origin.clone().add(new Vector3(0.6, 1.6, 3.2)))
  const view = camera.clone().invert()
  const model = remedy ? new Matrix4().makeTranslation(origin) : new Matrix4()
  return { modelView: new Matrix4().multiplyMatrices(view, model).elements, view: view.elements }
}
function errorAt(distance: number, remedy: boolean): number {
  const origin = new Vector3(distance, 0, 0)
  const buffer = writeVertexBuffer(new Float32Array(local.length), local, origin.toArray(), remedy)
  const { modelView, view } = cameraMatrices(origin, remedy)
  return vertexError(buffer, local, origin.toArray(), modelView, view)
}

describe('vertex error on the GPU (float32 buffers and matrices)', () => {
  it('stores world coordinates in the buffer for the fault, local ones for the remedy', () => {
    const buffer = writeVertexBuffer(new Float32Array(local.length), local, [1e7, 0, 0], false)
    expect(largestCoordinate(buffer)).toBeGreaterThan(9.9e6)
    expect(new Set(Array.from(buffer.filter((_, i) => i % 3 === 0))).size).toBeLessThanOrEqual(2) // 1 m grid
    const remedy = writeVertexBuffer(new Float32Array(local.length), local, [1e7, 0, 0], true)
    expect(Array.from(remedy)).toEqual(Array.from(local))
  })
  // At rounding level: within 4 float32 spacings (as below) of the largest coordinate in play near the origin, the
  // view-space distance of the box from the camera (≤ 4 m).
  const ROUNDING_LEVEL = 4 * float32Spacing(4)
  it('is float32 rounding level (about 1 µm) near the origin', () => {
    expect(errorAt(1, false)).toBeLessThanOrEqual(ROUNDING_LEVEL)
  })
  it('without the remedy grows with the float32 spacing at D: ~cm at 1 000 km, ~m at 10 000 km', () => {
    const at1000km = errorAt(1e6, false)
    const at10000km = errorAt(1e7, false)
    expect(at1000km).toBeGreaterThan(float32Spacing(1e6) / 8)
    expect(at1000km).toBeLessThan(4 * float32Spacing(1e6))
    expect(at10000km).toBeGreaterThan(float32Spacing(1e7) / 8)
    expect(at10000km).toBeLessThan(4 * float32Spacing(1e7))
  })
  it('with a local origin stays at rounding level at any D', () => {
    for (const d of [1, 1e3, 1e6, 1e7]) expect(errorAt(d, true)).toBeLessThanOrEqual(ROUNDING_LEVEL)
  })
})
