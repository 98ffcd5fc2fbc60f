/**
 * What #/axis-angle computes from its state and keeps between changes: the Euler turn between the two key
 * orientations (recomputed when a keyframe changes), the composition of the two axis-angle rotations (when one of
 * them changes), and both at a parameter k.
 */
import { DEG, quat } from '../../math'
import type { AtK } from './bands'
import { EulerTurn, compose, compositionAt, type Composition } from './model'
import type { AxisAngleState } from './state'

const composeOf = (state: AxisAngleState): Composition =>
  compose(state.firstAxis, state.firstAngleDegrees * DEG, state.secondAxis, state.secondAngleDegrees * DEG)

export function createDerived(initial: AxisAngleState) {
  let turn = new EulerTurn(initial.fromDegrees, initial.toDegrees, initial.order)
  let composition = composeOf(initial)
  let maxDeviation = turn.maxLectureDeviation()
  return {
    turn: () => turn,
    composition: () => composition,
    maxDeviation: () => maxDeviation,
    /** A keyframe changed: the turn between them again. */
    setKeyframes(state: AxisAngleState): EulerTurn {
      turn = new EulerTurn(state.fromDegrees, state.toDegrees, state.order)
      maxDeviation = turn.maxLectureDeviation()
      return turn
    },
    /** One of the two rotations changed: their composition again. */
    setComposition(state: AxisAngleState): Composition {
      composition = composeOf(state)
      return composition
    },
    atK(k: number): AtK {
      const lecture = turn.lectureAt(k)
      const slerp = turn.slerpAt(k)
      return { k, lecture, slerp, deviation: quat.angleBetween(lecture.quaternion, slerp) }
    },
    /** The composition at k: stepwise (one rotation, then the other) and as the single rotation. */
    compositionAt: (state: AxisAngleState) =>
      compositionAt(
        composition,
        state.firstAxis,
        state.firstAngleDegrees * DEG,
        state.secondAxis,
        state.secondAngleDegrees * DEG,
        state.k,
      ),
  }
}
