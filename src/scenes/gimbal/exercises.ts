/** Exercises for #/gimbal: find a lock, predict the nose, rename a locked orientation. */
import { angles, mat3 } from '../../math'
import type { Order } from '../../math'
import { componentAnswers, pick, randomInt, seededRandom, type ExerciseDefinition } from '../../app/exercise'
import { DEG, factor, formatVec, list, short } from '../../app/exercise-format'
import { translator } from '../../ui/i18n'
import { gimbalExerciseStrings } from './exercise-strings'

/** How near the lock an answer must be: half a degree is what a slider can hit. */
const LOCK_TOLERANCE = 0.5 * DEG

const dashed = (order: Order): string => order.split('').join('-')

/** a ≡ b modulo 360°, within `tolerance` degrees. */
function sameAngle(a: number, b: number, tolerance: number): boolean {
  const d = ((((a - b) % 360) + 540) % 360) - 180
  return Math.abs(d) <= tolerance
}

const lock: ExerciseDefinition = {
  create(seed, lang) {
    const t = translator(gimbalExerciseStrings, lang)
    const random = seededRandom(seed * 17 + 5)
    const order = seed === 1 ? 'zxy' : pick(random, angles.ORDERS)
    const proper = angles.isProper(order)
    const lockAngle = proper ? 0 : 90
    return {
      title: t('lockTitle'),
      prompt: [t('lockPrompt', { order: dashed(order) })],
      answers: [
        { id: 'a', label: t('alpha'), unit: '°' },
        { id: 'b', label: t('beta'), unit: '°', expected: lockAngle, tolerance: 0.5 },
        { id: 'c', label: t('gamma'), unit: '°' },
      ],
      check(values) {
        const finite = (v: number): boolean => Number.isFinite(v)
        const abc = [values.a, values.b, values.c]
        const locked =
          abc.every(finite) &&
          angles.gimbalLock(
            abc.map((v) => v * DEG),
            order,
            'fixed',
          ).distance <= LOCK_TOLERANCE
        return { a: finite(values.a), b: locked, c: finite(values.c) }
      },
      hints: [t('lockHint1'), t('lockHint2')],
      solution: [
        t('lockStep1', { middle: order[1], first: order[0], last: order[2] }),
        t('lockStep2', { order: dashed(order), angle: lockAngle, example: list([30, lockAngle, 20], lang) }),
      ],
    }
  },
}

const nose: ExerciseDefinition = {
  create(seed, lang) {
    const t = translator(gimbalExerciseStrings, lang)
    const random = seededRandom(seed * 23 + 11)
    const choices = [0, 30, 45, 60, 90, -30, -45, 120]
    const abc =
      seed === 1 ? [10, 45, 90] : [pick(random, choices), pick(random, choices), pick(random, choices)]
    const r = angles.toMat3(
      abc.map((v) => v * DEG),
      'xyz',
      'fixed',
    )
    const direction = mat3.column(r, 0)
    const b = abc[1] * DEG
    return {
      title: t('noseTitle'),
      prompt: [t('nosePrompt', { abc: list(abc, lang) })],
      answers: componentAnswers(['noseX', 'noseY', 'noseZ'], t, direction, 0.01),
      hints: [t('noseHint1'), t('noseHint2')],
      solution: [
        t('noseStep1'),
        t('noseStep2', { afterY: formatVec([Math.cos(b), 0, -Math.sin(b)], lang) }),
        t('noseStep3', { result: formatVec(direction, lang) }),
      ],
    }
  },
}

const rename: ExerciseDefinition = {
  create(seed, lang) {
    const t = translator(gimbalExerciseStrings, lang)
    const random = seededRandom(seed * 29 + 1)
    const a = seed === 1 ? 90 : randomInt(random, -12, 12) * 10
    const c = seed === 1 ? 90 : randomInt(random, -12, 12) * 10
    const expected = ((((c - a) % 360) + 540) % 360) - 180
    return {
      title: t('renameTitle'),
      prompt: [t('renamePrompt', { a, c })],
      answers: [{ id: 'g', label: t('gammaPrime'), unit: '°', expected, tolerance: 0.5 }],
      check: (values) => ({ g: Number.isFinite(values.g) && sameAngle(values.g, expected, 0.5) }),
      hints: [t('renameHint1'), t('renameHint2')],
      solution: [
        t('renameStep1'),
        t('renameStep2', { a: factor(a, lang), c: short(c, lang), result: short(expected, lang) }),
      ],
    }
  },
}

export const exercises: readonly ExerciseDefinition[] = [lock, nose, rename]
