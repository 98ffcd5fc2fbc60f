/**
 * The one interface every scene implements.
 *
 * A scene is a folder in src/scenes/<id>/ whose index.ts default-exports a SceneDefinition.
 * The shell (src/app/shell.ts) owns the page: it decodes the scene's state from the URL,
 * mounts the scene into an element, writes the state back to the URL when the scene reports
 * a change, and disposes the scene when it is left. On a language switch or a restored WebGL
 * context the shell disposes the scene and mounts it again from its current state, so a
 * scene never has to handle either itself.
 */
import type { Lang } from './i18n'
import type { SharedRenderer } from './renderer'
import type { SceneFrame } from '../ui/scene-frame'

/** What a codec returns: the decoded state, and the names of parameters that were invalid. */
export interface Decoded<State> {
  state: State
  /** Parameter names that were present but invalid; the shell shows a notice and uses the defaults for them. */
  invalid: string[]
}

export interface SceneContext<State> {
  /** The element the scene owns (it holds the frame). */
  readonly root: HTMLElement
  /**
   * The scene's layout (src/ui/scene-frame.ts): views, toolbar, readouts, controls, notes. Put every
   * element in one of its regions; the shell shows them as the presentation (page, lecture, embed,
   * phone) needs.
   */
  readonly frame: SceneFrame
  readonly lang: Lang
  readonly renderer: SharedRenderer
  /** True inside an iframe with ?embed=1: no chrome, small sizes (down to 360×300). */
  readonly embed: boolean
  /** prefers-reduced-motion: do not autoplay; jump instead of animating where that is natural. */
  readonly reducedMotion: boolean
  /**
   * Report the new state, as often as it changes (every frame is fine): the shell writes it to the URL
   * through one throttled writer (src/app/url-writer.ts) and flushes it when the scene is left.
   */
  stateChanged(state: State): void
  /** Show a short message to the user (not as HTML). */
  notify(message: string): void
}

export interface SceneInstance {
  /** Labels of the presets, in order; keys 1–9 call applyPreset(index). */
  readonly presets?: readonly string[]
  applyPreset?(index: number): void
  /** Space. */
  togglePlay?(): void
  /**
   * Whether the scene is playing, for the host API's `play` and `pause` (src/app/host-api.ts). A scene
   * without it is asked through `inspect().playing`, when that is a boolean.
   */
  readonly playing?: boolean
  /** Starts or stops playing; where absent the host API uses `playing` and togglePlay(). */
  setPlaying?(on: boolean): void
  /** ← / →. */
  step?(direction: 1 | -1): void
  /**
   * Optional: takes a new state in place (the tour's next step of the same scene, src/tour), turning
   * smoothly where that reads naturally, or jumping when `animate` is false (prefers-reduced-motion).
   * Without it the shell disposes the scene and mounts it afresh from the new state.
   */
  setState?(state: unknown, options: { animate: boolean }): void
  /** Extra lines for the help overlay (e.g. "r: reset"). */
  readonly shortcuts?: readonly { key: string; label: string }[]
  /** Extra keys the scene handles; return true if handled. Called only when focus is not in a field. */
  onKey?(event: KeyboardEvent): boolean
  /**
   * A JSON-serialisable snapshot of what the scene shows (readouts, state), for browser tests
   * and the exercise checker. Exposed as window.animationLab.inspect().
   */
  inspect(): unknown
  /**
   * Resolves once what the scene loads after its first frame (its panel: src/ui/after-first-frame.ts) is in
   * place. The shell marks the page ready (body[data-ready], which the browser tests wait for) only then;
   * without it, as soon as mount() returns.
   */
  readonly loaded?: Promise<void>
  /** Frees everything: three.js geometries, materials, textures, views, listeners, animation frames, observers. */
  dispose(): void
}

export interface SceneDefinition<State> {
  readonly id: string
  /** The scene's state as a fresh object. */
  defaults(): State
  /** Decodes the URL parameters (shell parameters like lang/embed are removed first). */
  decode(params: URLSearchParams): Decoded<State>
  /** Encodes the state; only parameters that differ from the defaults need to appear. */
  encode(state: State): URLSearchParams
  mount(context: SceneContext<State>, state: State): SceneInstance
}
