/**
 * Hostile URL parameters against a scene's codec (issue 8; issue 23 moved them here from the browser, where
 * each value was a page mount). Every parameter the codec reads (given no parameters, and given each preset's),
 * which includes every one it writes, is given each hostile value alone: the codec must name it in `invalid` (the shell shows
 * that list as the notice, tests/browser/reliability.spec.ts checks it end to end) and fall back to exactly the
 * state it decodes from no parameters at all, so nothing of the value (a NaN, markup) reaches the scene.
 */
import { describe, expect, it } from 'vitest'
import { HOSTILE_VALUES } from './hostile-values'
import { readNames, statesOf, writtenNames, type SceneCodec } from './scene-codec'

export function describeHostileUrls<State>(scene: string, codec: SceneCodec<State>): void {
  describe(`#/${scene}: hostile URL parameters`, () => {
    const names = readNames(codec)
    const fallback = codec.decode(new URLSearchParams()).state

    it('reads every parameter it writes, and decodes its own defaults and presets without complaint', () => {
      expect(names.length).toBeGreaterThan(0)
      expect(names).toEqual(expect.arrayContaining(writtenNames(codec)))
      for (const state of statesOf(codec)) expect(codec.decode(codec.encode(state)).invalid).toEqual([])
    })

    for (const name of names)
      it(`${name}: each hostile value is named in the notice and leaves the state at its defaults`, () => {
        for (const value of HOSTILE_VALUES) {
          const decoded = codec.decode(new URLSearchParams({ [name]: value }))
          const label = `${name}=${value.slice(0, 20)}`
          expect(decoded.invalid, label).toEqual([name])
          expect(decoded.state, label).toEqual(fallback)
        }
      })
  })
}
