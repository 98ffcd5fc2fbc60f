// The recipe's pseudocode lines against the lecture (DIGEST: orthonormalization): step 2 r₃ := norm(r₁ × r₂), step 3
// r₂ := norm(r₃ × r₁); the slide's step 3 (r₁ × r₃) is the erratum and is marked; Gram–Schmidt subtracts projections.
import { describe, expect, it } from 'vitest'
import { recipeLines } from '../../src/scenes/orthonormalization/recipe-lines'

describe('the recipe as pseudocode', () => {
  it('the lecture’s recipe, rows, unit length, in the row letter', () => {
    expect(recipeLines({ method: 'lecture', lengthMode: 'unit' }, 'r', 'the slide: wrong')).toEqual([
      'L := 1',
      '1. r₁ := L · norm(r₁)',
      '2. r₃ := L · norm(r₁ × r₂)',
      '3. r₂ := L · norm(r₃ × r₁)',
    ])
  })
  it('the slide taken literally: its step 3 is r₁ × r₃, marked wrong in the language of the page', () => {
    const lines = recipeLines({ method: 'slide-literal', lengthMode: 'first' }, 'w', 'slajd: błąd')
    expect(lines[0]).toBe('L := ‖w₁‖')
    expect(lines[3]).toBe('3. w₂ := L · norm(w₁ × w₃)   ← slajd: błąd')
  })
  it('Gram–Schmidt on columns, mean length: no cross product, projections removed', () => {
    const lines = recipeLines({ method: 'gram-schmidt', lengthMode: 'mean' }, 'c', '')
    expect(lines).toHaveLength(4)
    expect(lines[0]).toBe('L := (‖c₁‖ + ‖c₂‖ + ‖c₃‖) / 3')
    expect(lines.join('\n')).not.toContain('×')
    expect(lines[3]).toBe('3. c₃ := L·norm(c₃ − (c₃·ê₁)ê₁ − (c₃·ê₂)ê₂)')
    expect(lines.join('')).not.toContain('{v}')
  })
})
