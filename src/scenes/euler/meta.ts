/** The title of #/euler (the navigation and the page title); its home card is ./card.ts. */
import type { SceneMeta } from '../../app/scene-meta'

export const meta: SceneMeta = {
  id: 'euler',
  /** Its place in the lecture (the home page, the navigation, the keys ] and [). */
  order: 5,
  part: 'orientation',
  title: {
    pl: 'Kąty Eulera',
    en: 'Euler angles',
  },
}
