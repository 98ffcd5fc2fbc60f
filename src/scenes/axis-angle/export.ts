/**
 * #/axis-angle's export (src/app/export): k going from 0 to 1 once as its clip (one pass of the player,
 * LIMITS.passSeconds); its readouts are the frame's table of inspect()'s numbers.
 */
import { defineExport } from '../../app/export/table'
import type { AxisAngleScene } from './panel'
import { LIMITS } from './state'

export default defineExport<AxisAngleScene>({
  motion: {
    seconds: () => LIMITS.passSeconds,
    start(scene) {
      const playing = scene.player.playing
      scene.player.setPlaying(false)
      const saved = scene.store.value.k
      return {
        at: (time) => void scene.store.set({ k: Math.min(1, time / LIMITS.passSeconds) }),
        restore() {
          scene.store.set({ k: saved })
          scene.player.setPlaying(playing)
        },
      }
    },
  },
})
