/**
 * The page around the scenes: chrome (title, language switch, lecture mode, help), the home
 * page, notices, the context-lost overlay, keyboard shortcuts, and the scene lifecycle.
 *
 * The shell keeps each scene's current state. It mounts a scene from the URL, writes the
 * state back to the URL whenever the scene reports a change, and re-mounts the scene from that
 * state on a language switch or a restored WebGL context.
 */
import { chooseLang, isLang, loadLanguage, rememberLang, translator, type Lang, type Translate } from './i18n'
import { findScene, SCENES, type SceneEntry } from './registry'
import type { SharedRenderer } from './renderer'
import { releaseFirstPaint } from './first-paint'
import { formatRoute, parseOrigin, parseRoute, type Route } from './route'
import type { AnySceneDefinition, SceneDefinition, SceneInstance } from './scene'
import { runScene, type RunningScene } from './scene-runner'
import { shellStrings, type ShellKey } from './strings'
import { el, button } from '../ui/dom'
import { createUrlWriter } from './url-writer'
import { createSceneFrame, type SceneFrame } from '../ui/scene-frame'
import { afterFirstFrame } from '../ui/after-first-frame'
import type { ExercisePanel } from './exercise-panel'
import type { ExerciseDefinition } from './exercise'
import type { Tour } from '../tour/tour'
import type { HostBridge } from './host-api'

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

export class Shell {
  private lang: Lang
  private t: Translate<ShellKey>
  private embed: boolean
  private readonly reducedMotion: boolean
  private mounted: Mounted | null = null
  private navigation = 0
  private readonly chrome: HTMLElement
  private readonly main: HTMLElement
  private readonly notices: HTMLElement
  private readonly overlay: HTMLElement
  private helpDialog: HTMLElement | null = null
  /** The help dialog being loaded (a token: a newer opening replaces it). */
  private helpOpening: object | null = null
  private exercisePanel: ExercisePanel | null = null
  /** The lecture's guided path (src/tour), loaded with the first #/tour route. */
  private tour: Tour | null = null
  private loseContextExtension: WEBGL_lose_context | null = null
  /** The address the page shows (after the shell's own replaceState writes too). */
  private shownAddress = ''
  /** The one writer of the address: scenes report every change, the URL follows at most every 150 ms. */
  private readonly urlWriter = createUrlWriter(() => this.writeUrl())
  /** The host API (src/app/host-api.ts, docs/embedding.md): the course page around an iframe. */
  private host: HostBridge | null = null
  /** The scene whose `ready` is due while the host API is still loading. */
  private hostReadyDue: Mounted | null = null

  /** Undefined until the first scene needs it; null where there is no WebGL2. */
  private renderer: SharedRenderer | null | undefined = undefined
  private rendererPromise: Promise<SharedRenderer | null> | null = null

