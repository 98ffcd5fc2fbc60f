/**
 * The shader programs a scene compiles for its first frame. Software WebGL (SwiftShader) compiles and links each
 * in 80–135 ms before that frame can show, so each scene keeps to one lit program, one unlit program (meshes and
 * lines: stage.ts shareUnlitProgram) and one for its labels, plus its wide lines' where it draws them
 * (src/render/wide-line.ts; #/interpolation draws them dashed and solid, two programs). A new material type or
 * parameter (DoubleSide, a map, an opaque variant next to the blended ones…) in the first frame shows up here.
 */
import { test, expect } from './fixtures'
import { SCENE_IDS } from './scene-ids'

/** Lit + unlit + labels; moon and scale have no labels; wide lines add one program, dashed ones another. */
const PROGRAMS: Record<string, number> = {
  moon: 2,
  scale: 2,
  'axis-angle': 4,
  interpolation: 5,
}
const ROUTE: Record<string, string> = { quaternions: 'quaternions?part=rotation' }

for (const id of SCENE_IDS) {
  test(`#/${id} compiles at most ${PROGRAMS[id] ?? 3} shader programs for its first frame`, async ({
    page,
  }) => {
    const route = ROUTE[id] ?? id
    await page.goto(`./#/${route}${route.includes('?') ? '&' : '?'}lang=en`)
    // Read in the page as soon as the first frame is drawn, before anything that appears later is compiled.
    const programs = await page.evaluate(
      () =>
        new Promise<number>((resolve) => {
          const poll = (): void => {
            const hook = window.animationLab
            if (hook && hook.firstFrameAt() > 0) resolve(hook.memory().programs)
            else requestAnimationFrame(poll)
          }
          poll()
        }),
    )
    expect(programs).toBeLessThanOrEqual(PROGRAMS[id] ?? 3)
  })
}
