/** The home card of #/interpolation: one sentence and the picture (loaded with the home page only). */
import type { SceneCard } from '../../app/scene-meta'
import thumbnail from './thumbnail.svg'

export const card: SceneCard = {
  summary: {
    pl: 'Ten sam początek i koniec: interpolacja kątów (ustalone osie) obok interpolacji slerp.',
    en: 'The same start and end: interpolating fixed angles beside slerp.',
  },
  thumbnail,
}
