/** Exercises for #/orthonormalization: by rows, by columns, and the slide's erratum. */
import { axisAngle, mat3, orthonormalize, vec3 } from '../../math'
import { componentAnswers, randomInt, seededRandom, type ExerciseDefinition } from '../../app/exercise'
import { DEG, formatVec, short } from '../../app/exercise-format'
import { translator } from '../../ui/i18n'
import { orthonormalizationExerciseStrings } from './exercise-strings'

/** A rotation with a few per cent of noise, rounded to two decimals so it can be typed by hand. */
function brokenMatrix(seed: number): number[] {
  const random = seededRandom(seed * 97 + 21)
  const axis = [randomInt(random, -3, 3), randomInt(random, -3, 3), randomInt(random, 1, 3)]
  const rotation = axisAngle.toMat3(axis, randomInt(random, 2, 16) * 10 * DEG)
  return rotation.map((v) => Math.round((v + (random() - 0.5) * 0.1) * 100) / 100)
}

const rowsText = (m: number[], lang: 'pl' | 'en'): string =>
  [0, 1, 2].map((r) => formatVec(m.slice(3 * r, 3 * r + 3), lang, 2)).join(' ')

const byRows: ExerciseDefinition = {
  create(seed, lang) {
    const t = translator(orthonormalizationExerciseStrings, lang)
    const m = brokenMatrix(seed)
    const result = orthonormalize(m, { by: 'rows' })
    const cross = vec3.cross(mat3.row(m, 0), mat3.row(m, 1))
    return {
      title: t('rowsTitle'),
      prompt: [t('rowsPrompt', { rows: rowsText(m, lang) })],
      answers: componentAnswers(['x', 'y', 'z'], t, mat3.row(result, 2), 0.01),
      hints: [t('rowsHint1'), t('rowsHint2')],
      solution: [
        t('rowsStep1', { r1: formatVec(mat3.row(result, 0), lang) }),
        t('rowsStep2', { cross: formatVec(cross, lang), r3: formatVec(mat3.row(result, 2), lang) }),
      ],
    }
  },
}

const byColumns: ExerciseDefinition = {
  create(seed, lang) {
    const t = translator(orthonormalizationExerciseStrings, lang)
    const m = brokenMatrix(seed)
    const result = orthonormalize(m, { by: 'columns' })
    const c3 = mat3.column(result, 2)
    return {
      title: t('columnsTitle'),
      prompt: [t('columnsPrompt', { rows: rowsText(m, lang) })],
      answers: componentAnswers(['x', 'y', 'z'], t, c3, 0.01),
      hints: [t('columnsHint1')],
      solution: [
        t('columnsStep1', {
          c1: formatVec(mat3.column(m, 0), lang, 2),
          c2: formatVec(mat3.column(m, 1), lang, 2),
        }),
        t('columnsStep2', { c3: formatVec(c3, lang) }),
      ],
    }
  },
}

const erratum: ExerciseDefinition = {
  create(seed, lang) {
    const t = translator(orthonormalizationExerciseStrings, lang)
    const m = brokenMatrix(seed)
    const det = mat3.determinant(orthonormalize(m, { by: 'rows', method: 'slide-literal' }))
    return {
      title: t('erratumTitle'),
      prompt: [t('erratumPrompt', { rows: rowsText(m, lang) })],
      answers: [{ id: 'det', label: t('det'), expected: det, tolerance: 0.01 }],
      hints: [t('erratumHint1'), t('erratumHint2')],
      solution: [t('erratumStep1'), t('erratumStep2', { det: short(det, lang) })],
    }
  },
}

export const exercises: readonly ExerciseDefinition[] = [byRows, byColumns, erratum]
