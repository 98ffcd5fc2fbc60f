/** Exercises for #/axis-angle: the angle from the trace, the lecture's interpolation, composition. */
import { axisAngle, quat, vec3 } from '../../math'
import { pick, randomInt, seededRandom, type ExerciseDefinition } from '../../app/exercise'
import { DEG, factor, formatQuat, formatVec, short } from '../../app/exercise-format'
import { translator } from '../../ui/i18n'
import { axisAngleExerciseStrings } from './exercise-strings'

const trace: ExerciseDefinition = {
  create(seed, lang) {
    const t = translator(axisAngleExerciseStrings, lang)
    const random = seededRandom(seed * 61 + 7)
    const axis = [randomInt(random, -3, 3), randomInt(random, -3, 3), randomInt(random, 1, 3)]
    const angle = randomInt(random, 2, 17) * 10
    const m = axisAngle.toMat3(axis, angle * DEG).map((v) => Math.round(v * 1000) / 1000)
    const tr = m[0] + m[4] + m[8]
    const cos = (tr - 1) / 2
    const rows = [0, 1, 2].map((r) => formatVec(m.slice(3 * r, 3 * r + 3), lang)).join(' ')
    return {
      title: t('traceTitle'),
      prompt: [t('tracePrompt', { rows })],
      answers: [{ id: 'angle', label: t('angle'), unit: '°', expected: angle, tolerance: 0.5 }],
      hints: [t('traceHint1')],
      solution: [
        t('traceStep1', { trace: short(tr, lang) }),
        t('traceStep2', {
          cos: short(cos, lang),
          angle: short(Math.acos(Math.max(-1, Math.min(1, cos))) / DEG, lang, 1),
        }),
      ],
    }
  },
}

const AXES = [
  [1, 0, 0],
  [0, 1, 0],
  [0, 0, 1],
  [1, 1, 0],
  [0, 1, 1],
  [1, 0, 1],
]

/** The lecture's interpolated axis, as the slide writes it. */
export const LECTURE_AXIS_TEX = 'A_k = R_B(k\\varphi)\\,A_1, \\qquad B = A_1 \\times A_2'

const interpolation: ExerciseDefinition = {
  create(seed, lang) {
    const t = translator(axisAngleExerciseStrings, lang)
    const random = seededRandom(seed * 67 + 3)
    const a1 = pick(random, AXES)
    let a2 = pick(random, AXES)
    if (a2 === a1) a2 = AXES[(AXES.indexOf(a1) + 1) % AXES.length]
    const t1 = randomInt(random, 1, 9) * 10
    const t2 = randomInt(random, 1, 9) * 10
    const k = pick(random, [0.25, 0.5, 0.75])
    const dot = vec3.dot(a1, a2)
    const norms = vec3.length(a1) * vec3.length(a2)
    const phi = Math.acos(dot / norms) / DEG
    const result = axisAngle.interpolate(a1, t1 * DEG, a2, t2 * DEG, k)
    return {
      title: t('interpTitle'),
      prompt: [
        t('interpPrompt', { a1: formatVec(a1, lang), a2: formatVec(a2, lang), t1, t2, k: short(k, lang) }),
      ],
      // The lecture's axis formula, typeset (R_B with its subscript), for hint 2 to refer to.
      tex: LECTURE_AXIS_TEX,
      answers: [
        { id: 'phi', label: t('phi'), unit: '°', expected: phi, tolerance: 0.5 },
        { id: 'thetaK', label: t('thetaK'), unit: '°', expected: result.angle / DEG, tolerance: 0.5 },
      ],
      hints: [t('interpHint1'), t('interpHint2')],
      solution: [
        t('interpStep1', { dot: short(dot, lang), norms: short(norms, lang), phi: short(phi, lang, 2) }),
        t('interpStep2', {
          k: short(k, lang),
          t1: factor(t1, lang),
          t2: factor(t2, lang),
          thetaK: short(result.angle / DEG, lang, 2),
        }),
      ],
    }
  },
}

const NAMED_AXES = [
  { name: 'x', axis: [1, 0, 0] },
  { name: 'y', axis: [0, 1, 0] },
  { name: 'z', axis: [0, 0, 1] },
]

const composition: ExerciseDefinition = {
  create(seed, lang) {
    const t = translator(axisAngleExerciseStrings, lang)
    const random = seededRandom(seed * 71 + 5)
    const first = pick(random, NAMED_AXES)
    const second = pick(
      random,
      NAMED_AXES.filter((a) => a !== first),
    )
    const angle1 = seed === 1 ? 90 : pick(random, [90, 180, -90])
    const angle2 = seed === 1 ? 90 : pick(random, [90, 180, -90])
    const q1 = quat.fromAxisAngle(first.axis, angle1 * DEG)
    const q2 = quat.fromAxisAngle(second.axis, angle2 * DEG)
    const q = quat.compose(q1, q2)
    const { axis, angle } = axisAngle.fromQuat(q)
    return {
      title: t('composeTitle'),
      prompt: [t('composePrompt', { angle1, axis1: first.name, angle2, axis2: second.name })],
      answers: [{ id: 'angle', label: t('angle'), unit: '°', expected: angle / DEG, tolerance: 0.5 }],
      hints: [t('composeHint1'), t('composeHint2')],
      solution: [
        t('composeStep1', { q1: formatQuat(q1, lang, 4), q2: formatQuat(q2, lang, 4) }),
        t('composeStep2', { q: formatQuat(q, lang, 4) }),
        t('composeStep3', { angle: short(angle / DEG, lang, 2), axis: formatVec(axis, lang) }),
      ],
    }
  },
}

export const exercises: readonly ExerciseDefinition[] = [trace, interpolation, composition]
