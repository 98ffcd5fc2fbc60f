/** The home card of #/quaternions: one sentence and the picture (loaded with the home page only). */
import type { SceneCard } from '../../app/scene-meta'
import thumbnail from './thumbnail.svg'

export const card: SceneCard = {
  summary: {
    pl: 'Algebra kwaternionów krok po kroku i obrót punktu przez q p q⁻¹.',
    en: 'Quaternion algebra step by step, and rotating a point by q p q⁻¹.',
  },
  thumbnail,
}
