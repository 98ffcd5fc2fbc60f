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
    pl: 'Księżyc krąży wokół Ziemi: trzy sposoby liczenia obrotu i narastający błąd.',
    en: 'The moon orbits the earth: three ways to compute the rotation, and the error that builds up.',
  },
  thumbnail,
}
