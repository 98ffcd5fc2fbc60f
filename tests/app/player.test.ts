import { describe, expect, it, vi } from 'vitest'
import { advance, createParameterPlayer } from '../../src/ui/player'

describe('advance', () => {
  it('moves on, wraps when looping, and ends at exactly 1 otherwise', () => {
    expect(advance(0.25, 0.5, false)).toEqual({ value: 0.75, ended: false })
    expect(advance(0.75, 0.5, true).value).toBe(0.25) // 1.25 − 1: exact
    expect(advance(0.75, 0.5, false)).toEqual({ value: 1, ended: true })
    // The literals 0.9, 2.3, 0.2 are each within u relative of their decimal value, and 0.9 + 2.3 is rounded once
    // (u·3.2); 3.2… − 3 is exact (Sterbenz): within (0.9 + 2.3 + 0.2 + 3.2)u of 0.2.
    const u = 2 ** -53
    expect(Math.abs(advance(0.9, 2.3, true).value - 0.2)).toBeLessThanOrEqual((0.9 + 2.3 + 0.2 + 3.2) * u)
  })
})

describe('createParameterPlayer', () => {
  // A stand-in for the shared renderer's frame loop, driven by hand.
  function fakeRenderer() {
    const callbacks = new Set<(delta: number, time: number) => void>()
    return {
      animate(callback: (delta: number, time: number) => void) {
        callbacks.add(callback)
        return (): void => {
          callbacks.delete(callback)
        }
      },
      frame(delta: number) {
        for (const callback of [...callbacks]) callback(delta, 0)
      },
      get running() {
        return callbacks.size
      },
    }
  }
  const fakeButton = () => {
    const attributes = new Map<string, string>()
    return {
      textContent: '',
      setAttribute: (name: string, value: string) => attributes.set(name, value),
      attributes,
    }
  }

  it('plays from the end again, stops at 1 without loop, and reports once when it stops', () => {
    const renderer = fakeRenderer()
    const button = fakeButton()
    let value = 1
    const onStop = vi.fn()
    const player = createParameterPlayer({
      renderer,
      button: button as unknown as HTMLButtonElement,
      labels: { play: 'Play', pause: 'Pause' },
      get: () => value,
      set: (v) => (value = v),
      rate: () => 0.5,
      loop: () => false,
      onStop,
    })
    player.toggle()
    expect(value).toBe(0) // it was at the end: start again
    expect(player.playing).toBe(true)
    expect(button.textContent).toBe('Pause')
    expect(button.attributes.get('aria-pressed')).toBe('true')
    renderer.frame(1) // 0.5 per second × 1 s
    expect(value).toBe(0.5) // 0 + 0.5·1: exact
    expect(onStop).not.toHaveBeenCalled()
    renderer.frame(1.5)
    expect(value).toBe(1)
    expect(player.playing).toBe(false)
    expect(renderer.running).toBe(0)
    expect(onStop).toHaveBeenCalledTimes(1)
    expect(button.textContent).toBe('Play')
  })

  it('dispose stops the loop without reporting', () => {
    const renderer = fakeRenderer()
    const onStop = vi.fn()
    let value = 0
    const player = createParameterPlayer({
      renderer,
      button: fakeButton() as unknown as HTMLButtonElement,
      labels: { play: 'Play', pause: 'Pause' },
      get: () => value,
      set: (v) => (value = v),
      rate: () => 1,
      loop: () => true,
      onStop,
    })
    player.setPlaying(true)
    renderer.frame(1.25)
    expect(value).toBe(0.25) // looped: 1.25 − 1, exact
    player.dispose()
    expect(renderer.running).toBe(0)
    expect(onStop).not.toHaveBeenCalled()
  })
})
