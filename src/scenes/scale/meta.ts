/** The home card and the title of #/scale. */
import type { SceneMeta } from '../../app/scene-meta'
import thumbnail from './thumbnail.svg'

export const meta: SceneMeta = {
  id: 'scale',
  part: 'errors',
  title: {
    pl: 'Problemy skalowania',
    en: 'Scale problems',
  },
  summary: {
    pl: 'Lotnisko tysiące kilometrów od początku układu: precyzja float32 i lokalne układy.',
    en: 'An airport thousands of kilometres from the origin: float32 precision and local origins.',
  },
  thumbnail,
}
