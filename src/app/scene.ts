/**
 * The scene contract, version 2: a scene declares, the frame runs it (docs/scenes.md).
 *
 * A scene is a folder in src/scenes/<id>/ whose index.ts default-exports a SceneDefinition, and whose meta.ts
 * (titles, part, order) the registry (src/app/registry.ts) finds by itself. The frame (src/app/scene-runner.ts,
 * called by the shell) owns the lifecycle: it decodes the state from the URL, mounts the scene, loads the scene's
 * panel after the first frame and creates it, writes the state back to the URL when the scene reports a change,
 * and disposes everything through one DisposeBag when the scene is left. On a language switch or a restored WebGL
 * context the frame disposes the scene and mounts it again from its current state.
 *
 * The verbs, the same in every scene: `decode` / `encode` (URL ↔ state), `mount` (the first frame's views),
 * `createPanel` (the panel module's one export), `update` (state → view or panel), `dispose` (through the bag).
 */
import type { DisposeBag } from '../render/dispose'
import type { Lang } from '../ui/i18n'
import type { SharedRenderer } from '../render/renderer'
import type { SceneMeta } from './scene-meta'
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
   * The one disposal mechanism: whatever the scene and its panel set up (views, listeners, players, animation
   * frames) is added here, and the frame disposes the bag when the scene is left. `bag.disposed` tells late
   * arrivals (a module that loaded after the scene was left) not to build anything.
   */
  readonly bag: DisposeBag
  /**
   * Report the new state, as often as it changes (every frame is fine): the shell writes it to the URL
   * through one throttled writer (src/app/url-writer.ts) and flushes it when the scene is left.
   */
  stateChanged(state: State): void
  /** Show a short message to the user (not as HTML). */
  notify(message: string): void
}

/** What the frame drives in a mounted scene: its keys, the toolbar's presets, the host API and the tests. */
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
}

/** One of a scene's own keys: the frame lists it in the help (when it has a label) and calls it. */
export interface SceneKey {
  /** The KeyboardEvent.key values it answers. */
  readonly keys: readonly string[]
  /** How the help writes it; the first key by default. */
  readonly shown?: string
  /** The help's line; without one the key works but is not listed (another entry names it). */
  readonly label?: string
  /** Handles the key; returning false leaves it to the frame. */
  run(event: KeyboardEvent): boolean | void
}

/**
 * What a scene's mount() returns: the instance, with `inspect` reading the panel that the frame holds (null until
 * it has loaded), its own keys as one list (from which the frame makes `shortcuts` and `onKey`), and whatever the
 * scene's own panel needs of it (its store, views, actions).
 */
export interface MountedScene<Panel = unknown> extends Omit<
  SceneInstance,
  'inspect' | 'shortcuts' | 'onKey'
> {
  readonly keys?: readonly SceneKey[]
  /**
   * The scene's one state (src/ui/scene-state.ts). Through it the frame puts a new state in place, without a
   * new mount (a host's `set`, src/app/host-api.ts), where the scene has no `setState` of its own: every view,
   * readout and panel field follows the store, so the result is what a fresh mount of that state shows
   * (tests/browser/in-place.spec.ts compares the two in every scene).
   */
  readonly store?: { set(patch: object): unknown }
  inspect(panel: Panel | null): unknown
}

/**
 * A scene's panel.ts: one creator. The frame finds it in the scene's folder (src/app/scene-runner.ts) and imports it
 * after the first frame, as the exercise panel finds exercises.ts (src/app/exercise-mount.ts). It fills the frame's
 * regions, follows the scene's state by itself (`store.watch`, src/ui/scene-state.ts) and adds its cleanups to
 * `context.bag`.
 */
export interface PanelModule<State, Scene, Panel> {
  createPanel(context: SceneContext<State>, scene: Scene): Panel | Promise<Panel>
}

export interface SceneDefinition<State, Scene extends MountedScene<Panel> = MountedScene, Panel = unknown> {
  /** The titles, part and lecture order (meta.ts, read at start without loading the scene); its `id` is the route. */
  readonly meta: SceneMeta
  /** The scene's state as a fresh object. */
  defaults(): State
  /** Decodes the URL parameters (shell parameters like lang/embed are removed first). */
  decode(params: URLSearchParams): Decoded<State>
  /** Encodes the state; only parameters that differ from the defaults need to appear. */
  encode(state: State): URLSearchParams
  /** Builds what the first frame shows: the views, the state store, the keys. Everything goes into context.bag. */
  mount(context: SceneContext<State>, initial: State): Scene
  /** What the views show now, for screen readers (src/app/view-descriptions.ts writes it; the scene's describe.ts). */
  describe?(state: State, lang: Lang): SceneDescription
}

/** A scene's words for screen readers, from its state: the frame writes them (src/app/view-descriptions.ts). */
export interface SceneDescription {
  /** One text per 3D view, in the frame's order: what the view shows now, with numbers and units. */
  readonly views: readonly string[]
  /** The screen summary: what the scene shows, what one can do, and the state now, in one or two sentences. */
  readonly summary: string
  /**
   * What the live region says once a change the person made has settled (not while the scene plays): a short
   * sentence of the state now. Default: the first view's text.
   */
  readonly announce?: string
  /** A stage reached (gimbal lock, a step done) that is said when it changes, even while the scene plays. */
  readonly milestone?: string
}

/** Any scene, as the frame sees it: each has its own State, which the frame treats as opaque. */
// eslint-disable-next-line @typescript-eslint/no-explicit-any
export type AnySceneDefinition = SceneDefinition<any, MountedScene<any>, any>

/** What state.ts gives a scene's definition: the fresh state and the URL codec (and describe.ts, its words). */
export type SceneCodec<State> = Pick<SceneDefinition<State>, 'defaults' | 'decode' | 'encode' | 'describe'>

/**
 * A scene's definition from its three parts: the meta (meta.ts), the codec (state.ts) and the mount. The panel and
 * the exercises are found in the folder by the frame, so a scene writes only what is its own.
 */
export function defineScene<State, Scene extends MountedScene<Panel>, Panel = unknown>(
  meta: SceneMeta,
  codec: SceneCodec<State>,
  mount: SceneDefinition<State, Scene, Panel>['mount'],
): SceneDefinition<State, Scene, Panel> {
  return { meta, ...codec, mount }
}
