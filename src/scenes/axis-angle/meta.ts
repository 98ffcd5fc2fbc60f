/** The home card and the title of #/axis-angle. */
import type { SceneMeta } from '../../app/scene-meta'
import thumbnail from './thumbnail.svg'

export const meta: SceneMeta = {
  id: 'axis-angle',
  part: 'orientation',
  title: {
    pl: 'Kąt i oś obrotu',
    en: 'Axis and angle',
  },
  summary: {
    pl: 'Twierdzenie Eulera: jedna oś i jeden kąt między dowolnymi dwoma położeniami kątowymi.',
    en: "Euler's theorem: one axis and one angle between any two orientations.",
  },
  thumbnail,
}
