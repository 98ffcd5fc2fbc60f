/**
 * The lecture's scenes, found in their folders: every src/scenes/<id>/meta.ts is read at start (ids, parts,
 * titles), and each scene's code (index.ts) is loaded with a dynamic import only when its route is opened, so
 * the home page and any one scene load fast; the home cards (card.ts) load with the home page (home.ts). The
 * order is SCENE_ORDER's.
 */
import type { SceneDefinition } from './scene'
import type { SceneMeta } from './scene-meta'
import { SCENE_ORDER, type SceneId } from './scene-order'

// Each scene has its own State type; the shell treats it as opaque, so `any` is the honest type here.
// eslint-disable-next-line @typescript-eslint/no-explicit-any
type Loader = () => Promise<{ default: SceneDefinition<any> }>

export interface SceneEntry {
  readonly id: SceneId
  readonly part: SceneMeta['part']
  readonly meta: SceneMeta
  readonly load: Loader
}

const metaModules = import.meta.glob<{ meta: SceneMeta }>('../scenes/*/meta.ts', { eager: true })
const sceneModules = import.meta.glob<{ default: SceneDefinition<unknown> }>('../scenes/*/index.ts')

const folderOf = (path: string): string => path.split('/').at(-2) ?? ''

/**
 * The scenes in the lecture's order. A folder missing from SCENE_ORDER, or an id in it without a
 * folder, is a mistake of whoever added the scene: it fails here, at start, and in the registry test.
 */
export function buildRegistry(
  order: readonly string[],
  metas: Record<string, { meta: SceneMeta }>,
  loaders: Record<string, Loader>,
): SceneEntry[] {
  const byFolder = new Map(Object.entries(metas).map(([path, module]) => [folderOf(path), module.meta]))
  const loaderByFolder = new Map(Object.entries(loaders).map(([path, load]) => [folderOf(path), load]))
  const unlisted = [...byFolder.keys()].filter((id) => !order.includes(id))
  if (unlisted.length > 0) throw new Error(`scenes missing from SCENE_ORDER: ${unlisted.join(', ')}`)
  return order.map((id) => {
    const meta = byFolder.get(id)
    const load = loaderByFolder.get(id)
    if (!meta || !load) throw new Error(`SCENE_ORDER names '${id}', which has no meta.ts and index.ts`)
    if (meta.id !== id) throw new Error(`src/scenes/${id}/meta.ts says its id is '${meta.id}'`)
    return { id: id as SceneId, part: meta.part, meta, load }
  })
}

export const SCENES: readonly SceneEntry[] = buildRegistry(
  SCENE_ORDER,
  metaModules,
  sceneModules as Record<string, Loader>,
)

export function findScene(id: string): SceneEntry | undefined {
  return SCENES.find((scene) => scene.id === id)
}
