/**
 * The link to the course page around an iframe: the host API (src/app/host-api.ts, docs/embedding.md) loads
 * only inside a frame, and hears `ready` once a scene's first frame is on screen and `stateChanged` as its
 * state goes to the address.
 */
import type { HostBridge } from './host-api'
import type { parseOrigin } from './route'
import type { ShownScene } from './shell-context'
import type { ShellAccess } from './shell-port'

/** Host messages held while the host API loads: as many as its bridge reads in a second (LIMITS.perSecond). */
const EARLY_HOST_MESSAGES = 200

export class HostLink {
  private host: HostBridge | null = null
  /** The scene whose `ready` is due while the host API is still loading. */
  private readyDue: ShownScene | null = null

  constructor(private readonly shell: ShellAccess) {}

  /** The scene's first frame is on screen: the host hears `ready` (once the bridge is there). */
  ready(mounted: ShownScene): void {
    if (this.shell.shown() !== mounted) return
    if (this.host) this.host.ready()
    else this.readyDue = mounted
  }

  stateChanged(): void {
    this.host?.stateChanged()
  }

  /**
   * Loads the host API. What the host posts meanwhile is held and read first, in order (up to the
   * bridge's own limit of a second's messages; a flood beyond it would be dropped there too), and a
   * `ready` that fell due meanwhile is sent when the bridge is there.
   */
  connect(origin: ReturnType<typeof parseOrigin>): void {
    const early: MessageEvent[] = []
    const hold = (event: MessageEvent): void => {
      if (early.length < EARLY_HOST_MESSAGES) early.push(event)
    }
    window.addEventListener('message', hold)
    Promise.all([import('./host-api'), import('./exercise-storage'), import('./shell-port')])
      .then(([{ createHostBridge }, { onExerciseCheck }, { createShellPort }]) => {
        window.removeEventListener('message', hold)
        const host = createHostBridge({ port: createShellPort(this.shell), origin, early })
        this.host = host
        onExerciseCheck((report) => host.exercise(report))
        const due = this.readyDue
        this.readyDue = null
        if (due) this.ready(due)
      })
      .catch((error: unknown) => {
        window.removeEventListener('message', hold)
        console.warn('host API failed to load', error)
      })
  }
}
