/**
 * What the shell adds to a shown scene after its first frame (src/render/after-first-frame.ts): its part of
 * the toolbar (src/app/shell-tools.ts: presets, share, fullscreen, the side panel, and embedded the link out)
 * and the exercises (src/app/exercise-mount.ts). Both modules load then, not before the view is seen.
 */
import type { ExercisePanel } from './exercise-panel'
import type { ExerciseDefinition } from './exercise'
import type { ShellView, ShownScene } from './shell-context'
import { afterFirstFrame } from '../render/after-first-frame'

/** What the additions do in the shell. */
export interface AdditionsShell {
  readonly view: ShellView
  panelOpen(): boolean
  toggleShare(): void
  toggleExport(): void
  toggleFullscreen(): void
  togglePanel(open?: boolean): void
  /** Back to the shown scene's defaults (src/app/router.ts, resetScene). */
  resetScene(): void
  /** The full app at the scene's current state. */
  appAddress(): string
  notify(message: string): void
  replaceAddress(url: string): void
}

/** The shell's tools in the scene's toolbar; the promise resolves once they are in place. */
export async function addShellTools(shell: AdditionsShell, mounted: ShownScene): Promise<void> {
  await afterFirstFrame()
  if (shell.view.mounted !== mounted) return
  const { buildShellTools } = await import('./shell-tools')
  if (shell.view.mounted !== mounted) return
  const { t, lang, embed } = shell.view
  const tools = buildShellTools({
    sceneId: mounted.entry.id,
    instance: mounted.instance,
    t,
    lang,
    embed,
    shell,
  })
  mounted.frame.shellTools.replaceChildren(...tools)
}

/**
 * The scene's exercises, in its panel; null where it has none or was left meanwhile.
 * `invalidAtStart`: shell parameters the address had wrong when the scene was opened (exercise, seed).
 */
export async function addExercises(
  shell: AdditionsShell,
  mounted: ShownScene,
  invalidAtStart: readonly string[],
): Promise<ExercisePanel | null> {
  let definitions: readonly ExerciseDefinition[] | null
  let mountExercisePanel: typeof import('./exercise-mount').mountExercisePanel
  try {
    // After the scene's first frame: the exercises are read after the view is seen.
    await afterFirstFrame()
    if (shell.view.mounted !== mounted) return null
    const mount = await import('./exercise-mount')
    definitions = await mount.loadExercises(mounted.entry.id)
    mountExercisePanel = mount.mountExercisePanel
  } catch (error) {
    console.warn('exercises failed to load', error)
    return null
  }
  if (shell.view.mounted !== mounted || !definitions) return null
  const { t, lang, embed } = shell.view
  return mountExercisePanel({
    sceneId: mounted.entry.id,
    frame: mounted.frame,
    definitions,
    lang,
    t,
    embed,
    invalidAtStart,
    notify: (message) => shell.notify(message),
    replaceAddress: (url) => shell.replaceAddress(url),
    openPanel: () => shell.togglePanel(true),
  })
}
