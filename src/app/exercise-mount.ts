/**
 * A scene's exercises in its frame: which exercise and seed the address asks for (bad ones are noticed),
 * and the exercise panel. Loaded with the exercises, after the scene's first frame.
 */
import { createExercisePanel, type ExercisePanel, type ExerciseSelection } from './exercise-panel'
import { MAX_SEED, type ExerciseDefinition } from './exercise'
import type { Lang, Translate } from '../ui/i18n'
import { formatRoute, parseRoute } from './route'
import type { ShellKey } from './strings'
import type { SceneFrame } from '../ui/scene-frame'

/**
 * Each scene's exercises (src/scenes/<id>/exercises.ts). The table of their chunks lives here, not in the shell, so
 * the page does not fetch it before the first frame.
 */
const exerciseModules = import.meta.glob<{ exercises: readonly ExerciseDefinition[] }>(
  '../scenes/*/exercises.ts',
)

/** The scene's exercises, or null where it has none. */
export async function loadExercises(sceneId: string): Promise<readonly ExerciseDefinition[] | null> {
  const load = exerciseModules[`../scenes/${sceneId}/exercises.ts`]
  return load ? (await load()).exercises : null
}

export interface ExerciseMountOptions {
  sceneId: string
  frame: SceneFrame
  definitions: readonly ExerciseDefinition[]
  lang: Lang
  t: Translate<ShellKey>
  embed: boolean
  /** Shell parameters the address had wrong when the scene was opened (exercise, seed). */
  invalidAtStart: readonly string[]
  notify(message: string): void
  replaceAddress(url: string): void
  openPanel(): void
}

/** The panel, or null where there is none (no exercises; embedded without `exercise=`). */
export function mountExercisePanel(options: ExerciseMountOptions): ExercisePanel | null {
  const { definitions, invalidAtStart } = options
  if (definitions.length === 0) return null
  const route = parseRoute(location.hash, location.search)
  const exercise = Number(route.shellParams.get('exercise'))
  const seed = Number(route.shellParams.get('seed'))
  const selection: ExerciseSelection = {
    exercise: Number.isInteger(exercise) && exercise >= 1 && exercise <= definitions.length ? exercise : null,
    seed: Number.isInteger(seed) && seed >= 1 && seed <= MAX_SEED ? seed : 1,
  }
  const badParams = [
    invalidAtStart.includes('exercise') || (route.shellParams.has('exercise') && selection.exercise === null)
      ? 'exercise'
      : '',
    invalidAtStart.includes('seed') || (route.shellParams.has('seed') && selection.seed !== seed)
      ? 'seed'
      : '',
  ].filter(Boolean)
  if (badParams.length > 0) options.notify(options.t('invalidParams', { names: badParams.join(', ') }))
  // Embedded, the exercise is there only when the address asks for one.
  if (options.embed && selection.exercise === null) return null
  const panel = createExercisePanel({
    sceneId: options.sceneId,
    lang: options.lang,
    definitions,
    selection,
    onSelect: (next) => {
      const current = parseRoute(location.hash, location.search)
      if (next.exercise === null) {
        current.shellParams.delete('exercise')
        current.shellParams.delete('seed')
      } else {
        current.shellParams.set('exercise', String(next.exercise))
        current.shellParams.set('seed', String(next.seed))
      }
      options.replaceAddress(formatRoute(current.path, current.sceneParams, current.shellParams))
    },
  })
  options.frame.exercise.append(panel.element)
  if (selection.exercise !== null) {
    options.frame.showTab('exercise')
    if (options.embed) options.openPanel()
    // The address asked for this exercise: bring it into view, ready to type into.
    panel.element.scrollIntoView({ block: 'start' })
    panel.element.querySelector<HTMLInputElement>('.exercise-answers input')?.focus({ preventScroll: true })
  }
  return panel
}
