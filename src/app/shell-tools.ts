/**
 * The shell's part of a scene's toolbar: the presets menu, share, export, fullscreen, the side panel and (embedded)
 * the link out to the full app. It loads after the scene's first frame (src/render/after-first-frame.ts), like
 * the scene's own panel; the page is marked ready only once it is in place.
 */
import type { Lang, Translate } from '../ui/i18n'
import { translator } from '../ui/i18n'
import type { SceneInstance } from './scene'
import type { ShellKey } from './strings'
import { shareStrings } from './share-strings'
import { exportButtonStrings } from './export/button-strings'
import { button, el } from '../ui/dom'
import { icon } from '../ui/icons'

export interface ShellToolsOptions {
  sceneId: string
  instance: SceneInstance | null
  t: Translate<ShellKey>
  lang: Lang
  embed: boolean
  /** What the buttons do (src/app/scene-additions.ts, AdditionsShell). */
  shell: ShellToolActions
}

interface ShellToolActions {
  panelOpen(): boolean
  toggleShare(): void
  toggleExport(): void
  toggleFullscreen(): void
  togglePanel(): void
  /** Back to the scene's defaults: state, cameras, playing (a new history entry, which Back undoes). */
  resetScene(): void
  /** The full app at the scene's current state. */
  appAddress(): string
}

export function buildShellTools(options: ShellToolsOptions): HTMLElement[] {
  const { instance, t, shell } = options
  const tools: HTMLElement[] = []
  if (instance?.presets?.length && instance.applyPreset) {
    const placeholder = el('option', { text: `${t('presets')}…`, attrs: { value: '' } })
    const select = el('select', { className: 'preset-select', attrs: { 'aria-label': t('presetsLabel') } }, [
      placeholder,
      ...instance.presets.map((label, index) =>
        el('option', {
          text: index < 9 ? `${index + 1}. ${label}` : label,
          attrs: { value: String(index) },
        }),
      ),
    ])
    select.addEventListener('change', () => {
      const index = select.value === '' ? -1 : Number(select.value)
      select.value = '' // the list is a menu of actions, not a setting: it shows its name again
      if (Number.isInteger(index) && index >= 0) instance.applyPreset?.(index)
    })
    tools.push(select)
  }
  // PhET's "reset all": one button, its visible word in its name (WCAG 2.5.3).
  tools.push(
    toolButton('tool-reset', 'reset', () => shell.resetScene(), {
      name: t('resetButton'),
      title: t('resetTitle'),
      label: t('resetButton'),
    }),
  )
  const share = translator(shareStrings, options.lang)
  tools.push(
    toolButton('tool-share', 'share', () => shell.toggleShare(), {
      name: share('shareLabel'),
      label: share('shareButton'),
    }),
  )
  const exportText = translator(exportButtonStrings, options.lang)
  tools.push(
    toolButton('tool-export', 'download', () => shell.toggleExport(), {
      name: exportText('exportLabel'),
      label: exportText('exportButton'),
    }),
  )
  tools.push(
    toolButton('tool-fullscreen', 'fullscreen', () => shell.toggleFullscreen(), {
      name: t('fullscreenLabel'),
    }),
  )
  const panelButton = button(t('panelButton'), () => shell.togglePanel(), {
    class: 'tool-panel',
    'aria-controls': `${options.sceneId}-panel`,
    'aria-expanded': String(shell.panelOpen()),
    title: t('panelLabel'),
  })
  tools.push(panelButton)
  if (options.embed) {
    // A long and a short label: CSS shows the short one where the frame is narrow.
    const link = el(
      'a',
      {
        className: 'tool-open-app',
        attrs: {
          href: shell.appAddress(),
          target: '_blank',
          rel: 'noopener',
          'aria-label': t('openInApp'),
          title: t('openInApp'),
        },
      },
      [
        el('span', { className: 'label-long', text: t('openInApp') }),
        el('span', { className: 'label-short', text: t('openInAppShort') }),
        ' ↗',
      ],
    )
    // The state changes after the link is made: it points at the current state when it is used.
    const refresh = (): void => link.setAttribute('href', shell.appAddress())
    link.addEventListener('pointerdown', refresh)
    link.addEventListener('focus', refresh)
    link.addEventListener('click', refresh)
    tools.push(link)
  }
  return tools
}

/**
 * A toolbar button: an icon, and a visible label that lecture and embed leave out (the toolbar must stay one row
 * there). Its accessible name is `name`, its tooltip `title` (the name where none is given).
 */
function toolButton(
  className: string,
  iconName: Parameters<typeof icon>[0],
  onClick: () => void,
  text: { name: string; title?: string; label?: string },
): HTMLButtonElement {
  const b = button('', onClick, { class: className, 'aria-label': text.name, title: text.title ?? text.name })
  b.append(icon(iconName))
  if (text.label) b.append(el('span', { className: 'tool-label', text: text.label }))
  return b
}
