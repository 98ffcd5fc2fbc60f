/**
 * #/euler's words for screen readers: each view's turns and nose, against the closed form of Euler x-y-z,
 * R = Rx(α)·Ry(β)·Rz(γ), whose first column is (cβcγ, cα·sγ + sα·sβ·cγ, sα·sγ − cα·sβ·cγ); the global side after
 * one step has turned by Rz(γ) alone: (cγ, sγ, 0).
 */
import { describe, expect, it } from 'vitest'
import { describe as describeScene } from '../../src/scenes/euler/describe'
import { formatTuple } from '../../src/ui/format'

const DEG = Math.PI / 180
const [a, b, c] = [30 * DEG, 45 * DEG, 60 * DEG]
const full = [
  Math.cos(b) * Math.cos(c),
  Math.cos(a) * Math.sin(c) + Math.sin(a) * Math.sin(b) * Math.cos(c),
  Math.sin(a) * Math.sin(c) - Math.cos(a) * Math.sin(b) * Math.cos(c),
]

describe('#/euler describe', () => {
  it('after all three steps both views show the same nose, from the closed form', () => {
    const { views } = describeScene({ angles: [30, 45, 60], order: 'xyz', step: 3 }, 'pl')
    const nose = formatTuple(full, 'pl', { digits: 2, style: 'trim' })
    expect(views).toHaveLength(2)
    expect(views[0]).toContain(nose)
    expect(views[1]).toContain(nose)
    expect(views[0]).toContain('wykonano 3 obroty z 3 (α = 30° wokół x; β = 45° wokół y′; γ = 60° wokół z″)')
    expect(views[1]).toContain('Ustalone osie z-y-x')
    expect(views[1]).toContain('(γ = 60° wokół z; β = 45° wokół y; α = 30° wokół x)')
  })

  it('step by step, the text follows the step: one turn done, the next named', () => {
    const one = describeScene({ angles: [30, 45, 60], order: 'xyz', step: 1 }, 'en')
    expect(one.views[0]).toContain('1 turn of 3 done (α = 30° about x); next: β = 45° about y′')
    // The local side's first turn is about the nose itself: it still points along x.
    expect(one.views[0]).toContain('(1, 0, 0)')
    expect(one.views[1]).toContain(
      formatTuple([Math.cos(c), Math.sin(c), 0], 'en', { digits: 2, style: 'trim' }),
    )
    const none = describeScene({ angles: [30, 45, 60], order: 'xyz', step: 0 }, 'pl')
    expect(none.views[0]).toContain('wykonano 0 obrotów z 3; następny: α = 30° wokół x')
    expect(none.views[0]).not.toBe(
      describeScene({ angles: [30, 45, 60], order: 'xyz', step: 2 }, 'pl').views[0],
    )
  })

  it('uses Polish plurals (1 obrót, 2 obroty) and a true minus', () => {
    const text = describeScene({ angles: [-20, 10, 0], order: 'zyx', step: 2 }, 'pl').views[0]
    expect(text).toContain('wykonano 2 obroty z 3 (α = −20° wokół z; β = 10° wokół y′)')
    expect(describeScene({ angles: [-20, 10, 0], order: 'zyx', step: 1 }, 'pl').views[0]).toContain(
      '1 obrót z 3',
    )
  })
})
