/** The title of #/moon (the navigation and the page title); its home card is ./card.ts. */
import type { SceneMeta } from '../../app/scene-meta'

export const meta: SceneMeta = {
  id: 'moon',
  part: 'errors',
  title: {
    pl: 'Akumulacja błędów zaokrągleń',
    en: 'Accumulation of rounding errors',
  },
}
