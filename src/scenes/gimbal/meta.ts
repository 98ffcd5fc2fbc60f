/** The home card and the title of #/gimbal. */
import type { SceneMeta } from '../../app/scene-meta'
import thumbnail from './thumbnail.svg'

export const meta: SceneMeta = {
  id: 'gimbal',
  part: 'orientation',
  title: {
    pl: 'Ustalone osie i blokada przegubu',
    en: 'Fixed angles and gimbal lock',
  },
  summary: {
    pl: 'Samolot w zawieszeniu Cardana: trzy kąty, kolejność osi i utracony stopień swobody.',
    en: 'An aircraft in a gimbal: three angles, the order of the axes, and the lost degree of freedom.',
  },
  thumbnail,
}
