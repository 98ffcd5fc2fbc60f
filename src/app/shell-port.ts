/**
 * The shell as the host API sees it (ShellPort, src/app/host-api.ts). It loads with the host API, only inside a
 * frame, so a page that is not embedded does not fetch it before its first frame.
 */
import type { ShellPort } from './host-api'
import type { Lang } from '../ui/i18n'
import type { SceneDefinition, SceneInstance } from './scene'

/** The shown scene as the shell keeps it. */
export interface ShownScene {
  entry: { id: string }
  definition: SceneDefinition<unknown>
  state: unknown
  instance: SceneInstance | null
}

/** What the port reads and does in the shell. */
export interface ShellAccess {
  shown(): ShownScene | null
  /** Shows this state in the shown scene (in place where it can take it, else by a new mount); writes the address. */
  remountWith(state: unknown): void
  switchLanguage(lang: Lang): void
}

export function createShellPort(shell: ShellAccess): ShellPort {
  const decode = (state: Record<string, string>) => {
    const shown = shell.shown()
    if (!shown) return null
    try {
      return shown.definition.decode(new URLSearchParams(state))
    } catch {
      return { state: null, invalid: Object.keys(state) }
    }
  }
  return {
    current: () => {
      const shown = shell.shown()
      if (!shown?.instance) return null
      try {
        return { scene: shown.entry.id, state: Object.fromEntries(shown.definition.encode(shown.state)) }
      } catch {
        return null
      }
    },
    check: (state) => decode(state)?.invalid ?? [],
    apply: (state) => {
      const decoded = decode(state)
      if (!shell.shown() || !decoded || decoded.invalid.length > 0) return
      shell.remountWith(decoded.state)
    },
    setPlaying: (on) => {
      const instance = shell.shown()?.instance
      if (!instance) return
      if (instance.setPlaying) return instance.setPlaying(on)
      const shownState = instance.inspect() as { playing?: unknown } | null
      const playing = instance.playing ?? shownState?.playing
      if (typeof playing === 'boolean' && playing !== on) instance.togglePlay?.()
    },
    preset: (index) => {
      const instance = shell.shown()?.instance
      if (instance?.applyPreset && index < (instance.presets?.length ?? 0)) instance.applyPreset(index)
    },
    lang: (lang) => shell.switchLanguage(lang),
  }
}
