/**
 * The one layout every scene is built in (issue: one scene frame, four presentations).
 *
 * The shell builds the frame and hands its regions to the scene (SceneContext.frame); the scene fills
 * them and never places anything itself:
 *
 * - `views`: the 3D views (and a scene's other figure-like content, e.g. the quaternion algebra), each
 *   in a cell made by `addView()`: the `.view` element the renderer draws, and a caption band under it;
 * - `toolbar`: the scene's own play / step buttons; the shell adds presets, fullscreen, the panel switch
 *   and, embedded, "open in Animation Lab";
 * - `readouts` and `controls`: the side panel;
 * - `notes`: notes on the slides' errata, derivations, pseudocode, plots;
 * - `exercise`: the shell's exercise panel.
 *
 * How the regions are shown is CSS (src/styles.css, "scene frame"), by presentation:
 * - page (default): views with the side panel beside them, notes below, the exercise last;
 * - lecture (html.lecture): the whole viewport and no scrolling; the views fill what the side panel
 *   leaves (`c` collapses it), and controls, notes and the exercise are tabs of that panel;
 * - embed (html.embed): the views and the toolbar fill the frame; the panel is a drawer;
 * - phone (narrow screens): the views first, at most 60% of the height, then the rest.
 *
 * Where the views fill a box (lecture, embed, phone), `fitGrid` chooses the columns and rows that give
 * each view the largest square, for any number of views and any aspect ratio.
 */
import { el } from './dom'
import { icon } from './icons'

type FrameTab = 'controls' | 'notes' | 'exercise'

export interface ViewCell {
  /** The cell: the view and its caption band. */
  readonly cell: HTMLElement
  /** The element the renderer draws into (class `view`); it takes the pointer and the keyboard. */
  readonly view: HTMLElement
  /** The caption band under the view (never over it): text only, empty bands take no room. */
  readonly band: HTMLElement
}

export interface ViewOptions {
  /** The view's accessible name. */
  label: string
  /** More classes for the view element (the scene's own CSS hooks). */
  className?: string
  /** 'application' where the view takes keys of its own (orbiting with the arrows); default 'img'. */
  role?: 'img' | 'application'
}

export interface SceneFrame {
  readonly element: HTMLElement
  readonly views: HTMLElement
  readonly toolbar: HTMLElement
  /** The shell's part of the toolbar (presets, fullscreen, the panel switch, the link out). */
  readonly shellTools: HTMLElement
  readonly readouts: HTMLElement
  readonly controls: HTMLElement
  readonly notes: HTMLElement
  readonly exercise: HTMLElement
  /** A view cell, appended to `views`. */
  addView(options: ViewOptions): ViewCell
  /** Opens a tab of the side panel (lecture, embed); in the page presentation every region is shown. */
  showTab(tab: FrameTab): void
  dispose(): void
}

/** A view cell without a frame (for a scene's second figure inside another region). */
export function createViewCell(options: ViewOptions): ViewCell {
  const view = el('div', {
    className: `view ${options.className ?? ''}`.trim(),
    attrs: { tabindex: '0', role: options.role ?? 'img', 'aria-label': options.label },
  })
  const band = el('div', { className: 'view-band' })
  const cell = el('figure', { className: 'view-cell' }, [view, band])
  return { cell, view, band }
}

/**
 * The grid for `count` cells in a width × height box: the columns (and rows) that give each cell the
 * largest square, min(cell width, cell height). On a tie the squarer cell wins.
 */
export function fitGrid(count: number, width: number, height: number): { columns: number; rows: number } {
  let best = { columns: 1, rows: Math.max(1, count), score: -1, empty: Infinity, squareness: 0 }
  for (let columns = 1; columns <= Math.max(1, count); columns++) {
    const rows = Math.ceil(count / columns)
    const cellWidth = width / columns
    const cellHeight = height / rows
    const score = Math.min(cellWidth, cellHeight)
    const empty = columns * rows - count
    const squareness = score / Math.max(cellWidth, cellHeight)
    // Within TIE of the best square, a grid with fewer empty cells wins (2 × 2 over 3 + 1 for four
    // views: the empty cells are wasted room), then the squarer cell.
    const tie = Math.abs(score - best.score) <= GRID_TIE * Math.max(score, best.score)
    const better =
      (!tie && score > best.score) ||
      (tie && (empty < best.empty || (empty === best.empty && squareness > best.squareness)))
    if (better) best = { columns, rows, score, empty, squareness }
  }
  return { columns: best.columns, rows: best.rows }
}

/** Squares within 3% of each other count as equal: nobody sees 3%, everybody sees an empty cell. */
const GRID_TIE = 0.03

export interface FrameLabels {
  tabs: Record<FrameTab, string>
  panel: string
}

