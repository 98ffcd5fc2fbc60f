/** #/euler's snapshot of what is on screen, for the tests and the exercises (`inspect()`). */
import { angles as anglesCore, DEG } from '../../math'
import { reversedOrder, sideQuaternions } from './model'
import type { EulerPanel } from './panel'
import { STEP_COUNT, type EulerState } from './state'
import type { EulerViews } from './view'

export interface EulerShown {
  readonly state: Readonly<EulerState>
  /** The animation's progress, 0…3. */
  readonly progress: number
  readonly playing: boolean
  readonly views: EulerViews
  readonly panel: EulerPanel | null
}

export function snapshot({ state, progress, playing, views, panel }: EulerShown): unknown {
  const now = sideQuaternions(state.angles, state.order, progress)
  const final = sideQuaternions(state.angles, state.order, STEP_COUNT)
  const radians = state.angles.map((v) => v * DEG)
  const lock = anglesCore.gimbalLock(radians, state.order, 'euler')
  return {
    state: { ...state, angles: [...state.angles] },
    angles: [...state.angles],
    order: state.order,
    kind: 'euler',
    fixedOrder: reversedOrder(state.order),
    step: state.step,
    progress,
    playing,
    localQuaternion: now.local,
    globalQuaternion: now.global,
    finalLocalQuaternion: final.local,
    finalGlobalQuaternion: final.global,
    quaternion: anglesCore.toQuat(radians, state.order, 'euler'),
    matrix: anglesCore.toMat3(radians, state.order, 'euler'),
    lock: { distanceDegrees: lock.distance / DEG, locked: lock.locked },
    aircraftQuaternions: views.aircraftQuaternions(),
    currentRow: panel?.currentRow() ?? null,
  }
}
