/** Exercises for #/interpolation: the angle midpoint, its detour, and slerp's halfway angle. */
import { angles, quat } from '../../math'
import { pick, randomInt, seededRandom, type ExerciseDefinition } from '../../app/exercise'
import { DEG, short, factor, list } from '../../app/exercise-format'
import { translator } from '../../ui/i18n'
import { interpolationExerciseStrings } from './exercise-strings'

/** Keyframes in degrees: seed 1 is the lecture's example (0, 90, 0) → (90, 45, 90). */
function keyframes(seed: number): { from: number[]; to: number[] } {
  if (seed === 1) return { from: [0, 90, 0], to: [90, 45, 90] }
  const random = seededRandom(seed * 53 + 13)
  const angle = (): number => randomInt(random, -9, 9) * 10
  return { from: [angle(), angle() / 2, angle()], to: [angle(), angle() / 2, angle()] }
}

const toQuat = (abc: number[]): number[] =>
  angles.toQuat(
    abc.map((v) => v * DEG),
    'xyz',
    'fixed',
  )
const between = (a: number[], b: number[]): number => quat.angleBetween(toQuat(a), toQuat(b)) / DEG

const midpoint: ExerciseDefinition = {
  create(seed, lang) {
    const t = translator(interpolationExerciseStrings, lang)
    const { from, to } = keyframes(seed)
    const at = seed === 1 ? 0.5 : pick(seededRandom(seed), [0.25, 0.5, 0.75])
    const result = angles.lerp(from, to, at)
    const ids = ['alpha', 'beta', 'gamma'] as const
    return {
      title: t('midpointTitle'),
      prompt: [t('midpointPrompt', { from: list(from, lang), to: list(to, lang), t: short(at, lang) })],
      answers: ids.map((id, i) => ({ id, label: t(id), unit: '°', expected: result[i], tolerance: 0.05 })),
      hints: [t('midpointHint1')],
      solution: [
        t('midpointStep1', {
          t: short(at, lang),
          a1: factor(from[0], lang),
          a2: factor(to[0], lang),
          a: short(result[0], lang),
        }),
        t('midpointStep2', { b: short(result[1], lang), c: short(result[2], lang) }),
        t('midpointStep3', { t: short(at, lang) }),
      ],
    }
  },
}

const detour: ExerciseDefinition = {
  create(seed, lang) {
    const t = translator(interpolationExerciseStrings, lang)
    const { from, to } = keyframes(seed)
    const mid = angles.lerp(from, to, 0.5)
    const fromStart = between(from, mid)
    return {
      title: t('detourTitle'),
      prompt: [t('detourPrompt', { from: list(from, lang), to: list(to, lang) })],
      answers: [{ id: 'angle', label: t('angle'), unit: '°', expected: fromStart, tolerance: 0.5 }],
      hints: [t('detourHint1'), t('detourHint2')],
      solution: [
        t('detourStep1', { mid: list(mid, lang) }),
        t('detourStep2', {
          fromStart: short(fromStart, lang, 2),
          toEnd: short(between(mid, to), lang, 2),
          total: short(between(from, to), lang, 2),
        }),
      ],
    }
  },
}

const total: ExerciseDefinition = {
  create(seed, lang) {
    const t = translator(interpolationExerciseStrings, lang)
    const { from, to } = keyframes(seed)
    const whole = between(from, to)
    return {
      title: t('totalTitle'),
      prompt: [t('totalPrompt', { from: list(from, lang), to: list(to, lang) })],
      answers: [{ id: 'angle', label: t('angle'), unit: '°', expected: whole / 2, tolerance: 0.5 }],
      hints: [t('totalHint1'), t('totalHint2')],
      solution: [
        t('totalStep1', { total: short(whole, lang, 2) }),
        t('totalStep2', { half: short(whole / 2, lang, 2) }),
      ],
    }
  },
}

export const exercises: readonly ExerciseDefinition[] = [midpoint, detour, total]
