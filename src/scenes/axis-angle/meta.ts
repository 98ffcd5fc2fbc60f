/** The title of #/axis-angle (the navigation and the page title); its home card is ./card.ts. */
import type { SceneMeta } from '../../app/scene-meta'

export const meta: SceneMeta = {
  id: 'axis-angle',
  part: 'orientation',
  title: {
    pl: 'Kąt i oś obrotu',
    en: 'Axis and angle',
  },
}
