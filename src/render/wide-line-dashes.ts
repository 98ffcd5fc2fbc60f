/**
 * Dashes for wide lines: the distances along a WideLineGeometry that a dashed WideLineMaterial reads. Apart from
 * wide-line.ts because one scene dashes its lines (#/interpolation's reference trails) and the others should not
 * load it before their first frame.
 */
import { Float32BufferAttribute, Vector3 } from 'three'
import { QUAD_VERTICES, type WideLineGeometry } from './wide-line'

/**
 * The distance along the line at each segment's ends, as LineSegments2.computeLineDistances does it (summed in
 * float32, segment by segment), written on each of the segment's quad vertices.
 */
export function computeLineDistances(geometry: WideLineGeometry): WideLineGeometry {
  const segments = geometry.segments
  const start = geometry.getAttribute('instanceStart').array as Float32Array
  const end = geometry.getAttribute('instanceEnd').array as Float32Array
  const distances = new Float32Array(2 * segments)
  const a = new Vector3()
  const b = new Vector3()
  for (let s = 0; s < segments; s++) {
    const o = 3 * s * QUAD_VERTICES
    a.fromArray(start, o)
    b.fromArray(end, o)
    distances[2 * s] = s === 0 ? 0 : distances[2 * s - 1]
    distances[2 * s + 1] = distances[2 * s] + a.distanceTo(b)
  }
  const vertices = segments * QUAD_VERTICES
  const d0 = new Float32Array(vertices)
  const d1 = new Float32Array(vertices)
  for (let s = 0; s < segments; s++) {
    d0.fill(distances[2 * s], s * QUAD_VERTICES, (s + 1) * QUAD_VERTICES)
    d1.fill(distances[2 * s + 1], s * QUAD_VERTICES, (s + 1) * QUAD_VERTICES)
  }
  geometry.setAttribute('instanceDistanceStart', new Float32BufferAttribute(d0, 1))
  geometry.setAttribute('instanceDistanceEnd', new Float32BufferAttribute(d1, 1))
  return geometry
}
