/**
 * Dragging a keyframe in the interpolation views (./view.ts). It loads with the panel, where the keyframe to drag is
 * chosen: before that a drag turns the camera.
 */
import { DEG, angles, quat } from '../../math'
import type { AttachKeyframeDrag } from './view'

/** Dragging a keyframe: a 300-pixel drag turns it by about 86°. */
const DRAG_RADIANS_PER_PIXEL = 0.005

/** The keyboard's drag (WCAG 2.1.1): an arrow on the focused view turns the chosen keyframe by 5°. */
const KEY_TURN_RADIANS = 5 * DEG
const KEY_TURNS: Record<string, [number, number]> = {
  ArrowLeft: [-1, 0],
  ArrowRight: [1, 0],
  ArrowUp: [0, -1],
  ArrowDown: [0, 1],
}

/**
 * Dragging in a view turns the start or the end keyframe (when chosen in the panel): horizontal motion turns it
 * about the camera's up direction, vertical motion about the camera's right direction, both through the origin.
 * The keyframe's quaternion is accumulated during the drag and its fixed angles are read back by the math core.
 * With the view focused, the arrows do the same by 5° a press (← → about the vertical, ↑ ↓ about the horizontal);
 * while the camera is chosen they are left to the scene and the camera.
 */
export const attachKeyframeDrag: AttachKeyframeDrag = (element, stage, bag, drag) => {
  let last: { x: number; y: number } | null = null
  let which: 'from' | 'to' = 'from'
  let keyframe: number[] = [1, 0, 0, 0]
  /** Turns the keyframe by `across` radians about the screen's vertical and `down` about its horizontal. */
  const turnBy = (across: number, down: number): void => {
    const camera = stage.camera.matrixWorld.elements
    const right = [camera[0], camera[1], camera[2]]
    const up = [camera[4], camera[5], camera[6]]
    const turn = quat.multiply(quat.fromAxisAngle(up, across), quat.fromAxisAngle(right, down))
    keyframe = quat.normalize(quat.multiply(turn, keyframe))
    const degrees = angles
      .fromQuat(keyframe, drag.order(), 'fixed')
      .map((a) => Math.round((a / DEG) * 10) / 10)
    drag.move(which, degrees)
  }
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
    turnBy(dx * DRAG_RADIANS_PER_PIXEL, dy * DRAG_RADIANS_PER_PIXEL)
  }
  const onUp = (): void => {
    if (!last) return
    last = null
    drag.end()
  }
  const onKey = (event: KeyboardEvent): void => {
    const target = drag.target()
    const step = KEY_TURNS[event.key]
    if (target === 'camera' || !step || last || event.altKey || event.ctrlKey || event.metaKey) return
    // The key is the keyframe's: not the scene's ← → (t) nor the camera's.
    event.preventDefault()
    event.stopPropagation()
    which = target
    keyframe = [...drag.start(which)]
    turnBy(step[0] * KEY_TURN_RADIANS, step[1] * KEY_TURN_RADIANS)
    drag.end()
  }
  bag.listen(element, 'pointerdown', onDown)
  bag.listen(element, 'pointermove', onMove)
  bag.listen(element, 'pointerup', onUp)
  bag.listen(element, 'pointercancel', onUp)
  bag.listen(element, 'keydown', onKey)
}
