/**
 * The label placement rule (src/render/labels.ts, clearOf): an arrow's label steps aside from the axes'
 * labels by the shortest shift that clears them. Expected values: the shift worked by hand, and for random
 * rectangles a brute-force search over every whole-pixel shift (an independent computation).
 */
import { describe, expect, it } from 'vitest'
import fc from 'fast-check'
import { clearOf, type Rect } from '../../src/render/labels'

const rect = (left: number, top: number, width: number, height: number): Rect => ({
  left,
  top,
  right: left + width,
  bottom: top + height,
})
const meets = (a: Rect, b: Rect): boolean =>
  a.left < b.right && b.left < a.right && a.top < b.bottom && b.top < a.bottom
const move = (r: Rect, dx: number, dy: number): Rect =>
  rect(r.left + dx, r.top + dy, r.right - r.left, r.bottom - r.top)

describe('clearOf', () => {
  it('leaves a label that overlaps nothing where it is', () => {
    expect(clearOf(rect(0, 0, 20, 10), [rect(30, 0, 10, 10), rect(0, 15, 5, 5)], 2)).toEqual({ dx: 0, dy: 0 })
  })

  it('"axis" over "x" (the default pose): the shortest way out, here to the right', () => {
    // The label 40×16 at (100, 200); the axis's label 12×16 at (96, 204), with 2 px between them. The four
    // ways out: right by (96 + 12 + 2) − 100 = 10, left by 140 − (96 − 2) = 46, up by 216 − (204 − 2) = 14,
    // down by (204 + 16 + 2) − 200 = 22. Shortest: right, 10 px.
    expect(clearOf(rect(100, 200, 40, 16), [rect(96, 204, 12, 16)], 2)).toEqual({ dx: 10, dy: 0 })
  })

  it('between two labels: out past both', () => {
    // The label 10×10 at (0, 0) overlaps one label on its right (5…15); left of it (−12…−2) is another. Left
    // by 5 lands on that one; right takes 15 px, left past both 22; up or down takes 10.
    const shift = clearOf(rect(0, 0, 10, 10), [rect(5, 0, 10, 10), rect(-12, 0, 10, 10)], 0)
    expect(shift.dx).toBe(0)
    expect(Math.abs(shift.dy)).toBe(10)
  })

  it('the shift clears every obstacle and is as short as any whole-pixel shift that does', () => {
    const box = fc
      .tuple(
        fc.integer({ min: 0, max: 40 }),
        fc.integer({ min: 0, max: 40 }),
        fc.integer({ min: 1, max: 20 }),
        fc.integer({ min: 1, max: 20 }),
      )
      .map(([l, t, w, h]) => rect(l, t, w, h))
    fc.assert(
      fc.property(
        box,
        fc.array(box, { minLength: 1, maxLength: 4 }),
        fc.integer({ min: 0, max: 3 }),
        (label, obstacles, gap) => {
          const { dx, dy } = clearOf(label, obstacles, gap)
          const padded = obstacles.map((o) =>
            rect(o.left - gap, o.top - gap, o.right - o.left + 2 * gap, o.bottom - o.top + 2 * gap),
          )
          const free = (x: number, y: number): boolean => padded.every((o) => !meets(move(label, x, y), o))
          expect(free(dx, dy)).toBe(true)
          // Obstacles and label lie within 0…60 (the obstacles with their gap within −3…63): no side of a shortest
          // shift is longer than 63 px, so the search over ±72 px holds it.
          let shortest = Infinity
          for (let x = -72; x <= 72; x++)
            for (let y = -72; y <= 72; y++)
              if (x * x + y * y < shortest * shortest && free(x, y)) shortest = Math.hypot(x, y)
          expect(Math.hypot(dx, dy)).toBeLessThanOrEqual(shortest)
        },
      ),
      { numRuns: 200 },
    )
  })
})
