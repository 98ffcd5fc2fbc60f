/**
 * The moon's long runs in workers (issue 27): an Advance whose work is done in up to two dedicated workers (the
 * machine the lecture runs on may have two cores; the points of (a) split between them, one also carries the
 * matrices), so that the main thread only shows the progress and answers keys. The workers get copies; the result
 * is committed to the simulation when every part has arrived, unless the run was cancelled (which terminates the
 * workers at once).
 *
 * A worker that cannot start (a build or a browser without it, a policy that forbids it) or that fails makes the
 * advance `failed`, never an error on the console: the runner then runs the same advance on the main thread.
 */
import { advanceParts, commitAdvance, mergeAdvanceResults, type AdvanceResult } from './advance-result'
import { advanceRequest, type AdvanceReply } from './advance-request'
import type { Advance, MoonSimulation } from './simulation'

/** Workers exist here (not in node, not where a policy or a build made one fail before). */
let workersWork = typeof Worker !== 'undefined'

type WorkerConstructor = new (options?: { name?: string }) => Worker

/**
 * The worker's code: a file of its own beside the app's (the Content-Security-Policy allows workers from 'self'
 * only, not from blob: or data: URLs); in the single file, the code inside it, started from a blob: URL (a page
 * opened from file:// may not start a worker from a file). The build keeps only the branch of its mode. The
 * specifiers are template literals because build/static-imports-in-one-file.ts makes every dynamic import with a
 * quoted specifier static in the single file, which would bundle the worker's file there too.
 */
const workerModule: Promise<{ default: WorkerConstructor }> =
  import.meta.env.MODE === 'single'
    ? import(`./advance-worker?worker&inline`)
    : import(`./advance-worker?worker`)
let AdvanceWorker: WorkerConstructor | null = null

/** Resolves once the worker's constructor is there (a failure to load it makes the workers unavailable). */
const workersReady: Promise<void> = workerModule.then(
  (module) => void (AdvanceWorker = module.default),
  () => void (workersWork = false),
)

export interface RemoteAdvance extends Advance {
  /** A worker could not start or failed: nothing was committed, and the runner should advance on the main thread. */
  readonly failed: boolean
  /** Terminates the workers; nothing is committed. */
  cancel(): void
}

/** Worker threads to use: two where the machine has two cores or more. */
function workerCount(): 1 | 2 {
  const cores = typeof navigator === 'undefined' ? 1 : (navigator.hardwareConcurrency ?? 1)
  return cores >= 2 ? 2 : 1
}

export function canAdvanceInWorkers(): boolean {
  return workersWork
}

/** Starts advancing `sim` to `target` in workers; check `failed` before relying on it. */
export function advanceInWorkers(sim: MoonSimulation, requested: number): RemoteAdvance {
  const start = sim.frame
  const target = Math.max(start, Math.floor(requested))
  const parts = advanceParts(sim.mesh.pointCount, workerCount())
  const workers: Worker[] = []
  const progress = parts.map(() => 0)
  const results: (AdvanceResult | null)[] = parts.map(() => null)
  let state: 'running' | 'done' | 'failed' | 'cancelled' = 'running'

  const stop = (): void => {
    for (const worker of workers) worker.terminate()
    workers.length = 0
  }
  const fail = (): void => {
    if (state !== 'running') return
    state = 'failed'
    workersWork = false
    stop()
  }
  const receive = (index: number, reply: AdvanceReply): void => {
    if (state !== 'running') return
    if (reply.kind === 'failed') return fail()
    if (reply.kind === 'progress') {
      progress[index] = reply.progress
      return
    }
    results[index] = reply.result
    progress[index] = 1
    if (results.some((r) => r === null)) return
    commitAdvance(sim, mergeAdvanceResults(results as AdvanceResult[]))
    state = 'done'
    stop()
  }

  const requests = parts.map((part) => advanceRequest(sim, target, part))
  const begin = (Constructor: WorkerConstructor): void => {
    try {
      requests.forEach((request, index) => {
        const worker = new Constructor({ name: `moon-advance-${index + 1}` })
        workers.push(worker)
        worker.addEventListener('message', (event: MessageEvent<AdvanceReply>) => receive(index, event.data))
        worker.addEventListener('error', (event) => {
          event.preventDefault()
          fail()
        })
        worker.addEventListener('messageerror', fail)
        worker.postMessage(request)
      })
    } catch {
      fail()
    }
  }
  if (AdvanceWorker) begin(AdvanceWorker)
  else
    void workersReady.then(() => {
      if (state !== 'running') return
      if (AdvanceWorker) begin(AdvanceWorker)
      else fail()
    })

  return {
    start,
    target,
    get done() {
      return state === 'done'
    },
    get failed() {
      return state === 'failed'
    },
    get progress() {
      return state === 'done' ? 1 : Math.min(...progress)
    },
    run() {
      return state === 'done'
    },
    cancel() {
      if (state === 'running') state = 'cancelled'
      stop()
    },
  }
}
