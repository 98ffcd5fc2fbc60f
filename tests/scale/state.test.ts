import { describe, expect, it } from 'vitest'
import { PRESETS, decode, defaults, encode } from '../../src/scenes/scale/state'

describe('scale URL state', () => {
  it('encodes the defaults as nothing; decodes nothing as the defaults', () => {
    expect(encode(defaults()).toString()).toBe('')
    expect(decode(new URLSearchParams())).toEqual({ state: defaults(), invalid: [] })
  })
  it('round-trips the presets and odd distances', () => {
    for (const p of PRESETS) {
      const state = { ...p.state, drift: false }
      expect(decode(encode(state)).state).toEqual(state)
    }
    const state = { distance: 123456.789, localOrigin: true, drift: true }
    expect(decode(encode(state)).state).toEqual(state)
  })
  it('rejects distances outside 1 m … 10 000 km and junk', () => {
    for (const d of ['0.5', '2e7', 'abc', '', 'Infinity', '1e400']) {
      const { state, invalid } = decode(new URLSearchParams({ d }))
      expect(invalid).toEqual(['d'])
      expect(state.distance).toBe(defaults().distance)
    }
    expect(decode(new URLSearchParams('local=yes')).invalid).toEqual(['local'])
  })
  it('has the lecture’s two distances among its presets', () => {
    expect(PRESETS.map((p) => p.state.distance)).toEqual(expect.arrayContaining([1e6, 1e7]))
  })
})
