import { describe, expect, it } from 'vitest'
import { SCENES, buildRegistry } from '../../src/app/registry'
import { cardOf } from '../../src/app/home'
import { SCENE_ORDER } from '../../src/app/scene-order'
import type { SceneMeta } from '../../src/app/scene-meta'

const meta = (id: string): { meta: SceneMeta } => ({
  meta: { id, part: 'errors', title: { pl: id, en: id } },
})
const load = async () => ({ default: {} as never })

describe('the registry finds the scenes in their folders', () => {
  it('lists every folder with a meta.ts, in the lecture order', () => {
    expect(SCENES.map((scene) => scene.id)).toEqual([...SCENE_ORDER])
    // The lecture's two halves, in its order: three scenes on errors, then five on orientation.
    expect(SCENES.map((scene) => scene.part)).toEqual([
      'errors',
      'errors',
      'errors',
      'orientation',
      'orientation',
      'orientation',
      'orientation',
      'orientation',
    ])
    for (const scene of SCENES) {
      expect(scene.meta.title.pl.length).toBeGreaterThan(0)
      expect(scene.meta.title.en.length).toBeGreaterThan(0)
      // The home card (card.ts, loaded with the home page only): a sentence in each language and a picture.
      const card = cardOf(scene.id)
      expect(card?.thumbnail).toMatch(/^data:image\/svg\+xml|\.svg$/)
      expect(card?.summary.pl.length).toBeGreaterThan(0)
      expect(card?.summary.en.length).toBeGreaterThan(0)
    }
  })

  it('refuses a folder missing from the order list, an id without a folder, and a wrong id', () => {
    const metas = { '../scenes/a/meta.ts': meta('a'), '../scenes/b/meta.ts': meta('b') }
    const loaders = { '../scenes/a/index.ts': load, '../scenes/b/index.ts': load }
    expect(buildRegistry(['b', 'a'], metas, loaders).map((s) => s.id)).toEqual(['b', 'a'])
    expect(() => buildRegistry(['a'], metas, loaders)).toThrow(/missing from SCENE_ORDER: b/)
    expect(() => buildRegistry(['a', 'b', 'c'], metas, loaders)).toThrow(/'c'/)
    expect(() => buildRegistry(['a'], { '../scenes/a/meta.ts': meta('x') }, loaders)).toThrow(/says its id/)
  })
})
