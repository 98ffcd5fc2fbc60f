/**
 * Dragging a keyframe in the interpolation views (./view.ts). It loads with the panel, where the keyframe to drag is
 * chosen: before that a drag turns the camera.
 */
import { DEG, angles, quat } from '../../math'
import type { AttachKeyframeDrag } from './view'

/** Dragging a keyframe: a 300-pixel drag turns it by about 86°. */
const DRAG_RADIANS_PER_PIXEL = 0.005

/**
 * Dragging in a view turns the start or the end keyframe (when chosen in the panel): horizontal motion turns it
 * about the camera's up direction, vertical motion about the camera's right direction, both through the origin.
 * The keyframe's quaternion is accumulated during the drag and its fixed angles are read back by the math core.
 */
export const attachKeyframeDrag: AttachKeyframeDrag = (element, stage, bag, drag) => {
  let last: { x: number; y: number } | null = null
  let which: 'from' | 'to' = 'from'
  let keyframe: number[] = [1, 0, 0, 0]
  const onDown = (event: PointerEvent): void => {
    const target = drag.target()
    if (target === 'camera' || !event.isPrimary) return
    which = target
    element.setPointerCapture(event.pointerId)
    last = { x: event.clientX, y: event.clientY }
    keyframe = [...drag.start(which)]
    event.preventDefault()
  }
  const onMove = (event: PointerEvent): void => {
    if (!last) return
    const dx = event.clientX - last.x
    const dy = event.clientY - last.y
    if (dx === 0 && dy === 0) return
    last = { x: event.clientX, y: event.clientY }
    const camera = stage.camera.matrixWorld.elements
    const right = [camera[0], camera[1], camera[2]]
    const up = [camera[4], camera[5], camera[6]]
    const turn = quat.multiply(
      quat.fromAxisAngle(up, dx * DRAG_RADIANS_PER_PIXEL),
      quat.fromAxisAngle(right, dy * DRAG_RADIANS_PER_PIXEL),
    )
    keyframe = quat.normalize(quat.multiply(turn, keyframe))
    const degrees = angles
      .fromQuat(keyframe, drag.order(), 'fixed')
      .map((a) => Math.round((a / DEG) * 10) / 10)
    drag.move(which, degrees)
  }
  const onUp = (): void => {
    if (!last) return
    last = null
    drag.end()
  }
  bag.listen(element, 'pointerdown', onDown)
  bag.listen(element, 'pointermove', onMove)
  bag.listen(element, 'pointerup', onUp)
  bag.listen(element, 'pointercancel', onUp)
}
