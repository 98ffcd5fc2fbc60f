/** The title of #/axis-angle (the navigation and the page title); its home card is ./card.ts. */
import type { SceneMeta } from '../../app/scene-meta'

export const meta: SceneMeta = {
  id: 'axis-angle',
  /** Its place in the lecture (the home page, the navigation, the keys ] and [). */
  order: 6,
  part: 'orientation',
  title: {
    pl: 'Kąt i oś obrotu',
    en: 'Axis and angle',
  },
}
