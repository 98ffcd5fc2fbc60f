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
            expect(chosen).toBeGreaterThanOrEqual(other * 0.97 - 1e-9) // the 3% tie margin fitGrid allows
          }
        }
      }
    }
  })
})

describe('fitDistance: a sphere fits a perspective view of any aspect', () => {
  it('is r / sin(fov/2) for a square view (closed form)', () => {
    expect(fitDistance(2, 60, 1)).toBeCloseTo(2 / Math.sin(Math.PI / 6), 12)
  })
  it('in a tall view the narrower horizontal field decides, so the sphere touches the sides', () => {
    const aspect = 390 / 500
    const d = fitDistance(1, 45, aspect)
    const horizontal = 2 * Math.atan(Math.tan((45 * Math.PI) / 360) * aspect)
    // The tangent from the camera to the sphere makes the half-angle asin(r/d): the horizontal half-field.
    expect(Math.asin(1 / d)).toBeCloseTo(horizontal / 2, 12)
  })
  it('in a wide view the vertical field decides and the distance does not grow with the width', () => {
    expect(fitDistance(1, 45, 3)).toBeCloseTo(fitDistance(1, 45, 1), 12)
  })
})
