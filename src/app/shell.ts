/**
 * The page around the scenes: chrome (title, language switch, lecture mode, help), the home
 * page, notices, the context-lost overlay, keyboard shortcuts, and the scene lifecycle.
 *
 * The shell keeps each scene's current state. It mounts a scene from the URL, writes the
 * state back to the URL whenever the scene reports a change, and re-mounts the scene from that
 * state on a language switch or a restored WebGL context.
 */
import { chooseLang, isLang, rememberLang, translator, type Lang, type Translate } from './i18n'
import { findScene, SCENES, type SceneEntry } from './registry'
import type { SharedRenderer } from './renderer'
import { formatRoute, parseRoute, type Route } from './route'
import type { SceneDefinition, SceneInstance } from './scene'
import { shellStrings, type ShellKey } from './strings'
import { el, button } from '../ui/controls'
import { thumbnails } from './thumbnails'
import type { ExercisePanel, ExerciseSelection } from './exercise-panel'
import { MAX_SEED, type ExerciseDefinition } from './exercise'

/** Each scene's exercises, loaded with the scene (src/scenes/<id>/exercises.ts). */
const exerciseModules = import.meta.glob<{ exercises: readonly ExerciseDefinition[] }>(
  '../scenes/*/exercises.ts',
)

interface Mounted {
  entry: SceneEntry
  definition: SceneDefinition<unknown>
  state: unknown
  instance: SceneInstance | null
  root: HTMLElement
}

export interface TestHook {
  scene: string
  inspect(): unknown
  memory(): { geometries: number; textures: number; programs: number }
  framesRendered(): number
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
  private exercisePanel: ExercisePanel | null = null
  private loseContextExtension: WEBGL_lose_context | null = null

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

