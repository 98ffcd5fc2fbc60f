/** The home card of #/gimbal: one sentence and the picture (loaded with the home page only). */
import type { SceneCard } from '../../app/scene-meta'
import thumbnail from './thumbnail.svg'

export const card: SceneCard = {
  summary: {
    pl: 'Samolot w zawieszeniu Cardana: trzy kąty, kolejność osi i utracony stopień swobody.',
    en: 'An aircraft in a gimbal: three angles, the order of the axes, and the lost degree of freedom.',
  },
  thumbnail,
}
