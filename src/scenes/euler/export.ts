/**
 * #/euler's export (src/app/export): the build step by step, from the start to the third rotation, as its clip
 * (STEP_SECONDS a step, as the play button runs it); its readouts are the frame's table of inspect()'s numbers.
 */
import { defineExport } from '../../app/export/table'
import type { EulerScene } from './panel'
import { STEP_COUNT, STEP_SECONDS } from './state'

export default defineExport<EulerScene>({
  motion: {
    seconds: () => STEP_COUNT * STEP_SECONDS,
    start(scene) {
      const saved = scene.progress()
      return {
        at: (time) => scene.showProgress(Math.min(STEP_COUNT, time / STEP_SECONDS)),
        restore: () => scene.showProgress(saved),
      }
    },
  },
  fileState: (scene) => {
    const { angles, order, step } = scene.store.value
    return `${angles.join('_')}_${order}_${step}`
  },
})
