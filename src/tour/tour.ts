/**
 * The lecture as one guided path (issue 12): `#/tour/N` shows step N (src/tour/steps.ts) in the lecture
 * presentation, with a band above the scene (never over a view) holding a thin progress bar, the counter
 * "N / total", the step's title and sentences, and, for an erratum, the slide's value beside the correct one.
 *
 * Keys (a presenter's remote sends PageDown / PageUp, some `b` or `.`):
 * PageDown or n: next · PageUp or p: previous · Home / End: first / last · g: the overview, grouped by the
 * lecture's sections (Esc closes it) · b or .: blank the screen, any key brings it back · s: the presenter
 * view in a second window (src/tour/presenter.ts). With nothing focused (a remote that sends arrows or space),
 * → ↓ and space go on, ← ↑ go back; a focused view or control keeps its own meaning for them. In the overview the
 * arrows move through the steps, Home / End to the first / last, Enter opens one.
 *
 * The hash follows the step, so a reload or a shared link returns to it.
 *
 * An own path (issue 25, src/tour/path.ts): `#/tour/N?path=<id>,<id>,…&note=…` plays the named steps in that
 * order, N being the position in the path, with the lecturer's own notes; every address of the walk keeps the
 * path. The overview's "Own path…" edits one (src/tour/path-editor.ts). An unknown id is dropped and named in
 * the shell's notice for bad addresses; a path with no known step plays the built-in tour, with the notice.
 *
 * How it plugs into the shell (src/app/shell.ts, three small hooks):
 * - `route(route, lang)` for every route once the tour is loaded: a tour route becomes the step's scene
 *   route (the scene's own parameters), null for the presenter page (then `renderPage(main, lang)`);
 *   any other route is returned unchanged and the tour tidies itself away;
 * - `decorate(page, lang)` after a scene is mounted: the band goes into the scene page, above the frame.
 * A step of the same scene as the one shown is mounted afresh from the step's parameters, as any
 * navigation does (the shell disposes the old instance); the band's text fades in unless the person
 * prefers reduced motion.
 */
import { translator, type Lang, type Translate } from '../ui/i18n'
import { formatRoute, parseRoute, type Route } from '../app/route'
import { decodePathParams, encodePathParams, playedSteps, type OwnPath, type PlayedStep } from './path'
import { createPathEditor, stepCount } from './path-editor'
import { button, el } from '../ui/dom'
import {
  createPresenterView,
  createStepChannel,
  erratumParts,
  type PresenterView,
  type StepChannel,
} from './presenter'
import { SECTIONS, SECTION_ORDER, STEPS } from './steps'
import { strings, type TourKey } from './strings'
import './tour.css'

export interface Tour {
  /** The scene route of a tour route; null for the tour's own page (the presenter view); other routes as they are. */
  route(route: Route, lang: Lang): Route | null
  /** Renders the tour's own page (the presenter view) into the shell's main element. */
  renderPage(main: HTMLElement, lang: Lang): void
  /** Adds the tour's band to a mounted scene page (a no-op outside the tour). */
  decorate(page: HTMLElement, lang: Lang): void
}

/** `tour` → 1, `tour/7` → 7, anything else under tour/ → NaN; not a tour path → null. */
export function tourStepNumber(path: string): number | null {
  if (path === 'tour') return 1
  if (!path.startsWith('tour/')) return null
  const text = path.slice('tour/'.length)
  return /^\d{1,4}$/.test(text) ? Number(text) : Number.NaN
}

/** A path's own parameters as one string ('' for the built-in tour): what the windows compare. */
function pathKey(path: OwnPath | null): string {
  return path ? encodePathParams(path, new URLSearchParams()).toString() : ''
}

export function clampStep(n: number, total = STEPS.length): number {
  if (!Number.isFinite(n)) return 1
  return Math.min(total, Math.max(1, Math.round(n)))
}

const PRESENTER_WINDOW = 'animation-lab-presenter'

