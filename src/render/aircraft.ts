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
  ConeGeometry,
  CylinderGeometry,
  Group,
  Mesh,
  MeshStandardMaterial,
  SphereGeometry,
  Vector3,
} from 'three'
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

/** Builds one aircraft about 2.7 units long. Each call has its own geometries and materials. */
export function createAircraft(options: { bodyColor?: number; opacity?: number } = {}): Aircraft {
  const transparent = (options.opacity ?? 1) < 1
  const material = (color: number): MeshStandardMaterial =>
    new MeshStandardMaterial({
      color,
      roughness: 0.55,
      metalness: 0.1,
      transparent,
      opacity: options.opacity ?? 1,
      depthWrite: !transparent,
    })
  const body = material(options.bodyColor ?? AIRCRAFT_COLORS.body)
  const group = new Group()
  group.name = 'aircraft'

  // Fuselage along x: CylinderGeometry is built along y, so turn it onto x.
  const fuselage = new Mesh(new CylinderGeometry(0.16, 0.11, 2.1, 20), body)
  fuselage.rotation.z = -Math.PI / 2
  fuselage.position.x = 0.05
  group.add(fuselage)

  const nose = new Mesh(new ConeGeometry(0.16, 0.3, 20), material(AIRCRAFT_COLORS.nose))
  nose.rotation.z = -Math.PI / 2
  nose.position.x = 1.25
  group.add(nose)

  const cockpit = new Mesh(
    new SphereGeometry(0.13, 16, 10, 0, Math.PI * 2, 0, Math.PI / 2),
    material(AIRCRAFT_COLORS.cockpit),
  )
  cockpit.scale.set(2.0, 1, 0.9)
  cockpit.position.set(0.62, 0, 0.1)
  group.add(cockpit)

  // Wings along y; the right wing (−y) gets a stripe.
  const wing = new Mesh(new BoxGeometry(0.5, 2.4, 0.05), body)
  wing.position.set(-0.05, 0, 0)
  group.add(wing)
  const stripe = new Mesh(new BoxGeometry(0.2, 0.9, 0.055), material(AIRCRAFT_COLORS.rightStripe))
  stripe.position.set(-0.05, -0.7, 0.002)
  group.add(stripe)
  const lightGeometry = new SphereGeometry(0.07, 12, 8)
  const leftLight = new Mesh(lightGeometry, material(AIRCRAFT_COLORS.leftLight))
  leftLight.position.copy(AIRCRAFT_POINTS.leftWingTip)
  const rightLight = new Mesh(lightGeometry.clone(), material(AIRCRAFT_COLORS.rightLight))
  rightLight.position.copy(AIRCRAFT_POINTS.rightWingTip)
  group.add(leftLight, rightLight)

  // Tail: horizontal stabiliser and the fin (up, +z).
  const tailMaterial = material(AIRCRAFT_COLORS.tail)
  const stabiliser = new Mesh(new BoxGeometry(0.3, 0.9, 0.04), tailMaterial)
  stabiliser.position.set(-0.9, 0, 0.02)
  group.add(stabiliser)
  const fin = new Mesh(new BoxGeometry(0.36, 0.04, 0.5), tailMaterial)
  fin.position.set(-0.92, 0, 0.32)
  fin.rotation.y = -0.35
  group.add(fin)

  return {
    object: group,
    dispose() {
      disposeObject(group) // also frees anything a scene attached to it (labels, axes)
    },
  }
}
