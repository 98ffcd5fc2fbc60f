/**
 * The shell's dialogs: help (?, src/app/help-dialog.ts), share (s, src/app/share-dialog.ts) and export (e,
 * src/app/export/export-dialog.ts). Each
 * loads on first use, so the shell's first chunk (read before a scene's first frame) carries neither.
 */
import type { ShellView } from './shell-context'

export class Dialogs {
  private helpDialog: HTMLElement | null = null
  /** The help dialog being loaded (a token: a newer opening replaces it). */
  private helpOpening: object | null = null

  constructor(
    private readonly view: ShellView,
    /** The full app at the scene's current state (the share dialog's link). */
    private readonly appAddress: () => string,
  ) {}

  get helpOpen(): boolean {
    return this.helpDialog !== null
  }

  /** Closes the help dialog if it is open; false if it was not. */
  closeHelp(): boolean {
    if (!this.helpDialog) return false
    this.toggleHelp()
    return true
  }

  /** After a language switch: an open help dialog opens again in the new language. */
  refreshHelp(): void {
    if (!this.helpDialog) return
    this.toggleHelp()
    this.toggleHelp()
  }

  toggleHelp(): void {
    if (this.helpDialog) {
      this.helpDialog.remove()
      this.helpDialog = null
      return
    }
    // Pressed again while it loads: it does not open.
    if (this.helpOpening) {
      this.helpOpening = null
      return
    }
    const opening = (this.helpOpening = {})
    import('./help-dialog')
      .then(({ createHelpDialog }) => {
        // Closed again while the module loaded: this opening is void.
        if (this.helpOpening !== opening || this.helpDialog) return
        this.helpOpening = null
        const dialog = createHelpDialog({
          t: this.view.t,
          lang: this.view.lang,
          instance: this.view.mounted?.instance ?? null,
          mounted: Boolean(this.view.mounted),
          close: () => this.toggleHelp(),
        })
        // The dialog opens at its top, with focus on the dialog itself (its heading and the general keys in view).
        dialog.tabIndex = -1
        document.body.append(dialog)
        this.helpDialog = dialog
        dialog.scrollTop = 0
        dialog.focus({ preventScroll: true })
      })
      .catch((error: unknown) => console.warn('help failed to load', error))
  }

  toggleShare(): void {
    const mounted = this.view.mounted
    if (!mounted) return
    import('./share-dialog')
      .then(({ toggleShareDialog }) =>
        toggleShareDialog({
          lang: this.view.lang,
          title: mounted.entry.meta.title[this.view.lang],
          address: () => new URL(this.appAddress(), location.href).href,
        }),
      )
      .catch((error: unknown) => console.warn('share dialog failed to load', error))
  }

  toggleExport(): void {
    if (!this.view.mounted) return
    import('./export/export-dialog')
      .then(({ toggleExportDialog }) => toggleExportDialog(this.view))
      .catch((error: unknown) => console.warn('export dialog failed to load', error))
  }
}
