/**
 * A clip of the scene's own motion as WebM: frames drawn one by one from the scene's state over time (not
 * recorded in real time, so a slow machine makes the same clip, only later), encoded by WebCodecs' VideoEncoder
 * (VP8) and put into WebM by webm-muxer. Both load with the export dialog, never before a scene's first frame.
 */
import { ArrayBufferTarget, Muxer } from 'webm-muxer'

export const CLIP_FPS = 30
/** A key frame every second, so a player can seek in the clip. */
const KEY_FRAME_EVERY = CLIP_FPS
/** Frames waiting in the encoder before the next one is drawn (memory stays bounded at 4K). */
const MAX_QUEUE = 4
/** Bits a pixel a second at 30 fps: about 8 Mbit/s at 1920×1080, crisp lines without a huge file. */
const BITS_PER_PIXEL_SECOND = 4

export class ClipCancelled extends Error {
  constructor() {
    super('cancelled')
  }
}

/** Whether this browser can encode a clip (WebCodecs). */
export function canEncodeVideo(): boolean {
  return typeof VideoEncoder === 'function' && typeof VideoFrame === 'function'
}

export interface ClipJob {
  readonly width: number
  readonly height: number
  readonly frames: number
  /** Draws frame `index` (at index / CLIP_FPS seconds) and returns the canvas it is on. */
  draw(index: number): Promise<HTMLCanvasElement>
  progress(done: number): void
  readonly signal: AbortSignal
}

export async function encodeClip(job: ClipJob): Promise<Blob> {
  const { width, height } = job
  const muxer = new Muxer({
    target: new ArrayBufferTarget(),
    video: { codec: 'V_VP8', width, height, frameRate: CLIP_FPS },
  })
  let failure: unknown = null
  const encoder = new VideoEncoder({
    output: (chunk, meta) => muxer.addVideoChunk(chunk, meta),
    error: (error) => (failure = error),
  })
  const config: VideoEncoderConfig = {
    codec: 'vp8',
    width,
    height,
    framerate: CLIP_FPS,
    bitrate: Math.round(width * height * BITS_PER_PIXEL_SECOND),
  }
  const supported = await VideoEncoder.isConfigSupported(config)
  if (!supported.supported) throw new Error(`VP8 ${width}×${height}`)
  encoder.configure(config)
  try {
    for (let index = 0; index < job.frames; index++) {
      if (job.signal.aborted) throw new ClipCancelled()
      if (failure) throw failure
      const canvas = await job.draw(index)
      const frame = new VideoFrame(canvas, {
        timestamp: Math.round((index * 1e6) / CLIP_FPS),
        duration: Math.round(1e6 / CLIP_FPS),
      })
      encoder.encode(frame, { keyFrame: index % KEY_FRAME_EVERY === 0 })
      frame.close()
      while (encoder.encodeQueueSize > MAX_QUEUE && !failure)
        await new Promise((resolve) => encoder.addEventListener('dequeue', resolve, { once: true }))
      job.progress(index + 1)
    }
    await encoder.flush()
    if (failure) throw failure
    muxer.finalize()
    return new Blob([muxer.target.buffer], { type: 'video/webm' })
  } finally {
    if (encoder.state !== 'closed') encoder.close()
  }
}
