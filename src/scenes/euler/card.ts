/** The home card of #/euler: one sentence and the picture (loaded with the home page only). */
import type { SceneCard } from '../../app/scene-meta'
import thumbnail from './thumbnail.svg'

export const card: SceneCard = {
  summary: {
    pl: 'Obroty wokół osi lokalnych, krok po kroku: x-y-z lokalnie to z-y-x globalnie.',
    en: 'Rotations about the local axes, step by step: local x-y-z is global z-y-x.',
  },
  thumbnail,
}
