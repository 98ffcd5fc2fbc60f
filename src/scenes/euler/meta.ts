/** The title of #/euler (the navigation and the page title); its home card is ./card.ts. */
import type { SceneMeta } from '../../app/scene-meta'

export const meta: SceneMeta = {
  id: 'euler',
  part: 'orientation',
  title: {
    pl: 'Kąty Eulera',
    en: 'Euler angles',
  },
}
