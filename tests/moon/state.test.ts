import { describe, expect, it } from 'vitest'
import { pseudocode } from '../../src/scenes/moon/pseudocode'
import { METHODS } from '../../src/scenes/moon/model'
import { decode, defaults, encode, preset, PRESET_IDS, sameSimulation } from '../../src/scenes/moon/state'

describe('the moon URL state', () => {
  it('reads the issue’s example and writes it back', () => {
    const { state, invalid } = decode(new URLSearchParams('precision=bits&bits=8&step=5&repair=0'))
    expect(invalid).toEqual([])
    expect(state).toEqual({ ...defaults(), precision: 'bits', bits: 8 })
    expect(encode(state).toString()).toBe('precision=bits&bits=8&step=5&repair=0')
  })

  it('round-trips every field', () => {
    const state = {
      precision: 'float32',
      bits: 12,
      step: 0.37,
      repair: 25,
      by: 'columns',
      speed: 1000,
      magnify: 1000,
      frame: 720000,
    } as const
    const back = decode(encode({ ...state })).state
    expect(back).toEqual({ ...state, bits: 8 }) // bits only matter (and travel) with precision=bits
  })

  it('lists broken parameters and keeps the defaults for them', () => {
    const { state, invalid } = decode(
      new URLSearchParams(
        'precision=float16&bits=3&step=0&repair=-1&by=diagonal&speed=1e400&magnify=7&frame=1.5',
      ),
    )
    expect(invalid.sort()).toEqual(['bits', 'by', 'frame', 'magnify', 'precision', 'repair', 'speed', 'step'])
    expect(state).toEqual(defaults())
  })

  it('tells simulation settings from view settings', () => {
    const a = defaults()
    expect(sameSimulation(a, { ...a, speed: 100, magnify: 10, frame: 5 })).toBe(true)
    expect(sameSimulation(a, { ...a, bits: 12 })).toBe(true) // bits do not matter in float64
    expect(sameSimulation(a, { ...a, precision: 'bits' })).toBe(false)
    expect(sameSimulation(a, { ...a, step: 1 })).toBe(false)
    expect(sameSimulation(a, { ...a, repair: 10 })).toBe(false)
  })

  it('has the issue’s presets', () => {
    expect(preset('slide').state).toEqual(defaults())
    expect(preset('float32').state).toMatchObject({ precision: 'float32', step: 5, frame: 720_000 }) // 10 000 orbits
    expect(preset('collapse').state).toMatchObject({ precision: 'bits', bits: 8 })
    expect(PRESET_IDS.length).toBeLessThanOrEqual(9) // keys 1–9
  })
})

describe('the pseudocode', () => {
  it('rests on "record a frame" and steps through the loop body to it', () => {
    for (const method of METHODS) {
      for (const repair of [null, 'repair']) {
        const code = pseudocode(method, '5', repair)
        expect(code.lines[code.record]).toContain('record a frame of the animation')
        expect(code.sequence.at(-1)).toBe(code.record)
        for (const line of code.sequence) expect(code.lines[line]).toBeDefined()
        if (repair && method !== 'c')
          expect(code.sequence.map((i) => code.lines[i]).join()).toContain('repair')
      }
    }
    expect(pseudocode('a', '2.5', null).lines.join('\n')).toContain('rotation of 2.5 degrees')
    expect(pseudocode('b', '5', null).lines[pseudocode('b', '5', null).sequence[0]]).toContain('R = R*Rdy')
  })
})
