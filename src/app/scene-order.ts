/**
 * The lecture's order of the eight scenes as a plain list, for Node-side tools that cannot glob the folders (the
 * browser tests' matrix in tests/browser/scene-ids.ts, the SCORM build). The app does not read it: its registry
 * takes the order from each folder's meta.ts (`meta.order`), and tests/app/registry.test.ts checks that this list
 * agrees with it. It goes once those tools read the folders themselves.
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
