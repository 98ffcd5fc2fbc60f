/**
 * The frame's side of the scene contract (src/app/scene.ts), written once for every scene: mount the scene with a
 * DisposeBag of the frame's, load its panel after the first frame and create it from the state as it is then,
 * hand the panel to the scene's inspect(), and dispose all of it, the panel first, when the scene is left.
 */
import { DisposeBag } from '../render/dispose'
import { afterFirstFrame } from '../render/after-first-frame'
import { loadLanguage } from '../ui/i18n'
import type { AnySceneDefinition, PanelModule, SceneContext, SceneInstance, SceneKey } from './scene'
import { createViewDescriber } from './view-descriptions'
import './accessibility.css'

/**
 * Each scene's panel (src/scenes/<id>/panel.ts), found in its folder: a chunk of its own per scene, imported only
 * after the scene's first frame. A scene without a panel.ts has none.
 */
const panelModules = import.meta.glob<PanelModule<unknown, unknown, unknown>>('../scenes/*/panel.ts')

export interface RunningScene {
  /** What the shell's keys, toolbar, host bridge and test hook drive. */
  readonly instance: SceneInstance
  /** Resolves once the panel is in place (at once for a scene without one); rejects if it failed to load. */
  readonly loaded: Promise<void>
  /**
   * Puts a whole new state in place, as a fresh mount of it would show it, without mounting again: through the
   * scene's setState (not animated), else its store. False when the scene has neither (then mount it again).
   */
  replaceState(state: unknown): boolean
  /** Disposes the panel and the scene (everything in the bag). */
  dispose(): void
}

export function runScene(
  definition: AnySceneDefinition,
  context: Omit<SceneContext<unknown>, 'bag'>,
  initial: unknown,
): RunningScene {
  const bag = new DisposeBag()
  // What the views show, for screen readers (src/app/view-descriptions.ts): told of every change the scene reports.
  const describer = createViewDescriber({
    ...context,
    describe: definition.describe,
    sceneId: definition.meta.id,
    initial,
  })
  bag.add(() => describer.dispose())
  const stateChanged = (state: unknown): void => {
    context.stateChanged(state)
    describer.changed(state)
  }
  const full: SceneContext<unknown> = { ...context, stateChanged, bag }
  let scene
  try {
    scene = definition.mount(full, initial)
  } catch (error) {
    bag.dispose()
    throw error
  }
  let panel: unknown = null
  const mountedScene = scene
  // Playing: the scene's own getter, or (as the host API asks, src/app/shell-port.ts) its inspect().playing.
  describer.mounted(() =>
    typeof mountedScene.playing === 'boolean'
      ? mountedScene.playing
      : (mountedScene.inspect(panel) as { playing?: unknown } | null)?.playing === true,
  )
  const loadPanel = panelModules[`../scenes/${definition.meta.id}/panel.ts`]
  const loaded = loadPanel
    ? afterFirstFrame()
        .then(() => loadPanel())
        .then(async (module) => {
          // The panel's own text (panel-strings.ts) arrives with its module: its table in this language first.
          await loadLanguage(context.lang)
          if (bag.disposed) return // left before the panel arrived
          const created: unknown = await module.createPanel(full, scene)
          if (!bag.disposed) panel = created
        })
    : Promise.resolve()
  // The scene's own getters (playing) and methods stay its own: the instance adds inspect, which reads the panel
  // the frame holds, and the help's lines and the key handler made from the scene's one list of keys.
  const keys: readonly SceneKey[] = scene.keys ?? []
  const instance = Object.create(scene, {
    inspect: { value: () => scene.inspect(panel) },
    shortcuts: {
      value: keys.flatMap(({ keys, shown, label }) => (label ? [{ key: shown ?? keys[0], label }] : [])),
    },
    onKey: {
      value: (event: KeyboardEvent): boolean => {
        const entry = keys.find((candidate) => candidate.keys.includes(event.key))
        return entry ? entry.run(event) !== false : false
      },
    },
  }) as SceneInstance
  return {
    instance,
    loaded,
    replaceState: (state) => {
      if (scene.setState) scene.setState(state, { animate: false })
      else if (scene.store) scene.store.set(state as object)
      else return false
      return true
    },
    dispose: () => bag.dispose(),
  }
}
