/**
 * Wide polylines (three's LineMaterial, as Line2 draws them) WITHOUT instancing, and a compact material for them.
 *
 * Line2 draws one instance of an 8-vertex quad per segment. The software WebGL that the lecture-hall
 * fallback and the bench run on (SwiftShader) runs an instanced draw call as one draw per instance, so a
 * 120-segment trail costs about as much as 120 draw calls: on #/interpolation its ten trails took more
 * than half of the frame (measured by hiding them: 46–71 ms → 29 ms a frame at 1280×720). Here the quads
 * are written out into one ordinary indexed geometry, with the per-instance attributes repeated on each
 * of a segment's vertices. LineMaterial's shader reads the same attributes either way (instanceStart,
 * instanceEnd, instanceDistanceStart/End), so the picture is the same, in one real draw call.
 *
 * WideLineMaterial is LineMaterial's shader (three.js r187) cut down to what these scenes draw: a width in
 * screen pixels, one colour, an opacity, and optionally dashes. LineMaterial also carries world-unit widths,
 * per-vertex colours, alpha-to-coverage, fog, clipping and logarithmic depth (3.5 kB gzip of shader text,
 * in the first frame's JavaScript); none of them is used here (no fog, clipping planes or logarithmic depth
 * buffer anywhere in the app). The lines that remain are LineMaterial's, in its order, so the same pixels come
 * out (checked by screenshots of #/axis-angle and #/interpolation before and after, pl/en, 1280×720 and a
 * 640×400 embed). Its dashes are chosen by a uniform instead of its USE_DASH define, so that dashed and solid
 * lines are one program; the dash code runs only where the uniform is set.
 *
 * The one colour is handed to the shader already in the canvas's colour space (sRGB, converted once on the CPU), where
 * LineMaterial converts it at every fragment (three pow() each, which software GL evaluates as long polynomials,
 * src/render/prelit.ts). A uniform is the same at every fragment, so the output is the same; the app draws only into
 * the canvas, whose colour space is sRGB.
 */
import {
  BufferGeometry,
  Color,
  Float32BufferAttribute,
  Mesh,
  ShaderMaterial,
  Sphere,
  Uint32BufferAttribute,
  Vector2,
  Vector3,
  Vector4,
} from 'three'

/** LineSegmentsGeometry's quad (three.js r187): its corners, uv and triangles, per segment. */
const QUAD_POSITIONS = [-1, 2, 0, 1, 2, 0, -1, 1, 0, 1, 1, 0, -1, 0, 0, 1, 0, 0, -1, -1, 0, 1, -1, 0]
const QUAD_UVS = [-1, 2, 1, 2, -1, 1, 1, 1, -1, -1, 1, -1, -1, -2, 1, -2]
const QUAD_INDEX = [0, 2, 1, 2, 3, 1, 2, 4, 3, 4, 5, 3, 4, 6, 5, 6, 7, 5]
export const QUAD_VERTICES = 8

/**
 * The scenes' trails (#/axis-angle, #/interpolation) are drawn through every other sample of their model's trail
 * (setPositions's `step`): a sample step is under a pixel on the screen (0.5 px in axis-angle's first view at
 * 1280×720), and the chord of two steps stays within 0.03 px of the curve at the lecture's size. It halves the quads
 * and caps software GL draws (frame #/axis-angle 28.6 → 26.2 ms, #/interpolation 25.6 → 21.2 ms at 1280×720, one
 * run). The readouts and plots keep every sample.
 */
export const TRAIL_POINT_STEP = 2

/** Every `step`-th point of [x0, y0, z0, x1, …], and the last. */
function everyStep(points: ArrayLike<number>, step: number): Float32Array {
  const count = points.length / 3
  const kept = Math.ceil((count - 1) / step) + 1
  const out = new Float32Array(3 * Math.max(0, Math.min(count, kept)))
  for (let k = 0; k < out.length / 3; k++) {
    const i = Math.min(k * step, count - 1)
    for (let c = 0; c < 3; c++) out[3 * k + c] = points[3 * i + c]
  }
  return out
}

