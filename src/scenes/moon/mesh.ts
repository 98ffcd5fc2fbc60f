/** The moon mesh: a latitude-longitude sphere of points about (r, 0, 0), and its triangles. */

export interface MoonMesh {
  /** Point 0 is the moon's centre; the others are its surface. 3 numbers a point. */
  readonly points: Float64Array
  readonly pointCount: number
  /** Triangles over the points (indices, 3 a triangle; the centre is in none), counter-clockwise seen from outside. */
  readonly triangles: Uint32Array
  /**
   * The triangles the views draw: the same sphere over every second ring and every second point of a ring (a
   * quarter of the triangles). The moon is 40–80 pixels across in its views, so the full mesh's triangles are each
   * under a pixel there (software GL pays per triangle); the drawn points are simulated points, so the drawn moon
   * shows the same errors. The full mesh where rings or segments are odd.
   */
  readonly drawnTriangles: Uint32Array
  readonly orbitRadius: number
  readonly moonRadius: number
}

/** Index of the moon's centre in every point array. */
export const CENTRE = 0

/**
 * A latitude-longitude sphere about (r, 0, 0) with poles on ±y: 2 + (rings − 1)·segments surface points and the
 * centre. The defaults give 2523 points ("a few thousand").
 */
export function createMoonMesh(orbitRadius = 1, moonRadius = 0.2, rings = 36, segments = 72): MoonMesh {
  const surface = 2 + (rings - 1) * segments
  const pointCount = 1 + surface
  const points = new Float64Array(3 * pointCount)
  points[0] = orbitRadius
  const set = (i: number, x: number, y: number, z: number): void => {
    points[3 * i] = orbitRadius + x
    points[3 * i + 1] = y
    points[3 * i + 2] = z
  }
  const north = 1
  const south = pointCount - 1
  set(north, 0, moonRadius, 0)
  set(south, 0, -moonRadius, 0)
  const ringStart = (k: number): number => 2 + (k - 1) * segments // first point of ring k (1…rings−1)
  for (let k = 1; k < rings; k++) {
    const polar = (Math.PI * k) / rings
    const y = moonRadius * Math.cos(polar)
    const radius = moonRadius * Math.sin(polar)
    for (let s = 0; s < segments; s++) {
      const azimuth = (2 * Math.PI * s) / segments
      set(ringStart(k) + s, radius * Math.cos(azimuth), y, radius * Math.sin(azimuth))
    }
  }
  const step = rings % 2 === 0 && segments % 2 === 0 ? 2 : 1
  return {
    points,
    pointCount,
    triangles: latLongTriangles(rings, segments, 1),
    drawnTriangles: latLongTriangles(rings, segments, step),
    orbitRadius,
    moonRadius,
  }
}

/**
 * The triangles of the sphere's points (numbered as createMoonMesh numbers them) over rings step, 2·step, … and
 * points 0, step, 2·step, … of each ring; `step` divides rings and segments.
 */
function latLongTriangles(rings: number, segments: number, step: number): Uint32Array {
  const north = 1
  const south = 2 + (rings - 1) * segments
  const ringStart = (k: number): number => 2 + (k - 1) * segments // first point of ring k (1…rings−1)
  const triangles: number[] = []
  for (let s = 0; s < segments; s += step) {
    const t = (s + step) % segments
    // Around the poles. Seen from outside (from +y at the north pole), azimuth s → s+1 turns from x toward z,
    // which is clockwise seen from +y, so the fan is (pole, t, s).
    triangles.push(north, ringStart(step) + t, ringStart(step) + s)
    triangles.push(south, ringStart(rings - step) + s, ringStart(rings - step) + t)
    for (let k = step; k < rings - step; k += step) {
      const a = ringStart(k) + s,
        b = ringStart(k) + t,
        c = ringStart(k + step) + s,
        d = ringStart(k + step) + t
      triangles.push(a, b, c, b, d, c)
    }
  }
  return Uint32Array.from(triangles)
}
