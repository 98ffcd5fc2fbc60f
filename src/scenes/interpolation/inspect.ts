/** What #/interpolation's inspect() reports (window.animationLab.inspect(), for the browser tests and the exercises). */
import { DEG } from '../../math'
import { maxTrailSeparation, summarizeSpeed, type Interpolation, type MethodCurves } from './model'
import { METHODS, SLIDE_FROM, SLIDE_TO, shownMethods, type InterpolationState, type Method } from './state'

export function snapshot({
  state,
  model,
  curves,
  views,
  playing,
}: {
  state: InterpolationState
  model: Interpolation
  curves: Map<Method, MethodCurves>
  /** How many views there are. */
  views: number
  playing: boolean
}): unknown {
  const methods = shownMethods(state)
  const slerp = curves.get('slerp')!
  const perMethod: Record<string, unknown> = {}
  for (const m of METHODS) {
    const sample = model.sample(m, state.t)
    const curve = curves.get(m)!
    perMethod[m] = {
      shown: methods.includes(m),
      anglesDegrees: sample.anglesDegrees,
      quaternion: sample.quaternion,
      fromStartDegrees: sample.fromStartDegrees,
      toEndDegrees: sample.toEndDegrees,
      speed: summarizeSpeed(curve.speedDegrees),
      travelDegrees: curve.travelDegrees,
      trail: {
        noseLengthDegrees: curve.trail.noseLengthDegrees,
        wingLengthDegrees: curve.trail.wingLengthDegrees,
        noseMaxSeparationFromSlerpDegrees: maxTrailSeparation(curve.trail.nose, slerp.trail.nose),
        wingMaxSeparationFromSlerpDegrees: maxTrailSeparation(curve.trail.wing, slerp.trail.wing),
        noseEnd: Array.from(curve.trail.nose.slice(-3)),
      },
    }
  }
  return {
    state,
    shownMethods: methods,
    views,
    playing,
    separationDegrees: model.separation / DEG,
    shortestArc: { dot: model.dot, flipped: model.flipped, slerpTravelDegrees: model.slerpTravel / DEG },
    slerpSpeedMaxDeviation: summarizeSpeed(slerp.speedDegrees).maxDeviation,
    methods: perMethod,
    isSlideExample:
      state.order === 'xyz' &&
      SLIDE_FROM.every((v, i) => v === state.fromDegrees[i]) &&
      SLIDE_TO.every((v, i) => v === state.toDegrees[i]),
  }
}