export function createTour(): Tour {
  const root = document.documentElement
  /** The step shown, 1-based; null outside the tour. */
  let current: number | null = null
  let presenter = false
  let lang: Lang = 'en'
  let addedLecture = false
  let channel: StepChannel | null = null
  let overview: HTMLElement | null = null
  let blank: HTMLElement | null = null
  let presenterView: PresenterView | null = null
  let returnFocus: HTMLElement | null = null
  /** The own path playing (null: the built-in tour), and the steps it plays. */
  let path: OwnPath | null = null
  let played: readonly PlayedStep[] = playedSteps(null)
  /** The path last edited in the overview, kept while the tour is open. */
  let draft: OwnPath | null = null
  let editing = false

  const t: Translate<TourKey> = (key, vars) => translator(strings, lang)(key, vars)

  /** The address of step n of a path in this window (the presenter window keeps presenter=1). */
  function hashFor(n: number, of: OwnPath | null = path, asPresenter = presenter): string {
    const shellParams = parseRoute(location.hash, location.search).shellParams
    shellParams.delete('exercise')
    shellParams.delete('seed')
    const own = new URLSearchParams()
    if (asPresenter) own.set('presenter', '1')
    if (of) encodePathParams(of, own)
    return formatRoute(`tour/${n}`, own, shellParams)
  }

  /** Plays a path from its first step (null: the built-in tour), and tells the other windows. */
  function play(next: OwnPath | null): void {
    closeOverview()
    const chosen = next && next.length > 0 ? next : null
    channel?.announce(1, pathKey(chosen))
    const hash = hashFor(1, chosen)
    if (location.hash !== hash) location.hash = hash
  }

  /** Another window moved to step n of its path: the same path moves here, another one is taken up first. */
  function follow(n: number, otherPath: string | undefined): void {
    if (otherPath === undefined || otherPath === pathKey(path)) {
      go(n, false)
      return
    }
    if (current === null) return
    closeOverview()
    const { path: taken } = decodePathParams(new URLSearchParams(otherPath))
    location.hash = hashFor(n, taken)
  }

  /** Moves this window to step n; `tell` the other windows when the move is this window's own. */
  function go(n: number, tell = true): void {
    if (current === null) return
    const target = clampStep(n, played.length)
    closeOverview()
    if (tell) channel?.announce(target, pathKey(path))
    if (target === current) return
    location.hash = hashFor(target)
  }

  function enter(n: number, route: Route): void {
    const first = current === null
    current = n
    presenter = route.sceneParams.get('presenter') === '1'
    root.classList.add('tour')
    root.classList.toggle('tour-presenter-page', presenter)
    if (!presenter) {
      presenterView?.dispose()
      presenterView = null
    }
    if (!presenter && !root.classList.contains('lecture')) {
      root.classList.add('lecture')
      addedLecture = true
    }
    if (first) {
      channel = createStepChannel((other, otherPath) => follow(other, otherPath))
      window.addEventListener('keydown', onKey, { capture: true })
    }
  }

  function leave(): void {
    if (current === null) return
    current = null
    closeOverview()
    unblank()
    presenterView?.dispose()
    presenterView = null
    channel?.close()
    channel = null
    window.removeEventListener('keydown', onKey, { capture: true })
    root.classList.remove('tour', 'tour-presenter-page')
    if (addedLecture) root.classList.remove('lecture')
    addedLecture = false
  }

  // ----- the band over the scene -----

  function band(n: number): HTMLElement {
    const { step, note } = played[n - 1]
    const total = played.length
    const bar = el('div', { className: 'tour-progress-bar' })
    bar.style.width = `${(100 * n) / total}%`
    const progress = el(
      'div',
      {
        className: 'tour-progress',
        attrs: {
          role: 'progressbar',
          'aria-valuemin': '1',
          'aria-valuemax': String(total),
          'aria-valuenow': String(n),
          'aria-label': t('counter', { n, total: total }),
        },
      },
      [bar],
    )
    const text = el('div', { className: 'tour-text' }, [
      el('h2', { className: 'tour-title', text: step.title[lang] }),
      el('p', { className: 'tour-sentences', text: step.text[lang].join(' ') }),
    ])
    if (step.erratum) text.append(el('p', { className: 'tour-erratum' }, erratumParts(step, lang)))
    if (note?.place === 'screen')
      text.append(
        el('p', { className: 'tour-own-note' }, [
          el('span', { className: 'tour-own-note-label', text: `${t('ownNote')}: ` }),
          el('span', { className: 'tour-own-note-text', text: note.text }),
        ]),
      )
    const previous = button('‹', () => go((current ?? 1) - 1), {
      class: 'tour-previous',
      'aria-label': t('previous'),
      title: t('previous'),
    })
    previous.disabled = n <= 1
    const next = button('›', () => go((current ?? 1) + 1), {
      class: 'tour-next',
      'aria-label': t('next'),
      title: t('next'),
    })
    next.disabled = n >= total
    const nav = el('div', { className: 'tour-nav' }, [
      previous,
      el('span', {
        className: 'tour-counter',
        text: `${n} / ${total}`,
        attrs: { 'aria-label': t('counter', { n, total: total }) },
      }),
      next,
      button('☰', () => openOverview(), {
        class: 'tour-overview-button',
        'aria-label': t('overview'),
        title: t('overview'),
      }),
      button(t('presenterButton'), () => openPresenter(), {
        class: 'tour-presenter-button',
        'aria-label': t('presenter'),
        title: t('presenter'),
      }),
    ])
    return el(
      'div',
      { className: 'tour-band', attrs: { role: 'region', 'aria-label': t('tour'), 'data-step': String(n) } },
      [progress, el('div', { className: 'tour-band-body' }, [text, nav])],
    )
  }

  /**
   * Scrolls the part of the panel a step's text cites into view once the scene is ready (its panel loads after the
   * first frame): only its own scroll box moves (block 'nearest' inside the panel), never the page.
   */
  function revealWhenReady(page: HTMLElement, selector: string, n: number): void {
    const reveal = (): boolean => {
      if (current !== n || !page.isConnected) return true
      if (document.body.dataset.ready !== 'true') return false
      page.querySelector(selector)?.scrollIntoView({ block: 'start', inline: 'nearest' })
      window.scrollTo(0, 0) // the page itself stays put: only the panel's scroll box moves
      return true
    }
    if (reveal()) return
    const observer = new MutationObserver(() => {
      if (reveal()) observer.disconnect()
    })
    observer.observe(document.body, { attributes: true, attributeFilter: ['data-ready'] })
  }

  // ----- the overview (g) -----

  function openOverview(): void {
    if (current === null || overview) return
    returnFocus = document.activeElement as HTMLElement | null
    const closeButton = button(t('close'), () => closeOverview(), { class: 'tour-overview-close' })
    const editButton = button(t('pathEdit'), () => setEditing(!editing), {
      class: 'tour-path-toggle',
      'aria-pressed': String(editing),
    })
    overview = el(
      'div',
      {
        className: 'tour-overview',
        attrs: { role: 'dialog', 'aria-modal': 'true', 'aria-labelledby': 'tour-overview-title' },
      },
      [
        el('div', { className: 'tour-overview-head' }, [
          el('h2', { text: t('overviewTitle'), attrs: { id: 'tour-overview-title' } }),
          el('div', { className: 'tour-overview-head-buttons' }, [editButton, closeButton]),
        ]),
        el('div', { className: 'tour-overview-body' }),
        el('p', { className: 'tour-overview-keys hint', text: t('overviewKeys') }),
      ],
    )
    document.body.append(overview)
    fillOverview()
    const here = overview.querySelector<HTMLElement>('[aria-current="step"], .tour-path-pick') ?? closeButton
    here.focus()
  }

  /** The overview's body: the steps to jump to, or (editing) the steps to pick beside the path being edited. */
  function fillOverview(): void {
    const body = overview?.querySelector('.tour-overview-body')
    if (!overview || !body) return
    overview.classList.toggle('tour-overview-editing', editing)
    overview.querySelector('.tour-path-toggle')?.setAttribute('aria-pressed', String(editing))
    if (editing) {
      const editor = createPathEditor({
        lang,
        initial: draft ?? path ?? [],
        hashFor: (of) => hashFor(1, of.length > 0 ? of : null, false),
        play,
        changed: (of) => (draft = of),
      })
      body.replaceChildren(editor.picker, editor.panel)
      return
    }
    const entry = (index: number, at: number): HTMLElement =>
      el('li', {}, [
        button(`${at}. ${STEPS[index].title[lang]}`, () => go(at), {
          class: 'tour-overview-step',
          'data-step': String(at),
          ...(at === current ? { 'aria-current': 'step' } : {}),
        }),
      ])
    const groups = path
      ? [
          el('section', { className: 'tour-overview-section' }, [
            el('h3', { text: `${t('pathTitle')} · ${stepCount(played.length, lang)}` }),
            el(
              'ol',
              {},
              played.map(({ step }, at) => entry(STEPS.indexOf(step), at + 1)),
            ),
          ]),
        ]
      : SECTION_ORDER.map((section) =>
          el('section', { className: 'tour-overview-section' }, [
            el('h3', { text: SECTIONS[section].title[lang] }),
            el(
              'ol',
              {},
              STEPS.flatMap((step, index) => (step.section === section ? [entry(index, index + 1)] : [])),
            ),
          ]),
        )
    body.replaceChildren(el('div', { className: 'tour-overview-groups' }, groups))
  }

  function setEditing(on: boolean): void {
    editing = on
    fillOverview()
    overview?.querySelector<HTMLElement>(on ? '.tour-path-pick' : '.tour-path-toggle')?.focus()
  }

  /** Arrows move through the overview's steps in reading order; Home / End go to the first / last. */
  function moveInOverview(key: string): boolean {
    if (!overview) return false
    const steps = [...overview.querySelectorAll<HTMLElement>('.tour-overview-step')]
    const at = steps.indexOf(document.activeElement as HTMLElement)
    if (at < 0 && document.activeElement?.closest('.tour-overview-body')) return false
    const to =
      key === 'ArrowDown' || key === 'ArrowRight'
        ? Math.min(at + 1, steps.length - 1)
        : key === 'ArrowUp' || key === 'ArrowLeft'
          ? Math.max(at - 1, 0)
          : key === 'Home'
            ? 0
            : key === 'End'
              ? steps.length - 1
              : null
    if (to === null) return false
    steps[to]?.focus()
    return true
  }

  function closeOverview(): void {
    if (!overview) return
    overview.remove()
    overview = null
    editing = false // the next overview opens as the list to jump in; the draft stays
    if (returnFocus?.isConnected) returnFocus.focus()
    returnFocus = null
  }

  // ----- the blank screen (b) -----

  function blankScreen(): void {
    if (blank) return
    blank = el('div', { className: 'tour-blank', attrs: { role: 'status' } }, [
      el('span', { className: 'visually-hidden', text: t('blanked') }),
    ])
    blank.addEventListener('click', unblank)
    document.body.append(blank)
  }

  function unblank(): void {
    blank?.remove()
    blank = null
  }

  // ----- the presenter window (s) -----

  function openPresenter(): void {
    if (current === null || presenter) return
    const own = encodePathParams(path ?? [], new URLSearchParams({ presenter: '1' }))
    const shellParams = parseRoute(location.hash, location.search).shellParams
    shellParams.set('lang', lang)
    const address = `${location.pathname}${location.search}${formatRoute(`tour/${current}`, own, shellParams)}`
    window.open(address, PRESENTER_WINDOW, 'popup,width=1100,height=720')
  }

  // ----- keys -----

  function onKey(event: KeyboardEvent): void {
    if (current === null || event.ctrlKey || event.metaKey || event.altKey) return
    const consume = (): void => {
      event.preventDefault()
      event.stopPropagation()
    }
    if (blank) {
      unblank()
      consume()
      return
    }
    if (overview) {
      // Inside the path editor's fields, the keys are the field's (a note may hold a "g"); Esc still closes.
      const inField = (event.target as HTMLElement | null)?.closest?.('input, textarea, select')
      if (inField && event.key !== 'Escape') return
      if (event.key === 'Escape' || event.key === 'g') {
        closeOverview()
        consume()
      } else if (moveInOverview(event.key)) consume()
      return
    }
    const target = event.target as HTMLElement | null
    if (target?.closest?.('input, textarea, select, [contenteditable="true"]')) return
    // A remote that sends arrows or space (issue 26, defect 5) moves the tour when nothing on the page has the
    // focus; a focused view or control keeps them (a scene's ← → and space, a button's space).
    const nothingFocused = !target || target === document.body || target === document.documentElement
    switch (event.key) {
      case 'PageDown':
      case 'n':
        go(current + 1)
        break
      case 'PageUp':
      case 'p':
        go(current - 1)
        break
      case 'ArrowRight':
      case 'ArrowDown':
      case ' ':
        if (!nothingFocused) return
        go(current + 1)
        break
      case 'ArrowLeft':
      case 'ArrowUp':
        if (!nothingFocused) return
        go(current - 1)
        break
      case 'Home':
        go(1)
        break
      case 'End':
        go(played.length)
        break
      case 'g':
        openOverview()
        break
      case 'b':
      case '.':
        blankScreen()
        break
      case 's':
        if (presenter) return
        openPresenter()
        break
      case 'l': {
        // The presenter page is the tour's own: it changes language through its address.
        if (!presenter) return
        const route = parseRoute(location.hash, location.search)
        route.shellParams.set('lang', lang === 'pl' ? 'en' : 'pl')
        location.hash = formatRoute(
          `tour/${current}`,
          encodePathParams(path ?? [], route.sceneParams),
          route.shellParams,
        )
        break
      }
      default:
        return
    }
    consume()
  }

  return {
    route(route, nextLang) {
      lang = nextLang
      const asked = tourStepNumber(route.path)
      if (asked === null) {
        leave()
        return route
      }
      // An own path: unknown ids are dropped, and a path with none known is none (the built-in tour).
      const decoded = decodePathParams(route.sceneParams)
      path = decoded.path
      played = playedSteps(path)
      const n = clampStep(asked, played.length)
      enter(n, route)
      // A step out of range or malformed shows the nearest one (the first for a malformed one), the
      // address says which, and the shell's notice names the address, as for a scene's bad parameters;
      // the same notice names a path's bad ids. An over-long address gets the shell's "too long" notice instead.
      if (n !== asked || decoded.invalid.length > 0) history.replaceState(history.state, '', hashFor(n))
      if (presenter) return null
      const { step } = played[n - 1]
      return {
        path: step.scene,
        sceneParams: new URLSearchParams(step.params),
        shellParams: route.shellParams,
        tooLong: route.tooLong,
        invalidShell: [
          ...route.invalidShell,
          ...(n !== asked && !route.tooLong ? [route.path.slice(0, 30)] : []),
          ...decoded.invalid,
        ],
      }
    },

    renderPage(main, nextLang) {
      lang = nextLang
      if (current === null) return
      if (!presenterView?.element.isConnected) {
        presenterView?.dispose()
        presenterView = createPresenterView({ go: (n) => go(n) })
        main.replaceChildren(presenterView.element)
      }
      presenterView.show(current, lang, played)
      document.title = `${t('presenterTitle')} · ${current} / ${played.length}`
      document.querySelector('.chrome-scene-title')?.replaceChildren(t('presenterTitle'))
      document.body.dataset.scene = 'tour-presenter'
      document.body.dataset.ready = 'true'
    },

    decorate(page, nextLang) {
      lang = nextLang
      if (current === null || presenter) return
      closeOverview()
      const { step } = played[current - 1]
      page.querySelector('.tour-band')?.remove()
      page.insertBefore(band(current), page.querySelector('.scene-root'))
      document.title = `${current} / ${played.length} · ${step.title[lang]}`
      if (step.show) revealWhenReady(page, step.show, current)
    },
  }
}
