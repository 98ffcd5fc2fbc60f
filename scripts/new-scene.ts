/**
 * `npm run new-scene -- <id>`: a working minimal scene in src/scenes/<id>/ and its unit test in tests/<id>/, and
 * nothing else. With no other edit the scene is on the home page (the registry finds its meta.ts), routes
 * (#/<id>), and fits the lecture and embed layouts (it uses the frame's regions only). It has one 3D view, a state
 * with one URL parameter, a panel, strings in Polish and English, and one exercise: docs/scenes.md says what each
 * file is for. The templates are in scripts/new-scene/templates.ts.
 */
import { existsSync, mkdirSync, readFileSync, readdirSync, writeFileSync } from 'node:fs'
import { dirname, join, resolve } from 'node:path'
import { fileURLToPath } from 'node:url'
import { format, resolveConfig } from 'prettier'
import { sceneFiles } from './new-scene/templates'

/** A route and a folder name: lower-case words joined by hyphens, starting with a letter. */
const ID_PATTERN = /^[a-z][a-z0-9]*(-[a-z0-9]+)*$/

/** The place after the last scene's (meta.order), so the new scene comes last on the home page. */
export function nextOrder(scenesDir: string): number {
  let last = 0
  for (const folder of readdirSync(scenesDir)) {
    const file = join(scenesDir, folder, 'meta.ts')
    if (!existsSync(file)) continue
    const match = /\border:\s*(\d+)/.exec(readFileSync(file, 'utf8'))
    if (match) last = Math.max(last, Number(match[1]))
  }
  return last + 1
}

/** Writes the scene into `root` (the project folder), in the project's format; returns the files written. */
export async function createScene(root: string, id: string): Promise<string[]> {
  if (!ID_PATTERN.test(id))
    throw new Error(`'${id}' is not a scene id: use lower-case words and hyphens, e.g. demo`)
  const scenesDir = join(root, 'src', 'scenes')
  if (existsSync(join(scenesDir, id))) throw new Error(`src/scenes/${id}/ exists already`)
  const files = sceneFiles(id, nextOrder(scenesDir))
  for (const [path, text] of Object.entries(files)) {
    const target = join(root, path)
    mkdirSync(dirname(target), { recursive: true })
    const formatted = target.endsWith('.ts')
      ? await format(text, { ...(await resolveConfig(target)), filepath: target })
      : text
    writeFileSync(target, formatted)
  }
  return Object.keys(files)
}

if (process.argv[1] && resolve(process.argv[1]) === fileURLToPath(import.meta.url)) {
  const id = process.argv[2]
  if (!id) {
    console.error('usage: npm run new-scene -- <id>')
    process.exit(1)
  }
  try {
    const written = await createScene(resolve(dirname(fileURLToPath(import.meta.url)), '..'), id)
    console.log(`new scene #/${id}:\n  ${written.join('\n  ')}`)
  } catch (error) {
    console.error((error as Error).message)
    process.exit(1)
  }
}
