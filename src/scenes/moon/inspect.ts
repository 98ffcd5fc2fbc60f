/** What #/moon's inspect() reports: the state at the simulation's frame, its errors, and what the runner does. */
import type { Measurement } from './measurement'
import type { MoonRunner } from './runner'
import type { MoonSimulation } from './simulation'
import type { MoonState } from './state'

export function snapshot(
  state: Readonly<MoonState>,
  sim: MoonSimulation,
  measurement: Measurement,
  runner: Pick<MoonRunner, 'playing' | 'busy'>,
  pointCount: number,
): unknown {
  return {
    state: { ...state, frame: sim.frame },
    frame: sim.frame,
    angleDegrees: (((sim.frame * state.step) % 360) + 360) % 360,
    playing: runner.playing,
    busy: runner.busy,
    roundingUnit: sim.rounding.unit,
    errors: {
      radius: measurement.radius,
      shape: measurement.shape,
      orthonormality: measurement.orthonormality,
      determinant: measurement.determinant,
    },
    overflow: { ...sim.overflow },
    periodicity: { ...sim.periodicity },
    history: { length: sim.history.length, stride: sim.history.stride },
    pointCount,
  }
}
