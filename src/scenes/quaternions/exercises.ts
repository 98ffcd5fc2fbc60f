/** Exercises for #/quaternions: the product's order, the inverse, rotation by q p q⁻¹. */
import { quat, vec3 } from '../../math'
import { componentAnswers, pick, randomInt, seededRandom, type ExerciseDefinition } from '../../app/exercise'
import { formatQuat, formatVec } from '../../app/exercise-format'
import { translator } from '../../ui/i18n'
import { quaternionExerciseStrings } from './exercise-strings'
import { denoiseAll } from './model'

/** Small non-zero integers keep the arithmetic doable by hand. */
function smallQuat(random: () => number): number[] {
  const q: number[] = [0, 0, 0, 0].map(() => randomInt(random, -6, 6))
  if (!q.some((c) => c !== 0)) q[0] = 1
  return q
}

const components = ['s', 'x', 'y', 'z'] as const
const COMPONENT_KEYS = { s: 'componentS', x: 'componentX', y: 'componentY', z: 'componentZ' } as const

const product: ExerciseDefinition = {
  create(seed, lang) {
    const t = translator(quaternionExerciseStrings, lang)
    const random = seededRandom(seed)
    // Seed 1 is the slide's example, so the lecture's numbers come up first.
    const qa = seed === 1 ? [2, -2, 3, -4] : smallQuat(random)
    const qb = seed === 1 ? [1, -2, 5, -6] : smallQuat(random)
    const result = quat.multiply(qb, qa)
    const a = qa.slice(1)
    const b = qb.slice(1)
    return {
      title: t('productTitle'),
      prompt: [t('productPrompt', { qa: formatQuat(qa, lang), qb: formatQuat(qb, lang) })],
      answers: componentAnswers(components, (c) => t(COMPONENT_KEYS[c]), result, 1e-9),
      hints: [t('productHint1'), t('productHint2')],
      solution: [
        t('productStep1', { s: result[0] }),
        t('productStep2', {
          sba: formatVec(vec3.scale(a, qb[0]), lang),
          sab: formatVec(vec3.scale(b, qa[0]), lang),
          cross: formatVec(vec3.cross(b, a), lang),
        }),
        t('productStep3', { v: formatVec(result.slice(1), lang), result: formatQuat(result, lang) }),
      ],
    }
  },
}

const inverse: ExerciseDefinition = {
  create(seed, lang) {
    const t = translator(quaternionExerciseStrings, lang)
    const random = seededRandom(seed * 31 + 7)
    const q = smallQuat(random).map((c) => Math.max(-4, Math.min(4, c)))
    const result = quat.inverse(q)
    const n2 = q.reduce((sum, c) => sum + c * c, 0)
    return {
      title: t('inverseTitle'),
      prompt: [t('inversePrompt', { q: formatQuat(q, lang) })],
      answers: componentAnswers(components, (c) => t(COMPONENT_KEYS[c]), result, 1.5e-3),
      hints: [t('inverseHint1'), t('inverseHint2')],
      solution: [
        t('inverseStep1', { conj: formatQuat(quat.conjugate(q), lang) }),
        t('inverseStep2', { n2 }),
        t('inverseStep3', { result: formatQuat(result, lang, 4) }),
      ],
    }
  },
}

const AXES: readonly { name: string; axis: number[] }[] = [
  { name: 'x', axis: [1, 0, 0] },
  { name: 'y', axis: [0, 1, 0] },
  { name: 'z', axis: [0, 0, 1] },
  { name: '√3', axis: [1, 1, 1] }, // (1, 1, 1)/√3, written in the UI language
]

const rotation: ExerciseDefinition = {
  create(seed, lang) {
    const t = translator(quaternionExerciseStrings, lang)
    const random = seededRandom(seed * 131 + 3)
    const { name, axis } = pick(random, AXES)
    const angle = name.includes('√') ? pick(random, [120, 240]) : pick(random, [90, 180, 270, -90])
    const p = [randomInt(random, -3, 3), randomInt(random, -3, 3), randomInt(random, 1, 3)]
    const q = quat.fromAxisAngle(axis, (angle * Math.PI) / 180)
    const qp = quat.multiply(q, [0, ...p])
    const full = quat.multiply(qp, quat.conjugate(q))
    const rotated = quat.rotate(q, p)
    return {
      title: t('rotateTitle'),
      prompt: [
        t('rotatePrompt', {
          p: formatVec(p, lang),
          angle,
          axis: name.includes('√') ? `${formatVec(axis, lang)}/√3` : name,
        }),
      ],
      answers: (['pointX', 'pointY', 'pointZ'] as const).map((key, i) => ({
        id: key,
        label: t(key),
        expected: rotated[i],
        tolerance: 0.01,
      })),
      hints: [t('rotateHint1'), t('rotateHint2')],
      // cos 90° = 6,1·10⁻¹⁷ and its kin are rounding noise against |q| = 1 and |p|: shown as 0.
      solution: [
        t('rotateStep1', { q: formatQuat(denoiseAll(q, 1), lang, 4) }),
        t('rotateStep2', { qp: formatQuat(denoiseAll(qp, vec3.length(p)), lang, 4) }),
        t('rotateStep3', { result: formatQuat(denoiseAll(full, vec3.length(p)), lang, 4) }),
      ],
    }
  },
}

export const exercises: readonly ExerciseDefinition[] = [product, inverse, rotation]
