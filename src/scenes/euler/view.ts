/**
 * The two 3D views of #/euler: the same aircraft turned about its LOCAL axes (Euler order 1-2-3, the local axes
 * labelled with the lecture's primes x′, y″ …) and about the GLOBAL axes (fixed angles, the reverse order 3-2-1),
 * each with a ring guide about the axis of the step being turned. Both share the page's renderer.
 */
import {
  Group,
  Mesh,
  MeshBasicMaterial,
  CylinderGeometry,
  TorusGeometry,
  ConeGeometry,
  Vector3,
  type Object3D,
} from 'three'
import type { SharedRenderer } from '../../render/renderer'
import { createAircraft, type Aircraft } from '../../render/aircraft'
import { fromThreeQuaternion, toThreeQuaternion } from '../../render/convert'
import { AXIS_COLORS, createAxes, createStage, type Stage, zUpStageOptions } from '../../render/stage'
import type { Order, Quat } from '../../math'
import { primedAxisNames, sideQuaternions, stepAxes } from './model'

const AXIS_INDEX: Record<string, number> = { x: 0, y: 1, z: 2 }
const UNIT = [new Vector3(1, 0, 0), new Vector3(0, 1, 0), new Vector3(0, 0, 1)] as const
const Y_UP = new Vector3(0, 1, 0)
/** The sphere every view frames, for any aspect ratio: the global axes (2.5) with their labels. */
const FIT_RADIUS = 2.85

interface SideView {
  readonly stage: Stage
  readonly aircraft: Aircraft
  /** Shows the body axes labelled for `applied` steps (local side: x, x′, x″, x‴). */
  showAxes(applied: number): void
  /** The body's orientation, [s, x, y, z]. */
  orient(q: Quat): void
  /** The rotation guide (a ring about the axis of the step being turned), or hidden. */
  guide(direction: Vector3 | null, axis: string, strong: boolean, sign: number): void
  dispose(): void
}

function fadeMaterials(root: Object3D, opacity: number): void {
  root.traverse((node) => {
    const material = (node as { material?: { transparent: boolean; opacity: number } }).material
    if (material) {
      material.transparent = true
      material.opacity = opacity
    }
  })
}

function createSideView(renderer: SharedRenderer, element: HTMLElement, local: boolean): SideView {
  const stage = createStage(renderer, element, zUpStageOptions([5.2, 3.6, 2.9], FIT_RADIUS))
  const globalAxes = createAxes(2.5)
  fadeMaterials(globalAxes, local ? 0.35 : 0.85)
  stage.scene.add(globalAxes)
  const aircraft = createAircraft()
  stage.scene.add(aircraft.object)
  // Body axes: four labelled variants on the local side (primes after each step), one unlabelled on the global side.
  const axesVariants = local
    ? [0, 1, 2, 3].map((applied) => createAxes(1.9, primedAxisNames(applied)))
    : [createAxes(1.6, ['', '', ''])]
  if (!local) fadeMaterials(axesVariants[0], 0.5)
  for (const axes of axesVariants) aircraft.object.add(axes)

  const guide = new Group()
  const guideMaterial = new MeshBasicMaterial({ color: 0xffffff, transparent: true, opacity: 0.9 })
  const ring = new Mesh(new TorusGeometry(1.45, 0.035, 8, 72), guideMaterial)
  ring.rotation.x = Math.PI / 2 // the torus's normal (+z) onto the group's +y, the rotation axis
  const arrow = new Mesh(new ConeGeometry(0.11, 0.3, 14), guideMaterial)
  arrow.position.set(1.45, 0, 0)
  // At +x, a positive (right-handed) turn about +y heads for −z: the cone (built along +y) is turned onto −z.
  arrow.rotation.x = -Math.PI / 2
  const shaft = new Mesh(new CylinderGeometry(0.035, 0.035, 5.2, 8), guideMaterial)
  guide.add(ring, arrow, shaft)
  guide.visible = false
  stage.scene.add(guide)

  return {
    stage,
    aircraft,
    showAxes(applied) {
      axesVariants.forEach((axes, index) => (axes.visible = local ? index === applied : true))
    },
    orient(q) {
      toThreeQuaternion(q, aircraft.object.quaternion)
      aircraft.object.updateMatrixWorld(true)
    },
    guide(direction, axis, strong, sign) {
      guide.visible = direction !== null
      if (!direction) return
      arrow.scale.y = sign < 0 ? -1 : 1
      guide.quaternion.setFromUnitVectors(Y_UP, direction)
      guideMaterial.color.setHex(AXIS_COLORS[axis as 'x' | 'y' | 'z'])
      guideMaterial.opacity = strong ? 0.95 : 0.35
    },
    dispose() {
      // The stage disposes the whole scene, the aircraft with the labelled axes it carries. (Aircraft.dispose()
      // alone would free only its own meshes and detach it, leaving the label textures of its axes behind.)
      stage.dispose()
    },
  }
}

export interface EulerViews {
  /** Shows both sides at `progress` (0…3, continuous while a step animates). */
  update(anglesDegrees: readonly number[], order: Order, progress: number): void
  /** The drawn aircraft's orientations [local, global], [s, x, y, z] (for inspect()). */
  aircraftQuaternions(): Quat[]
  dispose(): void
}

export function createEulerViews(
  renderer: SharedRenderer,
  localElement: HTMLElement,
  globalElement: HTMLElement,
): EulerViews {
  const localSide = createSideView(renderer, localElement, true)
  const globalSide = createSideView(renderer, globalElement, false)
  const axisDirection = (q: Quat | null, axis: string): Vector3 => {
    const direction = UNIT[AXIS_INDEX[axis]].clone()
    if (q) direction.applyQuaternion(toThreeQuaternion(q))
    return direction
  }
  return {
    update(anglesDegrees, order, progress) {
      const sides = sideQuaternions(anglesDegrees, order, progress)
      localSide.orient(sides.local)
      globalSide.orient(sides.global)
      const applied = Math.floor(progress + 1e-9)
      localSide.showAxes(applied)
      globalSide.showAxes(applied)
      // The step being turned; at rest, the last one done (the one the captions describe), or the first.
      const moving = progress > applied + 1e-9
      const turning = moving ? applied + 1 : Math.max(applied, 1)
      const axes = stepAxes(order, turning)
      const before = sideQuaternions(anglesDegrees, order, turning - 1)
      const localSign = Math.sign(anglesDegrees[axes.local.angle])
      const globalSign = Math.sign(anglesDegrees[axes.global.angle])
      localSide.guide(axisDirection(before.local, axes.local.axis), axes.local.axis, moving, localSign)
      globalSide.guide(axisDirection(null, axes.global.axis), axes.global.axis, moving, globalSign)
      localSide.stage.requestRender()
    },
    aircraftQuaternions: () => [
      fromThreeQuaternion(localSide.aircraft.object.quaternion),
      fromThreeQuaternion(globalSide.aircraft.object.quaternion),
    ],
    dispose() {
      localSide.dispose()
      globalSide.dispose()
    },
  }
}
