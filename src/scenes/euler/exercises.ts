/** Exercises for #/euler: Euler angles as reversed fixed angles; the nose after local turns. */
import { angles, mat3 } from '../../math'
import type { Order } from '../../math'
import { componentAnswers, pick, randomInt, seededRandom, type ExerciseDefinition } from '../../app/exercise'
import { DEG, formatVec, list } from '../../app/exercise-format'
import { translator } from '../../ui/i18n'
import { eulerExerciseStrings } from './exercise-strings'

const dashed = (order: string): string => order.split('').join('-')
const reversedOrder = (order: Order): Order => order.split('').reverse().join('') as Order

/** a ≡ b modulo 360°, within `tolerance` degrees. */
function sameAngle(a: number, b: number, tolerance: number): boolean {
  const d = ((((a - b) % 360) + 540) % 360) - 180
  return Math.abs(d) <= tolerance
}

/** Half a degree: what a person rounding to whole degrees is sure to hit. */
const ANGLE_TOLERANCE = 0.5

/**
 * Marks each field of a Tait–Bryan answer (u, v, w) on its own. Away from gimbal lock (|v| < 90°) one orientation
 * has exactly two names modulo 360°: (u, v, w) and (u + 180, 180 − v, w + 180). The answer is held against the
 * name it is closest to (the fields given), and a field is right when it matches that name: a right middle angle
 * next to swapped outer angles is right, an empty field is wrong and says nothing about the others, and the
 * whole answer is right exactly when all three fields match one name, that is, when it names the orientation.
 */
export function checkFixedAngles<K extends string>(
  expected: readonly number[],
  keys: readonly K[],
  values: Record<string, number>,
): Record<K, boolean> {
  const names = [
    [expected[0], expected[1], expected[2]],
    [expected[0] + 180, 180 - expected[1], expected[2] + 180],
  ]
  const given = keys.map((key) => values[key])
  const matches = names.map((name) =>
    given.map((value, i) => Number.isFinite(value) && sameAngle(value, name[i], ANGLE_TOLERANCE)),
  )
  const count = (marks: boolean[]): number => marks.filter(Boolean).length
  const best = count(matches[1]) > count(matches[0]) ? matches[1] : matches[0]
  return Object.fromEntries(keys.map((key, i) => [key, best[i]])) as Record<K, boolean>
}

const reverse: ExerciseDefinition = {
  create(seed, lang) {
    const t = translator(eulerExerciseStrings, lang)
    const random = seededRandom(seed * 41 + 9)
    const order = seed === 1 ? 'xyz' : pick(random, angles.TAIT_BRYAN_ORDERS)
    const abc = [randomInt(random, -8, 8) * 10, randomInt(random, -8, 8) * 10, randomInt(random, -8, 8) * 10]
    const reversed = reversedOrder(order)
    const answer = [abc[2], abc[1], abc[0]]
    const keys = ['first', 'second', 'third'] as const
    return {
      title: t('reverseTitle'),
      prompt: [
        t('reversePrompt', { order: dashed(order), abc: list(abc, lang), reversed: dashed(reversed) }),
      ],
      answers: keys.map((key, i) => ({
        id: key,
        label: t(key, { axis: reversed[i] }),
        unit: '°',
        expected: answer[i],
        tolerance: 0.5,
      })),
      // Any angles naming the same orientation count, not just the reversed list; each field is judged on its own.
      check: (values) => checkFixedAngles(answer, keys, values),
      hints: [t('reverseHint1'), t('reverseHint2')],
      solution: [
        t('reverseStep1', {
          order: dashed(order),
          a1: order[0],
          a2: order[1],
          a3: order[2],
          v1: abc[0],
          v2: abc[1],
          v3: abc[2],
        }),
        t('reverseStep2', { a1: order[0], a2: order[1], a3: order[2], v1: abc[0], v2: abc[1], v3: abc[2] }),
        t('reverseStep3', { reversed: dashed(reversed), answer: list(answer, lang) }),
      ],
    }
  },
}

const nose: ExerciseDefinition = {
  create(seed, lang) {
    const t = translator(eulerExerciseStrings, lang)
    const random = seededRandom(seed * 43 + 2)
    const choices = [0, 30, 45, 60, 90, -45, -90]
    const abc = [pick(random, choices), pick(random, choices), pick(random, choices)]
    const [a, b, c] = abc.map((v) => v * DEG)
    const afterZ = mat3.apply(mat3.rotationZ(c), [1, 0, 0])
    const afterY = mat3.apply(mat3.rotationY(b), afterZ)
    const result = mat3.apply(mat3.rotationX(a), afterY)
    return {
      title: t('noseTitle'),
      prompt: [t('nosePrompt', { abc: list(abc, lang) })],
      answers: componentAnswers(
        ['noseX', 'noseY', 'noseZ'],
        t,
        mat3.column(angles.toMat3([a, b, c], 'xyz', 'euler'), 0),
        0.01,
      ),
      hints: [t('noseHint1'), t('noseHint2')],
      solution: [
        t('noseStep1', { afterZ: formatVec(afterZ, lang) }),
        t('noseStep2', { afterY: formatVec(afterY, lang) }),
        t('noseStep3', { result: formatVec(result, lang) }),
      ],
    }
  },
}

export const exercises: readonly ExerciseDefinition[] = [reverse, nose]
