/**
 * The help dialog (?): the keys this scene has, its own shortcuts and its presets. Loaded on first use, so the
 * shell's first chunk (read before a scene's first frame) does not carry it.
 */
import { translator, type Lang, type Translate } from './i18n'
import type { SceneInstance } from './scene'
import { helpStrings } from './help-strings'
import { shareStrings } from './share-strings'
import type { ShellKey } from './strings'
import { button, el } from '../ui/dom'

export interface HelpOptions {
  t: Translate<ShellKey>
  lang: Lang
  instance: SceneInstance | null
  /** A scene is shown (not the home page). */
  mounted: boolean
  close(): void
}

export function createHelpDialog(options: HelpOptions): HTMLElement {
  const { instance } = options
  const t = translator(helpStrings, options.lang)
  const own = instance?.shortcuts ?? []
  // The general keys this scene really has; a key the scene gives a meaning of its own is listed once, with it.
  const general: [string, string, boolean][] = [
    [t('keySpace'), t('keyPlay'), Boolean(instance?.togglePlay)],
    ['← →', t('keyStep'), Boolean(instance?.step)],
    ['1–9', t('keyPresets'), Boolean(instance?.presets?.length)],
    ['f', t('keyFullscreen'), true],
    ['c', t('keyPanel'), options.mounted],
    ['l', t('keyLanguage'), true],
    ['s', translator(shareStrings, options.lang)('shareLabel'), options.mounted],
    ['?', t('keyHelp'), true],
    ['Esc', t('keyEscape'), true],
  ]
  const ownKeys = new Set(own.flatMap((shortcut) => shortcut.key.split(/\s+|\/|,/).filter(Boolean)))
  const rows: [string, string][] = general
    .filter(([key, , available]) => available && !key.split(' ').some((k) => ownKeys.has(k)))
    .map(([key, label]) => [key, label])
  for (const shortcut of own) rows.push([shortcut.key, withoutKey(shortcut.label, shortcut.key)])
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
  const closeButton = button(options.t('close'), options.close)
  return el(
    'div',
    {
      className: 'help-dialog',
      attrs: { role: 'dialog', 'aria-modal': 'true', 'aria-labelledby': 'help-title' },
    },
    [el('h2', { text: t('helpTitle'), attrs: { id: 'help-title' } }), table, ...presets, closeButton],
  )
}

/** A shortcut's label without its key repeated at the start ("o: side by side" under the key o). */
function withoutKey(label: string, key: string): string {
  const escaped = key.replace(/[.*+?^${}()|[\]\\]/g, '\\$&')
  return label.replace(new RegExp(`^${escaped}\\s*[:—–-]\\s*`), '')
}
