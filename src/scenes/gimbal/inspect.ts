/** #/gimbal's snapshot of what is on screen, for the tests and the exercises (`inspect()`). */
import { derive, type DemoPhase } from './model'
import type { GimbalPanel } from './panel'
import type { GimbalState } from './state'
import { SYMBOLS } from './strings'
import type { GimbalView } from './view'

export interface GimbalShown {
  readonly state: Readonly<GimbalState>
  readonly view: GimbalView
  readonly panel: GimbalPanel | null
  readonly selectedAngle: number
  readonly demo: DemoPhase | null
  readonly jumped: boolean
  readonly slidePair: boolean
}

export function snapshot({
  state,
  view,
  panel,
  selectedAngle,
  demo,
  jumped,
  slidePair,
}: GimbalShown): unknown {
  const derived = derive(state)
  return {
    state: { ...state, angles: [...state.angles] },
    angles: [...state.angles],
    order: state.order,
    kind: state.kind,
    quaternion: derived.quaternion,
    matrix: derived.matrix,
    aircraftQuaternion: view.aircraftQuaternion(),
    lock: { ...derived.lock, warningVisible: panel?.lockWarningVisible ?? null },
    rings: view.rings.nesting.axes.map((axis) => 'xyz'[axis]),
    ringAngles: view.rings.nesting.angleIndex.map((index) => SYMBOLS[index]),
    selectedAngle,
    demo,
    jumped,
    formula: panel?.formula ?? null,
    probe: view.probe(),
    slidePair,
  }
}
