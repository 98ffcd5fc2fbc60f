/**
 * The moon scene's time: play, step, reset, jump and seek. Long advances run in slices inside animation frames
 * (never more than SLICE_MS at a time), show their progress and can be cancelled. No three.js, no DOM building:
 * the scene is told what to show through the host.
 *
 * A long jump or seek (more than OFF_THREAD_WORK point-steps) runs in workers (remote-advance.ts), started the moment
 * it is asked for (a tour step's seek: while the scene's first frame is drawn, not after): the main thread only shows
 * its progress, and cancelling terminates them. Where workers cannot run, it runs here in slices.
 *
 * The advancing code (advance.ts) loads after the scene's first frame: a job asked for before it is there (a seek to
 * the address's frame, play or a step at once) waits for it, showing no progress, and starts when it arrives.
 */
import * as workers from './remote-advance'
import { canAdvance, type Advance, type MoonSimulation } from './simulation'

/**
 * Work per animation frame (60 fps frames are 16.7 ms): while playing, the views must still be drawn; during a
 * jump only the progress bar changes, so the slice can take most of the frame and the page still answers.
 */
const SLICE_MS = 8
const JUMP_SLICE_MS = 14
/** Point-steps between two looks at the clock. */
const SLICE_UNITS = 20_000
/**
 * A jump or seek longer than this many point-steps (frames × points: 200 frames of the 2523-point moon, some tens of
 * milliseconds with its samples) goes to workers; a shorter one (a step back, a few frames) runs here, where it
 * needs no worker to start.
 */
const OFF_THREAD_WORK = 500_000

export type JobKind = 'play' | 'jump' | 'seek' | 'step'

/** What the host is shown of a running job. */
export interface JobProgress {
  /** 0…1. */
  readonly progress: number
  readonly target: number
}

export interface RunnerHost {
  /** The simulation now (a setting change makes a new one). */
  simulation(): MoonSimulation
  /** Frames a displayed frame while playing. */
  speed(): number
  /** The last frame a job may reach. */
  readonly maxFrame: number
  /** The simulation's frame changed: show it and report it. */
  show(): void
  /** A job started, moved on or ended (null: no job). */
  progress(job: JobProgress | null, kind: JobKind | null): void
  /** Loads advance.ts (the runner asks for it when a job needs it before the scene has loaded it). */
  loadAdvance(): Promise<unknown>
  playing(playing: boolean): void
  /** A jump or seek was cancelled: the state is as it was. */
  cancelled(): void
  /** One frame was stepped forward (the pseudocode walks its lines). */
  stepped(): void
}

export interface MoonRunner {
  readonly playing: boolean
  /** The running job; `inWorkers`: its work is done off the main thread. */
  readonly busy: { kind: JobKind | null; progress: number; target: number; inWorkers: boolean } | null
  togglePlay(): void
  step(direction: 1 | -1): void
  /** Back to frame 0 and paused. */
  reset(): void
  jump(frames: number): void
  /** Runs to `target` (from a URL or a preset), with progress. */
  seek(target: number): void
  /** Cancels the running job; false if there was none. */
  cancel(): boolean
  /**
   * Drops any job (before a new simulation replaces the old one); then plays or pauses as `play` says, or as it
   * was playing when `play` is not given.
   */
  restart(play?: boolean): void
  dispose(): void
}

/**
 * An advance of `sim` to `target`: in workers when `offThread` and they can run, else here once advance.ts has
 * loaded (both work on copies, as AdvanceJob does).
 */
class Job implements JobProgress {
  private job: Advance | null = null
  private remote: workers.RemoteAdvance | null = null
  constructor(
    private readonly sim: MoonSimulation,
    private readonly requested: number,
    private readonly offThread: boolean,
  ) {
    if (offThread) this.remote = workers.advanceInWorkers(sim, requested)
  }
  /** The work is done in workers (or waits for remote-advance.ts): nothing to run here. */
  get inWorkers(): boolean {
    return this.offThread && this.remote !== null && !this.remote.failed
  }
  get done(): boolean {
    return (this.inWorkers ? this.remote?.done : this.job?.done) ?? false
  }
  get progress(): number {
    return (this.inWorkers ? this.remote?.progress : this.job?.progress) ?? 0
  }
  get target(): number {
    return this.remote?.target ?? this.job?.target ?? this.requested
  }
  /** Runs about `units` point-steps here (none when in workers); true once done. Call only when canAdvance() or inWorkers. */
  run(units: number): boolean {
    if (this.inWorkers) return this.remote!.done
    if (!canAdvance()) return false
    this.job ??= this.sim.advance(this.requested)
    return this.job.run(units)
  }
  cancel(): void {
    this.remote?.cancel()
  }
}

