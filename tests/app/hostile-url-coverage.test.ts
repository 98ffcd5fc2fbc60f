/** Every scene folder has its hostile-URL test (tests/<scene>/hostile-url.test.ts, through tests/hostile-url.ts). */
import { existsSync, readdirSync } from 'node:fs'
import { describe, expect, it } from 'vitest'

const scenes = readdirSync('src/scenes', { withFileTypes: true })
  .filter((entry) => entry.isDirectory() && existsSync(`src/scenes/${entry.name}/meta.ts`))
  .map((entry) => entry.name)

describe('hostile URL tests', () => {
  it('finds the scene folders', () => expect(scenes.length).toBeGreaterThan(0))
  for (const scene of scenes)
    it(`#/${scene} has tests/${scene}/hostile-url.test.ts`, () =>
      expect(existsSync(`tests/${scene}/hostile-url.test.ts`)).toBe(true))
})
