/** The title of #/moon (the navigation and the page title); its home card is ./card.ts. */
import type { SceneMeta } from '../../app/scene-meta'

export const meta: SceneMeta = {
  id: 'moon',
  /** Its place in the lecture (the home page, the navigation, the keys ] and [). */
  order: 1,
  part: 'errors',
  title: {
    pl: 'Akumulacja błędów zaokrągleń',
    en: 'Accumulation of rounding errors',
  },
}
