/**
 * Wide polylines (three's LineMaterial, as Line2 draws them) WITHOUT instancing.
 *
 * Line2 draws one instance of an 8-vertex quad per segment. The software WebGL that the lecture-hall
 * fallback and the bench run on (SwiftShader) runs an instanced draw call as one draw per instance, so a
 * 120-segment trail costs about as much as 120 draw calls: on #/interpolation its ten trails took more
 * than half of the frame (measured by hiding them: 46–71 ms → 29 ms a frame at 1280×720). Here the quads
 * are written out into one ordinary indexed geometry, with the per-instance attributes repeated on each
 * of a segment's vertices. LineMaterial's shader reads the same attributes either way (instanceStart,
 * instanceEnd, instanceDistanceStart/End), so the picture is the same, in one real draw call.
 */
import {
  BufferGeometry,
  Float32BufferAttribute,
  Mesh,
  Sphere,
  Uint32BufferAttribute,
  Vector3,
  Vector4,
} from 'three'
import type { LineMaterial } from 'three/addons/lines/LineMaterial.js'

/** LineSegmentsGeometry's quad (three.js r187): its corners, uv and triangles, per segment. */
const QUAD_POSITIONS = [-1, 2, 0, 1, 2, 0, -1, 1, 0, 1, 1, 0, -1, 0, 0, 1, 0, 0, -1, -1, 0, 1, -1, 0]
const QUAD_UVS = [-1, 2, 1, 2, -1, 1, 1, 1, -1, -1, 1, -1, -1, -2, 1, -2]
const QUAD_INDEX = [0, 2, 1, 2, 3, 1, 2, 4, 3, 4, 5, 3, 4, 6, 5, 6, 7, 5]
const QUAD_VERTICES = 8

/** A polyline for LineMaterial, as LineGeometry holds it, but as plain (non-instanced) vertices. */
export class WideLineGeometry extends BufferGeometry {
  private segments = 0

  /** A polyline through the points [x0, y0, z0, x1, …] (as LineGeometry.setPositions). */
  setPositions(points: ArrayLike<number>): this {
    const segments = Math.max(0, points.length / 3 - 1)
    const vertices = segments * QUAD_VERTICES
    if (segments !== this.segments || !this.getAttribute('position')) this.allocate(segments)
    const start = this.getAttribute('instanceStart').array as Float32Array
    const end = this.getAttribute('instanceEnd').array as Float32Array
    for (let s = 0; s < segments; s++) {
      for (let v = 0; v < QUAD_VERTICES; v++) {
        const o = 3 * (s * QUAD_VERTICES + v)
        for (let c = 0; c < 3; c++) {
          start[o + c] = points[3 * s + c]
          end[o + c] = points[3 * s + 3 + c]
        }
      }
    }
    this.getAttribute('instanceStart').needsUpdate = true
    this.getAttribute('instanceEnd').needsUpdate = true
    this.setDrawRange(0, vertices > 0 ? segments * QUAD_INDEX.length : 0)
    this.computeBoundingSphere()
    return this
  }

  /** Draws only the first `count` segments (what LineGeometry's instanceCount does). */
  set segmentsDrawn(count: number) {
    this.setDrawRange(0, Math.max(0, Math.min(count, this.segments)) * QUAD_INDEX.length)
  }

  /**
   * The distance along the line at each segment's ends, for dashed materials: as
   * LineSegments2.computeLineDistances does it (summed in float32, segment by segment).
   */
  computeLineDistances(): this {
    const start = this.getAttribute('instanceStart').array as Float32Array
    const end = this.getAttribute('instanceEnd').array as Float32Array
    const distances = new Float32Array(2 * this.segments)
    const a = new Vector3()
    const b = new Vector3()
    for (let s = 0; s < this.segments; s++) {
      const o = 3 * s * QUAD_VERTICES
      a.fromArray(start, o)
      b.fromArray(end, o)
      distances[2 * s] = s === 0 ? 0 : distances[2 * s - 1]
      distances[2 * s + 1] = distances[2 * s] + a.distanceTo(b)
    }
    const vertices = this.segments * QUAD_VERTICES
    const d0 = new Float32Array(vertices)
    const d1 = new Float32Array(vertices)
    for (let s = 0; s < this.segments; s++) {
      d0.fill(distances[2 * s], s * QUAD_VERTICES, (s + 1) * QUAD_VERTICES)
      d1.fill(distances[2 * s + 1], s * QUAD_VERTICES, (s + 1) * QUAD_VERTICES)
    }
    this.setAttribute('instanceDistanceStart', new Float32BufferAttribute(d0, 1))
    this.setAttribute('instanceDistanceEnd', new Float32BufferAttribute(d1, 1))
    return this
  }

  /** The sphere around the points (the quad corners in `position` are not places). */
  override computeBoundingSphere(): void {
    const start = this.getAttribute('instanceStart')
    this.boundingSphere ??= new Sphere()
    if (!start || this.segments === 0) {
      this.boundingSphere.makeEmpty()
      return
    }
    const points: Vector3[] = []
    const end = this.getAttribute('instanceEnd')
    for (let s = 0; s < this.segments; s++) {
      const i = s * QUAD_VERTICES
      points.push(new Vector3().fromBufferAttribute(start, i), new Vector3().fromBufferAttribute(end, i))
    }
    this.boundingSphere.setFromPoints(points)
  }

  private allocate(segments: number): void {
    this.segments = segments
    const vertices = segments * QUAD_VERTICES
    const position = new Float32Array(3 * vertices)
    const uv = new Float32Array(2 * vertices)
    const index = new Uint32Array(segments * QUAD_INDEX.length)
    for (let s = 0; s < segments; s++) {
      position.set(QUAD_POSITIONS, 3 * s * QUAD_VERTICES)
      uv.set(QUAD_UVS, 2 * s * QUAD_VERTICES)
      for (let k = 0; k < QUAD_INDEX.length; k++)
        index[s * QUAD_INDEX.length + k] = QUAD_INDEX[k] + s * QUAD_VERTICES
    }
    this.dispose() // the GPU buffers of the old size
    this.setIndex(new Uint32BufferAttribute(index, 1))
    this.setAttribute('position', new Float32BufferAttribute(position, 3))
    this.setAttribute('uv', new Float32BufferAttribute(uv, 2))
    this.setAttribute('instanceStart', new Float32BufferAttribute(new Float32Array(3 * vertices), 3))
    this.setAttribute('instanceEnd', new Float32BufferAttribute(new Float32Array(3 * vertices), 3))
    this.deleteAttribute('instanceDistanceStart')
    this.deleteAttribute('instanceDistanceEnd')
  }
}

const _viewport = /*@__PURE__*/ new Vector4()

/** A wide polyline: a mesh of WideLineGeometry drawn with a LineMaterial (Line2's look, no instancing). */
export class WideLine extends Mesh<WideLineGeometry, LineMaterial> {
  constructor(geometry = new WideLineGeometry(), material: LineMaterial) {
    super(geometry, material)
    // As Line2 does: the material's resolution is the viewport it is drawn into.
    this.onBeforeRender = (renderer) => {
      renderer.getViewport(_viewport)
      this.material.resolution.set(_viewport.z, _viewport.w)
    }
  }

  /** Line2 has raycasting against its screen-space width; nothing picks these lines. */
  override raycast(): void {}
}