export function createMoonRunner(host: RunnerHost): MoonRunner {
  let job: Job | null = null
  let jobKind: JobKind | null = null
  let playing = false
  let stopLoop: (() => void) | null = null
  let disposed = false

  const setPlaying = (value: boolean): void => {
    playing = value
    host.playing(playing)
  }

  const tick = (): void => {
    if (disposed) return
    if (!job && playing) startJob(host.simulation().frame + host.speed(), 'play')
    if (job && !job.inWorkers && !canAdvance()) void host.loadAdvance() // a worker failed: on here
    if (job && (job.inWorkers || canAdvance())) {
      const deadline =
        performance.now() + (jobKind === 'jump' || jobKind === 'seek' ? JUMP_SLICE_MS : SLICE_MS)
      // In workers there is nothing to run here: `done` says when their result is committed.
      if (!job.inWorkers) while (!job.run(SLICE_UNITS) && performance.now() < deadline);
      if (job.done) {
        const kind = jobKind
        job = null
        jobKind = null
        host.progress(null, null)
        host.show()
        if (kind === 'step') host.stepped()
      } else host.progress(job, jobKind)
    }
    if (!job && !playing) stopAnimation()
  }
  // Our own frame loop, not renderer.animate: a long jump changes only the progress bar, so the 3D views are
  // redrawn only when the display changes (host.show asks for it), not after every slice.
  const ensureLoop = (): void => {
    if (stopLoop) return
    let request = 0
    const frame = (): void => {
      request = requestAnimationFrame(frame)
      tick()
    }
    request = requestAnimationFrame(frame)
    stopLoop = () => cancelAnimationFrame(request)
  }
  const stopAnimation = (): void => {
    stopLoop?.()
    stopLoop = null
  }

  const startJob = (target: number, kind: JobKind): void => {
    const sim = host.simulation()
    const to = Math.min(target, host.maxFrame)
    const offThread =
      (kind === 'jump' || kind === 'seek') &&
      workers.canAdvanceInWorkers() &&
      (to - sim.frame) * sim.mesh.pointCount > OFF_THREAD_WORK
    if (!offThread && !canAdvance()) void host.loadAdvance()
    job?.cancel()
    job = new Job(sim, to, offThread)
    jobKind = kind
    host.progress(job, jobKind)
    ensureLoop()
  }

  const drop = (): void => {
    job?.cancel()
    job = null
    jobKind = null
    host.progress(null, null)
  }

  return {
    get playing() {
      return playing
    },
    get busy() {
      return job
        ? { kind: jobKind, progress: job.progress, target: job.target, inWorkers: job.inWorkers }
        : null
    },
    togglePlay() {
      // While a seek reaches the state's frame (an address, a preset, the scene mounted again after a language
      // switch or a lost context), play waits for it and goes on from there; Cancel stops both.
      if (job && jobKind === 'seek') return setPlaying(!playing)
      if (job && jobKind !== 'play') return // a jump is running; Cancel stops it
      setPlaying(!playing)
      if (playing) ensureLoop()
      else host.show()
    },
    step(direction) {
      if (job && jobKind !== 'play') return
      setPlaying(false)
      job?.cancel()
      job = null
      jobKind = null
      const sim = host.simulation()
      if (direction === 1 && !canAdvance()) startJob(sim.frame + 1, 'step')
      else if (direction === 1) {
        sim.advanceNow(sim.frame + 1)
        host.show()
        host.stepped()
      } else if (sim.frame > 0) {
        // Incremental methods cannot run backwards: recompute from frame 0.
        const target = sim.frame - 1
        sim.reset()
        startJob(target, 'seek')
      }
    },
    reset() {
      drop()
      setPlaying(false)
      host.simulation().reset()
      host.show()
    },
    jump(frames) {
      if (job && jobKind !== 'play') return
      startJob(host.simulation().frame + frames, 'jump')
    },
    seek(target) {
      startJob(target, 'seek')
    },
    cancel() {
      if (!job) return false
      const wasJump = jobKind === 'jump' || jobKind === 'seek'
      drop()
      setPlaying(false)
      if (wasJump) host.cancelled()
      host.show()
      return true
    },
    restart(play = playing) {
      drop()
      if (play !== playing) setPlaying(play)
      if (play) ensureLoop()
    },
    dispose() {
      disposed = true
      job?.cancel()
      job = null
      stopAnimation()
    },
  }
}
