import { describe, expect, it } from 'vitest'
import { fitGrid } from '../../src/ui/scene-frame'
import { fitDistance } from '../../src/render/stage'

describe('fitGrid: the grid that gives each view the largest square', () => {
  it('puts two views side by side in a wide box and one above the other in a tall one', () => {
    expect(fitGrid(2, 1200, 500)).toEqual({ columns: 2, rows: 1 })
    expect(fitGrid(2, 390, 500)).toEqual({ columns: 1, rows: 2 })
  })
  it('puts four views 2 × 2 in a square-ish box, and in one row in a very wide one', () => {
    expect(fitGrid(4, 700, 650)).toEqual({ columns: 2, rows: 2 })
    // 3 + 1 gives the same square here (min(233, 325) vs min(350, 325)), but wastes two cells.
    expect(fitGrid(4, 700, 650)).not.toEqual({ columns: 3, rows: 2 })
    expect(fitGrid(4, 980, 660)).toEqual({ columns: 2, rows: 2 })
    expect(fitGrid(4, 1800, 300)).toEqual({ columns: 4, rows: 1 })
  })
  it('never gives a cell a smaller square than any other grid would (exhaustive over sizes)', () => {
    for (const count of [1, 2, 3, 4, 5]) {
      for (let width = 100; width <= 2000; width += 97) {
        for (let height = 100; height <= 1200; height += 89) {
          const { columns, rows } = fitGrid(count, width, height)
          expect(columns * rows).toBeGreaterThanOrEqual(count)
          const chosen = Math.min(width / columns, height / rows)
          for (let c = 1; c <= count; c++) {
            const other = Math.min(width / c, height / Math.ceil(count / c))
            // The 3% tie margin fitGrid allows; its test |a − b| ≤ 0.03·max(a, b) rounds twice (2u·other), and the
            // literal 0.97 is within u of 1 − 0.03: 4u·other of slack.
            expect(chosen).toBeGreaterThanOrEqual(other * 0.97 - 4 * U * other)
          }
        }
      }
    }
  })
})

const U = 2 ** -53 // Higham's u (tests/math/helpers.ts)

describe('fitDistance: a sphere fits a perspective view of any aspect', () => {
  it('is r / sin(fov/2) for a square view (closed form)', () => {
    // The half-angle: fitDistance's (60·π)/180/2 (2.5u relative, with fl(π)'s u/2) and, for aspect 1, tan and atan
    // (4u more); the reference's π/6 (1.5u). sin moves by cot(π/6)·(π/6) = 0.907 times the relative angle error,
    // plus 1 ulp (2u) each, and the divisions u each: ≤ 0.907·8u + 6u ≤ 14u relative.
    const d = 2 / Math.sin(Math.PI / 6)
    expect(Math.abs(fitDistance(2, 60, 1) - d)).toBeLessThanOrEqual(14 * U * d)
  })
  it('in a tall view the narrower horizontal field decides, so the sphere touches the sides', () => {
    const aspect = 390 / 500
    const d = fitDistance(1, 45, aspect)
    const horizontal = 2 * Math.atan(Math.tan((45 * Math.PI) / 360) * aspect)
    // The tangent from the camera to the sphere makes the half-angle asin(r/d): the horizontal half-field.
    // horizontal is computed exactly as fitDistance computes it (45π/360 = 45π/180/2 bit for bit); d = 1/sin(h/2)
    // and 1/d carry sin's ulp and two divisions (4u relative), which asin turns into tan(h/2)·4u, plus its own ulp.
    const half = horizontal / 2
    expect(Math.abs(Math.asin(1 / d) - half)).toBeLessThanOrEqual((4 * Math.tan(half) + 2 * half) * U)
  })
  it('in a wide view the vertical field decides and the distance does not grow with the width', () => {
    // For aspect 1 the horizontal field 2·atan(tan(v/2)) is v up to tan's and atan's ulps (4u relative), and either
    // may be the smaller; x·cot x ≤ 1 keeps the distance within 4u relative.
    const square = fitDistance(1, 45, 1)
    expect(Math.abs(fitDistance(1, 45, 3) - square)).toBeLessThanOrEqual(4 * U * square)
  })
})
