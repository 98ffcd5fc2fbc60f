/**
 * #/interpolation's export (src/app/export): per method and sample of t, the angles and the angular speed (the
 * curves the plots draw, MethodCurves in model.ts, on the SAMPLE_SEGMENTS + 1 samples of t), and t going from 0
 * to 1 once as its clip (as long as the player's pass at the scene's speed).
 */
import { defineExport } from '../../app/export/table'
import type { ExportCell, ExportColumn } from '../../app/export/table'
import { translator } from '../../ui/i18n'
import type { InterpolationScene } from './panel'
import { METHODS } from './state'
import { strings } from './strings'

const NAMES = {
  pl: { speed: 'prędkość kątowa na odcinku od t', angle: 'kąt' },
  en: { speed: 'angular speed on the segment from t', angle: 'angle' },
} as const

/** The angles about the order's axes, as the readouts name them. */
const GREEK = ['α', 'β', 'γ']

export default defineExport<InterpolationScene>({
  table(scene, _snapshot, lang) {
    const t = translator(strings, lang)
    const n = NAMES[lang]
    const model = scene.model()
    const curves = scene.curves()
    const columns: ExportColumn[] = [
      { name: 't', unit: '' },
      ...METHODS.flatMap((method) => [
        ...GREEK.map((letter) => ({ name: `${t(`method.${method}`)}: ${n.angle} ${letter}`, unit: '°' })),
        { name: `${t(`method.${method}`)}: ${n.speed}`, unit: '°/t' },
      ]),
    ]
    const samples = curves.get('slerp')!.t
    const rows: ExportCell[][] = Array.from(samples, (time, i) => [
      time,
      ...METHODS.flatMap((method) => {
        const speed = curves.get(method)!.speedDegrees
        // The speed of the segment [tᵢ, tᵢ₊₁]: the last sample starts none.
        return [...model.sample(method, time).anglesDegrees, i < speed.length ? speed[i] : null]
      }),
    ])
    return { columns, rows }
  },
  motion: {
    // The state's speed is passes of t from 0 to 1 per ten seconds (state.ts).
    seconds: (scene) => 10 / scene.store.value.speed,
    start(scene) {
      const playing = scene.player.playing
      scene.player.setPlaying(false)
      const saved = scene.store.value.t
      const seconds = 10 / scene.store.value.speed
      return {
        at: (time) => void scene.store.set({ t: Math.min(1, time / seconds) }),
        restore() {
          scene.store.set({ t: saved })
          scene.player.setPlaying(playing)
        },
      }
    },
  },
})
