/**
 * The help dialog (?): the keys this scene has (from the key map, src/app/key-map.ts), its own shortcuts and its presets. Loaded on first use, so the
 * shell's first chunk (read before a scene's first frame) does not carry it.
 */
import { translator, type Lang, type Translate } from '../ui/i18n'
import type { SceneInstance } from './scene'
import { helpStrings } from './help-strings'
import { CAMERA_KEYS, keysOfShortcut, SCENE_SLOTS, SHELL_KEYS } from './key-map'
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
  // The key map's rows this page has (src/app/key-map.ts). A slot the scene gives a meaning of its own is listed
  // once, with it; a shell key is the shell's in every scene (a scene cannot declare one).
  const ownKeys = new Set(own.flatMap((shortcut) => keysOfShortcut(shortcut.key)))
  const slots = SCENE_SLOTS.filter(
    (slot) => instance && slot.has(instance) && !slot.keys.some((k) => ownKeys.has(k)),
  )
  const shell = SHELL_KEYS.filter((binding) => options.mounted || !binding.inScene)
  const rows: [string, string][] = [
    ...slots.map((slot): [string, string] => [
      slot.shown === 'keySpace' ? t('keySpace') : slot.shown,
      t(slot.label),
    ]),
    ...shell.map((binding): [string, string] => [binding.keys.join(' '), t(binding.label)]),
  ]
  if (!ownKeys.has('Escape')) rows.push(['Esc', t('keyEscape')])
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
  const camera = options.mounted
    ? [
        el('h3', { text: t('cameraTitle') }),
        el(
          'dl',
          { className: 'camera-keys' },
          CAMERA_KEYS.flatMap(({ shown, label }) => [
            el('dt', {}, [el('kbd', { text: shown })]),
            el('dd', { text: t(label) }),
          ]),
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
    [
      el('h2', { text: t('helpTitle'), attrs: { id: 'help-title' } }),
      table,
      ...camera,
      ...presets,
      closeButton,
    ],
  )
}

/** A shortcut's label without its key repeated at the start ("o: side by side" under the key o). */
function withoutKey(label: string, key: string): string {
  const escaped = key.replace(/[.*+?^${}()|[\]\\]/g, '\\$&')
  return label.replace(new RegExp(`^${escaped}\\s*[:—–-]\\s*`), '')
}
