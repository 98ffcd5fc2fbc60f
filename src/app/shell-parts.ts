/**
 * The shell's parts, made and wired to each other: the router, the chrome, the dialogs, language and
 * presentation, the host link, context loss, what is added to a scene after its first frame, and the key
 * map's view of them all. The shell (src/app/shell.ts) keeps what is shown and runs the scene's lifecycle;
 * each part asks it only through `ShellCore` and `SceneLifecycle`.
 */
import { Chrome } from './chrome'
import { ContextLoss } from './context-loss'
import { Dialogs } from './dialogs'
import { HostLink } from './host-link'
import { translator, type Lang, type Translate } from '../ui/i18n'
import { reportKeyClashes, type KeyContext } from './key-map'
import { Presentation } from './language'
import type { SceneEntry } from './registry'
import { parseRoute, type Route } from './route'
import { Router } from './router'
import type { SceneDefinition } from './scene'
import type { AdditionsShell } from './scene-additions'
import type { ShellView, ShownScene } from './shell-context'
import { shellStrings, type ShellKey } from './strings'

/** The shell as its parts change it. */
export interface ShellCore extends ShellView {
  lang: Lang
  t: Translate<ShellKey>
  embed: boolean
  mounted: ShownScene | null
  /** Disposes the scene and mounts it again from its current state. */
  remount(): void
  loadRenderer(): Promise<unknown>
}

/** The scene's lifecycle, which the shell keeps to itself. */
export interface SceneLifecycle {
  mount(entry: SceneEntry, definition: SceneDefinition<unknown>, state: unknown, route?: Route): void
  unmount(): void
}

export interface ShellParts {
  readonly chrome: Chrome
  readonly router: Router
  readonly dialogs: Dialogs
  readonly presentation: Presentation
  readonly host: HostLink
  readonly contextLoss: ContextLoss
  readonly additions: AdditionsShell
  readonly keys: KeyContext
}

export function createShellParts(shell: ShellCore, lifecycle: SceneLifecycle): ShellParts {
  const presentation: Presentation = new Presentation({
    view: shell,
    setLanguage: (lang) => {
      shell.lang = lang
      shell.t = translator(shellStrings, lang)
    },
    setEmbed: (embed) => (shell.embed = embed),
    renderChrome: () => chrome.render(),
    redrawInLanguage: () => {
      chrome.render()
      dialogs.refreshHelp()
      if (shell.mounted) shell.remount()
      else if (parseRoute(location.hash).path === '') router.showHome()
    },
    replaceAddress: (url) => router.replaceAddress(url),
    addressWith: (name, value) => router.addressWith(name, value),
    showLectureMode: (on) => chrome.showLectureMode(on),
  })
  const chrome = new Chrome(shell, {
    switchLanguage: () => presentation.switchLanguage(),
    toggleLectureMode: () => presentation.toggleLectureMode(),
    toggleHelp: () => dialogs.toggleHelp(),
  })
  const router: Router = new Router({
    view: shell,
    chrome,
    applyShellParams: (route) => presentation.applyShellParams(route),
    mount: (entry, definition, state, route) => {
      lifecycle.mount(entry, definition, state, route)
      reportKeyClashes(entry.id, shell.mounted?.instance)
    },
    unmount: () => lifecycle.unmount(),
    loadRenderer: () => shell.loadRenderer(),
    routeChanged: () => contextLoss.forget(),
    stateWritten: () => host.stateChanged(),
  })
  const dialogs = new Dialogs(shell, () => router.appAddress())
  const host = new HostLink({
    shown: () => shell.mounted,
    remountWith: (state) => {
      const mounted = shell.mounted
      if (!mounted) return
      mounted.state = state
      // In place where the scene can take it (no frame lost to a new mount under a flood of `set`s).
      if (!mounted.running?.replaceState(state)) shell.remount()
      router.urlWriter.schedule()
    },
    switchLanguage: (lang) => presentation.switchLanguage(lang),
  })
  const contextLoss: ContextLoss = new ContextLoss({
    view: shell,
    putAside: () => {
      router.urlWriter.flush()
      lifecycle.unmount()
    },
    mountAgain: (scene) => lifecycle.mount(scene.entry, scene.definition, scene.state),
  })
  const additions: AdditionsShell = {
    view: shell,
    panelOpen: () => presentation.panelOpen(),
    toggleShare: () => dialogs.toggleShare(),
    toggleExport: () => dialogs.toggleExport(),
    toggleFullscreen: () => presentation.toggleFullscreen(),
    togglePanel: (open) => presentation.togglePanel(open),
    resetScene: () => router.resetScene(),
    appAddress: () => router.appAddress(),
    notify: (message) => chrome.notify(message),
    replaceAddress: (url) => router.replaceAddress(url),
  }
  const keys: KeyContext = {
    instance: () => shell.mounted?.instance ?? null,
    scene: () => Boolean(shell.mounted),
    closeDialog: () => dialogs.closeHelp(),
    leaveField: (field) => {
      field.blur()
      shell.main.querySelector<HTMLElement>('.frame-views .view, .view')?.focus({ preventScroll: true })
    },
    actions: {
      fullscreen: () => presentation.toggleFullscreen(),
      panel: () => presentation.togglePanel(),
      language: () => presentation.switchLanguage(),
      share: () => dialogs.toggleShare(),
      exportDialog: () => dialogs.toggleExport(),
      help: () => dialogs.toggleHelp(),
      neighbour: (direction) => router.goToNeighbour(direction),
    },
  }
  return { chrome, router, dialogs, presentation, host, contextLoss, additions, keys }
}
