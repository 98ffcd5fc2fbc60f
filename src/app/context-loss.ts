/**
 * A lost WebGL context: the overlay says so, the scene is disposed meanwhile, and it is mounted again from its
 * state when the context comes back (unless the person has gone elsewhere by then).
 *
 * The scene is disposed while the context is lost: deleting its buffers then is a no-op, where deleting them
 * after the restore would name objects of the old context (a WebGL warning each).
 */
import { parseRoute } from './route'
import type { SharedRenderer } from '../render/renderer'
import type { ShellView, ShownScene } from './shell-context'
import { el } from '../ui/dom'

/** What the shell does for it. */
export interface ContextLossShell {
  readonly view: ShellView
  /** Writes the pending state to the address, and disposes the scene. */
  putAside(): void
  /** Mounts a scene put aside again, from its state. */
  mountAgain(scene: ShownScene): void
}

export class ContextLoss {
  readonly overlay = el('div', { className: 'context-lost', attrs: { role: 'alert', hidden: '' } })
  /** The scene to mount again when the WebGL context comes back. */
  private suspended: ShownScene | null = null

  constructor(private readonly shell: ContextLossShell) {}

  watch(renderer: SharedRenderer): void {
    renderer.onContextLost(() => {
      this.show(true)
      const mounted = this.shell.view.mounted
      if (!mounted) return
      this.shell.putAside()
      this.suspended = mounted
    })
    renderer.onContextRestored(() => {
      this.show(false)
      const suspended = this.suspended
      this.suspended = null
      // Navigated elsewhere meanwhile: that route is shown already.
      if (!suspended || this.shell.view.mounted || parseRoute(location.hash).path !== suspended.entry.id)
        return
      this.shell.mountAgain(suspended)
    })
  }

  /** A new route is shown: the scene put aside is not coming back. */
  forget(): void {
    this.suspended = null
  }

  private show(lost: boolean): void {
    this.overlay.textContent = lost ? this.shell.view.t('contextLost') : ''
    this.overlay.hidden = !lost
  }
}
