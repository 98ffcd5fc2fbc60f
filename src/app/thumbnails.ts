/** The home page's pictures, one small SVG per scene folder (inlined by vite as data URLs). */
import type { SceneId } from './registry'
import moon from '../scenes/moon/thumbnail.svg'
import orthonormalization from '../scenes/orthonormalization/thumbnail.svg'
import scale from '../scenes/scale/thumbnail.svg'
import gimbal from '../scenes/gimbal/thumbnail.svg'
import euler from '../scenes/euler/thumbnail.svg'
import axisAngle from '../scenes/axis-angle/thumbnail.svg'
import quaternions from '../scenes/quaternions/thumbnail.svg'
import interpolation from '../scenes/interpolation/thumbnail.svg'

export const thumbnails: Record<SceneId, string> = {
  moon,
  orthonormalization,
  scale,
  gimbal,
  euler,
  'axis-angle': axisAngle,
  quaternions,
  interpolation,
}
