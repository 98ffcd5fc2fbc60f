/**
 * The moon's long runs off the main thread: a dedicated worker that runs one advance request (advance-request.ts)
 * a message and posts its progress and its result (the result's arrays transferred, not copied). Cancelling is
 * the scene's: it terminates the worker.
 */
import { runAdvanceRequest } from './advance'
import type { AdvanceReply, AdvanceRequest } from './advance-request'

/** At most this often a progress message (the veil's bar moves at that pace; more would only be messages). */
const PROGRESS_MS = 50

const post = (reply: AdvanceReply, transfer: Transferable[] = []): void =>
  self.postMessage(reply, { transfer })

self.addEventListener('message', (event: MessageEvent<AdvanceRequest>) => {
  let reported = performance.now()
  try {
    const result = runAdvanceRequest(event.data, (progress) => {
      const now = performance.now()
      if (now - reported < PROGRESS_MS) return
      reported = now
      post({ kind: 'progress', progress })
    })
    const arrays = [result.pointsA, result.matrixB, result.matrixD, result.sampleFrames, result.sampleValues]
    post({ kind: 'done', result }, [...new Set(arrays.map((a) => a.buffer))])
  } catch (error) {
    post({ kind: 'failed', message: error instanceof Error ? error.message : String(error) })
  }
})
