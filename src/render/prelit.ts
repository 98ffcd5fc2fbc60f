/**
 * Faces whose vertex colours are the finished picture: lit already (bake-lambert.ts) and converted once, on the CPU,
 * into the canvas's colour space (sRGB), drawn by a shader that passes them on.
 *
 * Why: three.js ends every fragment shader with the conversion of its linear colour to the output colour space
 * (the colorspace_fragment chunk: sRGB's transfer function, three pow() a fragment). The software GL of the bench and
 * the lecture-hall fallback (SwiftShader) evaluates pow as a long polynomial, at every fragment: on #/scale, whose
 * baked ground, markings and crate fill most of the view, the conversion was about 30% of the frame (lecture
 * presentation, 1920×1080, measured by leaving it out of those meshes' shader).
 *
 * Where every vertex of a triangle has the same colour (a flat face baked by bakeLambert, painted one colour) the
 * interpolated colour is that colour at every fragment, so converting it per vertex gives every fragment the value
 * the per-fragment conversion gives, up to float32 rounding (far below an 8-bit channel's 1/255): the same picture.
 * Faces whose vertices differ in colour would be converted wrongly between them; such geometry must keep
 * MeshBasicMaterial.
 *
 * The vertex shader is three's basic one without its options (no skinning, morphs, instancing, clipping): the model-view
 * product in the same order, so float32 positions (the scale scene's subject) move on the screen exactly as before.
 * Everything here is drawn into the canvas (no render targets in the app), whose colour space is sRGB.
 */
import { type BufferGeometry, Color, Float32BufferAttribute, ShaderMaterial } from 'three'

const VERTEX = /* glsl */ `
varying vec3 vColor;
void main() {
  vColor = color;
  vec4 mvPosition = vec4(position, 1.0);
  mvPosition = modelViewMatrix * mvPosition;
  gl_Position = projectionMatrix * mvPosition;
}
`

const FRAGMENT = /* glsl */ `
varying vec3 vColor;
void main() {
  gl_FragColor = vec4(vColor, 1.0);
}
`

/** Draws a geometry's vertex colours as they are (see the top of this file): prepare them with toOutputColors. */
export class PrelitMaterial extends ShaderMaterial {
  constructor() {
    super({ vertexShader: VERTEX, fragmentShader: FRAGMENT, vertexColors: true })
  }
}

const _color = /*@__PURE__*/ new Color()

/**
 * Converts the geometry's vertex colours (three's working space, linear sRGB) into the canvas's sRGB, for
 * PrelitMaterial. Throws where a triangle's three vertices differ in colour (the conversion would be wrong between
 * them). Returns the geometry.
 */
export function toOutputColors<T extends BufferGeometry>(geometry: T): T {
  if (geometry.index) throw new Error('toOutputColors: an indexed geometry shares vertices between faces')
  const source = geometry.getAttribute('color')
  const out = new Float32Array(source.count * 3)
  for (let i = 0; i < source.count; i++) {
    const first = i - (i % 3)
    if (
      source.getX(i) !== source.getX(first) ||
      source.getY(i) !== source.getY(first) ||
      source.getZ(i) !== source.getZ(first)
    )
      throw new Error(`toOutputColors: triangle ${first / 3} has vertices of different colours`)
    _color.setRGB(source.getX(i), source.getY(i), source.getZ(i)).convertLinearToSRGB()
    out[3 * i] = _color.r
    out[3 * i + 1] = _color.g
    out[3 * i + 2] = _color.b
  }
  geometry.setAttribute('color', new Float32BufferAttribute(out, 3))
  return geometry
}
