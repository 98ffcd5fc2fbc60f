/**
 * The scenes under test: every folder of src/scenes with a meta.ts (as the registry finds them), so a new
 * scene is in every browser test's matrix without an edit here. In the lecture's order (src/app/scene-order.ts)
 * where it names them; a folder it does not name yet comes after, by name.
 */
import { existsSync, readdirSync } from 'node:fs'
import { join } from 'node:path'
import { fileURLToPath } from 'node:url'
import { SCENE_ORDER } from '../../src/app/scene-order'

const scenesDir = fileURLToPath(new URL('../../src/scenes', import.meta.url))
const folders = readdirSync(scenesDir, { withFileTypes: true })
  .filter((entry) => entry.isDirectory() && existsSync(join(scenesDir, entry.name, 'meta.ts')))
  .map((entry) => entry.name)
const rank = (id: string): number => {
  const at = (SCENE_ORDER as readonly string[]).indexOf(id)
  return at === -1 ? SCENE_ORDER.length : at
}

export const SCENE_IDS: readonly string[] = folders.sort((a, b) => rank(a) - rank(b) || a.localeCompare(b))
