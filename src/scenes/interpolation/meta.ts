/** The home card and the title of #/interpolation. */
import type { SceneMeta } from '../../app/scene-meta'
import thumbnail from './thumbnail.svg'

export const meta: SceneMeta = {
  id: 'interpolation',
  part: 'orientation',
  title: {
    pl: 'Interpolacja: kąty a kwaterniony',
    en: 'Interpolation: angles vs quaternions',
  },
  summary: {
    pl: 'Ten sam początek i koniec: interpolacja ustalonych kątów obok slerp.',
    en: 'The same start and end: interpolating fixed angles beside slerp.',
  },
  thumbnail,
}
