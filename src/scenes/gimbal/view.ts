/**
 * #/gimbal's 3D view: the aircraft in the physical gimbal (src/render/gimbal-rings.ts), its local axes and the
 * faded global axes, and what a press on the view grabs (the aircraft, or nothing: the camera orbits).
 */
import {
  Quaternion,
  Raycaster,
  Sphere,
  Vector2,
  Vector3,
  type Mesh,
  type Object3D,
  type TorusGeometry,
} from 'three'
import type { SharedRenderer } from '../../render/renderer'
import { createAircraft } from '../../render/aircraft'
import { fromThreeQuaternion } from '../../render/convert'
import { createGimbalRings } from '../../render/gimbal-rings'
import { createAxes, createStage, type Stage, zUpStageOptions } from '../../render/stage'
import type { Quat } from '../../math'
import type { Derived } from './model'
import type { GimbalState } from './state'

/** A mouse press inside this sphere about the centre turns the aircraft; outside it turns the camera. */
const GRAB_RADIUS = 1.5
/**
 * A finger turns the aircraft only from its handle: the aircraft's own body, or this small sphere about its centre
 * (a fingertip is wide), when no ring lies in front of it. Anywhere else, a ring's body included, one finger orbits
 * the camera and two pinch to zoom.
 */
const HANDLE_RADIUS = 0.45
/** The sphere the camera frames for any aspect ratio: the rings, the stand and the global axes with their labels. */
const FIT_RADIUS = 3.1

export interface GimbalView {
  readonly stage: Stage
  update(state: GimbalState, derived: Derived): void
  /** Whether a press at these client coordinates grabs the aircraft (touch: only its handle). */
  grabs(clientX: number, clientY: number, touch: boolean): boolean
  /** The aircraft's world orientation as the scene graph has it. */
  aircraftQuaternion(): Quat
  /**
   * For tests: client coordinates of a ring's body over the aircraft's grab sphere but off the aircraft, and the
   * camera's position.
   */
  probe(): { ring: [number, number]; camera: [number, number, number] }
  readonly rings: ReturnType<typeof createGimbalRings>
  dispose(): void
}

export function createGimbalView(
  renderer: SharedRenderer,
  element: HTMLElement,
  initial: GimbalState,
): GimbalView {
  const stage = createStage(renderer, element, zUpStageOptions([6.4, 4.6, 3.6], FIT_RADIUS, 42))
  const rings = createGimbalRings(initial.order, initial.kind)
  stage.scene.add(rings.object)
  const aircraft = createAircraft()
  rings.mount.add(aircraft.object)
  rings.mount.add(createAxes(1.75, ['x′', 'y′', 'z′']))
  const globalAxes = createAxes(3.1)
  globalAxes.traverse((node) => {
    const material = (node as { material?: { transparent: boolean; opacity: number } }).material
    if (material) {
      material.transparent = true
      material.opacity = 0.45
    }
  })
  stage.scene.add(globalAxes)

  let shownNesting = `${initial.order}:${initial.kind}`
  const raycaster = new Raycaster()
  const pointer = new Vector2()
  const grabSphere = new Sphere(new Vector3(), GRAB_RADIUS)
  const handleSphere = new Sphere(new Vector3(), HANDLE_RADIUS)
  const hit = new Vector3()

  /** The ring bodies (tori and their pins; not the hidden lock halos or the thin axis lines). */
  const ringBodies = (): Object3D[] => {
    const bodies: Object3D[] = []
    rings.object.traverse((node) => {
      if (node.name.startsWith('ring-')) bodies.push(node)
    })
    return bodies
  }
  const nearest = (objects: Object3D[]): number => {
    const hits = raycaster
      .intersectObjects(objects, true)
      .filter((h) => h.object.visible && h.object.name !== 'lock-halo')
    return hits.length ? hits[0].distance : Infinity
  }

  return {
    stage,
    rings,
    update(state, derived) {
      const nestingKey = `${state.order}:${state.kind}`
      if (nestingKey !== shownNesting) {
        rings.setNesting(state.order, state.kind)
        shownNesting = nestingKey
      }
      rings.setAngles(derived.radians)
      rings.setLockHighlight(derived.lock.glow)
      stage.requestRender()
    },
    grabs(clientX, clientY, touch) {
      const rect = element.getBoundingClientRect()
      pointer.set(((clientX - rect.left) / rect.width) * 2 - 1, -((clientY - rect.top) / rect.height) * 2 + 1)
      raycaster.setFromCamera(pointer, stage.camera)
      if (!touch) return raycaster.ray.intersectSphere(grabSphere, hit) !== null
      const handle = Math.min(
        nearest([aircraft.object]),
        raycaster.ray.intersectSphere(handleSphere, hit) ? hit.distanceTo(raycaster.ray.origin) : Infinity,
      )
      return handle < Infinity && handle <= nearest(ringBodies())
    },
    aircraftQuaternion() {
      const world = new Quaternion()
      aircraft.object.getWorldQuaternion(world)
      return fromThreeQuaternion(world)
    },
    probe() {
      // A point on a ring's body that lies over the aircraft's grab sphere (a mouse there turns the aircraft) but
      // not over the aircraft or its handle: where a finger must orbit.
      const rect = element.getBoundingClientRect()
      let ring: [number, number] = [0, 0]
      search: for (const body of ringBodies()) {
        const radius = (body as Mesh<TorusGeometry>).geometry.parameters.radius
        for (let i = 0; i < 64; i++) {
          const angle = (i / 64) * 2 * Math.PI
          const point = body.localToWorld(new Vector3(radius * Math.cos(angle), radius * Math.sin(angle), 0))
          point.project(stage.camera)
          const x = rect.left + ((point.x + 1) / 2) * rect.width
          const y = rect.top + ((1 - point.y) / 2) * rect.height
          if (!this.grabs(x, y, false)) continue
          if (nearest([aircraft.object]) < Infinity || raycaster.ray.intersectSphere(handleSphere, hit))
            continue
          if (nearest(ringBodies()) === Infinity) continue
          ring = [x, y]
          break search
        }
      }
      const { x, y, z } = stage.camera.position
      return { ring, camera: [x, y, z] }
    },
    dispose() {
      stage.dispose()
      rings.dispose()
      aircraft.dispose()
    },
  }
}
