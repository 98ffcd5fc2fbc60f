/** Exercises for #/scale: the float32 spacing at a distance, and how far a precision reaches. */
import { precision } from '../../math'
import { pick, seededRandom, type ExerciseDefinition } from '../../app/exercise'
import { short } from '../../app/exercise-format'
import { translator } from '../../ui/i18n'
import { scaleExerciseStrings } from './exercise-strings'

const spacing: ExerciseDefinition = {
  create(seed, lang) {
    const t = translator(scaleExerciseStrings, lang)
    const random = seededRandom(seed * 101 + 8)
    const distance = seed === 1 ? 1000 : pick(random, [50, 100, 300, 1000, 2500, 6371, 10000])
    const meters = distance * 1000
    const cm = precision.spacing(meters, precision.FLOAT32_BITS) * 100
    const e = Math.floor(Math.log2(meters))
    return {
      title: t('spacingTitle'),
      prompt: [t('spacingPrompt', { distance })],
      answers: [{ id: 'cm', label: t('cm'), unit: 'cm', expected: cm, tolerance: cm * 0.01 }],
      hints: [t('spacingHint1'), t('spacingHint2')],
      solution: [
        t('spacingStep1', { meters, e, e1: e + 1 }),
        t('spacingStep2', { e, cm: short(cm, lang, 4) }),
      ],
    }
  },
}

const NEEDS = [
  { label: '1 mm', meters: 0.001 },
  { label: '1 cm', meters: 0.01 },
  { label: '10 cm', meters: 0.1 },
  { label: '1 m', meters: 1 },
]

const limit: ExerciseDefinition = {
  create(seed, lang) {
    const t = translator(scaleExerciseStrings, lang)
    const need = seed === 1 ? NEEDS[1] : pick(seededRandom(seed * 103 + 2), NEEDS)
    const p = Math.floor(Math.log2(need.meters)) // the largest spacing 2^p ≤ need
    const limitExp = p + 24 // spacing 2^p holds for x < 2^(p + 23 + 1)
    const km = 2 ** limitExp / 1000
    return {
      title: t('limitTitle'),
      prompt: [t('limitPrompt', { needed: need.label })],
      answers: [{ id: 'km', label: t('km'), unit: 'km', expected: km, tolerance: km * 0.01 }],
      hints: [t('limitHint1'), t('limitHint2')],
      solution: [
        t('limitStep1', { needed: need.label, p }),
        t('limitStep2', { limitExp, km: short(km, lang, 3) }),
      ],
    }
  },
}

export const exercises: readonly ExerciseDefinition[] = [spacing, limit]
