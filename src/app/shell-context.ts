/**
 * The shell as its parts see it (src/app/router.ts, chrome.ts, dialogs.ts, language.ts, host-link.ts,
 * context-loss.ts): what is shown, in which language and presentation. The shell (src/app/shell.ts) is the
 * one that changes it; the parts read it here and ask the shell through their own small interfaces.
 */
import type { Lang, Translate } from '../ui/i18n'
import type { SceneEntry } from './registry'
import type { SharedRenderer } from '../render/renderer'
import type { SceneDefinition, SceneInstance } from './scene'
import type { RunningScene } from './scene-runner'
import type { ShellKey } from './strings'
import type { SceneFrame } from '../ui/scene-frame'

/** The scene on the page, as the shell keeps it. */
export interface ShownScene {
  entry: SceneEntry
  definition: SceneDefinition<unknown>
  state: unknown
  instance: SceneInstance | null
  /** The frame's hold on the mounted scene (src/app/scene-runner.ts); null where it could not mount. */
  readonly running?: Pick<RunningScene, 'replaceState'> | null
  root: HTMLElement
  frame: SceneFrame
}

export interface ShellView {
  readonly lang: Lang
  readonly t: Translate<ShellKey>
  /** ?embed=1: inside a course page's iframe. */
  readonly embed: boolean
  readonly reducedMotion: boolean
  readonly mounted: ShownScene | null
  /** Undefined until the first scene needs it; null where there is no WebGL2. */
  readonly renderer: SharedRenderer | null | undefined
  readonly main: HTMLElement
}
