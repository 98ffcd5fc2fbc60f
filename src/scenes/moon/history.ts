/** The error history for the plot: bounded and downsampled however long the scene runs. */

/** The plotted series, in order: |radius error| and shape error per method, ‖RᵀR − I‖ for (b) and (d). */
export const SERIES = [
  'shapeA',
  'shapeB',
  'shapeC',
  'shapeD',
  'orthoB',
  'orthoD',
  'radiusA',
  'radiusB',
  'radiusC',
  'radiusD',
] as const
export type SeriesId = (typeof SERIES)[number]
/** The series' columns in a history row. */
export const S_SHAPE_A = 0,
  S_SHAPE_B = 1,
  S_SHAPE_C = 2,
  S_SHAPE_D = 3,
  S_ORTHO_B = 4,
  S_ORTHO_D = 5,
  S_RADIUS_A = 6,
  S_RADIUS_B = 7,
  S_RADIUS_C = 8,
  S_RADIUS_D = 9
export const SERIES_COUNT = SERIES.length

/**
 * Errors against the frame number with bounded memory however long the scene runs: samples are kept at frames that
 * are multiples of `stride`; when the frames would outgrow the capacity the stride doubles and every other sample goes.
 */
export class ErrorHistory {
  stride = 1
  length = 0
  readonly frames: Float64Array
  readonly values: Float64Array[]

  constructor(readonly capacity = 1024) {
    this.frames = new Float64Array(capacity)
    this.values = SERIES.map(() => new Float64Array(capacity))
  }

  clear(): void {
    this.stride = 1
    this.length = 0
  }

  /** Makes room for samples up to `lastFrame`; returns the stride the new samples must use. */
  prepare(lastFrame: number): number {
    while (Math.floor(lastFrame / this.stride) >= this.capacity) {
      const stride = this.stride * 2
      let kept = 0
      for (let i = 0; i < this.length; i++) {
        if (this.frames[i] % stride !== 0) continue
        this.frames[kept] = this.frames[i]
        for (const series of this.values) series[kept] = series[i]
        kept++
      }
      this.length = kept
      this.stride = stride
    }
    return this.stride
  }

  /** Adds a sample (frames must increase; ignored if the frame is not a multiple of the stride or there is no room). */
  push(frame: number, row: ArrayLike<number>): void {
    if (frame % this.stride !== 0 || this.length >= this.capacity) return
    if (this.length > 0 && frame <= this.frames[this.length - 1]) return
    this.frames[this.length] = frame
    for (let s = 0; s < this.values.length; s++) this.values[s][this.length] = row[s]
    this.length++
  }

  /** Drops the samples after `frame` (stepping back). */
  truncate(frame: number): void {
    while (this.length > 0 && this.frames[this.length - 1] > frame) this.length--
  }
}
