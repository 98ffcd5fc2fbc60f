/**
 * #/orthonormalization's words for screen readers, on a matrix whose repair is known in closed form:
 * M = diag(2, 1, 1) (no noise): MᵀM − I = diag(3, 0, 0), so ‖MᵀM − I‖_F = 3 and det M = 2; the recipe's first step
 * normalizes row 1, and after step 3 the matrix is I (error 0, det 1).
 */
import { describe, expect, it } from 'vitest'
import { describe as describeScene } from '../../src/scenes/orthonormalization/describe'
import { defaults } from '../../src/scenes/orthonormalization/state'

const state = (step: number, matrix = [2, 0, 0, 0, 1, 0, 0, 0, 1]) => ({
  ...defaults(),
  source: 'grid' as const,
  matrix,
  noise: 0,
  step,
})

describe('#/orthonormalization describe', () => {
  it('step 0: the rows of M, its error and its determinant', () => {
    const text = describeScene(state(0), 'pl').views[0]
    expect(text).toContain('(2,000; 0,000; 0,000) (0,000; 1,000; 0,000) (0,000; 0,000; 1,000)')
    expect(text).toContain('‖MᵀM − I‖ = 3,00')
    expect(text).toContain('wyznacznik 2,000')
  })

  it('after the repair: the identity, error 0, determinant 1; the text follows the step', () => {
    const done = describeScene(state(3), 'en').views[0]
    expect(done).toContain('after step 3 of 3')
    expect(done).toContain('(1.000, 0.000, 0.000) (0.000, 1.000, 0.000) (0.000, 0.000, 1.000)')
    expect(done).toContain('‖MᵀM − I‖ = 0.00')
    expect(done).toContain('determinant 1.000')
    expect(done).not.toBe(describeScene(state(0), 'en').views[0])
  })

  it('says a reflection: det diag(1, 1, −1) = −1, with a true minus', () => {
    const text = describeScene(state(0, [1, 0, 0, 0, 1, 0, 0, 0, -1]), 'pl').views[0]
    expect(text).toContain('wyznacznik −1,000')
    expect(text).toContain('odbicie')
  })
})
