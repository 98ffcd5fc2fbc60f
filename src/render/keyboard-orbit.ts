/**
 * The camera's keyboard path (WCAG 2.1.1), for every stage's view alike: with the view focused, the arrows orbit the
 * camera about its target, + and − zoom, Home (or 0) puts it back where it started. A key the shell or the scene
 * has already taken (a scene's ← → step, the gimbal's arrows) is left to them: the stage hears it after them and only
 * when its default was not prevented (src/render/stage.ts).
 */
import { type PerspectiveCamera, Quaternion, Spherical, Vector3 } from 'three'

/** One arrow press turns the camera by this much: 24 presses go round once, few enough to be quick. */
export const ORBIT_STEP_RADIANS = Math.PI / 12
/** One + or − press: the distance to the target times 0.8 or 1.25 (five presses double or halve the picture). */
export const ZOOM_FACTOR = 0.8
/** The polar angle stays this far from the poles, as OrbitControls' does (looking straight down flips the up vector). */
const POLE_MARGIN = 1e-3

export type OrbitMove = { azimuth: number; polar: number; zoom: number } | 'home'

/** The move a key asks for, or null for a key that is not the camera's. */
export function orbitMoveOf(
  event: Pick<KeyboardEvent, 'key' | 'ctrlKey' | 'metaKey' | 'altKey'>,
): OrbitMove | null {
  if (event.ctrlKey || event.metaKey || event.altKey) return null
  switch (event.key) {
    case 'ArrowLeft':
      return { azimuth: -ORBIT_STEP_RADIANS, polar: 0, zoom: 1 }
    case 'ArrowRight':
      return { azimuth: ORBIT_STEP_RADIANS, polar: 0, zoom: 1 }
    case 'ArrowUp':
      return { azimuth: 0, polar: -ORBIT_STEP_RADIANS, zoom: 1 }
    case 'ArrowDown':
      return { azimuth: 0, polar: ORBIT_STEP_RADIANS, zoom: 1 }
    case '+':
    case '=':
      return { azimuth: 0, polar: 0, zoom: ZOOM_FACTOR }
    case '-':
    case '_':
      return { azimuth: 0, polar: 0, zoom: 1 / ZOOM_FACTOR }
    case 'Home':
    case '0':
      return 'home'
    default:
      return null
  }
}

const _offset = new Vector3()
const _spherical = new Spherical()
const _toYUp = new Quaternion()
const _fromYUp = new Quaternion()
const _yUp = new Vector3(0, 1, 0)

/**
 * Turns the camera about `target` on the sphere it is on, as OrbitControls does: the azimuth about the camera's up
 * vector, the polar angle from it (kept off the poles), the distance times `zoom`. The camera keeps looking at the
 * target.
 */
export function orbitCamera(
  camera: PerspectiveCamera,
  target: Vector3,
  move: { azimuth: number; polar: number; zoom: number },
): void {
  _toYUp.setFromUnitVectors(camera.up, _yUp)
  _fromYUp.copy(_toYUp).invert()
  _offset.subVectors(camera.position, target).applyQuaternion(_toYUp)
  _spherical.setFromVector3(_offset)
  _spherical.theta -= move.azimuth
  _spherical.phi = Math.min(Math.PI - POLE_MARGIN, Math.max(POLE_MARGIN, _spherical.phi + move.polar))
  _spherical.radius *= move.zoom
  _offset.setFromSpherical(_spherical).applyQuaternion(_fromYUp)
  camera.position.copy(target).add(_offset)
  camera.lookAt(target)
}
