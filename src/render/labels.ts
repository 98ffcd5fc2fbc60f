/**
 * Text labels (createLabel's sprites) that must not land on one another: where an arrow's label would sit
 * on a coordinate axis's label (the axis–angle scene's "axis" on "x" at its default pose, the axis being x),
 * it moves aside on the screen, by the shortest shift that clears every such label.
 */
import type { Camera, Sprite } from 'three'
import { Vector3 } from 'three'

/** A rectangle on the screen in CSS pixels, y downwards. */
export interface Rect {
  left: number
  top: number
  right: number
  bottom: number
}

/** Whether two rectangles share an area (touching edges do not). */
export const overlaps = (a: Rect, b: Rect): boolean =>
  a.left < b.right && b.left < a.right && a.top < b.bottom && b.top < a.bottom

const shifted = (r: Rect, dx: number, dy: number): Rect => ({
  left: r.left + dx,
  top: r.top + dy,
  right: r.right + dx,
  bottom: r.bottom + dy,
})

/**
 * The shortest shift (dx, dy) that moves `label` off every obstacle, with `gap` pixels between them: none
 * where it overlaps nothing. The candidates are the shifts that put the label just beside one obstacle
 * (left, right, above, below), and those beside one obstacle and then beside another along the other axis
 * (a label between two obstacles); of those that overlap nothing, the shortest wins. Where none does, the
 * label stays (overlapping beats jumping across the view).
 */
export function clearOf(label: Rect, obstacles: readonly Rect[], gap = 0): { dx: number; dy: number } {
  const padded = obstacles.map((o) => ({
    left: o.left - gap,
    top: o.top - gap,
    right: o.right + gap,
    bottom: o.bottom + gap,
  }))
  const free = (dx: number, dy: number): boolean => {
    const moved = shifted(label, dx, dy)
    return padded.every((o) => !overlaps(moved, o))
  }
  if (free(0, 0)) return { dx: 0, dy: 0 }
  const xs = [0, ...padded.flatMap((o) => [o.left - label.right, o.right - label.left])]
  const ys = [0, ...padded.flatMap((o) => [o.top - label.bottom, o.bottom - label.top])]
  let best = { dx: 0, dy: 0 }
  let bestLength = Infinity
  for (const dx of xs)
    for (const dy of ys) {
      const length = Math.hypot(dx, dy)
      if (length < bestLength && free(dx, dy)) {
        best = { dx, dy }
        bestLength = length
      }
    }
  return best
}

const scratch = new Vector3()
const toCamera = new Vector3()

/**
 * Where a label sprite (createLabel: size-attenuated, its text in the middle `inkWidth` of its width) is
 * drawn in a view of `width` × `height` CSS pixels, its sprite.center taken into account. Null when it is
 * behind the camera or hidden. The camera's and the sprite's world matrices must be current.
 */
export function labelRect(
  sprite: Sprite,
  camera: Camera & { fov?: number },
  width: number,
  height: number,
): Rect | null {
  for (let node: typeof sprite.parent | Sprite = sprite; node; node = node.parent)
    if (!node.visible) return null
  sprite.getWorldPosition(scratch)
  toCamera.copy(scratch).applyMatrix4(camera.matrixWorldInverse)
  const depth = -toCamera.z
  if (!(depth > 0) || camera.fov === undefined) return null
  scratch.project(camera)
  const pixelsPerUnit = height / (2 * depth * Math.tan((camera.fov * Math.PI) / 360))
  const w = sprite.scale.x * pixelsPerUnit
  const h = sprite.scale.y * pixelsPerUnit
  const ink = (sprite.userData.inkWidth as number | undefined) ?? 1
  const x = ((scratch.x + 1) / 2) * width + (0.5 - sprite.center.x) * w
  const y = ((1 - scratch.y) / 2) * height - (0.5 - sprite.center.y) * h
  return { left: x - (ink * w) / 2, right: x + (ink * w) / 2, top: y - h / 2, bottom: y + h / 2 }
}

/**
 * Moves each of `movable` (its sprite.center) so that it clears every label of `fixed`, on the screen of a
 * view `width` × `height`: call before each render of the view (the camera orbits).
 */
export function placeLabels(
  movable: readonly Sprite[],
  fixed: readonly Sprite[],
  camera: Camera & { fov?: number },
  width: number,
  height: number,
  gap: number,
): void {
  camera.updateMatrixWorld()
  for (const sprite of [...movable, ...fixed]) sprite.updateWorldMatrix(true, false)
  const obstacles = fixed.map((s) => labelRect(s, camera, width, height)).filter((r): r is Rect => r !== null)
  for (const sprite of movable) {
    sprite.center.set(0.5, 0.5)
    const rect = labelRect(sprite, camera, width, height)
    if (!rect) continue
    const { dx, dy } = clearOf(rect, obstacles, gap)
    const w = rect.right - rect.left
    const h = rect.bottom - rect.top
    const fullWidth = w / ((sprite.userData.inkWidth as number | undefined) ?? 1)
    // sprite.center is the anchor in the sprite's own units, y upwards: a shift right of dx is −dx / width.
    if (w > 0 && h > 0) sprite.center.set(0.5 - dx / fullWidth, 0.5 + dy / h)
  }
}
