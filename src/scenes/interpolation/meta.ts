/** The title of #/interpolation (the navigation and the page title); its home card is ./card.ts. */
import type { SceneMeta } from '../../app/scene-meta'

export const meta: SceneMeta = {
  id: 'interpolation',
  /** Its place in the lecture (the home page, the navigation, the keys ] and [). */
  order: 8,
  part: 'orientation',
  title: {
    pl: 'Interpolacja: kąty a kwaterniony',
    en: 'Interpolation: angles vs quaternions',
  },
}
