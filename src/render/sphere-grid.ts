/**
 * A sphere's latitude–longitude grid as line segments: its meridians and parallels, without the diagonal that
 * WireframeGeometry draws across every quad (24 × 12: 552 segments instead of 804). Software GL (SwiftShader)
 * pays per line segment, and the guide spheres of the orientation scenes fill their views.
 *
 * How: EdgesGeometry keeps an edge where the faces on either side turn by at least the threshold. Each quad of a
 * SphereGeometry is planar (its corners lie on two parallels at the same two longitudes: an isosceles trapezoid),
 * so the diagonal between its two triangles has a 0° turn (up to rounding, ~1e-7 rad) and is dropped. A parallel
 * between rows turns by 180°/h; a meridian between columns by 2·asin(sin(180°/w)·sin(c)) at a row whose normals
 * are c from the pole, least in the polar row (c = 90°/h): 1.96° for the 24 × 12 guide spheres, 3.45° for the
 * moon's 18 × 9. The threshold sits between rounding and those.
 */
import { EdgesGeometry, SphereGeometry } from 'three'

/** Degrees: above the diagonals' rounding, below the smallest turn of a grid line (≥ 1.96° for w ≤ 24, h ≤ 12). */
const THRESHOLD_DEGREES = 0.5

export function sphereGrid(radius: number, widthSegments: number, heightSegments: number): EdgesGeometry {
  const sphere = new SphereGeometry(radius, widthSegments, heightSegments)
  const grid = new EdgesGeometry(sphere, THRESHOLD_DEGREES)
  sphere.dispose()
  return grid
}
