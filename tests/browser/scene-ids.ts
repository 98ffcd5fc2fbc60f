/** The routes in the lecture's order (kept apart from src/ so the tests state it independently). */
export const SCENE_IDS = [
  'moon',
  'orthonormalization',
  'scale',
  'gimbal',
  'euler',
  'axis-angle',
  'quaternions',
  'interpolation',
] as const
