/**
 * #/quaternions' words for screen readers, against the closed form: 120° about (1, 1, 1)/√3 is
 * q = [cos 60°, sin 60°/√3 (1, 1, 1)] = [½, ½, ½, ½]; it takes x to y (q p q⁻¹) and, turned back, x to z (q⁻¹ p q).
 */
import { describe, expect, it } from 'vitest'
import { describe as describeScene } from '../../src/scenes/quaternions/describe'
import { defaults } from '../../src/scenes/quaternions/state'

describe('#/quaternions describe', () => {
  it('the rotation view: q, and where p goes, in Polish', () => {
    const { views } = describeScene({ ...defaults(), part: 'rotation' }, 'pl')
    expect(views).toHaveLength(1)
    expect(views[0]).toContain('θ = 120°')
    expect(views[0]).toContain('q = [0,5; 0,5; 0,5; 0,5]')
    expect(views[0]).toContain('qpq⁻¹ = (0; 1; 0)')
    expect(views[0]).toContain('q⁻¹pq daje (0; 0; 1)')
  })

  it('follows the angle: 90° about z takes x to y, and back to −y; no 3D view in the algebra part', () => {
    const state = { ...defaults(), part: 'rotation' as const, axis: [0, 0, 1], thetaDegrees: 90 }
    const text = describeScene(state, 'en').views[0]
    const half = Math.SQRT1_2.toFixed(3)
    expect(text).toContain(`q = [${half}, 0, 0, ${half}]`)
    expect(text).toContain('qpq⁻¹ = (0, 1, 0), and the inverse turn q⁻¹pq gives (0, −1, 0)')
    expect(describeScene({ ...state, part: 'algebra' }, 'en').views).toEqual([])
  })
})
