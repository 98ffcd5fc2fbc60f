/**
 * The aircraft of the orientation scenes (gimbal, Euler angles, axis–angle, interpolation),
 * built from a few primitives so it costs no download.
 *
 * Its body frame is the lecture's roll–pitch–yaw frame: x forward (the nose; roll is about x),
 * y along the LEFT wing (pitch is about y), z up (yaw is about z). That is right-handed:
 * x × y = z. The right (starboard) wing is therefore along −y. As on a real aircraft, the
 * left wing tip carries a red light and the right one a green light; the right wing is also
 * painted with a stripe, and the nose cone is orange, so both read from the back of a hall.
 */
import {
  BoxGeometry,
  type BufferGeometry,
  Color,
  ConeGeometry,
  CylinderGeometry,
  Euler,
  Float32BufferAttribute,
  Group,
  Matrix4,
  Mesh,
  MeshLambertMaterial,
  Quaternion,
  SphereGeometry,
  Vector3,
} from 'three'
import { mergeIndexed } from './merge'
import { disposeObject } from './dispose'

export const AIRCRAFT_COLORS = {
  body: 0xe8ebf0,
  nose: 0xf28c28,
  cockpit: 0x2b5f9e,
  leftLight: 0xd62728,
  rightLight: 0x1f9e3a,
  rightStripe: 0x1f9e3a,
  tail: 0x5b6b82,
} as const

/** Points on the model in its body frame, for trails and labels. */
export const AIRCRAFT_POINTS = {
  noseTip: new Vector3(1.35, 0, 0),
  rightWingTip: new Vector3(-0.1, -1.25, 0),
  leftWingTip: new Vector3(-0.1, 1.25, 0),
  tailTip: new Vector3(-1.05, 0, 0.62),
} as const

export interface Aircraft {
  /** Set its quaternion (or matrix) to orient it; the body frame is described above. */
  readonly object: Group
  dispose(): void
}

/**
 * Builds one aircraft about 2.7 units long: one mesh, one material, one draw call. Its parts are merged
 * into a single geometry whose vertex colours carry the paint (ten separate meshes cost ten draw calls,
 * and a scene shows up to four aircraft). Each call has its own geometry and material.
 */
export function createAircraft(options: { bodyColor?: number; opacity?: number } = {}): Aircraft {
  const transparent = (options.opacity ?? 1) < 1
  const bodyColor = options.bodyColor ?? AIRCRAFT_COLORS.body
  const parts: BufferGeometry[] = []
  const _color = new Color()
  /** A part: its geometry moved into place in the body frame and painted one colour. */
  const part = (
    geometry: BufferGeometry,
    color: number,
    place: {
      position?: [number, number, number]
      rotation?: [number, number, number]
      scale?: [number, number, number]
    },
  ): void => {
    const matrix = new Matrix4().compose(
      new Vector3(...(place.position ?? [0, 0, 0])),
      new Quaternion().setFromEuler(new Euler(...(place.rotation ?? [0, 0, 0]))),
      new Vector3(...(place.scale ?? [1, 1, 1])),
    )
    geometry.applyMatrix4(matrix)
    _color.setHex(color)
    const count = geometry.getAttribute('position').count
    const colors = new Float32Array(count * 3)
    for (let i = 0; i < count; i++) _color.toArray(colors, 3 * i)
    geometry.setAttribute('color', new Float32BufferAttribute(colors, 3))
    parts.push(geometry)
  }

  // Tessellation: the wing-tip lights are a few pixels wide even in a 1920×1080 lecture view, and the cockpit
  // is a small dome, so they have fewer facets than the fuselage, whose outline is the longest curve on the model
  // (SwiftShader's frame cost grows with triangles: several aircraft are drawn at once).
  // Fuselage along x: CylinderGeometry is built along y, so turn it onto x.
  part(new CylinderGeometry(0.16, 0.11, 2.1, 20), bodyColor, {
    position: [0.05, 0, 0],
    rotation: [0, 0, -Math.PI / 2],
  })
  part(new ConeGeometry(0.16, 0.3, 20), AIRCRAFT_COLORS.nose, {
    position: [1.25, 0, 0],
    rotation: [0, 0, -Math.PI / 2],
  })
  part(new SphereGeometry(0.13, 12, 6, 0, Math.PI * 2, 0, Math.PI / 2), AIRCRAFT_COLORS.cockpit, {
    position: [0.62, 0, 0.1],
    scale: [2.0, 1, 0.9],
  })
  // Wings along y; the right wing (−y) gets a stripe.
  part(new BoxGeometry(0.5, 2.4, 0.05), bodyColor, { position: [-0.05, 0, 0] })
  part(new BoxGeometry(0.2, 0.9, 0.055), AIRCRAFT_COLORS.rightStripe, { position: [-0.05, -0.7, 0.002] })
  part(new SphereGeometry(0.07, 8, 6), AIRCRAFT_COLORS.leftLight, {
    position: AIRCRAFT_POINTS.leftWingTip.toArray(),
  })
  part(new SphereGeometry(0.07, 8, 6), AIRCRAFT_COLORS.rightLight, {
    position: AIRCRAFT_POINTS.rightWingTip.toArray(),
  })
  // Tail: horizontal stabiliser and the fin (up, +z).
  part(new BoxGeometry(0.3, 0.9, 0.04), AIRCRAFT_COLORS.tail, { position: [-0.9, 0, 0.02] })
  part(new BoxGeometry(0.36, 0.04, 0.5), AIRCRAFT_COLORS.tail, {
    position: [-0.92, 0, 0.32],
    rotation: [0, -0.35, 0],
  })

  const geometry = mergeIndexed(parts)
  for (const piece of parts) piece.dispose()
  const material = new MeshLambertMaterial({
    vertexColors: true,
    transparent,
    opacity: options.opacity ?? 1,
    depthWrite: !transparent,
  })
  const group = new Group()
  group.name = 'aircraft'
  const mesh = new Mesh(geometry, material)
  mesh.name = 'aircraft-body'
  group.add(mesh)

  return {
    object: group,
    dispose() {
      disposeObject(group) // also frees anything a scene attached to it (labels, axes)
    },
  }
}
