/**
 * `npm run new-scene` (scripts/new-scene.ts) into a scratch copy of the project: it writes only the scene's folder
 * and its test, the scene it writes has the whole contract and type-checks, its codec and exercise work, and it
 * refuses a bad id or a folder that exists.
 */
import {
  mkdtempSync,
  mkdirSync,
  readFileSync,
  readdirSync,
  rmSync,
  symlinkSync,
  writeFileSync,
} from 'node:fs'
import { tmpdir } from 'node:os'
import { join, relative, resolve } from 'node:path'
import ts from 'typescript'
import { afterAll, describe, expect, it } from 'vitest'
import { createScene } from '../../scripts/new-scene'

const project = resolve(__dirname, '../..')
const scratch = mkdtempSync(join(tmpdir(), 'new-scene-'))
afterAll(() => rmSync(scratch, { recursive: true, force: true }))

/** The scratch project: the shared layers linked in, and one scene folder of its own (order 8). */
function scratchProject(): string {
  mkdirSync(join(scratch, 'src', 'scenes', 'last'), { recursive: true })
  writeFileSync(
    join(scratch, 'src', 'scenes', 'last', 'meta.ts'),
    "export const meta = { id: 'last', order: 8 }\n",
  )
  for (const layer of ['app', 'math', 'render', 'ui', 'types'])
    symlinkSync(join(project, 'src', layer), join(scratch, 'src', layer), 'dir')
  symlinkSync(join(project, 'node_modules'), join(scratch, 'node_modules'), 'dir')
  return scratch
}

function filesUnder(dir: string): string[] {
  return readdirSync(dir, { recursive: true, withFileTypes: true })
    .filter((entry) => entry.isFile())
    .map((entry) => relative(scratch, join(entry.parentPath, entry.name)))
    .sort()
}

describe('npm run new-scene -- <id>', () => {
  const root = scratchProject()
  const written = createScene(root, 'my-demo')

  it('writes the scene folder and its unit test, nothing else, and places the scene after the last', async () => {
    const files = (await written).sort()
    expect(
      files.every((file) => file.startsWith('src/scenes/my-demo/') || file.startsWith('tests/my-demo/')),
    ).toBe(true)
    expect(
      filesUnder(join(root, 'src', 'scenes', 'my-demo')).concat(filesUnder(join(root, 'tests'))),
    ).toEqual(files)
    for (const part of ['meta.ts', 'card.ts', 'state.ts', 'strings.ts', 'view.ts', 'panel.ts', 'index.ts'])
      expect(files).toContain(`src/scenes/my-demo/${part}`)
    expect(readFileSync(join(root, 'src/scenes/my-demo/meta.ts'), 'utf8')).toMatch(/order: 9,/)
  })

  it('type-checks with the project settings, the unit test included', async () => {
    const files = (await written).filter((file) => file.endsWith('.ts')).map((file) => join(root, file))
    const config = ts.getParsedCommandLineOfConfigFile(
      join(project, 'tsconfig.json'),
      {},
      {
        ...ts.sys,
        onUnRecoverableConfigFileDiagnostic: () => undefined,
      },
    )
    const program = ts.createProgram(files, {
      ...config!.options,
      noEmit: true,
    })
    const messages = ts
      .getPreEmitDiagnostics(program)
      .map((d) => `${d.file?.fileName ?? ''}: ${ts.flattenDiagnosticMessageText(d.messageText, '\n')}`)
    expect(messages).toEqual([])
  }, 120_000)

  it('declares the whole contract: one URL parameter, a panel, an exercise', async () => {
    await written
    const { default: scene } = await import(join(root, 'src/scenes/my-demo/index.ts'))
    expect(scene.meta).toMatchObject({ id: 'my-demo', order: 9 })
    expect(scene.decode(new URLSearchParams('angle=45'))).toEqual({
      state: { angleDegrees: 45 },
      invalid: [],
    })
    expect(scene.decode(new URLSearchParams('angle=x')).invalid).toEqual(['angle'])
    expect(scene.encode({ angleDegrees: 45 }).toString()).toBe('angle=45')
    expect(scene.encode(scene.defaults()).toString()).toBe('')
    // The frame finds the panel and the exercises in the folder (src/app/scene-runner.ts, exercise-mount.ts).
    const panel = await import(join(root, 'src/scenes/my-demo/panel.ts'))
    expect(typeof panel.createPanel).toBe('function')
    const { exercises } = await import(join(root, 'src/scenes/my-demo/exercises.ts'))
    // 90° is π/2 rad: the exercise's first variant, from the closed form.
    expect(exercises[0].create(1, 'pl').answers[0].expected).toBeCloseTo(Math.PI / 2, 12)
    const { strings } = await import(join(root, 'src/scenes/my-demo/strings.ts'))
    expect(Object.keys(strings.pl).sort()).toEqual(Object.keys(strings.en).sort())
  })

  it('refuses an id that is no route and a folder that exists', async () => {
    await written
    await expect(createScene(root, 'My Demo')).rejects.toThrow(/not a scene id/)
    await expect(createScene(root, 'my-demo')).rejects.toThrow(/exists already/)
  })
})
