/**
 * The lecture's scenes, in the lecture's order. Each is loaded with a dynamic import only when
 * its route is opened, so the home page and any one scene load fast.
 */
import type { SceneDefinition } from './scene'

export type SceneId =
  | 'moon'
  | 'orthonormalization'
  | 'scale'
  | 'gimbal'
  | 'euler'
  | 'axis-angle'
  | 'quaternions'
  | 'interpolation'

export interface SceneEntry {
  readonly id: SceneId
  readonly part: 'errors' | 'orientation'
  readonly load: () => Promise<{ default: SceneDefinition<unknown> }>
}

// Each scene has its own State type; the shell treats it as opaque, so `any` is the honest type here.
// eslint-disable-next-line @typescript-eslint/no-explicit-any
type Loader = () => Promise<{ default: SceneDefinition<any> }>
const entry = (id: SceneId, part: SceneEntry['part'], load: Loader): SceneEntry => ({ id, part, load })

export const SCENES: readonly SceneEntry[] = [
  entry('moon', 'errors', () => import('../scenes/moon/index')),
  entry('orthonormalization', 'errors', () => import('../scenes/orthonormalization/index')),
  entry('scale', 'errors', () => import('../scenes/scale/index')),
  entry('gimbal', 'orientation', () => import('../scenes/gimbal/index')),
  entry('euler', 'orientation', () => import('../scenes/euler/index')),
  entry('axis-angle', 'orientation', () => import('../scenes/axis-angle/index')),
  entry('quaternions', 'orientation', () => import('../scenes/quaternions/index')),
  entry('interpolation', 'orientation', () => import('../scenes/interpolation/index')),
]

export function findScene(id: string): SceneEntry | undefined {
  return SCENES.find((scene) => scene.id === id)
}