/** A polyline for LineMaterial, as LineGeometry holds it, but as plain (non-instanced) vertices. */
export class WideLineGeometry extends BufferGeometry {
  private segmentCount = 0
  /** How many points setPositions was given, and every how many it drew through. */
  private sampleCount = 0
  private sampleStep = 1

  /** How many segments the polyline has (setPositions). */
  get segments(): number {
    return this.segmentCount
  }

  /**
   * A polyline through the points [x0, y0, z0, x1, …] (as LineGeometry.setPositions), or through every `step`-th of
   * them and the last. A trail sampled finer than a pixel on the screen is drawn through fewer of its samples: each
   * segment costs software GL its quad and two round caps (8 vertices, 6 triangles), and the caps of segments shorter
   * than the line is wide lie over one another, each shaded and mostly discarded.
   */
  setPositions(source: ArrayLike<number>, step = 1): this {
    this.sampleCount = source.length / 3
    this.sampleStep = step
    const points = step === 1 ? source : everyStep(source, step)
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

  /** Draws the polyline from the first of setPositions's points to point `k` (or the last point drawn before it). */
  set pointsDrawn(k: number) {
    this.segmentsDrawn = k >= this.sampleCount - 1 ? this.segments : Math.floor(k / this.sampleStep)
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
    this.segmentCount = segments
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

/** LineMaterial's vertex shader without WORLD_UNITS, vertex colours, log depth, clipping and fog. */
const VERTEX = /* glsl */ `
uniform float linewidth;
uniform vec2 resolution;
attribute vec3 instanceStart;
attribute vec3 instanceEnd;
varying vec2 vUv;
uniform float dashScale;
attribute float instanceDistanceStart;
attribute float instanceDistanceEnd;
varying float vLineDistance;
float trimSegmentAlpha(const in vec4 start, const in vec4 end) {
  float a = projectionMatrix[2][2];
  float b = projectionMatrix[3][2];
  float nearEstimate = (a > 0.0) ? (-b / (a + 1.0)) : (-0.5 * b / a);
  return (nearEstimate - start.z) / (end.z - start.z);
}
void main() {
  float aspect = resolution.x / resolution.y;
  vec4 start = modelViewMatrix * vec4(instanceStart, 1.0);
  vec4 end = modelViewMatrix * vec4(instanceEnd, 1.0);
  float lineDistanceStart = dashScale * instanceDistanceStart;
  float lineDistanceEnd = dashScale * instanceDistanceEnd;
  vUv = uv;
  bool perspective = (projectionMatrix[2][3] == -1.0);
  if (perspective) {
    if (start.z < 0.0 && end.z >= 0.0) {
      float alpha = trimSegmentAlpha(start, end);
      end.xyz = mix(start.xyz, end.xyz, alpha);
      lineDistanceEnd = mix(lineDistanceStart, lineDistanceEnd, alpha);
    } else if (end.z < 0.0 && start.z >= 0.0) {
      float alpha = trimSegmentAlpha(end, start);
      start.xyz = mix(end.xyz, start.xyz, alpha);
      lineDistanceStart = mix(lineDistanceEnd, lineDistanceStart, alpha);
    }
  }
  vLineDistance = (position.y < 0.5) ? lineDistanceStart : lineDistanceEnd;
  vec4 clipStart = projectionMatrix * start;
  vec4 clipEnd = projectionMatrix * end;
  vec3 ndcStart = clipStart.xyz / clipStart.w;
  vec3 ndcEnd = clipEnd.xyz / clipEnd.w;
  vec2 dir = ndcEnd.xy - ndcStart.xy;
  dir.x *= aspect;
  dir = normalize(dir);
  vec2 offset = vec2(dir.y, -dir.x);
  dir.x /= aspect;
  offset.x /= aspect;
  if (position.x < 0.0) offset *= -1.0;
  if (position.y < 0.0) {
    offset += -dir;
  } else if (position.y > 1.0) {
    offset += dir;
  }
  offset *= linewidth;
  offset /= resolution.y;
  vec4 clip = (position.y < 0.5) ? clipStart : clipEnd;
  offset *= clip.w;
  clip.xy += offset;
  gl_Position = clip;
}
`

/**
 * LineMaterial's fragment shader, likewise (round caps by discarding outside the unit disc; dashes), with `diffuse`
 * in sRGB already: no colour-space conversion, and no tone mapping (none is set anywhere in the app).
 */
const FRAGMENT = /* glsl */ `
uniform vec3 diffuse;
uniform float opacity;
varying vec2 vUv;
uniform bool dashed;
uniform float dashOffset;
uniform float dashSize;
uniform float gapSize;
varying float vLineDistance;
void main() {
  float alpha = opacity;
  vec4 diffuseColor = vec4(diffuse, alpha);
  if (dashed) {
    if (vUv.y < -1.0 || vUv.y > 1.0) discard;
    if (mod(vLineDistance + dashOffset, dashSize + gapSize) > dashSize) discard;
  }
  if (abs(vUv.y) > 1.0) {
    float a = vUv.x;
    float b = (vUv.y > 0.0) ? vUv.y - 1.0 : vUv.y + 1.0;
    float len2 = a * a + b * b;
    if (len2 > 1.0) discard;
  }
  gl_FragColor = vec4(diffuseColor.rgb, alpha);
  #include <premultiplied_alpha_fragment>
}
`

/** What a WideLineMaterial draws: LineMaterial's parameters of the same names (linewidth in CSS pixels). */
export interface WideLineMaterialParameters {
  color: number
  linewidth: number
  opacity?: number
  transparent?: boolean
  /** Dashes along the line (computeLineDistances, wide-line-dashes.ts, must have run), in world units. */
  dashed?: { dashSize: number; gapSize: number }
}

/** LineMaterial for screen-space widths only (see the top of this file). */
export class WideLineMaterial extends ShaderMaterial {
  /** The size of the viewport the line is drawn into, in pixels (as LineMaterial.resolution). */
  readonly resolution: Vector2

  constructor(parameters: WideLineMaterialParameters) {
    const resolution = new Vector2()
    super({
      uniforms: {
        // three's working colour space is linear; the canvas's is sRGB (see the top of this file).
        diffuse: { value: new Color(parameters.color).convertLinearToSRGB() },
        opacity: { value: parameters.opacity ?? 1 },
        linewidth: { value: parameters.linewidth },
        resolution: { value: resolution },
        dashScale: { value: 1 },
        dashOffset: { value: 0 },
        dashSize: { value: parameters.dashed?.dashSize ?? 1 },
        gapSize: { value: parameters.dashed?.gapSize ?? 1 },
        // A uniform, not LineMaterial's USE_DASH define: dashed and solid lines share one shader program, one compile
        // fewer before #/interpolation's first frame (it draws both).
        dashed: { value: Boolean(parameters.dashed) },
      },
      vertexShader: VERTEX,
      fragmentShader: FRAGMENT,
      transparent: parameters.transparent ?? false,
    })
    // Solid lines have no dash distances: attribute 0 must be one every line has (a disabled attribute 0 makes desktop
    // OpenGL emulate it, with a warning). Set here: three's setValues skips a property that starts undefined.
    this.index0AttributeName = 'position'
    this.resolution = resolution
  }
}

const _viewport = /*@__PURE__*/ new Vector4()

/** A wide polyline: a mesh of WideLineGeometry drawn with a WideLineMaterial (Line2's look, no instancing). */
export class WideLine extends Mesh<WideLineGeometry, WideLineMaterial> {
  constructor(geometry = new WideLineGeometry(), material: WideLineMaterial) {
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
