/**
 * The router: which page the address names (home, a scene, a page of the tour), the address written back as
 * the scene's state changes, and Back and Forward.
 *
 * The router reads the address, decodes the scene's state and asks the shell to mount it; scenes report their
 * changes to the shell, and the address follows through one throttled writer (src/app/url-writer.ts).
 */
import type { Chrome } from './chrome'
import { isLang, loadLanguage } from '../ui/i18n'
import { findScene, SCENES, type SceneEntry } from './registry'
import { formatRoute, parseRoute, type Route } from './route'
import { registeredRouteHook, type RouteHook } from './route-hook'
import type { SceneDefinition } from './scene'
import type { ShellView } from './shell-context'
import { createUrlWriter } from './url-writer'
import { el } from '../ui/dom'

/** What the router asks of the shell. */
export interface RouterShell {
  readonly view: ShellView
  readonly chrome: Chrome
  /** A link may change the language or the embed mode without reloading the page. */
  applyShellParams(route: Route): void
  mount(entry: SceneEntry, definition: SceneDefinition<unknown>, state: unknown, route: Route): void
  unmount(): void
  /** The renderer, loaded with the first scene. */
  loadRenderer(): Promise<unknown>
  /** A new route is being shown (a scene put aside for a lost context is not coming back). */
  routeChanged(): void
  /** The address was written from the scene's state (the host hears of it). */
  stateWritten(): void
}

export class Router {
  /** The one writer of the address: scenes report every change, the URL follows at most every 150 ms. */
  readonly urlWriter = createUrlWriter(() => this.writeUrl())
  /** The route hook (the tour), once a route it claims has loaded it. */
  hook: RouteHook | null = null
  /** The address the page shows (after the router's own replaceState writes too). */
  private shownAddress = ''
  /** Each showing's ticket: a showing that is overtaken by a newer one stops where it is. */
  private navigation = 0

  constructor(private readonly shell: RouterShell) {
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
    // Before a link inside the app changes the address, and before the page goes, the last report lands.
    document.addEventListener(
      'click',
      (event) => {
        if ((event.target as Element | null)?.closest?.('a[href^="#"]')) this.urlWriter.flush()
      },
      { capture: true },
    )
    window.addEventListener('pagehide', () => this.urlWriter.flush())
  }

  /** `fresh`: mount the scene anew even where the route hook's step could go in place (Reset). */
  async showRoute(options: { fresh?: boolean } = {}): Promise<void> {
    const { shell } = this
    this.shownAddress = location.href
    shell.routeChanged()
    let route = parseRoute(location.hash, location.search)
    const ticket = ++this.navigation
    // A link may name another language: its text first.
    const linkLang = route.shellParams.get('lang')
    await loadLanguage(isLang(linkLang) ? linkLang : shell.view.lang)
    if (ticket !== this.navigation) return
    // The route hook (src/app/route-hook.ts): #/tour/N becomes step N's scene route; the presenter view is the tour's page.
    const registration = registeredRouteHook()
    if (registration && (this.hook || registration.claims(route))) {
      this.hook ??= await registration.load()
      if (ticket !== this.navigation) return
      const next = this.hook.route(route, shell.view.lang)
      if (!next) {
        shell.unmount()
        shell.chrome.clearNotices()
        this.hook.renderPage(shell.view.main, shell.view.lang)
        return
      }
      route = next
      if (!options.fresh && this.applyInPlace(route)) return
    }
    shell.applyShellParams(route)
    shell.unmount()
    shell.chrome.clearNotices()
    const t = shell.view.t
    if (route.tooLong) shell.chrome.notify(t('addressTooLong'))
    // exercise and seed are reported with the exercises, which know how many there are.
    const invalidShell = route.invalidShell.filter((name) => name !== 'exercise' && name !== 'seed')
    if (invalidShell.length > 0) shell.chrome.notify(t('invalidParams', { names: invalidShell.join(', ') }))
    if (route.path === '') return this.showHome()
    const entry = findScene(route.path)
    if (!entry) {
      shell.chrome.notify(t('unknownRoute', { route: route.path.slice(0, 60) }))
      return this.showHome()
    }
    shell.view.main.replaceChildren(el('p', { className: 'loading', text: t('loading') }))
    let definition: SceneDefinition<unknown>
    try {
      const [module] = await Promise.all([entry.load(), shell.loadRenderer()])
      definition = module.default
      // The scene's module is evaluated: its text in this language (src/ui/i18n.ts), before mount.
      await loadLanguage(shell.view.lang)
    } catch (error) {
      console.warn('scene failed to load', error)
      if (ticket === this.navigation)
        shell.view.main.replaceChildren(shell.chrome.messageCard(t('sceneFailed')))
      return
    }
    if (ticket !== this.navigation) return // the user navigated on meanwhile
    shell.mount(entry, definition, this.decodeState(definition, route.sceneParams), route)
  }

