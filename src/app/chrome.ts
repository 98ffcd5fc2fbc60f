/**
 * The chrome: the header (the app's title, the scene's title, the list of scenes, lecture mode, the language
 * switch, help), the notices under it, and the message card a page shows when it cannot show itself. The
 * scene's toolbar is the shell's too: src/app/scene-additions.ts adds it after the first frame.
 */
import { SCENES } from './registry'
import { parseRoute } from './route'
import type { ShellView } from './shell-context'
import { button, el } from '../ui/dom'

/** What the header's buttons do. */
export interface ChromeActions {
  switchLanguage(): void
  toggleLectureMode(): void
  toggleHelp(): void
}

export class Chrome {
  readonly header = el('header', { className: 'chrome' })
  readonly notices = el('div', { className: 'notices', attrs: { role: 'status', 'aria-live': 'polite' } })

  constructor(
    private readonly view: ShellView,
    private readonly actions: ChromeActions,
  ) {}

  /** The header in the current language (again after each switch). */
  render(): void {
    const { lang, t, mounted } = this.view
    document.documentElement.lang = lang
    // The name begins with the word shown (WCAG 2.5.3, label in name), in the page's language; the word itself is
    // the other language's, and says so.
    const other = lang === 'pl' ? 'en' : 'pl'
    const languageButton = button('', () => this.actions.switchLanguage(), {
      'aria-label': t('switchLanguageLabel'),
      class: 'language-switch',
    })
    languageButton.append(
      el('span', { className: 'label-long', text: t('switchLanguage'), attrs: { lang: other } }),
      el('span', { className: 'label-short', text: t('switchLanguageShort'), attrs: { lang: other } }),
    )
    const lectureButton = button(t('lectureMode'), () => this.actions.toggleLectureMode(), {
      'aria-label': t('lectureModeLabel'),
      'aria-pressed': String(document.documentElement.classList.contains('lecture')),
      class: 'lecture-toggle',
    })
    const helpButton = button('?', () => this.actions.toggleHelp(), {
      'aria-label': t('help'),
      class: 'help-toggle',
    })
    const home = el('a', { className: 'app-title', text: t('appTitle'), attrs: { href: '#/' } })
    const nav = el(
      'nav',
      { className: 'scene-nav', attrs: { 'aria-label': t('home'), id: 'scene-nav' } },
      SCENES.map((scene) => el('a', { text: scene.meta.title[lang], attrs: { href: `#/${scene.id}` } })),
    )
    // On a phone the list of scenes folds into a menu.
    const menuButton = button(
      '☰',
      () => {
        const open = this.header.classList.toggle('menu-open')
        menuButton.setAttribute('aria-expanded', String(open))
      },
      {
        class: 'menu-toggle',
        'aria-label': t('menu'),
        'aria-controls': 'scene-nav',
        'aria-expanded': 'false',
      },
    )
    nav.addEventListener('click', () => {
      this.header.classList.remove('menu-open')
      menuButton.setAttribute('aria-expanded', 'false')
    })
    const sceneTitle = el('span', {
      className: 'chrome-scene-title',
      text: mounted ? mounted.entry.meta.title[lang] : '',
    })
    this.header.replaceChildren(
      menuButton,
      home,
      sceneTitle,
      nav,
      el('div', { className: 'chrome-actions' }, [lectureButton, languageButton, helpButton]),
    )
    this.markCurrentNav()
  }

  /** The list of scenes marks the one the address shows. */
  markCurrentNav(): void {
    const path = parseRoute(location.hash).path
    for (const link of this.header.querySelectorAll<HTMLAnchorElement>('.scene-nav a')) {
      if (link.getAttribute('href') === `#/${path}`) link.setAttribute('aria-current', 'page')
      else link.removeAttribute('aria-current')
    }
  }

  /** The scene's title in the header ('' on a page that is no scene). */
  showSceneTitle(title: string): void {
    this.header.querySelector('.chrome-scene-title')?.replaceChildren(...(title ? [title] : []))
  }

  /** Shows `pressed` on the lecture-mode button. */
  showLectureMode(pressed: boolean): void {
    this.header.querySelector('.lecture-toggle')?.setAttribute('aria-pressed', String(pressed))
  }

  /** A short message under the header (as text), until the person dismisses it or the route changes. */
  notify(message: string): void {
    const item = el('div', { className: 'notice' }, [
      el('span', { text: message }),
      button('×', () => item.remove(), { 'aria-label': this.view.t('dismiss') }),
    ])
    this.notices.append(item)
  }

  clearNotices(): void {
    this.notices.replaceChildren()
  }

  /** What a page shows where it cannot show itself: the reason and the way home. */
  messageCard(text: string): HTMLElement {
    return el('div', { className: 'message-card', attrs: { role: 'alert' } }, [
      el('p', { text }),
      el('a', { text: this.view.t('backHome'), attrs: { href: '#/' } }),
    ])
  }
}
