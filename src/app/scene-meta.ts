/** What the home page, the navigation and the title need of a scene, without loading it (src/scenes/<id>/meta.ts). */
import type { Lang } from './i18n'

export interface SceneMeta {
  /** The route (#/<id>) and the folder's name. */
  readonly id: string
  /** The lecture's half: errors in computation, or representing orientation. */
  readonly part: 'errors' | 'orientation'
  readonly title: Readonly<Record<Lang, string>>
  /** One sentence for the home card. */
  readonly summary: Readonly<Record<Lang, string>>
  /** The home card's picture (an SVG in the folder, inlined by vite). */
  readonly thumbnail: string
}
