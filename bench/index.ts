/**
 * `npm run bench`: runs every bench/*.bench.ts in turn. Each file measures its candidates
 * side by side in this one process and prints a table of ratios (see harness.ts).
 * Pass a substring to run only matching files: `npm run bench -- moon`.
 */
import { readdirSync } from 'node:fs'
import { dirname, join } from 'node:path'
import { fileURLToPath, pathToFileURL } from 'node:url'

const here = dirname(fileURLToPath(import.meta.url))
const filter = process.argv[2] ?? ''
const files = readdirSync(here)
  .filter((f) => f.endsWith('.bench.ts') && f.includes(filter))
  .sort()
for (const file of files) {
  console.log(`\n=== ${file} ===`)
  await import(pathToFileURL(join(here, file)).href)
}
