/** The home card of #/axis-angle: one sentence and the picture (loaded with the home page only). */
import type { SceneCard } from '../../app/scene-meta'
import thumbnail from './thumbnail.svg'

export const card: SceneCard = {
  summary: {
    pl: 'Twierdzenie Eulera: jedna oś i jeden kąt między dowolnymi dwoma położeniami kątowymi.',
    en: "Euler's theorem: one axis and one angle between any two orientations.",
  },
  thumbnail,
}
