/**
 * The test build's hook (`npm run build:test`, in dist-test/): `window.animationLab`, through which the
 * browser tests and the bench read what a scene shows and drive the renderer (lose the WebGL context, draw
 * now, read the GL context). The users' build (`npm run build`, dist/) carries none of it: src/main.ts
 * installs it only in the vite mode `test`, and the build drops it otherwise.
 */
import type { ExercisePanel } from './exercise-panel'
import type { SharedRenderer } from '../render/renderer'
import type { SceneInstance } from './scene'

export interface TestHook {
  scene: string
  inspect(): unknown
  memory(): { geometries: number; textures: number; programs: number }
  framesRendered(): number
  /** Views drawn by the last frame. */
  viewsDrawn(): number
  /** Draw calls and primitives of the last frame, summed over its views. */
  drawn(): { calls: number; triangles: number; lines: number; points: number }
  /** Each view's camera position, in the order the views were added. */
  cameras(): number[][]
  loseContext(): boolean
  restoreContext(): boolean
  renderNow(): void
  exercise(): unknown
  /** performance.now() of the first frame the renderer drew; 0 before it. */
  firstFrameAt(): number
  /** The WebGL context, for benchmarks (a 1-pixel readPixels waits for the GPU). */
  gl(): WebGLRenderingContext | WebGL2RenderingContext | null
}

declare global {
  interface Window {
    animationLab?: TestHook
  }
}

/** What the hook reads of the shell (src/app/shell.ts). */
export interface InspectedShell {
  readonly mounted: { readonly instance: SceneInstance | null } | null
  readonly renderer: SharedRenderer | null | undefined
  readonly exercisePanel: ExercisePanel | null
}

export function installTestHook(shell: InspectedShell): void {
  // Taken while the context is there: once it is lost, getExtension answers null.
  let extension: WEBGL_lose_context | null = null
  const loseContext = (): WEBGL_lose_context | null =>
    (extension ??= shell.renderer?.three.getContext().getExtension('WEBGL_lose_context') ?? null)
  window.animationLab = {
    get scene() {
      return document.body.dataset.scene ?? ''
    },
    inspect: () => shell.mounted?.instance?.inspect() ?? null,
    memory: () => {
      const info = shell.renderer?.three.info
      return {
        geometries: info?.memory.geometries ?? 0,
        textures: info?.memory.textures ?? 0,
        programs: info?.programs?.length ?? 0,
      }
    },
    framesRendered: () => shell.renderer?.framesRendered ?? 0,
    viewsDrawn: () => shell.renderer?.viewsDrawn ?? 0,
    drawn: () => ({ ...(shell.renderer?.lastFrame ?? { calls: 0, triangles: 0, lines: 0, points: 0 }) }),
    cameras: () =>
      (shell.renderer?.saveCameras() ?? []).map((saved) => [
        ...((saved as { position?: number[] })?.position ?? []),
      ]),
    loseContext: () => {
      const lose = loseContext()
      lose?.loseContext()
      return Boolean(lose)
    },
    restoreContext: () => {
      const lose = loseContext()
      lose?.restoreContext()
      return Boolean(lose)
    },
    renderNow: () => shell.renderer?.renderNow(),
    exercise: () => shell.exercisePanel?.inspect() ?? null,
    firstFrameAt: () => shell.renderer?.firstFrameAt ?? 0,
    gl: () => shell.renderer?.three.getContext() ?? null,
  }
}
