/** The home card of #/orthonormalization: one sentence and the picture (loaded with the home page only). */
import type { SceneCard } from '../../app/scene-meta'
import thumbnail from './thumbnail.svg'

export const card: SceneCard = {
  summary: {
    pl: 'Naprawa macierzy obrotu zepsutej przez zaokrąglenia: wiersze, kolumny, Gram–Schmidt.',
    en: 'Repairing a rotation matrix broken by rounding: rows, columns, Gram–Schmidt.',
  },
  thumbnail,
}
