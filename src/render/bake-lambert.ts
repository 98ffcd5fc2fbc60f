/**
 * Lambert shading baked into vertex colours, for static flat-faced meshes drawn with MeshBasicMaterial: the same
 * picture as MeshLambertMaterial under the same lights, with the cheapest fragment shader three.js has.
 *
 * What MeshLambertMaterial computes (three.js r155+ lighting, no legacy light scaling; the shader chunks
 * lights_lambert_pars_fragment, lights_fragment_begin, lights_pars_begin), per fragment, with c the diffuse colour
 * times the vertex colour (linear), n the normalized interpolated normal, and for each directional light l its unit
 * direction (position − target) and E its colour × intensity (linear):
 *
 *   outgoing = c/π · (Σ ambient colour × intensity + Σ saturate(n · l) E)
 *
 * then the output colour-space conversion. MeshBasicMaterial outputs c = material colour × vertex colour, through
 * the same conversion. On a flat face n is the same at every fragment (the face's normal: every vertex of the face
 * carries it), so the bracket is constant over the face and the baked vertex colour c/π · (…) gives every fragment
 * the Lambert value, up to float32 rounding in a different order (a few ulps of a number ≤ a few units, far below
 * the 1/255 of an 8-bit channel). Lights must stay fixed in the world and the mesh must not rotate: n and l are
 * taken in world coordinates here, and a translation does not change them.
 *
 * On a curved surface (smooth normals) a baked colour would be interpolated linearly between vertices instead of
 * evaluated per fragment (Gouraud shading): not exact, so such parts are left to MeshLambertMaterial.
 */
import {
  type AmbientLight,
  type BufferGeometry,
  Color,
  type DirectionalLight,
  Float32BufferAttribute,
  type Object3D,
  Vector3,
} from 'three'

/** The lights a baked mesh is lit by, in the form the bake needs: world directions and linear irradiance. */
export interface BakedLights {
  readonly ambient: Color
  readonly directional: readonly { direction: Vector3; irradiance: Color }[]
}

/** The ambient and directional lights among `objects` (a scene's children), as three.js's renderer sees them. */
export function lightsOf(objects: readonly Object3D[]): BakedLights {
  const ambient = new Color(0, 0, 0)
  const directional: { direction: Vector3; irradiance: Color }[] = []
  for (const object of objects) {
    if ((object as AmbientLight).isAmbientLight) {
      const light = object as AmbientLight
      ambient.r += light.color.r * light.intensity
      ambient.g += light.color.g * light.intensity
      ambient.b += light.color.b * light.intensity
    } else if ((object as DirectionalLight).isDirectionalLight) {
      const light = object as DirectionalLight
      light.updateMatrixWorld()
      light.target.updateMatrixWorld()
      // As WebGLLights: the light's world position minus its target's, normalized.
      const direction = new Vector3()
        .setFromMatrixPosition(light.matrixWorld)
        .sub(new Vector3().setFromMatrixPosition(light.target.matrixWorld))
        .normalize()
      directional.push({ direction, irradiance: light.color.clone().multiplyScalar(light.intensity) })
    }
  }
  return { ambient, directional }
}

/**
 * Replaces the geometry's vertex colours (linear; white where it has none) by their Lambert-lit values under
 * `lights`, from its normals (world coordinates). Returns the geometry. Exact for flat faces only (see above).
 */
export function bakeLambert<T extends BufferGeometry>(geometry: T, lights: BakedLights): T {
  const normals = geometry.getAttribute('normal')
  const count = geometry.getAttribute('position').count
  const source = geometry.getAttribute('color')
  const colors = new Float32Array(count * 3)
  const n = new Vector3()
  for (let i = 0; i < count; i++) {
    n.fromBufferAttribute(normals, i).normalize()
    let r = lights.ambient.r,
      g = lights.ambient.g,
      b = lights.ambient.b
    for (const { direction, irradiance } of lights.directional) {
      const dotNL = Math.min(1, Math.max(0, n.dot(direction)))
      r += dotNL * irradiance.r
      g += dotNL * irradiance.g
      b += dotNL * irradiance.b
    }
    const cr = source ? source.getX(i) : 1,
      cg = source ? source.getY(i) : 1,
      cb = source ? source.getZ(i) : 1
    colors[3 * i] = (cr * r) / Math.PI
    colors[3 * i + 1] = (cg * g) / Math.PI
    colors[3 * i + 2] = (cb * b) / Math.PI
  }
  geometry.setAttribute('color', new Float32BufferAttribute(colors, 3))
  return geometry
}
