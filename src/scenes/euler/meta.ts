/** The home card and the title of #/euler. */
import type { SceneMeta } from '../../app/scene-meta'
import thumbnail from './thumbnail.svg'

export const meta: SceneMeta = {
  id: 'euler',
  part: 'orientation',
  title: {
    pl: 'Kąty Eulera',
    en: 'Euler angles',
  },
  summary: {
    pl: 'Obroty wokół osi lokalnych, krok po kroku: x-y-z lokalnie to z-y-x globalnie.',
    en: 'Rotations about the local axes, step by step: local x-y-z is global z-y-x.',
  },
  thumbnail,
}
