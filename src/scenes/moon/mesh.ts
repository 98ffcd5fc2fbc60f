/** The moon mesh: a latitude-longitude sphere of points about (r, 0, 0), and its triangles. */

export interface MoonMesh {
  /** Point 0 is the moon's centre; the others are its surface. 3 numbers a point. */
  readonly points: Float64Array
  readonly pointCount: number
  /** Triangles over the points (indices, 3 a triangle; the centre is in none), counter-clockwise seen from outside. */
  readonly triangles: Uint32Array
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
  const triangles: number[] = []
  for (let s = 0; s < segments; s++) {
    const t = (s + 1) % segments
    // Around the poles. Seen from outside (from +y at the north pole), azimuth s → s+1 turns from x toward z,
    // which is clockwise seen from +y, so the fan is (pole, t, s).
    triangles.push(north, ringStart(1) + t, ringStart(1) + s)
    triangles.push(south, ringStart(rings - 1) + s, ringStart(rings - 1) + t)
    for (let k = 1; k < rings - 1; k++) {
      const a = ringStart(k) + s,
        b = ringStart(k) + t,
        c = ringStart(k + 1) + s,
        d = ringStart(k + 1) + t
      triangles.push(a, b, c, b, d, c)
    }
  }
  return { points, pointCount, triangles: Uint32Array.from(triangles), orbitRadius, moonRadius }
}
