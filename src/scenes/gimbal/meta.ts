/** The title of #/gimbal (the navigation and the page title); its home card is ./card.ts. */
import type { SceneMeta } from '../../app/scene-meta'

export const meta: SceneMeta = {
  id: 'gimbal',
  /** Its place in the lecture (the home page, the navigation, the keys ] and [). */
  order: 4,
  part: 'orientation',
  title: {
    pl: 'Ustalone osie i blokada przegubu',
    en: 'Fixed angles and gimbal lock',
  },
}
