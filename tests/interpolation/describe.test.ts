/**
 * #/interpolation's words for screen readers, against closed forms:
 * - the slide's pair (0, 90, 0)° → (90, 45, 90)°: interpolating the angles at t = ½ gives their mean, (45; 67,5; 45)°
 *   (the lecture's example);
 * - (0, 0, 0) → (0, 0, 90)° is one turn of 90° about z: lerp and slerp at t = ¼ are 22.5° from the start and 67.5° from
 *   the end, but nlerp (not at constant speed).
 */
import { describe, expect, it } from 'vitest'
import { describe as describeScene } from '../../src/scenes/interpolation/describe'
import { defaults } from '../../src/scenes/interpolation/state'

describe('#/interpolation describe', () => {
  it("the slide's midpoint: the angles' mean, in Polish", () => {
    const state = { ...defaults(), fromDegrees: [0, 90, 0], toDegrees: [90, 45, 90], t: 0.5 }
    const { views } = describeScene(state, 'pl')
    expect(views).toHaveLength(2) // side by side: lerp and slerp
    expect(views[0]).toContain(
      `interpolacja kątów: kąty (${0.5 * 90}; ${String((90 + 45) / 2).replace('.', ',')}; 45)°`,
    )
    expect(views[1]).toContain('slerp: kąty')
  })

  it('one view per method side by side, one overlaid; the text follows t', () => {
    const state = { ...defaults(), fromDegrees: [0, 0, 0], toDegrees: [0, 0, 90], t: 0.25, showNlerp: true }
    const side = describeScene(state, 'en').views
    expect(side).toHaveLength(3)
    for (const view of side.slice(0, 2))
      expect(view).toContain(`${0.25 * 90}° from the start, ${0.75 * 90}° to the end`)
    // nlerp is not at constant speed: normalize((1 − t)q₁ + t·q₂) with half-angle Ω = 45° has turned
    // 2·atan2(t·sin Ω, 1 − t + t·cos Ω) at t.
    const omega = Math.PI / 4
    const nlerp = (2 * Math.atan2(0.25 * Math.sin(omega), 0.75 + 0.25 * Math.cos(omega)) * 180) / Math.PI
    expect(side[2]).toContain(`${nlerp.toFixed(1)}° from the start, ${(90 - nlerp).toFixed(1)}° to the end`)
    const overlay = describeScene({ ...state, layout: 'overlay' }, 'en').views
    expect(overlay).toHaveLength(1)
    expect(overlay[0]).toContain('nlerp:')
    expect(describeScene({ ...state, t: 0.5 }, 'en').views[0]).toContain('45° from the start, 45° to the end')
  })
})
