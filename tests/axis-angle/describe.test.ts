/**
 * #/axis-angle's words for screen readers, against closed forms:
 * - from (0, 0, 0) to (0, 0, 90)° fixed x-y-z is one turn of 90° about z; at k = 0.5 it has turned 45°, and the
 *   lecture's interpolation about a fixed axis is slerp (deviation 0);
 * - 90° about x, then 90° about y: q₂q₁ = (½, ½, ½, −½), one turn of 2·acos ½ = 120° about (1, 1, −1)/√3, and in the
 *   other order q₁q₂ = (½, ½, ½, ½), 120° about (1, 1, 1)/√3 (the product does not commute).
 */
import { describe, expect, it } from 'vitest'
import { describe as describeScene } from '../../src/scenes/axis-angle/describe'
import { defaults } from '../../src/scenes/axis-angle/state'
import { formatValue } from '../../src/ui/format'

const state = (k: number) => ({ ...defaults(), fromDegrees: [0, 0, 0], toDegrees: [0, 0, 90], k })

describe('#/axis-angle describe', () => {
  it('the single turn: its axis, its angle and how far along it is at k', () => {
    const [one, lecture] = describeScene(state(0.5), 'en').views
    expect(one).toContain('axis (0, 0, 1), angle θ = 90°')
    expect(one).toContain('at k = 0.5 turned through kθ = 45°')
    expect(lecture).toContain('θₖ = 45°')
    expect(lecture).toContain('away from slerp by 0°')
    const later = describeScene(state(0.75), 'en').views[0]
    expect(later).toContain(`kθ = ${0.75 * 90}°`)
  })

  it('the composition, in Polish: 120° about (1; 1; −1)/√3, and the other order about (1; 1; 1)/√3', () => {
    const composed = describeScene(state(0.5), 'pl').views[2]
    const c = formatValue(1 / Math.sqrt(3), 'pl', { digits: 2 })
    expect(composed).toContain(
      `jeden obrót o ${Math.round((2 * Math.acos(0.5) * 180) / Math.PI)}° wokół (${c}; ${c}; −${c})`,
    )
    expect(composed).toContain(`q₁q₂ o 120° wokół (${c}; ${c}; ${c})`)
  })
})
