/** The home card and the title of #/orthonormalization. */
import type { SceneMeta } from '../../app/scene-meta'
import thumbnail from './thumbnail.svg'

export const meta: SceneMeta = {
  id: 'orthonormalization',
  part: 'errors',
  title: {
    pl: 'Ortonormalizacja',
    en: 'Orthonormalization',
  },
  summary: {
    pl: 'Naprawa macierzy obrotu zepsutej przez zaokrąglenia: wiersze, kolumny, Gram–Schmidt.',
    en: 'Repairing a rotation matrix broken by rounding: rows, columns, Gram–Schmidt.',
  },
  thumbnail,
}
