/**
 * The page around the scenes, put together from its parts: the router (src/app/router.ts: route, address,
 * Back), the chrome (chrome.ts: header, notices), the key map (key-map.ts), the dialogs (dialogs.ts), language
 * and presentation (language.ts), the host link (host-link.ts) and context loss (context-loss.ts). The shell
 * itself keeps what is shown and runs the scene's lifecycle.
 *
 * The shell keeps each scene's current state. It mounts a scene from the URL, writes the state back to the
 * URL whenever the scene reports a change, and re-mounts the scene from that state on a language switch or a
 * restored WebGL context.
 */
import type { ExercisePanel } from './exercise-panel'
import { releaseFirstPaint } from './first-paint'
import { chooseLang, loadLanguage, preferLanguage, translator, type Lang, type Translate } from '../ui/i18n'
import { handleKey } from './key-map'
import { safeStorage } from './language'
import type { SceneEntry } from './registry'
import type { SharedRenderer } from '../render/renderer'
import { parseOrigin, parseRoute, type Route } from './route'
import type { AnySceneDefinition, SceneInstance } from './scene'
import { runScene, type RunningScene } from './scene-runner'
import { addExercises, addShellTools } from './scene-additions'
import { createShellParts, type ShellCore, type ShellParts } from './shell-parts'
import { shellStrings, type ShellKey } from './strings'
import { el } from '../ui/dom'
import { createSceneFrame, type SceneFrame } from '../ui/scene-frame'

interface Mounted {
  entry: SceneEntry
  definition: AnySceneDefinition
  state: unknown
  /** The scene as the frame runs it (src/app/scene-runner.ts); null where it could not mount. */
  running: RunningScene | null
  instance: SceneInstance | null
  root: HTMLElement
  frame: SceneFrame
}

export class Shell implements ShellCore {
  lang: Lang
  t: Translate<ShellKey>
  embed: boolean
  readonly reducedMotion: boolean
  mounted: Mounted | null = null
  readonly main = el('main', { className: 'main', attrs: { id: 'main', tabindex: '-1' } })
  /** Undefined until the first scene needs it; null where there is no WebGL2. */
  renderer: SharedRenderer | null | undefined = undefined
  /** The shown scene's exercises, once they are in its panel. */
  exercisePanel: ExercisePanel | null = null
  private rendererPromise: Promise<SharedRenderer | null> | null = null
  private readonly parts: ShellParts
  /** The header (src/app/chrome.ts). */
  private readonly chrome: HTMLElement

  /** three.js and the renderer load with the first scene, so the home page stays light. */
  constructor(private readonly createRenderer: () => Promise<SharedRenderer | null>) {
    const route = parseRoute(location.hash, location.search)
    this.lang = chooseLang(route.shellParams, safeStorage(), navigator.language || 'en')
    this.t = translator(shellStrings, this.lang)
    this.embed = route.shellParams.get('embed') === '1'
    this.reducedMotion = window.matchMedia?.('(prefers-reduced-motion: reduce)').matches ?? false
    document.documentElement.classList.toggle('embed', this.embed)
    if (route.shellParams.get('lecture') === '1') document.documentElement.classList.add('lecture')

    const parts = (this.parts = createShellParts(this, {
      mount: (entry, definition, state, next) => this.mount(entry, definition, state, next),
      unmount: () => this.unmount(),
    }))
    this.chrome = parts.chrome.header
    document.body.append(this.chrome, parts.chrome.notices, this.main, parts.contextLoss.overlay)
    window.addEventListener('keydown', (event) => {
      if (handleKey(event, parts.keys)) event.preventDefault()
    })
    const origin = parseOrigin(route.shellParams.get('origin'))
    // Outside a frame the bridge would be inert: the host API loads only inside one.
    if (window.parent !== window && !origin.invalid) parts.host.connect(origin)
    // Each dictionary fetches its table in this language as soon as its module is evaluated: the scene's text arrives
    // beside the scene's code, not in a round trip of its own after it, before the first frame.
    preferLanguage(this.lang)
    // The chrome waits for its language's text (src/ui/i18n.ts, loadLanguage), fetched beside the scene's code.
    void loadLanguage(this.lang)
      .then(() => parts.chrome.render())
      .then(() => parts.router.showRoute())
      .finally(() => this.showFirstPaint())
      .then(() => {
        if (origin.invalid) this.notify(this.t('invalidParams', { names: 'origin' }))
      })
  }

  /** The first route is in place: the page appears whole with its first frame (src/app/first-paint.ts). */
  private showFirstPaint(): void {
    if (!this.renderer || !this.mounted?.instance) releaseFirstPaint('no-view')
    else this.renderer.afterNextFrame((views) => releaseFirstPaint(views > 0 ? 'frame' : 'no-view'))
  }

  loadRenderer(): Promise<SharedRenderer | null> {
    this.rendererPromise ??= this.createRenderer()
      .catch((error) => {
        console.warn('renderer failed to load', error)
        return null
      })
      .then((renderer) => {
        this.renderer = renderer
        if (renderer) this.parts.contextLoss.watch(renderer)
        return renderer
      })
    return this.rendererPromise
  }

  // ----- the scene's lifecycle -----

