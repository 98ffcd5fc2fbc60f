/**
 * Dragging the aircraft (an arcball): the rotation between two points on a virtual ball over the view, taken in
 * camera coordinates and applied after the orientation at the press; the angles come back from the quaternion via
 * angles.fromQuat. A press the view does not grab (see GimbalView.grabs) goes to the camera's orbit controls.
 */
import { Quaternion, Vector3 } from 'three'
import { DisposeBag } from '../../render/dispose'
import { fromThreeQuaternion, toThreeQuaternion } from '../../render/convert'
import { angles as anglesCore } from '../../math'
import { anglesFromQuat, arcballPoint, derive, rotationBetween } from './model'
import type { GimbalState } from './state'
import type { GimbalView } from './view'

/** The arcball's radius as a share of the view's shorter side. */
const ARCBALL_SHARE = 0.42

export interface DragOptions {
  /** The element whose capture phase sees the press before the orbit controls on the view. */
  container: HTMLElement
  element: HTMLElement
  view: GimbalView
  state(): GimbalState
  /** A drag began (stop the demonstration). */
  start(): void
  /** The angles the drag gives. */
  move(angles: [number, number, number]): void
}

export function attachAircraftDrag(options: DragOptions): { dispose(): void } {
  const { container, element, view } = options
  const bag = new DisposeBag()
  const startQuaternion = new Quaternion()
  const cameraQuaternion = new Quaternion()
  const dragRotation = new Quaternion()
  const current = new Quaternion()
  const origin = new Vector3()
  let drag: {
    pointerId: number
    from: [number, number, number]
    centreX: number
    centreY: number
    radius: number
  } | null = null

  const ballPoint = (event: PointerEvent): [number, number, number] => {
    const d = drag!
    return arcballPoint((event.clientX - d.centreX) / d.radius, -(event.clientY - d.centreY) / d.radius)
  }

  const onPointerDown = (event: PointerEvent): void => {
    if (!element.contains(event.target as Node)) return
    // A press on the aircraft or a ring gives the keys to the scene: the shortcuts (space, arrows) then reach it
    // and are prevented, instead of scrolling the page (in an iframe: the host page) as keys of nobody.
    if (document.activeElement !== element) element.focus({ preventScroll: true })
    if (event.button > 0 || drag) return
    if (!view.grabs(event.clientX, event.clientY, event.pointerType === 'touch')) return // the camera takes it
    event.stopPropagation()
    event.preventDefault()
    options.start()
    const rect = element.getBoundingClientRect()
    const camera = view.stage.camera
    origin.set(0, 0, 0).project(camera)
    drag = {
      pointerId: event.pointerId,
      from: [0, 0, 1],
      centreX: rect.left + ((origin.x + 1) / 2) * rect.width,
      centreY: rect.top + ((1 - origin.y) / 2) * rect.height,
      radius: Math.max(40, ARCBALL_SHARE * Math.min(rect.width, rect.height)),
    }
    drag.from = ballPoint(event)
    const state = options.state()
    toThreeQuaternion(anglesCore.toQuat(derive(state).radians, state.order, state.kind), startQuaternion)
    element.setPointerCapture?.(event.pointerId)
    element.classList.add('dragging')
  }

  const onPointerMove = (event: PointerEvent): void => {
    if (!drag || event.pointerId !== drag.pointerId) return
    event.stopPropagation()
    const rotationInCamera = rotationBetween(drag.from, ballPoint(event))
    // A rotation about an axis given in camera coordinates, C·q·C⁻¹ in world coordinates, applied after the start.
    cameraQuaternion.copy(view.stage.camera.quaternion)
    toThreeQuaternion(rotationInCamera, dragRotation)
    dragRotation.premultiply(cameraQuaternion).multiply(cameraQuaternion.invert())
    current.copy(startQuaternion).premultiply(dragRotation)
    const state = options.state()
    options.move(anglesFromQuat(fromThreeQuaternion(current), state.order, state.kind))
  }

  const endDrag = (event: PointerEvent): void => {
    if (!drag || event.pointerId !== drag.pointerId) return
    if (element.hasPointerCapture?.(event.pointerId)) element.releasePointerCapture(event.pointerId)
    drag = null
    element.classList.remove('dragging')
  }

  // Capture phase on the container: runs before the orbit controls' own listener on the view.
  bag.listen(container, 'pointerdown', onPointerDown as (event: Event) => void, { capture: true })
  bag.listen(element, 'pointermove', onPointerMove as (event: Event) => void)
  bag.listen(element, 'pointerup', endDrag as (event: Event) => void)
  bag.listen(element, 'pointercancel', endDrag as (event: Event) => void)
  return {
    dispose() {
      drag = null
      bag.dispose()
    },
  }
}
