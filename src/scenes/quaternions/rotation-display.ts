/** The rotation part's state → screen: its numbers (rotation-model.ts), the caption band and the 3D view. */
import { DEG } from '../../math/units'
import type { RotationBand } from './band'
import { rotationLab, type RotationLab } from './rotation-model'
import type { QuaternionsState } from './state'
import type { RotationView } from './view'

/** Runs a computation; an error keeps the last good screen (every input is validated first, so it is a bug). */
export function computeSafely(run: () => void): void {
  try {
    run()
  } catch (error) {
    console.warn('quaternions: could not compute', error)
  }
}

export interface RotationDisplay {
  /** Computes the rotation of this state and shows it. */
  show(state: Readonly<QuaternionsState>): void
  /** The numbers last shown. */
  readonly numbers: RotationLab | null
  /** The rotation's figures as inspect() reports them. */
  readonly figures: Record<string, unknown>
}

export function createRotationDisplay(band: RotationBand, view: RotationView): RotationDisplay {
  let numbers: RotationLab | null = null
  let figures: Record<string, unknown> = {}
  return {
    show: (s) =>
      computeSafely(() => {
        numbers = rotationLab({
          ...s,
          thetaRadians: s.thetaDegrees * DEG,
          theta2Radians: s.theta2Degrees * DEG,
        })
        const { rotation: r, composition: c, orderMatters } = numbers
        band.showComposition(s.showComposition)
        view.update({
          axis: r.axis,
          thetaRadians: r.thetaRadians,
          point: s.point,
          rotated: r.rotated,
          rotatedInverse: r.rotatedInverse,
          composition: { show: s.showComposition, inOneGo: c.inOneGo, otherOrder: c.otherOrder },
        })
        figures = { rotation: r, composition: c, orderMatters }
      }),
    get numbers() {
      return numbers
    },
    get figures() {
      return figures
    },
  }
}
