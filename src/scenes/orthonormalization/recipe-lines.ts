/**
 * The repair recipe as pseudocode, one line a step (the notes show it with the current step marked). The lines are
 * formulas, the same in Polish and English; `v` is the vectors' letter (w/k in Polish, r/c in English) and
 * `slideWrong` the words that mark the slide's literal step 3 as wrong.
 */
import type { OrthonormalizationState } from './state'

const LENGTH = {
  unit: 'L := 1',
  first: 'L := ‖{v}₁‖',
  mean: 'L := (‖{v}₁‖ + ‖{v}₂‖ + ‖{v}₃‖) / 3',
} as const
const STEP_1 = '1. {v}₁ := L · norm({v}₁)'
const LECTURE = ['2. {v}₃ := L · norm({v}₁ × {v}₂)', '3. {v}₂ := L · norm({v}₃ × {v}₁)']
const SLIDE_3 = '3. {v}₂ := L · norm({v}₁ × {v}₃)'
const GRAM_SCHMIDT = [
  '2. {v}₂ := L·norm({v}₂ − ({v}₂·ê₁)ê₁)',
  '3. {v}₃ := L·norm({v}₃ − ({v}₃·ê₁)ê₁ − ({v}₃·ê₂)ê₂)',
]

export function recipeLines(
  state: Pick<OrthonormalizationState, 'method' | 'lengthMode'>,
  v: string,
  slideWrong: string,
): string[] {
  const steps =
    state.method === 'gram-schmidt'
      ? GRAM_SCHMIDT
      : state.method === 'lecture'
        ? LECTURE
        : [LECTURE[0], `${SLIDE_3}   ← ${slideWrong}`]
  return [LENGTH[state.lengthMode], STEP_1, ...steps].map((line) => line.replaceAll('{v}', v))
}
