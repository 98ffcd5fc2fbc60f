/** The title of #/quaternions (the navigation and the page title); its home card is ./card.ts. */
import type { SceneMeta } from '../../app/scene-meta'

export const meta: SceneMeta = {
  id: 'quaternions',
  /** Its place in the lecture (the home page, the navigation, the keys ] and [). */
  order: 7,
  part: 'orientation',
  title: {
    pl: 'Kwaterniony',
    en: 'Quaternions',
  },
}
