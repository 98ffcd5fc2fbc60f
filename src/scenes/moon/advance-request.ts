/**
 * An advance as a message: what a worker needs to run (a part of) one (the settings, the mesh's points, the
 * simulation's state at the start), and its replies. Pure: no DOM. The scene (remote-advance.ts) builds the
 * requests here, without loading the advancing code; the worker runs them with advance.ts's runAdvanceRequest.
 */
import type { AdvancePart, AdvanceResult } from './advance-result'
import type { SimulationSettings } from './settings'
import type { MoonSimulation } from './simulation'

export interface AdvanceRequest {
  readonly settings: SimulationSettings
  readonly mesh: { readonly points: Float64Array; readonly orbitRadius: number; readonly moonRadius: number }
  readonly frame: number
  readonly pointsA: Float64Array
  readonly matrixB: Float64Array
  readonly matrixD: Float32Array
  readonly overflow: { readonly a: number | null; readonly b: number | null; readonly d: number | null }
  /** The history's stride for the new samples (the scene's history has made room up to the target already). */
  readonly stride: number
  readonly target: number
  readonly part: AdvancePart
}

/** What a worker posts: progress (0…1) now and then, then the result, or why it failed. */
export type AdvanceReply =
  | { readonly kind: 'progress'; readonly progress: number }
  | { readonly kind: 'done'; readonly result: AdvanceResult }
  | { readonly kind: 'failed'; readonly message: string }

/** A request for `part` of advancing `sim` to `target` (copies: the simulation stays as it is). */
export function advanceRequest(sim: MoonSimulation, target: number, part: AdvancePart): AdvanceRequest {
  return {
    settings: { ...sim.settings },
    mesh: { points: sim.mesh.points, orbitRadius: sim.mesh.orbitRadius, moonRadius: sim.mesh.moonRadius },
    frame: sim.frame,
    pointsA: new Float64Array(sim.pointsA),
    matrixB: new Float64Array(sim.matrixB),
    matrixD: new Float32Array(sim.matrixD),
    overflow: { ...sim.overflow },
    stride: sim.history.prepare(target),
    target,
    part,
  }
}
