/** The title of #/orthonormalization (the navigation and the page title); its home card is ./card.ts. */
import type { SceneMeta } from '../../app/scene-meta'

export const meta: SceneMeta = {
  id: 'orthonormalization',
  part: 'errors',
  title: {
    pl: 'Ortonormalizacja',
    en: 'Orthonormalization',
  },
}
