/**
 * #/gimbal's export (src/app/export): the readouts as a table (the angles, the quaternion, the matrix, the lock),
 * the lock demonstration as its clip, and the angles in the file name ("gimbal-10_90_90.png").
 */
import { defineExport, readoutTable } from '../../app/export/table'
import { demoAngles, demoSeconds } from './model'
import type { GimbalScene } from './panel'

/** What the table reads of inspect() (src/scenes/gimbal/inspect.ts). */
interface Shown {
  angles: number[]
  quaternion: number[]
  matrix: number[]
  lock: { distanceDegrees: number; nearestDegrees: number }
}

const NAMES = {
  pl: {
    angle: 'kąt',
    quaternion: 'kwaternion',
    matrix: 'macierz R',
    lockDistance: 'odległość od blokady',
    lockAt: 'blokada przy',
  },
  en: {
    angle: 'angle',
    quaternion: 'quaternion',
    matrix: 'matrix R',
    lockDistance: 'distance to the lock',
    lockAt: 'lock at',
  },
} as const

const GREEK = ['α', 'β', 'γ']
const QUATERNION = ['s', 'x', 'y', 'z']

export default defineExport<GimbalScene>({
  table(_scene, snapshot, lang) {
    const shown = snapshot as Shown
    const n = NAMES[lang]
    return readoutTable(
      [
        ...shown.angles.map((value, i) => [`${n.angle} ${GREEK[i]}`, value, '°'] as const),
        ...shown.quaternion.map((value, i) => [`${n.quaternion} ${QUATERNION[i]}`, value, ''] as const),
        // Row-major, as the math core stores it: R11 R12 R13 R21 …
        ...shown.matrix.map(
          (value, i) => [`${n.matrix} ${Math.floor(i / 3) + 1}${(i % 3) + 1}`, value, ''] as const,
        ),
        [n.lockDistance, shown.lock.distanceDegrees, '°'],
        [n.lockAt, shown.lock.nearestDegrees, '°'],
      ],
      lang,
    )
  },
  motion: {
    seconds: (scene) => {
      const { angles, order, kind } = scene.store.value
      return demoSeconds(angles, order, kind)
    },
    start(scene) {
      if (scene.demoPhase() !== null) scene.togglePlay?.() // the demonstration playing on screen stops
      const saved = {
        ...scene.store.value,
        angles: [...scene.store.value.angles] as [number, number, number],
      }
      return {
        at: (time) =>
          void scene.store.set({ angles: demoAngles(saved.angles, saved.order, saved.kind, time).angles }),
        restore: () => void scene.store.set(saved),
      }
    },
  },
  fileState: (scene) => scene.store.value.angles.map((a) => String(Math.round(a * 100) / 100)).join('_'),
})
