/**
 * The app's one key map: what every key does, in one table, which the keyboard handler follows and the help
 * dialog (src/app/help-dialog.ts) lists.
 *
 * - The shell's keys (SHELL_KEYS) are the same in every scene, and a scene cannot take one: they are handled
 *   before a scene's `onKey` sees the event, and a scene that declares a shortcut on one of them is reported as
 *   a console error when it is shown (`reportKeyClashes`; tests/browser/keys.spec.ts shows every scene).
 * - The tour (src/tour) listens before the shell while a step is shown and has keys of its own (n, p, g, b, s
 *   for its presenter view): docs in the README, "The lecture as one guided path".
 * - Three slots (SCENE_SLOTS) are filled by the scene: space plays, ← → step, 1–9 choose a preset. A scene may
 *   give them a meaning of its own through `onKey`, as it may any key the shell does not have.
 * - Esc closes the dialog that is open, or leaves a field and gives the keys back to the scene.
 *
 * The labels are keys of the help dialog's strings (src/app/help-strings.ts), which load with the dialog.
 */
import type { HelpKey } from './help-strings'
import type { SceneInstance } from './scene'

/** What the shell's keys do. `neighbour` is the next (1) or previous (−1) scene in the lecture's order. */
export interface ShellActions {
  fullscreen(): void
  panel(): void
  language(): void
  share(): void
  /** The export dialog (src/app/export). */
  exportDialog(): void
  help(): void
  /** False where there is no neighbour to go to (the key is then left to the browser). */
  neighbour(direction: 1 | -1): boolean
}

type ActionName = keyof ShellActions

export interface ShellKeyBinding {
  /** KeyboardEvent.key values. */
  readonly keys: readonly string[]
  readonly action: ActionName
  readonly label: HelpKey
  /** Only while a scene is shown (not on the home page or the tour's own pages). */
  readonly inScene: boolean
}

/** The shell's keys, in the order the help dialog lists them. */
export const SHELL_KEYS: readonly ShellKeyBinding[] = [
  { keys: ['f'], action: 'fullscreen', label: 'keyFullscreen', inScene: false },
  { keys: ['c'], action: 'panel', label: 'keyPanel', inScene: true },
  { keys: ['l'], action: 'language', label: 'keyLanguage', inScene: false },
  { keys: ['s'], action: 'share', label: 'keyShare', inScene: true },
  { keys: ['e'], action: 'exportDialog', label: 'keyExport', inScene: true },
  { keys: ['[', ']'], action: 'neighbour', label: 'keyNeighbour', inScene: false },
  { keys: ['?'], action: 'help', label: 'keyHelp', inScene: false },
]

export interface SceneSlot {
  readonly keys: readonly string[]
  /** How the help dialog writes the keys; `keySpace` is the word for space in the dialog's language. */
  readonly shown: string | 'keySpace'
  readonly label: HelpKey
  /** Whether the scene fills the slot. */
  has(instance: SceneInstance): boolean
}

const DIGITS = ['1', '2', '3', '4', '5', '6', '7', '8', '9']

/** The keys a scene fills, in the order the help dialog lists them (before the shell's). */
export const SCENE_SLOTS: readonly SceneSlot[] = [
  { keys: [' '], shown: 'keySpace', label: 'keyPlay', has: (instance) => Boolean(instance.togglePlay) },
  {
    keys: ['ArrowLeft', 'ArrowRight'],
    shown: '← →',
    label: 'keyStep',
    has: (instance) => Boolean(instance.step),
  },
  {
    keys: DIGITS,
    shown: '1–9',
    label: 'keyPresets',
    has: (instance) => Boolean(instance.presets?.length && instance.applyPreset),
  },
]

/**
 * The camera's keys on a focused 3D view (src/render/keyboard-orbit.ts): heard after the shell and the scene, so an
 * arrow the scene takes (← → step) stays the scene's, and Shift + ← → is left to the camera.
 */