export function createSceneFrame(sceneId: string, labels: FrameLabels): SceneFrame {
  const views = el('div', { className: 'frame-views' })
  const toolbar = el('div', { className: 'toolbar-scene' })
  const shellTools = el('div', { className: 'toolbar-shell' })
  const toolbarRow = el('div', { className: 'frame-toolbar', attrs: { role: 'toolbar' } }, [
    toolbar,
    shellTools,
  ])
  const readouts = el('div', { className: 'frame-readouts readouts' })
  const controls = el('div', { className: 'frame-controls' })
  const side = el('div', { className: 'frame-side panel', attrs: { id: `${sceneId}-side` } }, [
    readouts,
    controls,
  ])
  const notes = el('div', { className: 'frame-notes', attrs: { id: `${sceneId}-notes` } })
  const exercise = el('div', { className: 'frame-exercise', attrs: { id: `${sceneId}-exercise` } })
  const regions: Record<FrameTab, HTMLElement> = { controls: side, notes, exercise }
  const tabButtons = (Object.keys(regions) as FrameTab[]).map((tab) => {
    const tabButton = el(
      'button',
      {
        className: `frame-tab frame-tab-${tab}`,
        attrs: {
          type: 'button',
          role: 'tab',
          'aria-controls': regions[tab].id,
          'data-tab': tab,
          title: labels.tabs[tab],
        },
      },
      [icon(tab), el('span', { className: 'frame-tab-label', text: labels.tabs[tab] })],
    )
    tabButton.addEventListener('click', () => showTab(tab))
    return tabButton
  })
  const tabs = el(
    'div',
    { className: 'frame-tabs', attrs: { role: 'tablist', 'aria-label': labels.panel } },
    tabButtons,
  )
  const panel = el('div', { className: 'frame-panel', attrs: { id: `${sceneId}-panel` } }, [
    tabs,
    side,
    notes,
    exercise,
  ])
  const element = el('div', { className: 'scene-frame', attrs: { 'data-tab': 'controls' } }, [
    views,
    toolbarRow,
    panel,
  ])

  function showTab(tab: FrameTab): void {
    element.dataset.tab = tab
    for (const tabButton of tabButtons)
      tabButton.setAttribute('aria-selected', String(tabButton.dataset.tab === tab))
    fitTabs()
  }

  // The tabs keep one row (lecture, embed): the labels where they all fit (at 20 px, "Sterowanie Uwagi
  // Ćwiczenie" takes 351 px), else the icons with the open tab's label, else the icons alone. A hidden
  // label stays the tab's name for screen readers, and its title shows it to the pointer.
  function fitTabs(): void {
    for (const level of ['', 'open', 'icons'] as const) {
      if (level) tabs.dataset.compact = level
      else delete tabs.dataset.compact
      if (tabs.scrollWidth <= tabs.clientWidth + 1) return
    }
  }
  showTab('controls')

  // A tab shows only where its region has content (a scene without notes has no notes tab).
  const refreshTabs = (): void => {
    for (const tabButton of tabButtons) {
      const region = regions[tabButton.dataset.tab as FrameTab]
      tabButton.hidden = region.childElementCount === 0
    }
    if (regions[element.dataset.tab as FrameTab].childElementCount === 0) showTab('controls')
    fitTabs()
  }
  const contentObserver = new MutationObserver(refreshTabs)
  for (const region of [notes, exercise]) contentObserver.observe(region, { childList: true })
  refreshTabs()

  // Where the views fill a box, the grid follows the box and the number of visible cells.
  const fit = (): void => {
    const cells = [...views.children].filter((child) => !(child as HTMLElement).hidden)
    const box = views.getBoundingClientRect()
    const grid = fitGrid(cells.length, box.width, box.height)
    views.style.setProperty('--columns', String(grid.columns))
    views.style.setProperty('--rows', String(grid.rows))
    views.dataset.count = String(cells.length)
  }
  const sizeObserver = new ResizeObserver(fit)
  sizeObserver.observe(views)
  // The panel's width is set by the layout, not by the tabs: fitting them cannot resize what is observed.
  const panelObserver = new ResizeObserver(fitTabs)
  panelObserver.observe(panel)
  const cellObserver = new MutationObserver(fit)
  cellObserver.observe(views, { childList: true, subtree: true, attributeFilter: ['hidden'] })

  return {
    element,
    views,
    toolbar,
    shellTools,
    readouts,
    controls,
    notes,
    exercise,
    addView(options) {
      const cell = createViewCell(options)
      views.append(cell.cell)
      return cell
    },
    showTab,
    dispose() {
      contentObserver.disconnect()
      sizeObserver.disconnect()
      panelObserver.disconnect()
      cellObserver.disconnect()
      element.remove()
    },
  }
}
