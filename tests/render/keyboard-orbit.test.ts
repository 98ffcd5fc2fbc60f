/**
 * The camera's keyboard path: an orbit is a turn about the camera's up vector through the target, so 2π / step presses
 * bring the camera back (a property, not a pasted position); ↑ ↓ never pass the pole; + then − is the identity on the
 * distance; and the keys with a modifier are not the camera's.
 */
import { PerspectiveCamera, Vector3 } from 'three'
import { describe, expect, it } from 'vitest'
import { ORBIT_STEP_RADIANS, ZOOM_FACTOR, orbitCamera, orbitMoveOf } from '../../src/render/keyboard-orbit'

/** A few float64 roundings per press (a quaternion, a spherical round trip: ~20 ulps of 1) times 24 presses. */
const TOLERANCE = 24 * 20 * Number.EPSILON * 10

const cameraAt = (
  x: number,
  y: number,
  z: number,
  up: [number, number, number] = [0, 0, 1],
): PerspectiveCamera => {
  const camera = new PerspectiveCamera()
  camera.up.set(...up)
  camera.position.set(x, y, z)
  return camera
}

describe('keyboard orbit', () => {
  it('a full circle of → presses comes back, keeping the height along up (z) and the distance', () => {
    const camera = cameraAt(4, 3, 5)
    const target = new Vector3(0.5, -1, 0.25)
    const start = camera.position.clone()
    const presses = Math.round((2 * Math.PI) / ORBIT_STEP_RADIANS)
    for (let i = 0; i < presses; i++) {
      orbitCamera(
        camera,
        target,
        orbitMoveOf({ key: 'ArrowRight', ctrlKey: false, metaKey: false, altKey: false }) as never,
      )
      expect(camera.position.z).toBeCloseTo(start.z, 12)
      expect(camera.position.distanceTo(target)).toBeCloseTo(start.distanceTo(target), 12)
    }
    expect(camera.position.distanceTo(start)).toBeLessThan(TOLERANCE * start.length())
  })

  it('↑ stops short of the pole, and the camera still looks at the target', () => {
    const camera = cameraAt(3, 0, 0)
    const target = new Vector3()
    for (let i = 0; i < 20; i++)
      orbitCamera(camera, target, { azimuth: 0, polar: -ORBIT_STEP_RADIANS, zoom: 1 })
    const direction = camera.position.clone().normalize()
    expect(direction.z).toBeLessThan(1)
    expect(direction.z).toBeGreaterThan(Math.cos(0.01))
    const looking = new Vector3(0, 0, -1).applyQuaternion(camera.quaternion)
    expect(looking.dot(direction)).toBeCloseTo(-1, 9)
  })

  it('+ then − leaves the distance; modifiers and other keys are not the camera’s', () => {
    const camera = cameraAt(0, -5, 2)
    const target = new Vector3()
    const distance = camera.position.length()
    orbitCamera(camera, target, { azimuth: 0, polar: 0, zoom: ZOOM_FACTOR })
    expect(camera.position.length()).toBeCloseTo(distance * ZOOM_FACTOR, 12)
    orbitCamera(camera, target, { azimuth: 0, polar: 0, zoom: 1 / ZOOM_FACTOR })
    expect(camera.position.length()).toBeCloseTo(distance, 12)
    const plain = { ctrlKey: false, metaKey: false, altKey: false }
    expect(orbitMoveOf({ ...plain, key: 'Home' })).toBe('home')
    expect(orbitMoveOf({ ...plain, key: 'ArrowLeft', altKey: true })).toBeNull()
    expect(orbitMoveOf({ ...plain, key: 'x' })).toBeNull()
  })
})
