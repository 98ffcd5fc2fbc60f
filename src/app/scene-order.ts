/**
 * The lecture's order of the scenes: the one list a new scene is added to (besides its own folder,
 * src/scenes/<id>/, which the registry finds by itself). Plain data, so the browser tests and the
 * bench can import it in Node.
 */
export const SCENE_ORDER = [
  'moon',
  'orthonormalization',
  'scale',
  'gimbal',
  'euler',
  'axis-angle',
  'quaternions',
  'interpolation',
] as const

export type SceneId = (typeof SCENE_ORDER)[number]
