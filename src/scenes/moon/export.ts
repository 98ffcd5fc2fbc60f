/**
 * #/moon's export (src/app/export): the errors per frame for each method, as the plot has them (the simulation's
 * ErrorHistory, history.ts: every frame at first, every stride-th frame once the run outgrows its capacity), and
 * one orbit from frame 0 as its clip, one simulation frame a clip frame.
 */
import { CLIP_FPS } from '../../app/export/clip'
import { defineExport, type ExportCell, type ExportColumn } from '../../app/export/table'
import { SERIES, type SeriesId } from './history'
import type { MoonScene } from './panel'

const NAMES = {
  pl: {
    frame: 'klatka',
    angle: 'kąt',
    shape: 'błąd kształtu max |P − P_dokł|/r',
    ortho: '‖RᵀR − I‖',
    radius: 'błąd promienia ||C| − |C₀||/r',
  },
  en: {
    frame: 'frame',
    angle: 'angle',
    shape: 'shape error max |P − P_exact|/r',
    ortho: '‖RᵀR − I‖',
    radius: 'radius error ||C| − |C₀||/r',
  },
} as const

/** A series' quantity and method: 'shapeB' is the shape error of method (b). */
function seriesName(id: SeriesId, names: (typeof NAMES)[keyof typeof NAMES]): string {
  const quantity = id.startsWith('shape') ? names.shape : id.startsWith('ortho') ? names.ortho : names.radius
  return `${quantity} (${id.slice(-1).toLowerCase()})`
}

/** Resolves once the runner has no job (a seek runs in slices over animation frames). */
function idle(scene: MoonScene): Promise<void> {
  return new Promise((resolve) => {
    const look = (): void => (scene.runner.busy ? void requestAnimationFrame(look) : resolve())
    look()
  })
}

export default defineExport<MoonScene>({
  table(scene, _snapshot, lang) {
    const names = NAMES[lang]
    const { history } = scene.sim()
    const step = scene.simState().step
    const columns: ExportColumn[] = [
      { name: names.frame, unit: '' },
      { name: names.angle, unit: '°' },
      // The errors are relative to the orbit's radius r (pure numbers); ‖RᵀR − I‖ is a Frobenius norm.
      ...SERIES.map((id) => ({ name: seriesName(id, names), unit: '' })),
    ]
    const rows: ExportCell[][] = []
    for (let i = 0; i < history.length; i++) {
      const frame = history.frames[i]
      rows.push([frame, (((frame * step) % 360) + 360) % 360, ...history.values.map((series) => series[i])])
    }
    return { columns, rows }
  },
  motion: {
    // One orbit: 360° / step frames, one a clip frame (the dialog keeps it within MAX_CLIP_SECONDS).
    seconds: (scene) => Math.ceil(360 / Math.abs(scene.simState().step)) / CLIP_FPS,
    start(scene) {
      const { runner } = scene
      const playing = runner.playing
      if (playing) runner.togglePlay()
      const savedFrame = scene.sim().frame
      const goTo = async (target: number): Promise<void> => {
        await idle(scene)
        if (scene.sim().frame > target) runner.reset() // the methods run forwards only
        if (scene.sim().frame < target) runner.seek(target)
        await idle(scene)
      }
      return {
        at: (time) => goTo(Math.round(time * CLIP_FPS)),
        restore() {
          void goTo(savedFrame).then(() => {
            if (playing && !runner.playing) runner.togglePlay()
          })
        },
      }
    },
  },
})