export const CAMERA_KEYS: readonly { readonly shown: string; readonly label: HelpKey }[] = [
  { shown: '← → ↑ ↓', label: 'keyOrbit' },
  { shown: '+ −', label: 'keyZoom' },
  { shown: 'Home / 0', label: 'keyCameraHome' },
]

/** How the keys are written in a shortcut's `key` (SceneInstance.shortcuts), as KeyboardEvent.key values. */
const WRITTEN_KEYS: Record<string, string> = {
  '←': 'ArrowLeft',
  '→': 'ArrowRight',
  '↑': 'ArrowUp',
  '↓': 'ArrowDown',
  Esc: 'Escape',
  space: ' ',
  spacja: ' ',
}

/** The KeyboardEvent.key values a shortcut names: "← →" is ArrowLeft and ArrowRight, "Home / End" two keys. */
export function keysOfShortcut(written: string): string[] {
  return written
    .split(/\s+|\/|,/)
    .filter(Boolean)
    .map((key) => WRITTEN_KEYS[key] ?? key)
}

const SHELL_KEY = new Map(SHELL_KEYS.flatMap((binding) => binding.keys.map((key) => [key, binding] as const)))

/** The shortcuts a scene declares on a shell key (none may be): the keys as written. */
export function shellKeyClashes(shortcuts: readonly { key: string }[] | undefined): string[] {
  return (shortcuts ?? [])
    .filter((shortcut) => keysOfShortcut(shortcut.key).some((key) => SHELL_KEY.has(key)))
    .map((shortcut) => shortcut.key)
}

/** A scene that declares a shortcut on a shell key is a bug: the key stays the shell's, and the console says so. */
export function reportKeyClashes(sceneId: string, instance: SceneInstance | null | undefined): void {
  const clashes = shellKeyClashes(instance?.shortcuts)
  if (clashes.length > 0)
    console.error(`scene ${sceneId} declares the shell's keys ${clashes.join(', ')}: they stay the shell's`)
}

export interface KeyContext {
  /** The shown scene's instance; null on the home page and while a scene cannot be mounted. */
  instance(): SceneInstance | null
  /** A scene is shown. */
  scene(): boolean
  /** Closes the open dialog (help) if there is one; false if none is open. */
  closeDialog(): boolean
  /** Esc in a field: leave it (its value stays as committed) and give the keys back to the scene. */
  leaveField(field: HTMLElement): void
  readonly actions: ShellActions
}

/** The keyboard handler: true when the key was the app's (then its default is prevented). */
export function handleKey(event: KeyboardEvent, context: KeyContext): boolean {
  if (event.ctrlKey || event.metaKey || event.altKey) return false
  const target = event.target as HTMLElement | null
  if (event.key === 'Escape' && context.closeDialog()) return false
  if (target?.closest?.('input, textarea, select, [contenteditable="true"]')) {
    if (event.key !== 'Escape') return false
    context.leaveField(target)
    return true
  }
  const binding = SHELL_KEY.get(event.key)
  if (binding) {
    if (binding.inScene && !context.scene()) return false
    if (binding.action === 'neighbour') return context.actions.neighbour(event.key === ']' ? 1 : -1)
    context.actions[binding.action]()
    return true
  }
  const instance = context.instance()
  if (!instance) return false
  if (instance.onKey?.(event)) return true
  if (event.key === ' ') {
    if (target?.closest?.('button, a, summary') || !instance.togglePlay) return false
    instance.togglePlay()
    return true
  }
  if (event.key === 'ArrowLeft' || event.key === 'ArrowRight') {
    // Shift + ← → turns the camera of a focused view (CAMERA_KEYS).
    if (!instance.step || event.shiftKey) return false
    instance.step(event.key === 'ArrowLeft' ? -1 : 1)
    return true
  }
  const preset = DIGITS.indexOf(event.key)
  if (preset < 0 || !instance.applyPreset || preset >= (instance.presets?.length ?? 0)) return false
  instance.applyPreset(preset)
  return true
}
