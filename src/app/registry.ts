/**
 * The lecture's scenes, found in their folders: every src/scenes/<id>/meta.ts is read at start (id, order, part,
 * titles), and each scene's code (index.ts) is loaded with a dynamic import only when its route is opened, so
 * the home page and any one scene load fast; the home cards (card.ts) load with the home page (home.ts). The
 * order is the metas' own (`meta.order`): a new scene is its folder and nothing else.
 */
import type { AnySceneDefinition } from './scene'
import type { SceneMeta } from './scene-meta'

/** A scene's route and folder name. */
export type SceneId = string

type Loader = () => Promise<{ default: AnySceneDefinition }>

export interface SceneEntry {
  readonly id: SceneId
  readonly part: SceneMeta['part']
  readonly meta: SceneMeta
  readonly load: Loader
}

const metaModules = import.meta.glob<{ meta: SceneMeta }>('../scenes/*/meta.ts', { eager: true })
const sceneModules = import.meta.glob<{ default: AnySceneDefinition }>('../scenes/*/index.ts')

const folderOf = (path: string): string => path.split('/').at(-2) ?? ''

/**
 * The scenes in the lecture's order (`meta.order`). A meta without its index.ts, an id that is not its folder's
 * name, or two scenes with the same place are mistakes of whoever added the scene: they fail here, at start, and
 * in the registry test.
 */
export function buildRegistry(
  metas: Record<string, { meta: SceneMeta }>,
  loaders: Record<string, Loader>,
): SceneEntry[] {
  const loaderByFolder = new Map(Object.entries(loaders).map(([path, load]) => [folderOf(path), load]))
  const entries = Object.entries(metas).map(([path, { meta }]): SceneEntry => {
    const id = folderOf(path)
    const load = loaderByFolder.get(id)
    if (!load) throw new Error(`src/scenes/${id}/ has a meta.ts but no index.ts`)
    if (meta.id !== id) throw new Error(`src/scenes/${id}/meta.ts says its id is '${meta.id}'`)
    return { id, part: meta.part, meta, load }
  })
  entries.sort((a, b) => a.meta.order - b.meta.order)
  entries.forEach((entry, index) => {
    const before = entries[index - 1]
    if (before && before.meta.order === entry.meta.order)
      throw new Error(
        `scenes '${before.id}' and '${entry.id}' share the place ${entry.meta.order} (meta.order)`,
      )
  })
  return entries
}

export const SCENES: readonly SceneEntry[] = buildRegistry(metaModules, sceneModules)

export function findScene(id: string): SceneEntry | undefined {
  return SCENES.find((scene) => scene.id === id)
}
