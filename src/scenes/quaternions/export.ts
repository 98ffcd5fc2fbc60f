/**
 * #/quaternions' export (src/app/export): one full turn of θ about the axis as its clip, 0° to 360° at the player's
 * own speed (LIMITS.playDegreesPerSecond, 8 s), in the rotation part (the algebra part has no 3D view). Its readouts
 * are the frame's table of inspect()'s numbers.
 */
import { defineExport } from '../../app/export/table'
import type { QuaternionsScene } from './panel'
import { ANGLE_LIMIT_DEGREES, LIMITS } from './state'

const TURN_SECONDS = ANGLE_LIMIT_DEGREES / LIMITS.playDegreesPerSecond

export default defineExport<QuaternionsScene>({
  motion: {
    seconds: () => TURN_SECONDS,
    start(scene) {
      const playing = scene.player.playing
      scene.player.setPlaying(false)
      const { part, thetaDegrees } = scene.store.value
      scene.store.set({ part: 'rotation' })
      return {
        // θ to a tenth of a degree, as the player sets it.
        at: (time) =>
          void scene.store.set({
            thetaDegrees: Math.round(Math.min(1, time / TURN_SECONDS) * ANGLE_LIMIT_DEGREES * 10) / 10,
          }),
        restore() {
          scene.store.set({ part, thetaDegrees })
          scene.player.setPlaying(playing)
        },
      }
    },
  },
})
