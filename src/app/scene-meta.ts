/** What the navigation and the title need of a scene, without loading it (src/scenes/<id>/meta.ts). */
import type { Lang } from '../ui/i18n'

export interface SceneMeta {
  /** The route (#/<id>) and the folder's name. */
  readonly id: string
  /** The scene's place in the lecture's order (1, 2, …): the home page, the navigation, the keys ] and [. */
  readonly order: number
  /** The lecture's half: errors in computation, or representing orientation. */
  readonly part: 'errors' | 'orientation'
  readonly title: Readonly<Record<Lang, string>>
}

/** A scene's home card (src/scenes/<id>/card.ts): only the home page loads it. */
export interface SceneCard {
  /** One sentence for the home card. */
  readonly summary: Readonly<Record<Lang, string>>
  /** The home card's picture (an SVG file in the folder). */
  readonly thumbnail: string
}