  private mount(entry: SceneEntry, definition: AnySceneDefinition, state: unknown, route?: Route): void {
    const title = entry.meta.title[this.lang]
    document.title = `${title} · ${this.t('appTitle')}`
    const frame = createSceneFrame(entry.id, {
      tabs: { controls: this.t('tabControls'), notes: this.t('tabNotes'), exercise: this.t('tabExercise') },
      panel: this.t('panel'),
    })
    const root = el('div', { className: `scene-root scene-${entry.id}` }, [frame.element])
    const page = el('section', { className: 'scene-page', attrs: { 'aria-labelledby': 'scene-title' } }, [
      el('h1', { className: 'scene-title', text: title, attrs: { id: 'scene-title' } }),
      root,
    ])
    this.main.replaceChildren(page)
    this.chrome.querySelector('.chrome-scene-title')?.replaceChildren(title)
    this.markCurrentNav()
    this.tour?.decorate(page, this.lang) // Tour hook 2/3: the step's band above the frame
    document.body.dataset.scene = entry.id
    const mounted: Mounted = { entry, definition, state, running: null, instance: null, root, frame }
    this.mounted = mounted
    if (!this.renderer) {
      root.append(this.messageCard(this.t('noWebgl')))
      return
    }
    try {
      const running = runScene(
        definition,
        {
          root,
          frame,
          lang: this.lang,
          renderer: this.renderer,
          embed: this.embed,
          reducedMotion: this.reducedMotion,
          stateChanged: (next) => {
            if (this.mounted !== mounted) return
            mounted.state = next
            this.urlWriter.schedule()
          },
          notify: (message) => this.notify(message),
        },
        state,
      )
      mounted.running = running
      mounted.instance = running.instance
      // Ready once the scene's panel (if it loads later), the shell's tools and the exercises are in place (else a
      // course page's auto-height heard the page 114 px short first).
      const warn = (what: string) => (error: unknown) => console.warn(`${what} failed to load`, error)
      const tools = this.buildShellTools(mounted).catch(warn('toolbar'))
      const exercises = this.mountExercises(mounted, route?.invalidShell ?? []).catch(warn('exercises'))
      Promise.all([running.loaded, tools, exercises]).then(
        () => {
          if (this.mounted === mounted) document.body.dataset.ready = 'true'
        },
        (error: unknown) => {
          console.error('scene failed to load its panel', error)
          if (this.mounted === mounted) document.body.dataset.ready = 'error'
        },
      )
    } catch (error) {
      // An error, not a warning: a scene that cannot mount is a bug, and the tests must see it.
      console.error('scene failed to mount', error)
      root.replaceChildren(this.messageCard(this.t('sceneFailed')))
      document.body.dataset.ready = 'error'
    }
    // One write at mount: the address shows the state as decoded (defaults filled in, bad values gone).
    this.urlWriter.cancel()
    if (route) this.writeUrl()
    // The host hears `ready` once the first frame is on screen (two frames later).
    if (route && mounted.instance)
      requestAnimationFrame(() => requestAnimationFrame(() => this.hostReady(mounted)))
  }

  private hostReady(mounted: Mounted): void {
    this.parts.host.ready(mounted)
  }

  private buildShellTools(mounted: Mounted): Promise<void> {
    return addShellTools(this.parts.additions, mounted)
  }

  /** `invalidAtStart`: shell parameters the address had wrong when the scene was opened (exercise, seed). */
  private async mountExercises(mounted: Mounted, invalidAtStart: readonly string[] = []): Promise<void> {
    this.exercisePanel = null
    const panel = await addExercises(this.parts.additions, mounted, invalidAtStart)
    if (this.mounted === mounted) this.exercisePanel = panel
  }

  private unmount(): void {
    const mounted = this.mounted
    this.mounted = null
    delete document.body.dataset.ready
    delete document.body.dataset.scene
    if (mounted?.running) {
      try {
        mounted.running.dispose()
      } catch (error) {
        console.error('scene failed to dispose', error)
      }
    }
    mounted?.frame.dispose()
  }

  /** Disposes the scene and mounts it again from its current state. */
  remount(): void {
    const mounted = this.mounted
    if (!mounted) return
    this.urlWriter.flush()
    // What the address does not hold survives too: the cameras as the person left them, and playing.
    const cameras = this.renderer?.saveCameras() ?? []
    const playing = mounted.instance?.playing === true
    this.unmount()
    this.mount(mounted.entry, mounted.definition, mounted.state)
    this.renderer?.restoreCameras(cameras)
    const instance = this.mounted?.instance
    if (playing && instance?.togglePlay && instance.playing === false) instance.togglePlay()
  }

  // What mount() uses of the parts, under the names it has.

  private get urlWriter() {
    return this.parts.router.urlWriter
  }

  private get tour() {
    return this.parts.router.hook
  }

  private writeUrl(): void {
    this.parts.router.writeUrl()
  }

  private markCurrentNav(): void {
    this.parts.chrome.markCurrentNav()
  }

  private messageCard(text: string): HTMLElement {
    return this.parts.chrome.messageCard(text)
  }

  notify(message: string): void {
    this.parts.chrome.notify(message)
  }
}
