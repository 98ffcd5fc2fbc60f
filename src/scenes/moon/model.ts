/**
 * The moon scene's model, pure (no three.js, no DOM; tested in node): the simulation of the lecture's methods and
 * its parts, one idea a file —
 *
 * - settings.ts: precisions, methods, the simulation's settings;
 * - mesh.ts: the moon's points and triangles;
 * - rounding.ts: rounding at the working precision, and the rounded point transform;
 * - angles.ts: each frame's exact angle and the rounded reference rotation;
 * - repair.ts: orthonormalization, ‖RᵀR − I‖ and det R;
 * - measurement.ts: the readouts' errors against the exact rotation;
 * - history.ts: the plot's bounded, downsampled error history;
 * - simulation.ts: MoonSimulation, the four methods' state at a frame;
 * - advance.ts: advancing it in resumable slices, with cycle detection;
 * - kernels.ts: the hot loops of a frame's transform; step-kernels.ts: those of an advance; pseudocode.ts: the slides' pseudocode.
 */
export * from './settings'
export * from './mesh'
export * from './rounding'
export * from './angles'
export * from './repair'
export * from './measurement'
export * from './history'
export * from './simulation'
export * from './advance'
export { multiplyRoundedInto } from './step-kernels'
export * from './pseudocode'
