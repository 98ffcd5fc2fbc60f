/** The home card and the title of #/moon. */
import type { SceneMeta } from '../../app/scene-meta'
import thumbnail from './thumbnail.svg'

export const meta: SceneMeta = {
  id: 'moon',
  part: 'errors',
  title: {
    pl: 'Akumulacja błędów zaokrągleń',
    en: 'Accumulation of rounding errors',
  },
  summary: {
    pl: 'Księżyc krąży wokół Ziemi: trzy sposoby liczenia obrotu z wykładu, czwarty z gl-matrix we float32, i narastający błąd.',
    en: 'The moon orbits the earth: the lecture’s three ways to compute the rotation, a fourth with gl-matrix in float32, and the error that builds up.',
  },
  thumbnail,
}
