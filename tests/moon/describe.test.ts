/**
 * #/moon's words for screen readers: the angle turned is frame × step, written as whole turns and the rest
 * (720 000 frames × 5° = 3 600 000° = 10 000 turns and 0°; 75 frames × 5° = 375° = 1 turn and 15°).
 */
import { describe, expect, it } from 'vitest'
import { describe as describeScene } from '../../src/scenes/moon/describe'
import { defaults } from '../../src/scenes/moon/state'

describe('#/moon describe', () => {
  it('one text per method, each with the frame and the angle turned', () => {
    const state = { ...defaults(), frame: 75, step: 5 }
    const { views } = describeScene(state, 'pl')
    expect(views).toHaveLength(4)
    const turned = 75 * 5
    for (const view of views) {
      expect(view).toContain('klatka 75')
      expect(view).toContain(`${turned}° (1 pełny obrót i ${turned - 360}°)`)
    }
    expect(views[2]).toContain('od nowa')
  })

  it('plurals and the precision follow the state; the text changes with the frame', () => {
    const state = {
      ...defaults(),
      precision: 'float32' as const,
      frame: 720_000,
      step: 5,
      repair: 2,
      magnify: 1000,
    }
    const [a] = describeScene(state, 'pl').views
    expect(a).toContain(`${10_000 / 1000} 000 pełnych obrotów i 0°`.replace(' ', '\u202f'))
    expect(a).toContain('precyzja float32, naprawa co 2 klatki')
    expect(a).toContain('×1000')
    const en = describeScene({ ...state, frame: 72 }, 'en').views[0]
    expect(en).toContain('frame 72, the moon has turned through 360° (1 whole turn and 0°)')
    expect(en).not.toBe(describeScene({ ...state, frame: 73 }, 'en').views[0])
    expect(describeScene({ ...state, precision: 'bits', bits: 8 }, 'en').views[0]).toContain(
      '8 bits of mantissa',
    )
    expect(describeScene({ ...state, precision: 'bits', bits: 23 }, 'pl').views[0]).toContain(
      '23 bity mantysy',
    )
    expect(describeScene({ ...state, precision: 'bits', bits: 8 }, 'pl').views[0]).toContain(
      '8 bitów mantysy',
    )
  })
})
