/**
 * The README's table of scenes (its first table: part | scene | route) against the registry, which reads the
 * folders: every scene is listed, in the lecture's order (meta.order), under its part.
 */
import { readFileSync } from 'node:fs'
import { resolve } from 'node:path'
import { describe, expect, it } from 'vitest'
import { SCENES } from '../../src/app/registry'
import { SCENE_ORDER } from '../../src/app/scene-order'

const README = readFileSync(resolve(__dirname, '../../README.md'), 'utf8')
const PARTS = { 'Errors in computation': 'errors', 'Representing orientation': 'orientation' } as const

/** The rows of the table whose header is "| part | scene | route |": the route and the part it is under. */
function sceneTable(): { id: string; part: string }[] {
  const lines = README.split('\n')
  const start = lines.findIndex((line) => /^\|\s*part\s*\|\s*scene\s*\|\s*route\s*\|/.test(line))
  const rows: { id: string; part: string }[] = []
  let part = ''
  for (const line of lines.slice(start + 2)) {
    if (!line.startsWith('|')) break
    const [partCell, , routeCell] = line
      .split('|')
      .slice(1)
      .map((cell) => cell.trim())
    if (partCell) part = PARTS[partCell as keyof typeof PARTS] ?? partCell
    rows.push({ id: /`#\/([a-z0-9-]+)`/.exec(routeCell)?.[1] ?? routeCell, part })
  }
  return rows
}

describe('the README lists the scenes the folders hold', () => {
  it('in the registry’s order, each under its part', () => {
    // The lecture's own scenes; one made since by `npm run new-scene` joins the table when it is written up.
    const lecture = SCENES.filter((scene) => SCENE_ORDER.some((id) => id === scene.id))
    expect(sceneTable()).toEqual(lecture.map((scene) => ({ id: scene.id, part: scene.part })))
  })
})
