/** The home card of #/moon: one sentence and the picture (loaded with the home page only). */
import type { SceneCard } from '../../app/scene-meta'
import thumbnail from './thumbnail.svg'

export const card: SceneCard = {
  summary: {
    pl: 'Księżyc krąży wokół Ziemi: trzy sposoby liczenia obrotu z wykładu, czwarty z gl-matrix we float32, i narastający błąd.',
    en: 'The moon orbits the earth: the lecture’s three ways to compute the rotation, a fourth with gl-matrix in float32, and the error that builds up.',
  },
  thumbnail,
}
