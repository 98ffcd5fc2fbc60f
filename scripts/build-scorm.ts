/**
 * npm run build:scorm → dist-scorm/*.zip: SCORM 1.2 packages for an LMS (README, "Uploading a
 * package to Moodle").
 *
 * One package per scene with exercises (all its exercises, as one assignment) and one per
 * assignment in scorm.config.json. Each holds the whole app (the build in dist/, made by `npm run build`
 * when it is not there; APP_DIR names another) with imsmanifest.xml
 * at the root and the assignment in a meta tag of index.html (src/scorm/detect.ts), so the
 * same files run as the normal app outside an LMS.
 */
import { mkdir, readdir, readFile, rm, writeFile } from 'node:fs/promises'
import { existsSync } from 'node:fs'
import { join, relative, resolve, sep } from 'node:path'
import { fileURLToPath } from 'node:url'
import { build } from 'vite'
import { SCENE_ORDER } from '../src/app/scene-order'
import { scormManifest, withPackageMeta } from './scorm-manifest'
import { writeZip, type ZipEntry } from './zip'

interface Config {
  mastery: number
  assignments: { id: string; title: string; items: string; mastery?: number }[]
}

const root = fileURLToPath(new URL('..', import.meta.url))
/** `--test`: the same packages from the test build (with its hook, src/app/test-hook.ts), for the browser tests. */
const testBuild = process.argv.includes('--test')
/** SCORM_OUT_DIR names another folder for the zips (the bench packages its own build). */
const outDir = resolve(root, process.env.SCORM_OUT_DIR ?? (testBuild ? 'dist-scorm-test' : 'dist-scorm'))
/** The app's build, packaged as it is: `npm run build` (or build:test) made it; npm test builds each once. */
const appDir = resolve(root, process.env.APP_DIR ?? (testBuild ? 'dist-test' : 'dist'))

async function listFiles(dir: string): Promise<string[]> {
  const found: string[] = []
  for (const entry of await readdir(dir, { withFileTypes: true })) {
    const path = join(dir, entry.name)
    if (entry.isDirectory()) found.push(...(await listFiles(path)))
    else found.push(relative(appDir, path).split(sep).join('/'))
  }
  return found.sort()
}

/** The English title from a scene's meta.ts (read as text: it imports an SVG, which Node cannot). */
async function sceneTitle(id: string): Promise<string> {
  const text = await readFile(join(root, 'src/scenes', id, 'meta.ts'), 'utf8')
  return /title:\s*\{[^}]*en:\s*'([^']*)'/.exec(text)?.[1] ?? id
}

async function main(): Promise<void> {
  const config = JSON.parse(await readFile(join(root, 'scorm.config.json'), 'utf8')) as Config
  await rm(outDir, { recursive: true, force: true })
  if (!existsSync(join(appDir, 'index.html')))
    await build({
      root,
      logLevel: 'warn',
      mode: testBuild ? 'test' : 'production',
      build: { outDir: appDir, emptyOutDir: true },
    })
  const files = await listFiles(appDir)
  const contents = new Map<string, Buffer>()
  for (const file of files) contents.set(file, await readFile(join(appDir, file)))
  const indexHtml = contents.get('index.html')?.toString('utf8')
  if (!indexHtml) throw new Error('the build has no index.html')

  const packages: { id: string; title: string; items: string; mastery: number }[] = []
  for (const id of SCENE_ORDER) {
    const module = (await import(`../src/scenes/${id}/exercises.ts`)) as { exercises?: unknown[] }
    const count = module.exercises?.length ?? 0
    if (count === 0) continue
    packages.push({
      id,
      title: `Animation Lab: ${await sceneTitle(id)} (exercises)`,
      items: Array.from({ length: count }, (_, i) => `${id}:${i + 1}`).join(','),
      mastery: config.mastery,
    })
  }
  for (const assignment of config.assignments)
    packages.push({ ...assignment, mastery: assignment.mastery ?? config.mastery })

  await mkdir(outDir, { recursive: true })
  for (const pkg of packages) {
    const entries: ZipEntry[] = [
      { name: 'imsmanifest.xml', data: Buffer.from(scormManifest({ ...pkg, files }), 'utf8') },
      ...files.map((name) => ({
        name,
        data:
          name === 'index.html'
            ? Buffer.from(withPackageMeta(indexHtml, pkg.items, pkg.mastery))
            : contents.get(name)!,
      })),
    ]
    const zip = writeZip(entries)
    const path = join(outDir, `animation-lab-${pkg.id}.zip`)
    await writeFile(path, zip)
    console.log(`${relative(root, path)}  ${(zip.length / 1024).toFixed(0)} KiB  ${pkg.items}`)
  }
}

await main()
