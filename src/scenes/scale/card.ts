/** The home card of #/scale: one sentence and the picture (loaded with the home page only). */
import type { SceneCard } from '../../app/scene-meta'
import thumbnail from './thumbnail.svg'

export const card: SceneCard = {
  summary: {
    pl: 'Lotnisko tysiące kilometrów od początku układu: precyzja float32 i lokalne układy.',
    en: 'An airport thousands of kilometres from the origin: float32 precision and local origins.',
  },
  thumbnail,
}
