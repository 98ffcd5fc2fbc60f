/** The home card and the title of #/quaternions. */
import type { SceneMeta } from '../../app/scene-meta'
import thumbnail from './thumbnail.svg'

export const meta: SceneMeta = {
  id: 'quaternions',
  part: 'orientation',
  title: {
    pl: 'Kwaterniony',
    en: 'Quaternions',
  },
  summary: {
    pl: 'Algebra kwaternionów krok po kroku i obrót punktu przez q p q⁻¹.',
    en: 'Quaternion algebra step by step, and rotating a point by q p q⁻¹.',
  },
  thumbnail,
}
