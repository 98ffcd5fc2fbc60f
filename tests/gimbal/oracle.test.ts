/**
 * Tests of the three.js oracle itself (tests/gimbal/oracle.ts), not of src: if these fail, the gimbal and Euler tests
 * that compare against the oracle mean nothing.
 */
import fc from 'fast-check'
import { describe, it } from 'vitest'
import {
  KINDS,
  TAIT_BRYAN,
  expectSameOrientation,
  sxyz,
  threeEulerOrientation,
  threeOrientation,
} from './oracle'
import { ORIENTATION_360_ERR, ORIENTATION_ERR, sameOrientationTol } from '../bounds'

const angle = fc.double({ min: -180, max: 180, noNaN: true })
const triple = fc.tuple(angle, angle, angle)
const kind = fc.constantFrom(...KINDS)

describe('oracle (three.js): threeOrientation', () => {
  it('oracle: (α, β, γ) and (α + 180°, 180° − β, γ + 180°) are the same orientation (Tait–Bryan identity)', () => {
    fc.assert(
      fc.property(triple, fc.constantFrom(...TAIT_BRYAN), kind, ([a, b, c], o, k) => {
        expectSameOrientation(
          sxyz(threeOrientation([a, b, c], o, k)),
          sxyz(threeOrientation([a + 180, 180 - b, c + 180], o, k)),
          sameOrientationTol(ORIENTATION_ERR, ORIENTATION_360_ERR),
        )
      }),
    )
  })
  it('oracle: the axis-by-axis product agrees with three.js Euler for the Tait–Bryan orders', () => {
    fc.assert(
      fc.property(triple, fc.constantFrom(...TAIT_BRYAN), kind, (abc, o, k) => {
        expectSameOrientation(sxyz(threeOrientation(abc, o, k)), sxyz(threeEulerOrientation(abc, o, k)))
      }),
    )
  })
})
