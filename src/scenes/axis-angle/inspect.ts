/** What #/axis-angle's inspect() reports (window.animationLab.inspect(), for the browser tests and the exercises). */
import { DEG, quat } from '../../math'
import type { AtK } from './bands'
import { sphericalZUp, type Composition, type EulerTurn } from './model'
import type { AxisAngleState } from './state'
import type { AxisAngleViews } from './view'

export function snapshot({
  state,
  playing,
  turn,
  composition,
  maxDeviation,
  atK,
  views,
}: {
  state: AxisAngleState
  playing: boolean
  turn: EulerTurn
  composition: Composition
  maxDeviation: number
  atK(k: number): AtK
  views: AxisAngleViews
}): unknown {
  const { lecture, slerp, deviation } = atK(state.k)
  const spherical = sphericalZUp(turn.turn.axis)
  return {
    state,
    playing,
    turn: {
      axis: turn.turn.axis,
      angleDegrees: turn.turn.angle / DEG,
      longitudeDegrees: spherical.longitude / DEG,
      latitudeDegrees: spherical.latitude / DEG,
      quaternionAtK: turn.turnedAt(state.k),
      endErrorDegrees: quat.angleBetween(turn.turnedAt(1), turn.qTo) / DEG,
    },
    lecture: {
      a1: turn.first.axis,
      theta1Degrees: turn.first.angle / DEG,
      a2: turn.second.axis,
      theta2Degrees: turn.second.angle / DEG,
      b: turn.lectureB,
      phiDegrees: turn.lecturePhi / DEG,
      axisAtK: lecture.axis,
      thetaAtKDegrees: lecture.angle / DEG,
      quaternionAtK: lecture.quaternion,
      slerpAtK: slerp,
      deviationFromSlerpDegrees: deviation / DEG,
      maxDeviationFromSlerpDegrees: maxDeviation / DEG,
    },
    composition: {
      q1: composition.q1,
      q2: composition.q2,
      product: composition.product,
      equivalentAxis: composition.equivalent.axis,
      equivalentAngleDegrees: composition.equivalent.angle / DEG,
      otherOrderAngleDegrees: composition.otherOrder.angle / DEG,
      otherOrderAxis: composition.otherOrder.axis,
      naiveAngleDegrees: composition.naive.angle / DEG,
      naiveErrorDegrees: composition.naiveErrorRadians / DEG,
    },
    views: views.count,
    axisArrowDirection: views.axisArrowDirection(),
    labelOverlaps: views.labelOverlaps(),
  }
}
