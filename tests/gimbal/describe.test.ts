/**
 * #/gimbal's words for screen readers: they carry the state's numbers, and the nose direction and the lock come from
 * the closed form of fixed angles x-y-z, R = Rz(γ)·Ry(β)·Rx(α), whose first column is (cos γ cos β, sin γ cos β, −sin β).
 */
import { describe, expect, it } from 'vitest'
import { describe as describeScene } from '../../src/scenes/gimbal/describe'
import { formatTuple } from '../../src/ui/format'

const DEG = Math.PI / 180
const nose = (beta: number, gamma: number): number[] => [
  Math.cos(gamma * DEG) * Math.cos(beta * DEG),
  Math.sin(gamma * DEG) * Math.cos(beta * DEG),
  -Math.sin(beta * DEG),
]

describe('#/gimbal describe', () => {
  it('names the three angles, the order and the nose in Polish, with a decimal comma and a true minus', () => {
    const text = describeScene({ angles: [10, 45, 90], order: 'xyz', kind: 'fixed' }, 'pl').views[0]
    expect(text).toContain('α = 10°; β = 45°; γ = 90°')
    expect(text).toContain('kolejność x-y-z')
    // (0; 0,71; −0,71): cos 90° = 0, sin 90°·cos 45° = √2/2, −sin 45° = −√2/2.
    expect(text).toContain(formatTuple(nose(45, 90), 'pl', { digits: 2, style: 'trim' }))
    expect(text).toContain('(0; 0,71; −0,71)')
    // β = 45° is 45° from the lock at 90°.
    expect(text).toContain('brakuje 45°')
    expect(text).not.toContain('Blokada przegubu:')
  })

  it('says the lock at β = 90° in both languages, and the text changes with the state', () => {
    const locked = {
      angles: [30, 90, 60] as [number, number, number],
      order: 'xyz' as const,
      kind: 'fixed' as const,
    }
    const pl = describeScene(locked, 'pl')
    const en = describeScene(locked, 'en')
    expect(pl.views[0]).toContain('Blokada przegubu: obroty α i γ działają wokół tej samej osi.')
    expect(en.views[0]).toContain('Gimbal lock: the turns α and γ act about the same axis.')
    expect(en.views[0]).toContain('α = 30°, β = 90°, γ = 60°')
    // At β = 90° the nose points straight down, whatever α and γ: (0, 0, −1).
    expect(en.views[0]).toContain('(0, 0, −1)')
    expect(pl.milestone).toBeDefined()
    const moved = describeScene({ ...locked, angles: [30, 80, 60] }, 'en')
    expect(moved.views[0]).not.toBe(en.views[0])
    expect(moved.views[0]).toContain('10° from gimbal lock')
    expect(moved.milestone).toBeUndefined()
    expect(en.summary).toContain(en.views[0])
  })

  it('writes a negative angle with a true minus', () => {
    const text = describeScene({ angles: [-12.5, 0, 0], order: 'zyx', kind: 'euler' }, 'pl').views[0]
    expect(text).toContain('α = −12,5°')
    expect(text).toContain('kolejność z-y-x, kąty Eulera')
  })
})
