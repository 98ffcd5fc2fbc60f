/** The title of #/scale (the navigation and the page title); its home card is ./card.ts. */
import type { SceneMeta } from '../../app/scene-meta'

export const meta: SceneMeta = {
  id: 'scale',
  /** Its place in the lecture (the home page, the navigation, the keys ] and [). */
  order: 3,
  part: 'errors',
  title: {
    pl: 'Problemy skalowania',
    en: 'Scale problems',
  },
}
