import { describe, expect, it } from 'vitest'
import { SCENES, buildRegistry } from '../../src/app/registry'
import { cardOf } from '../../src/app/home'
import { SCENE_ORDER } from '../../src/app/scene-order'
import type { SceneMeta } from '../../src/app/scene-meta'

const meta = (id: string, order: number): { meta: SceneMeta } => ({
  meta: { id, order, part: 'errors', title: { pl: id, en: id } },
})
const load = async () => ({ default: {} as never })

describe('the registry finds the scenes in their folders', () => {
  it('lists every folder with a meta.ts, in the lecture order', () => {
    // The eight scenes of the lecture, in its order (DIGEST.md §1–7); a scene added since sorts in by its meta.order.
    expect(SCENES.map((scene) => scene.id).filter((id) => SCENE_ORDER.some((known) => known === id))).toEqual(
      [...SCENE_ORDER],
    )
    expect(SCENES.map((scene) => scene.meta.order)).toEqual(
      [...SCENES.map((scene) => scene.meta.order)].sort((a, b) => a - b),
    )
    // The lecture's two halves, in its order: three scenes on errors, then five on orientation.
    expect(
      SCENES.filter((scene) => SCENE_ORDER.some((id) => id === scene.id)).map((scene) => scene.part),
    ).toEqual([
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

  it('orders the folders by meta.order, and refuses a meta without index.ts, a wrong id and a shared place', () => {
    const metas = { '../scenes/a/meta.ts': meta('a', 2), '../scenes/b/meta.ts': meta('b', 1) }
    const loaders = { '../scenes/a/index.ts': load, '../scenes/b/index.ts': load }
    expect(buildRegistry(metas, loaders).map((s) => s.id)).toEqual(['b', 'a'])
    expect(() => buildRegistry(metas, { '../scenes/a/index.ts': load })).toThrow(
      /b\/ has a meta.ts but no index/,
    )
    expect(() => buildRegistry({ '../scenes/a/meta.ts': meta('x', 1) }, loaders)).toThrow(/says its id/)
    const shared = { ...metas, '../scenes/b/meta.ts': meta('b', 2) }
    expect(() => buildRegistry(shared, loaders)).toThrow(/share the place 2/)
  })
})
