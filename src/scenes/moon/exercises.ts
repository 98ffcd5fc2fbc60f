/** Exercises for #/moon: the frames of method (c), and when method (b) drifts by 1%. */
import { mat3, precision } from '../../math'
import { pick, randomInt, seededRandom, type ExerciseDefinition } from '../../app/exercise'
import { DEG } from '../../app/exercise-format'
import { translator } from '../../ui/i18n'
import { moonExerciseStrings } from './exercise-strings'

/** The search for the 1% frame stops here; variants whose drift stays below 1% are not offered. */
const MAX_FRAMES = 50_000

/**
 * The first frame at which method (b), R = R·Rdy rounded to `bits` after every operation,
 * moves the point (1, 0, 0) off the unit circle by 1% or more; null if it never does.
 */
export function firstDriftFrame(bits: number, stepDegrees: number, threshold = 0.01): number | null {
  const round = precision.makeRounder(bits)
  const step = mat3.rotationY(stepDegrees * DEG).map(round)
  const r = mat3.identity()
  for (let frame = 1; frame <= MAX_FRAMES; frame++) {
    precision.multiplyMat3Into(r, r, step, round)
    // |R·(1, 0, 0)| is the length of R's first column.
    const radius = Math.hypot(r[0], r[3], r[6])
    if (!(Math.abs(radius - 1) < threshold)) return frame
  }
  return null
}

const orbit: ExerciseDefinition = {
  create(seed, lang) {
    const t = translator(moonExerciseStrings, lang)
    const random = seededRandom(seed * 83 + 1)
    const step = seed === 1 ? 5 : pick(random, [1, 2, 3, 4, 5, 6, 8, 9, 10, 12, 15])
    const frame = randomInt(random, 100, 5000)
    const frames = 360 / step
    const angle = (frame * step) % 360
    return {
      title: t('orbitTitle'),
      prompt: [t('orbitPrompt', { step, frame })],
      answers: [
        { id: 'frames', label: t('framesPerOrbit'), expected: frames, tolerance: 0 },
        { id: 'angle', label: t('angle'), unit: '°', expected: angle, tolerance: 0 },
      ],
      hints: [t('orbitHint1'), t('orbitHint2')],
      solution: [t('orbitStep1', { step, frames }), t('orbitStep2', { frame, step, angle })],
    }
  },
}

const drift: ExerciseDefinition = {
  create(seed, lang) {
    const t = translator(moonExerciseStrings, lang)
    const random = seededRandom(seed * 89 + 4)
    let bits = 8
    let step = 5
    let frames = firstDriftFrame(bits, step) ?? 0
    for (let attempt = 0; attempt < 8; attempt++) {
      const b = randomInt(random, 8, 12)
      const s = pick(random, [1, 2, 3, 5])
      const f = firstDriftFrame(b, s)
      if (f !== null) {
        ;[bits, step, frames] = [b, s, f]
        break
      }
    }
    return {
      title: t('driftTitle'),
      prompt: [t('driftPrompt', { bits, step })],
      answers: [{ id: 'frames', label: t('frames'), expected: frames }],
      check: (values) => ({
        frames: Number.isFinite(values.frames) && values.frames >= frames / 2 && values.frames <= frames * 2,
      }),
      hints: [t('driftHint1', { bits, step }), t('driftHint2', { bits })],
      solution: [t('driftStep1', { bits, frames }), t('driftStep2')],
    }
  },
}

export const exercises: readonly ExerciseDefinition[] = [orbit, drift]
