/**
 * Language and presentation: the language switch (l, the header's button, the host's `lang`), the embed
 * and lecture modes, fullscreen (f) and the side panel (c).
 */
import { isLang, loadLanguage, preferLanguage, rememberLang, type Lang } from '../ui/i18n'
import { parseRoute, type Route } from './route'
import type { ShellView } from './shell-context'

/** What switching the language or the presentation asks of the shell. */
export interface PresentationShell {
  readonly view: ShellView
  /** The shell's language and translator become `lang`'s. */
  setLanguage(lang: Lang): void
  setEmbed(embed: boolean): void
  renderChrome(): void
  /** The page again in the new language: the header, an open help dialog, the scene or the home page. */
  redrawInLanguage(): void
  /** Rewrites the address in place. */
  replaceAddress(url: string): void
  /** This address with the page query's `name` moved into the hash, set to `value`. */
  addressWith(name: string, value: string): string
  showLectureMode(on: boolean): void
}

export class Presentation {
  /** Language switches in order: each waits for the one before and for its language's text. */
  private switching: Promise<void> = Promise.resolve()

  constructor(private readonly shell: PresentationShell) {}

  /** `to`: the language the host asked for; without it, the other one (as it is when the switch's turn comes). */
  switchLanguage(to?: Lang): void {
    this.switching = this.switching
      .then(async () => {
        const next = to ?? (this.shell.view.lang === 'pl' ? 'en' : 'pl')
        if (next === this.shell.view.lang) return
        await loadLanguage(next)
        preferLanguage(next) // the scenes opened from now on fetch this language's text with their code
        this.applyLanguage(next)
      })
      .catch((error: unknown) => console.error('language switch failed', error))
  }

  private applyLanguage(lang: Lang): void {
    const { shell } = this
    shell.setLanguage(lang)
    rememberLang(lang, safeStorage())
    if (parseRoute(location.hash, location.search).shellParams.has('lang'))
      shell.replaceAddress(shell.addressWith('lang', lang))
    shell.redrawInLanguage()
  }

  /** A link may change the language or embed mode without reloading the page. */
  applyShellParams(route: Route): void {
    const embed = route.shellParams.get('embed') === '1'
    this.shell.setEmbed(embed)
    document.documentElement.classList.toggle('embed', embed)
    const lang = route.shellParams.get('lang')
    if (isLang(lang) && lang !== this.shell.view.lang) {
      this.shell.setLanguage(lang)
      this.shell.renderChrome() // the scene is mounted afresh next, in this language
    }
  }

  toggleLectureMode(): void {
    const on = document.documentElement.classList.toggle('lecture')
    this.shell.showLectureMode(on)
    if (on && !document.fullscreenElement) void document.documentElement.requestFullscreen?.().catch(() => {})
    if (!on && document.fullscreenElement) void document.exitFullscreen().catch(() => {})
    this.shell.view.renderer?.requestRender()
  }

  toggleFullscreen(): void {
    if (document.fullscreenElement) void document.exitFullscreen().catch(() => {})
    else void document.documentElement.requestFullscreen?.().catch(() => {})
  }

  /** Lecture: the side panel is open unless collapsed (c). Embedded: the drawer is closed unless opened. */
  panelOpen(): boolean {
    const root = document.documentElement
    return this.shell.view.embed
      ? root.classList.contains('drawer-open')
      : !root.classList.contains('side-collapsed')
  }

  togglePanel(open = !this.panelOpen()): void {
    const root = document.documentElement
    if (this.shell.view.embed) root.classList.toggle('drawer-open', open)
    else root.classList.toggle('side-collapsed', !open)
    this.shell.view.main.querySelector('.tool-panel')?.setAttribute('aria-expanded', String(open))
    this.shell.view.renderer?.requestRender()
  }
}

export function safeStorage(): Storage | null {
  try {
    return window.localStorage
  } catch {
    return null
  }
}