    window.addEventListener('hashchange', () => void this.showRoute())
    window.addEventListener('keydown', this.handleKey)
    this.installTestHook()
    this.renderChrome()
    void this.showRoute()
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
          renderer.onContextLost(() => this.showContextLost(true))
          renderer.onContextRestored(() => {
            this.showContextLost(false)
            this.remount()
          })
          this.loseContextExtension = renderer.three.getContext().getExtension('WEBGL_lose_context')
        }
        return renderer
      })
    return this.rendererPromise
  }

  private async showRoute(): Promise<void> {
    const route = parseRoute(location.hash, location.search)
    const ticket = ++this.navigation
    this.applyShellParams(route)
    this.unmount()
    this.clearNotices()
    if (route.tooLong) this.notify(this.t('addressTooLong'))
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

  private mount(
    entry: SceneEntry,
    definition: SceneDefinition<unknown>,
    state: unknown,
    route?: Route,
  ): void {
    const title = this.t(`${entry.id}.title` as ShellKey)
    document.title = `${title} · ${this.t('appTitle')}`
    const root = el('div', { className: `scene-root scene-${entry.id}` })
    const page = el('section', { className: 'scene-page', attrs: { 'aria-labelledby': 'scene-title' } }, [
      el('h1', { className: 'scene-title', text: title, attrs: { id: 'scene-title' } }),
      root,
    ])
    this.main.replaceChildren(page)
    document.body.dataset.scene = entry.id
    const mounted: Mounted = { entry, definition, state, instance: null, root }
    this.mounted = mounted
    if (!this.renderer) {
      root.append(this.messageCard(this.t('noWebgl')))
      return
    }
    try {
      mounted.instance = definition.mount(
        {
          root,
          lang: this.lang,
          renderer: this.renderer,
          embed: this.embed,
          reducedMotion: this.reducedMotion,
          stateChanged: (next) => {
            if (this.mounted !== mounted) return
            mounted.state = next
            this.writeUrl()
          },
          notify: (message) => this.notify(message),
        },
        state,
      )
      document.body.dataset.ready = 'true'
    } catch (error) {
      // An error, not a warning: a scene that cannot mount is a bug, and the tests must see it.
      console.error('scene failed to mount', error)
      root.replaceChildren(this.messageCard(this.t('sceneFailed')))
      document.body.dataset.ready = 'error'
    }
    if (route) this.writeUrl()
    void this.mountExercises(mounted, page)
  }

  private async mountExercises(mounted: Mounted, page: HTMLElement): Promise<void> {
    this.exercisePanel = null
    const load = exerciseModules[`../scenes/${mounted.entry.id}/exercises.ts`]
    if (!load) return
    // The panel and the exercises load with the scene, not with the home page.
    let definitions: readonly ExerciseDefinition[]
    let createExercisePanel: typeof import('./exercise-panel').createExercisePanel
    try {
      const [module, panelModule] = await Promise.all([load(), import('./exercise-panel')])
      definitions = module.exercises
      createExercisePanel = panelModule.createExercisePanel
    } catch (error) {
      console.warn('exercises failed to load', error)
      return
    }
    if (this.mounted !== mounted || definitions.length === 0) return
    const route = parseRoute(location.hash, location.search)
    const exercise = Number(route.shellParams.get('exercise'))
    const seed = Number(route.shellParams.get('seed'))
    const selection: ExerciseSelection = {
      exercise:
        Number.isInteger(exercise) && exercise >= 1 && exercise <= definitions.length ? exercise : null,
      seed: Number.isInteger(seed) && seed >= 1 && seed <= MAX_SEED ? seed : 1,
    }
    const panel = createExercisePanel({
      sceneId: mounted.entry.id,
      lang: this.lang,
      definitions,
      selection,
      onSelect: (next) => {
        const current = parseRoute(location.hash, location.search)
        if (next.exercise === null) {
          current.shellParams.delete('exercise')
          current.shellParams.delete('seed')
        } else {
          current.shellParams.set('exercise', String(next.exercise))
          current.shellParams.set('seed', String(next.seed))
        }
        history.replaceState(
          history.state,
          '',
          formatRoute(current.path, current.sceneParams, current.shellParams),
        )
      },
    })
    this.exercisePanel = panel
    page.append(panel.element)
  }

  private unmount(): void {
    const mounted = this.mounted
    this.mounted = null
    delete document.body.dataset.ready
    delete document.body.dataset.scene
    if (mounted?.instance) {
      try {
        mounted.instance.dispose()
      } catch (error) {
        console.error('scene failed to dispose', error)
      }
    }
  }

  /** Disposes the scene and mounts it again from its current state. */
  private remount(): void {
    const mounted = this.mounted
    if (!mounted) return
    this.unmount()
    this.mount(mounted.entry, mounted.definition, mounted.state)
  }

  /**
   * The URL follows the state: a reload or a shared link restores the same view. Browsers
   * throttle history.replaceState, so scenes report drags and animation at a bounded rate
   * (docs/scenes.md); each report is written at once, so a reload never loses the last one.
   */
  private writeUrl(): void {
    const mounted = this.mounted
    if (!mounted) return
    const route = parseRoute(location.hash, location.search)
    // The person has navigated elsewhere meanwhile: that address wins.
    if (route.path !== mounted.entry.id) return
    let sceneParams: URLSearchParams
    try {
      sceneParams = mounted.definition.encode(mounted.state)
    } catch (error) {
      console.error('state encoding failed', error)
      return
    }
    const hash = formatRoute(mounted.entry.id, sceneParams, route.shellParams)
    if (hash !== location.hash) history.replaceState(history.state, '', hash)
  }

  // ----- the page -----

  private renderChrome(): void {
    document.documentElement.lang = this.lang
    const languageButton = button(this.t('switchLanguage'), () => this.switchLanguage(), {
      'aria-label': this.t('switchLanguageLabel'),
      class: 'language-switch',
      lang: this.lang === 'pl' ? 'en' : 'pl',
    })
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
      { className: 'scene-nav', attrs: { 'aria-label': this.t('home') } },
      SCENES.map((scene) =>
        el('a', { text: this.t(`${scene.id}.title` as ShellKey), attrs: { href: `#/${scene.id}` } }),
      ),
    )
    this.chrome.replaceChildren(
      home,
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

  private renderHome(): void {
    document.title = `${this.t('appTitle')} · ${this.t('appSubtitle')}`
    document.body.dataset.scene = 'home'
    const part = (name: SceneEntry['part'], heading: ShellKey): HTMLElement =>
      el('section', { className: 'home-part' }, [
        el('h2', { text: this.t(heading) }),
        el(
          'ul',
          { className: 'scene-cards' },
          SCENES.filter((s) => s.part === name).map((scene) =>
            el('li', {}, [
              el('a', { className: 'scene-card', attrs: { href: `#/${scene.id}` } }, [
                el('img', { attrs: { src: thumbnails[scene.id], alt: '', width: '160', height: '100' } }),
                el('span', { className: 'scene-card-title', text: this.t(`${scene.id}.title` as ShellKey) }),
                el('span', {
                  className: 'scene-card-summary',
                  text: this.t(`${scene.id}.summary` as ShellKey),
                }),
              ]),
            ]),
          ),
        ),
      ])
    this.main.replaceChildren(
      el('div', { className: 'home' }, [
        el('h1', { text: this.t('appTitle') }),
        el('p', { className: 'home-subtitle', text: this.t('appSubtitle') }),
        part('errors', 'partErrors'),
        part('orientation', 'partOrientation'),
      ]),
    )
    document.body.dataset.ready = 'true'
    this.markCurrentNav()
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

  private switchLanguage(): void {
    this.lang = this.lang === 'pl' ? 'en' : 'pl'
    this.t = translator(shellStrings, this.lang)
    rememberLang(this.lang, safeStorage())
    const route = parseRoute(location.hash, location.search)
    if (route.shellParams.has('lang')) {
      route.shellParams.set('lang', this.lang)
      const search = new URLSearchParams(location.search)
      search.delete('lang')
      const query = search.toString()
      history.replaceState(
        history.state,
        '',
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

  private toggleHelp(): void {
    if (this.helpDialog) {
      this.helpDialog.remove()
      this.helpDialog = null
      return
    }
    const t = this.t
    const rows: [string, string][] = [
      [t('keySpace'), t('keyPlay')],
      ['← →', t('keyStep')],
      ['1–9', t('keyPresets')],
      ['f', t('keyFullscreen')],
      ['l', t('keyLanguage')],
      ['?', t('keyHelp')],
      ['Esc', t('keyEscape')],
    ]
    const instance = this.mounted?.instance
    for (const shortcut of instance?.shortcuts ?? []) rows.push([shortcut.key, shortcut.label])
    const table = el(
      'dl',
      { className: 'shortcut-list' },
      rows.flatMap(([key, label]) => [el('dt', {}, [el('kbd', { text: key })]), el('dd', { text: label })]),
    )
    const presets = instance?.presets?.length
      ? [
          el('h3', { text: t('presetsOfScene') }),
          el(
            'ol',
            { className: 'preset-list' },
            instance.presets.slice(0, 9).map((p) => el('li', { text: p })),
          ),
        ]
      : []
    const closeButton = button(t('close'), () => this.toggleHelp())
    const dialog = el(
      'div',
      {
        className: 'help-dialog',
        attrs: { role: 'dialog', 'aria-modal': 'true', 'aria-labelledby': 'help-title' },
      },
      [el('h2', { text: t('helpTitle'), attrs: { id: 'help-title' } }), table, ...presets, closeButton],
    )
    document.body.append(dialog)
    this.helpDialog = dialog
    closeButton.focus()
  }

  private readonly handleKey = (event: KeyboardEvent): void => {
    if (event.ctrlKey || event.metaKey || event.altKey) return
    const target = event.target as HTMLElement | null
    const typing = target?.closest('input, textarea, select, [contenteditable="true"]')
    if (event.key === 'Escape' && this.helpDialog) {
      this.toggleHelp()
      return
    }
    if (typing) return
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
      case 'l':
        this.switchLanguage()
        break
      case '?':
        this.toggleHelp()
        break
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

function safeStorage(): Storage | null {
  try {
    return window.localStorage
  } catch {
    return null
  }
}
