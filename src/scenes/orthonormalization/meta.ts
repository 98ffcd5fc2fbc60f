/** The title of #/orthonormalization (the navigation and the page title); its home card is ./card.ts. */
import type { SceneMeta } from '../../app/scene-meta'

export const meta: SceneMeta = {
  id: 'orthonormalization',
  /** Its place in the lecture (the home page, the navigation, the keys ] and [). */
  order: 2,
  part: 'errors',
  title: {
    pl: 'Ortonormalizacja',
    en: 'Orthonormalization',
  },
}