  private decodeState(definition: SceneDefinition<unknown>, params: URLSearchParams): unknown {
    const { chrome, view } = this.shell
    try {
      const decoded = definition.decode(params)
      if (decoded.invalid.length > 0) {
        chrome.notify(
          view.t('invalidParams', { names: decoded.invalid.map((n) => n.slice(0, 30)).join(', ') }),
        )
      }
      return decoded.state
    } catch (error) {
      console.error('state decoding failed', error)
      chrome.notify(view.t('invalidParams', { names: [...params.keys()].join(', ').slice(0, 80) }))
      return definition.defaults()
    }
  }

  /** The route hook's step of the scene already shown goes to its setState (if it has one) instead of a new mount. */
  private applyInPlace(route: Route): boolean {
    const { view } = this.shell
    const mounted = view.mounted
    const lang = route.shellParams.get('lang')
    if (
      !mounted?.instance?.setState ||
      mounted.entry.id !== route.path ||
      (isLang(lang) && lang !== view.lang)
    )
      return false
    const decoded = mounted.definition.decode(route.sceneParams)
    mounted.state = decoded.state
    mounted.instance.setState(decoded.state, { animate: !view.reducedMotion })
    const page = mounted.root.closest<HTMLElement>('.scene-page')
    if (page) this.hook?.decorate(page, view.lang)
    return true
  }

  /** The home page (src/app/home.ts), loaded when it is shown. */
  showHome(): void {
    const { chrome, view } = this.shell
    document.title = `${view.t('appTitle')} · ${view.t('appSubtitle')}`
    chrome.showSceneTitle('')
    document.body.dataset.scene = 'home'
    chrome.markCurrentNav()
    view.main.replaceChildren()
    const ticket = this.navigation
    const lang = view.lang
    import('./home')
      .then(({ createHome }) => {
        // Navigated on, or the language switched, meanwhile: that showing wins.
        if (ticket !== this.navigation || lang !== view.lang || view.mounted) return
        view.main.replaceChildren(createHome(view.t, view.lang))
        document.body.dataset.ready = 'true'
      })
      .catch((error: unknown) => {
        console.warn('home page failed to load', error)
        view.main.replaceChildren(chrome.messageCard(view.t('sceneFailed')))
      })
  }

  /**
   * The URL follows the state: a reload or a shared link restores the same view. Called through
   * the url writer (at most every 150 ms while reports keep coming, and always the last one).
   */
  writeUrl(): void {
    const mounted = this.shell.view.mounted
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
    this.shell.stateWritten()
  }

  /** The one way to rewrite the address in place (no new history entry). */
  replaceAddress(url: string): void {
    history.replaceState(history.state, '', url)
    this.shownAddress = location.href
  }

  /** This address with a parameter of the page query moved into the hash's, or dropped (`value` null). */
  addressWith(name: string, value: string | null): string {
    const route = parseRoute(location.hash, location.search)
    if (value === null) route.shellParams.delete(name)
    else route.shellParams.set(name, value)
    const search = new URLSearchParams(location.search)
    search.delete(name)
    const query = search.toString()
    return `${location.pathname}${query ? `?${query}` : ''}${formatRoute(route.path, route.sceneParams, route.shellParams)}`
  }

  /** The full app at this scene's current state: the same address without embed=1. */
  appAddress(): string {
    this.urlWriter.flush()
    return this.addressWith('embed', null)
  }

  /**
   * Reset (PhET's "reset all"): the shown scene at its defaults, with its cameras and playing as a fresh mount
   * has them. A scene's address becomes the scene's bare address, a new history entry that Back undoes; a tour
   * step, or an address that is already the bare one, is shown afresh.
   */
  resetScene(): void {
    const mounted = this.shell.view.mounted
    if (!mounted) return
    this.urlWriter.flush()
    const route = parseRoute(location.hash, location.search)
    if (route.path === mounted.entry.id) {
      const hash = formatRoute(route.path, new URLSearchParams(), route.shellParams)
      if (hash !== location.hash) {
        location.hash = hash
        return
      }
    }
    this.shownAddress = ''
    void this.showRoute({ fresh: true })
  }

  /** `]` and `[`: the next / previous scene in the lecture's order (not inside the tour: its path is no scene). */
  goToNeighbour(direction: 1 | -1): boolean {
    const path = parseRoute(location.hash).path
    const index = path === '' ? -1 : SCENES.findIndex((scene) => scene.id === path)
    const target = SCENES[index + direction]
    if ((index < 0 && path !== '') || !target) return false
    const { shellParams } = parseRoute(location.hash, location.search)
    shellParams.delete('exercise')
    shellParams.delete('seed')
    this.urlWriter.flush()
    location.hash = formatRoute(target.id, new URLSearchParams(), shellParams)
    return true
  }
}