  /** three.js and the renderer load with the first scene, so the home page stays light. */
  constructor(private readonly loadRenderer: () => Promise<SharedRenderer | null>) {
    const route = parseRoute(location.hash, location.search)
    this.lang = chooseLang(route.shellParams, safeStorage(), navigator.language || 'en')
    this.t = translator(shellStrings, this.lang)
    this.embed = route.shellParams.get('embed') === '1'
    this.reducedMotion = window.matchMedia?.('(prefers-reduced-motion: reduce)').matches ?? false
    document.documentElement.classList.toggle('embed', this.embed)
    if (route.shellParams.get('lecture') === '1') document.documentElement.classList.add('lecture')

    this.chrome = el('header', { className: 'chrome' })
    this.notices = el('div', { className: 'notices', attrs: { role: 'status', 'aria-live': 'polite' } })
    this.main = el('main', { className: 'main', attrs: { id: 'main', tabindex: '-1' } })
    this.overlay = el('div', { className: 'context-lost', attrs: { role: 'alert', hidden: '' } })
    document.body.append(this.chrome, this.notices, this.main, this.overlay)

    // Back and Forward: a traversal between entries that differ in more than the hash (a language moved
    // from the page query into the hash) fires popstate without hashchange, so both are heard; the
    // address shown decides whether anything is to be done.
    const follow = (): void => {
      if (location.href === this.shownAddress) return
      // The new address wins over a report still pending for the old one.
      this.urlWriter.cancel()
      void this.showRoute()
    }
    window.addEventListener('hashchange', follow)
    window.addEventListener('popstate', follow)
    window.addEventListener('keydown', this.handleKey)
    // Before a link inside the app changes the address, and before the page goes, the last report lands.
    document.addEventListener('click', this.flushBeforeLink, { capture: true })
    window.addEventListener('pagehide', () => this.urlWriter.flush())
    this.installTestHook()
    const origin = parseOrigin(route.shellParams.get('origin'))
    // Outside a frame the bridge would be inert: the host API loads only inside one.
    if (window.parent !== window && !origin.invalid) this.connectHost(origin)
    // The chrome waits for its language's text (src/app/i18n.ts, loadLanguage), fetched beside the scene's code.
    void loadLanguage(this.lang)
      .then(() => this.renderChrome())
      .then(() => this.showRoute())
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

  // ----- routes and the scene lifecycle -----

  private getRenderer(): Promise<SharedRenderer | null> {
    this.rendererPromise ??= this.loadRenderer()
      .catch((error) => {
        console.warn('renderer failed to load', error)
        return null
      })
      .then((renderer) => {
        this.renderer = renderer
        if (renderer) {
          // The scene is disposed while the context is lost: deleting its buffers then is a no-op, where
          // deleting them after the restore would name objects of the old context (a WebGL warning each).
          renderer.onContextLost(() => {
            this.showContextLost(true)
            this.suspendForContextLoss()
          })
          renderer.onContextRestored(() => {
            this.showContextLost(false)
            this.resumeAfterContextLoss()
          })
          this.loseContextExtension = renderer.three.getContext().getExtension('WEBGL_lose_context')
        }
        return renderer
      })
    return this.rendererPromise
  }

  private async showRoute(): Promise<void> {
    this.shownAddress = location.href
    this.suspended = null
    let route = parseRoute(location.hash, location.search)
    const ticket = ++this.navigation
    // A link may name another language: its text first.
    const linkLang = route.shellParams.get('lang')
    await loadLanguage(isLang(linkLang) ? linkLang : this.lang)
    if (ticket !== this.navigation) return
    // Tour hook 1/3 (src/tour/tour.ts): #/tour/N becomes step N's scene route; the presenter view is the tour's page.
    if (route.path.split('/')[0] === 'tour' || this.tour) {
      this.tour ??= (await import('../tour/tour')).createTour()
      if (ticket !== this.navigation) return
      const next = this.tour.route(route, this.lang)
      if (!next) {
        this.unmount()
        this.clearNotices()
        this.tour.renderPage(this.main, this.lang)
        return
      }
      route = next
      if (this.applyInPlace(route)) return
    }
    this.applyShellParams(route)
    this.unmount()
    this.clearNotices()
    if (route.tooLong) this.notify(this.t('addressTooLong'))
    // exercise and seed are reported with the exercises, which know how many there are.
    const invalidShell = route.invalidShell.filter((name) => name !== 'exercise' && name !== 'seed')
    if (invalidShell.length > 0) this.notify(this.t('invalidParams', { names: invalidShell.join(', ') }))
    if (route.path === '') {
      this.renderHome()
      return
    }
    const entry = findScene(route.path)
    if (!entry) {
      this.notify(this.t('unknownRoute', { route: route.path.slice(0, 60) }))
      this.renderHome()
      return
    }
    this.main.replaceChildren(el('p', { className: 'loading', text: this.t('loading') }))
    let definition: SceneDefinition<unknown>
    try {
      const [module] = await Promise.all([entry.load(), this.getRenderer()])
      definition = module.default
      // The scene's module is evaluated: its text in this language (src/app/i18n.ts), before mount.
      await loadLanguage(this.lang)
    } catch (error) {
      console.warn('scene failed to load', error)
      if (ticket === this.navigation) this.main.replaceChildren(this.messageCard(this.t('sceneFailed')))
      return
    }
    if (ticket !== this.navigation) return // the user navigated on meanwhile
    let state: unknown
    try {
      const decoded = definition.decode(route.sceneParams)
      state = decoded.state
      if (decoded.invalid.length > 0) {
        this.notify(this.t('invalidParams', { names: decoded.invalid.map((n) => n.slice(0, 30)).join(', ') }))
      }
    } catch (error) {
      console.error('state decoding failed', error)
      state = definition.defaults()
      this.notify(this.t('invalidParams', { names: [...route.sceneParams.keys()].join(', ').slice(0, 80) }))
    }
    this.mount(entry, definition, state, route)
  }

  /** Tour hook: a step of the scene already shown goes to its setState (if it has one) instead of a new mount. */
  private applyInPlace(route: Route): boolean {
    const mounted = this.mounted
    const lang = route.shellParams.get('lang')
    if (
      !mounted?.instance?.setState ||
      mounted.entry.id !== route.path ||
      (isLang(lang) && lang !== this.lang)
    )
      return false
    const decoded = mounted.definition.decode(route.sceneParams)
    mounted.state = decoded.state
    mounted.instance.setState(decoded.state, { animate: !this.reducedMotion })
    const page = mounted.root.closest<HTMLElement>('.scene-page')
    if (page) this.tour?.decorate(page, this.lang)
    return true
  }

  /** A link may change the language or embed mode without reloading the page. */
  private applyShellParams(route: Route): void {
    this.embed = route.shellParams.get('embed') === '1'
    document.documentElement.classList.toggle('embed', this.embed)
    const lang = route.shellParams.get('lang')
    if (isLang(lang) && lang !== this.lang) {
      this.lang = lang
      this.t = translator(shellStrings, lang)
      this.renderChrome()
    }
  }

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
      // Ready once the scene's panel (if it loads later) and the shell's tools are in place.
      const tools = this.buildShellTools(mounted).catch((error: unknown) => {
        console.warn('toolbar failed to load', error)
      })
      Promise.all([running.loaded, tools]).then(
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
    void this.mountExercises(mounted, route?.invalidShell ?? [])
    // The host hears `ready` once the first frame is on screen (two frames later).
    if (route && mounted.instance)
      requestAnimationFrame(() => requestAnimationFrame(() => this.hostReady(mounted)))
  }

  private hostReady(mounted: Mounted): void {
    if (this.mounted !== mounted) return
    if (this.host) this.host.ready()
    else this.hostReadyDue = mounted
  }

  /**
   * Loads the host API. What the host posts meanwhile is held and read first, in order (up to the
   * bridge's own limit of a second's messages; a flood beyond it would be dropped there too), and a
   * `ready` that fell due meanwhile is sent when the bridge is there.
   */
  private connectHost(origin: ReturnType<typeof parseOrigin>): void {
    const early: MessageEvent[] = []
    const hold = (event: MessageEvent): void => {
      if (early.length < EARLY_HOST_MESSAGES) early.push(event)
    }
    window.addEventListener('message', hold)
    Promise.all([import('./host-api'), import('./exercise-storage'), import('./shell-port')])
      .then(([{ createHostBridge }, { onExerciseCheck }, { createShellPort }]) => {
        window.removeEventListener('message', hold)
        const port = createShellPort({
          shown: () => this.mounted,
          remountWith: (state) => {
            if (!this.mounted) return
            this.mounted.state = state
            this.remount()
            this.urlWriter.schedule()
          },
          switchLanguage: (lang) => this.switchLanguage(lang),
        })
        const host = createHostBridge({ port, origin, early })
        this.host = host
        onExerciseCheck((report) => host.exercise(report))
        const due = this.hostReadyDue
        this.hostReadyDue = null
        if (due) this.hostReady(due)
      })
      .catch((error: unknown) => {
        window.removeEventListener('message', hold)
        console.warn('host API failed to load', error)
      })
  }

  /**
   * The shell's part of the toolbar: presets, share, fullscreen, the side panel, and (embedded) the link out
   * (src/app/shell-tools.ts). It loads after the first frame; the promise resolves once it is in place.
   */
  private async buildShellTools(mounted: Mounted): Promise<void> {
    await afterFirstFrame()
    if (this.mounted !== mounted) return
    const { buildShellTools } = await import('./shell-tools')
    if (this.mounted !== mounted) return
    const tools = buildShellTools({
      sceneId: mounted.entry.id,
      instance: mounted.instance,
      t: this.t,
      lang: this.lang,
      embed: this.embed,
      panelOpen: () => this.panelOpen(),
      toggleShare: () => this.toggleShare(),
      toggleFullscreen: () => this.toggleFullscreen(),
      togglePanel: () => this.togglePanel(),
      appAddress: () => this.appAddress(),
    })
    mounted.frame.shellTools.replaceChildren(...tools)
  }

  /** The share dialog (src/app/share-dialog.ts), loaded on first use. */
  private toggleShare(): void {
    const mounted = this.mounted
    if (!mounted) return
    import('./share-dialog')
      .then(({ toggleShareDialog }) =>
        toggleShareDialog({
          lang: this.lang,
          title: mounted.entry.meta.title[this.lang],
          address: () => new URL(this.appAddress(), location.href).href,
        }),
      )
      .catch((error: unknown) => console.warn('share dialog failed to load', error))
  }

  /** The full app at this scene's current state: the same address without embed=1. */
  private appAddress(): string {
    this.urlWriter.flush()
    const route = parseRoute(location.hash, location.search)
    route.shellParams.delete('embed')
    const search = new URLSearchParams(location.search)
    search.delete('embed')
    const query = search.toString()
    return `${location.pathname}${query ? `?${query}` : ''}${formatRoute(route.path, route.sceneParams, route.shellParams)}`
  }

  /** Lecture: the side panel is open unless collapsed (c). Embedded: the drawer is closed unless opened. */
  private panelOpen(): boolean {
    const root = document.documentElement
    return this.embed ? root.classList.contains('drawer-open') : !root.classList.contains('side-collapsed')
  }

  private togglePanel(open = !this.panelOpen()): void {
    const root = document.documentElement
    if (this.embed) root.classList.toggle('drawer-open', open)
    else root.classList.toggle('side-collapsed', !open)
    this.main.querySelector('.tool-panel')?.setAttribute('aria-expanded', String(open))
    this.renderer?.requestRender()
  }

  private readonly flushBeforeLink = (event: MouseEvent): void => {
    const link = (event.target as Element | null)?.closest?.('a[href^="#"]')
    if (link) this.urlWriter.flush()
  }

  /** `invalidAtStart`: shell parameters the address had wrong when the scene was opened (exercise, seed). */
  private async mountExercises(mounted: Mounted, invalidAtStart: readonly string[] = []): Promise<void> {
    this.exercisePanel = null
    let definitions: readonly ExerciseDefinition[] | null
    let mountExercisePanel: typeof import('./exercise-mount').mountExercisePanel
    try {
      // After the scene's first frame: the exercises are read after the view is seen.
      await afterFirstFrame()
      if (this.mounted !== mounted) return
      const mount = await import('./exercise-mount')
      definitions = await mount.loadExercises(mounted.entry.id)
      mountExercisePanel = mount.mountExercisePanel
    } catch (error) {
      console.warn('exercises failed to load', error)
      return
    }
    if (this.mounted !== mounted || !definitions) return
    this.exercisePanel = mountExercisePanel({
      sceneId: mounted.entry.id,
      frame: mounted.frame,
      definitions,
      lang: this.lang,
      t: this.t,
      embed: this.embed,
      invalidAtStart,
      notify: (message) => this.notify(message),
      replaceAddress: (url) => this.replaceAddress(url),
      openPanel: () => this.togglePanel(true),
    })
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

  /** The scene to mount again when the WebGL context comes back. */
  private suspended: Mounted | null = null

  private suspendForContextLoss(): void {
    const mounted = this.mounted
    if (!mounted) return
    this.urlWriter.flush()
    this.unmount()
    this.suspended = mounted
  }

  private resumeAfterContextLoss(): void {
    const suspended = this.suspended
    this.suspended = null
    // Navigated elsewhere meanwhile: that route is shown already.
    if (!suspended || this.mounted || parseRoute(location.hash).path !== suspended.entry.id) return
    this.mount(suspended.entry, suspended.definition, suspended.state)
  }

  /** Disposes the scene and mounts it again from its current state. */
  private remount(): void {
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

  /**
   * The URL follows the state: a reload or a shared link restores the same view. Called through
   * the url writer (at most every 150 ms while reports keep coming, and always the last one).
   */
  private writeUrl(): void {
    const mounted = this.mounted
    if (!mounted) return
    // The address changed behind the shell's back (a link, a typed address, Back) and its hashchange
    // has not been handled yet: that address wins, and a report of the old state must not overwrite it.
    if (this.shownAddress && location.href !== this.shownAddress) return
    const route = parseRoute(location.hash, location.search)
    if (route.path !== mounted.entry.id) return
    let sceneParams: URLSearchParams
    try {
      sceneParams = mounted.definition.encode(mounted.state)
    } catch (error) {
      console.error('state encoding failed', error)
      return
    }
    const hash = formatRoute(mounted.entry.id, sceneParams, route.shellParams)
    if (hash !== location.hash) this.replaceAddress(hash)
    this.host?.stateChanged()
  }

  /** The shell's one way to rewrite the address in place (no new history entry). */
  private replaceAddress(url: string): void {
    history.replaceState(history.state, '', url)
    this.shownAddress = location.href
  }

  // ----- the page -----

  private renderChrome(): void {
    document.documentElement.lang = this.lang
    const languageButton = button('', () => this.switchLanguage(), {
      'aria-label': this.t('switchLanguageLabel'),
      class: 'language-switch',
      lang: this.lang === 'pl' ? 'en' : 'pl',
    })
    languageButton.append(
      el('span', { className: 'label-long', text: this.t('switchLanguage') }),
      el('span', { className: 'label-short', text: this.t('switchLanguageShort') }),
    )
    const lectureButton = button(this.t('lectureMode'), () => this.toggleLectureMode(), {
      'aria-label': this.t('lectureModeLabel'),
      'aria-pressed': String(document.documentElement.classList.contains('lecture')),
      class: 'lecture-toggle',
    })
    const helpButton = button('?', () => this.toggleHelp(), {
      'aria-label': this.t('help'),
      class: 'help-toggle',
    })
    const home = el('a', { className: 'app-title', text: this.t('appTitle'), attrs: { href: '#/' } })
    const nav = el(
      'nav',
      { className: 'scene-nav', attrs: { 'aria-label': this.t('home'), id: 'scene-nav' } },
      SCENES.map((scene) => el('a', { text: scene.meta.title[this.lang], attrs: { href: `#/${scene.id}` } })),
    )
    // On a phone the list of scenes folds into a menu.
    const menuButton = button(
      '☰',
      () => {
        const open = this.chrome.classList.toggle('menu-open')
        menuButton.setAttribute('aria-expanded', String(open))
      },
      {
        class: 'menu-toggle',
        'aria-label': this.t('menu'),
        'aria-controls': 'scene-nav',
        'aria-expanded': 'false',
      },
    )
    nav.addEventListener('click', () => {
      this.chrome.classList.remove('menu-open')
      menuButton.setAttribute('aria-expanded', 'false')
    })
    const sceneTitle = el('span', {
      className: 'chrome-scene-title',
      text: this.mounted ? this.mounted.entry.meta.title[this.lang] : '',
    })
    this.chrome.replaceChildren(
      menuButton,
      home,
      sceneTitle,
      nav,
      el('div', { className: 'chrome-actions' }, [lectureButton, languageButton, helpButton]),
    )
    this.markCurrentNav()
  }

  private markCurrentNav(): void {
    const path = parseRoute(location.hash).path
    for (const link of this.chrome.querySelectorAll<HTMLAnchorElement>('.scene-nav a')) {
      if (link.getAttribute('href') === `#/${path}`) link.setAttribute('aria-current', 'page')
      else link.removeAttribute('aria-current')
    }
  }

  /** The home page (src/app/home.ts), loaded when it is shown. */
  private renderHome(): void {
    document.title = `${this.t('appTitle')} · ${this.t('appSubtitle')}`
    this.chrome.querySelector('.chrome-scene-title')?.replaceChildren()
    document.body.dataset.scene = 'home'
    this.markCurrentNav()
    this.main.replaceChildren()
    const ticket = this.navigation
    const lang = this.lang
    import('./home')
      .then(({ createHome }) => {
        // Navigated on, or the language switched, meanwhile: that showing wins.
        if (ticket !== this.navigation || lang !== this.lang || this.mounted) return
        this.main.replaceChildren(createHome(this.t, this.lang))
        document.body.dataset.ready = 'true'
      })
      .catch((error: unknown) => {
        console.warn('home page failed to load', error)
        this.main.replaceChildren(this.messageCard(this.t('sceneFailed')))
      })
  }

  private messageCard(text: string): HTMLElement {
    return el('div', { className: 'message-card', attrs: { role: 'alert' } }, [
      el('p', { text }),
      el('a', { text: this.t('backHome'), attrs: { href: '#/' } }),
    ])
  }

  notify(message: string): void {
    const item = el('div', { className: 'notice' }, [
      el('span', { text: message }),
      button('×', () => item.remove(), { 'aria-label': this.t('dismiss') }),
    ])
    this.notices.append(item)
  }

  private clearNotices(): void {
    this.notices.replaceChildren()
  }

  private showContextLost(lost: boolean): void {
    this.overlay.textContent = lost ? this.t('contextLost') : ''
    this.overlay.hidden = !lost
  }

  // ----- language, lecture mode, help, keyboard -----

  /** Language switches in order: each waits for the one before and for its language's text. */
  private switching: Promise<void> = Promise.resolve()

  /** `to`: the language the host asked for; without it, the other one (as it is when the switch's turn comes). */
  private switchLanguage(to?: Lang): void {
    this.switching = this.switching
      .then(async () => {
        const next = to ?? (this.lang === 'pl' ? 'en' : 'pl')
        if (next === this.lang) return
        await loadLanguage(next)
        this.applyLanguage(next)
      })
      .catch((error: unknown) => console.error('language switch failed', error))
  }

  private applyLanguage(lang: Lang): void {
    this.lang = lang
    this.t = translator(shellStrings, this.lang)
    rememberLang(this.lang, safeStorage())
    const route = parseRoute(location.hash, location.search)
    if (route.shellParams.has('lang')) {
      route.shellParams.set('lang', this.lang)
      const search = new URLSearchParams(location.search)
      search.delete('lang')
      const query = search.toString()
      this.replaceAddress(
        `${location.pathname}${query ? `?${query}` : ''}${formatRoute(route.path, route.sceneParams, route.shellParams)}`,
      )
    }
    this.renderChrome()
    if (this.helpDialog) {
      this.toggleHelp()
      this.toggleHelp()
    }
    if (this.mounted) this.remount()
    else if (parseRoute(location.hash).path === '') this.renderHome()
  }

  private toggleLectureMode(): void {
    const on = document.documentElement.classList.toggle('lecture')
    this.chrome.querySelector('.lecture-toggle')?.setAttribute('aria-pressed', String(on))
    if (on && !document.fullscreenElement) void document.documentElement.requestFullscreen?.().catch(() => {})
    if (!on && document.fullscreenElement) void document.exitFullscreen().catch(() => {})
    this.renderer?.requestRender()
  }

  private toggleFullscreen(): void {
    if (document.fullscreenElement) void document.exitFullscreen().catch(() => {})
    else void document.documentElement.requestFullscreen?.().catch(() => {})
  }

  /** The help dialog (src/app/help-dialog.ts), loaded on first use. */
  private toggleHelp(): void {
    if (this.helpDialog) {
      this.helpDialog.remove()
      this.helpDialog = null
      return
    }
    // Pressed again while it loads: it does not open.
    if (this.helpOpening) {
      this.helpOpening = null
      return
    }
    const opening = (this.helpOpening = {})
    import('./help-dialog')
      .then(({ createHelpDialog }) => {
        // Closed again while the module loaded: this opening is void.
        if (this.helpOpening !== opening || this.helpDialog) return
        this.helpOpening = null
        const dialog = createHelpDialog({
          t: this.t,
          lang: this.lang,
          instance: this.mounted?.instance ?? null,
          mounted: Boolean(this.mounted),
          close: () => this.toggleHelp(),
        })
        // The dialog opens at its top, with focus on the dialog itself (its heading and the general keys in view).
        dialog.tabIndex = -1
        document.body.append(dialog)
        this.helpDialog = dialog
        dialog.scrollTop = 0
        dialog.focus({ preventScroll: true })
      })
      .catch((error: unknown) => console.warn('help failed to load', error))
  }

  private readonly handleKey = (event: KeyboardEvent): void => {
    if (event.ctrlKey || event.metaKey || event.altKey) return
    const target = event.target as HTMLElement | null
    const typing = target?.closest('input, textarea, select, [contenteditable="true"]')
    if (event.key === 'Escape' && this.helpDialog) {
      this.toggleHelp()
      return
    }
    if (typing) {
      // Esc leaves the field (its value stays as committed) and gives the keys back to the scene.
      if (event.key === 'Escape') {
        ;(target as HTMLElement).blur()
        this.main.querySelector<HTMLElement>('.frame-views .view, .view')?.focus({ preventScroll: true })
        event.preventDefault()
      }
      return
    }
    const instance = this.mounted?.instance
    if (instance?.onKey?.(event)) {
      event.preventDefault()
      return
    }
    const onButton = target?.closest('button, a, summary')
    switch (event.key) {
      case ' ':
        if (onButton || !instance?.togglePlay) return
        instance.togglePlay()
        break
      case 'ArrowLeft':
      case 'ArrowRight':
        if (!instance?.step) return
        instance.step(event.key === 'ArrowLeft' ? -1 : 1)
        break
      case 'f':
        this.toggleFullscreen()
        break
      case 'c':
        if (!this.mounted) return
        this.togglePanel()
        break
      case 'l':
        this.switchLanguage()
        break
      case 's':
        this.toggleShare()
        break
      case '?':
        this.toggleHelp()
        break
      case ']':
      case '[': {
        // Tour hook 3/3: the next / previous scene in the lecture's order (not inside the tour: its path is no scene).
        const path = parseRoute(location.hash).path
        const index = path === '' ? -1 : SCENES.findIndex((scene) => scene.id === path)
        const target = SCENES[index + (event.key === ']' ? 1 : -1)]
        if ((index < 0 && path !== '') || !target) return
        const { shellParams } = parseRoute(location.hash, location.search)
        shellParams.delete('exercise')
        shellParams.delete('seed')
        this.urlWriter.flush()
        location.hash = formatRoute(target.id, new URLSearchParams(), shellParams)
        break
      }
      default:
        if (/^[1-9]$/.test(event.key) && instance?.applyPreset && instance.presets) {
          const index = Number(event.key) - 1
          if (index >= instance.presets.length) return
          instance.applyPreset(index)
          break
        }
        return
    }
    event.preventDefault()
  }

  private installTestHook(): void {
    window.animationLab = {
      get scene() {
        return document.body.dataset.scene ?? ''
      },
      inspect: () => this.mounted?.instance?.inspect() ?? null,
      memory: () => {
        const info = this.renderer?.three.info
        return {
          geometries: info?.memory.geometries ?? 0,
          textures: info?.memory.textures ?? 0,
          programs: info?.programs?.length ?? 0,
        }
      },
      framesRendered: () => this.renderer?.framesRendered ?? 0,
      viewsDrawn: () => this.renderer?.viewsDrawn ?? 0,
      drawn: () => ({ ...(this.renderer?.lastFrame ?? { calls: 0, triangles: 0, lines: 0, points: 0 }) }),
      cameras: () =>
        (this.renderer?.saveCameras() ?? []).map((saved) => [
          ...((saved as { position?: number[] })?.position ?? []),
        ]),
      loseContext: () => {
        if (!this.loseContextExtension) return false
        this.loseContextExtension.loseContext()
        return true
      },
      restoreContext: () => {
        if (!this.loseContextExtension) return false
        this.loseContextExtension.restoreContext()
        return true
      },
      renderNow: () => this.renderer?.renderNow(),
      exercise: () => this.exercisePanel?.inspect() ?? null,
      firstFrameAt: () => this.renderer?.firstFrameAt ?? 0,
      gl: () => this.renderer?.three.getContext() ?? null,
    }
  }
}

/** Host messages held while the host API loads: as many as its bridge reads in a second (LIMITS.perSecond). */
const EARLY_HOST_MESSAGES = 200

function safeStorage(): Storage | null {
  try {
    return window.localStorage
  } catch {
    return null
  }
}
