/**
 * The figure off screen: the scene's views with their captions, or one view alone, at a size of its own (the
 * window's, 1920×1080, 3840×2160) whatever the window's size.
 *
 * The route through the shared renderer (src/render/renderer.ts) is the simplest sound one: within one task its
 * drawing buffer is set to the figure's size at pixel ratio 1, each view is drawn into its cell of the figure (the
 * same scenes, cameras and colour management as on screen, the context's own antialiasing), the pixels are read,
 * and the buffer is given back its size and the screen drawn again before the browser next paints. Nothing is
 * allocated on the GPU that outlives the call. The captions are 2D canvas text over the read pixels.
 *
 * Where the GPU cannot make a buffer that size (the browser gives a smaller one), or the context is lost, the
 * figure is not made and the caller shows why (FigureError).
 */
import type { SharedRenderer, View } from '../../render/renderer'
import { PerspectiveCamera } from 'three'

export interface FigureView {
  readonly view: View
  /** The caption under it: the view's name and its band's text. */
  readonly caption: string
  /** Its place on screen, for the figure's grid (columns from the lefts, rows from the tops). */
  readonly rect: { left: number; top: number }
  /** The view's background as CSS paints it (the canvas is transparent). */
  readonly background: string
  readonly captionColor: string
}

export interface FigureOptions {
  readonly width: number
  readonly height: number
  /** Leave the background transparent (the views' and the captions' backgrounds are not painted). */
  readonly transparent: boolean
  /** Draw the captions (a clip may leave them out; the PNG has them). */
  readonly captions: boolean
  /** The page's background under the captions. */
  readonly pageBackground: string
}

export type FigureError = 'size' | 'lost'

export class FigureFailure extends Error {
  constructor(readonly reason: FigureError) {
    super(reason)
  }
}

/** A caption band's height as a share of a cell's, and its text's as a share of the band. */
const BAND_SHARE = 0.08
const TEXT_SHARE = 0.6
/** A caption's text is never smaller than this (px), so a 640×360 figure stays readable. */
const MIN_TEXT_PX = 12

/** Distinct values, sorted, where values within `tolerance` CSS pixels are one (views in a row share a top). */
function distinct(values: readonly number[], tolerance = 4): number[] {
  const sorted = [...values].sort((a, b) => a - b)
  const out: number[] = []
  for (const v of sorted) if (out.length === 0 || v - out[out.length - 1] > tolerance) out.push(v)
  return out
}

const indexIn = (levels: readonly number[], value: number): number => {
  let best = 0
  for (let i = 1; i < levels.length; i++)
    if (Math.abs(levels[i] - value) < Math.abs(levels[best] - value)) best = i
  return best
}

interface Cell {
  part: FigureView
  x: number
  y: number
  width: number
  height: number
  band: number
}

/** The figure's grid: the views as they stand on screen (side by side, or two by two), cells of equal size. */
function layout(parts: readonly FigureView[], options: FigureOptions): Cell[] {
  const lefts = distinct(parts.map((p) => p.rect.left))
  const tops = distinct(parts.map((p) => p.rect.top))
  const columns = lefts.length
  const rows = tops.length
  const cellWidth = Math.floor(options.width / columns)
  const cellHeight = Math.floor(options.height / rows)
  const withCaptions = options.captions && parts.some((p) => p.caption !== '')
  const band = withCaptions
    ? Math.max(Math.round(cellHeight * BAND_SHARE), Math.ceil(MIN_TEXT_PX / TEXT_SHARE))
    : 0
  return parts.map((part) => ({
    part,
    x: indexIn(lefts, part.rect.left) * cellWidth,
    y: indexIn(tops, part.rect.top) * cellHeight,
    width: cellWidth,
    height: cellHeight - band,
    band,
  }))
}

/**
 * Draws the figure into `out` (made the figure's size). Reuses `pixels` where it is the right length (a clip draws
 * hundreds of frames). Throws FigureFailure where the GPU cannot.
 */
export function drawFigure(
  renderer: SharedRenderer,
  parts: readonly FigureView[],
  options: FigureOptions,
  out: HTMLCanvasElement,
  scratch: { pixels?: Uint8ClampedArray<ArrayBuffer> } = {},
): void {
  const { width, height } = options
  if (renderer.contextLost || parts.length === 0) throw new FigureFailure('lost')
  const cells = layout(parts, options)
  const pixels = readViews(renderer, cells, options, scratch)
  out.width = width
  out.height = height
  const context = out.getContext('2d')
  if (!context) throw new FigureFailure('size')
  context.clearRect(0, 0, width, height)
  if (!options.transparent) {
    context.fillStyle = options.pageBackground
    context.fillRect(0, 0, width, height)
    for (const cell of cells) {
      context.fillStyle = cell.part.background
      context.fillRect(cell.x, cell.y, cell.width, cell.height)
    }
  }
  // The views' pixels go over the backgrounds (drawImage blends; putImageData would replace them).
  const layer = document.createElement('canvas')
  layer.width = width
  layer.height = height
  layer.getContext('2d')?.putImageData(new ImageData(pixels, width, height), 0, 0)
  context.drawImage(layer, 0, 0)
  layer.width = layer.height = 0 // frees its memory now, not when collected
  for (const cell of cells) if (cell.band > 0) drawCaption(context, cell)
}

function drawCaption(context: CanvasRenderingContext2D, cell: Cell): void {
  let size = Math.max(MIN_TEXT_PX, Math.round(cell.band * TEXT_SHARE))
  const text = cell.part.caption
  const room = cell.width - size
  const font = (px: number): string => `${px}px system-ui, sans-serif`
  context.font = font(size)
  // A long caption is made smaller to fit its cell, down to the smallest readable size, then cut.
  while (size > MIN_TEXT_PX && context.measureText(text).width > room) context.font = font(--size)
  let shown = text
  while (shown.length > 1 && context.measureText(shown).width > room) shown = shown.slice(0, -2) + '…'
  context.fillStyle = cell.part.captionColor
  context.textAlign = 'center'
  context.textBaseline = 'middle'
  context.fillText(shown, cell.x + cell.width / 2, cell.y + cell.height + cell.band / 2)
}

/** Draws each view into its cell of a buffer the figure's size and reads it back, top row first, not premultiplied. */
function readViews(
  renderer: SharedRenderer,
  cells: readonly Cell[],
  options: FigureOptions,
  scratch: { pixels?: Uint8ClampedArray<ArrayBuffer> },
): Uint8ClampedArray<ArrayBuffer> {
  const { width, height } = options
  const three = renderer.three
  const gl = three.getContext()
  const ratio = three.getPixelRatio()
  const size = { width: renderer.canvas.clientWidth, height: renderer.canvas.clientHeight }
  const length = width * height * 4
  const pixels = scratch.pixels?.length === length ? scratch.pixels : new Uint8ClampedArray(length)
  scratch.pixels = pixels
  try {
    three.setPixelRatio(1)
    three.setSize(width, height, false)
    // The browser gives a smaller buffer than asked where the GPU cannot make it (its limits, its memory).
    if (gl.drawingBufferWidth !== width || gl.drawingBufferHeight !== height || gl.isContextLost())
      throw new FigureFailure(gl.isContextLost() ? 'lost' : 'size')
    three.setScissorTest(true)
    three.setClearColor(0x000000, 0)
    three.setScissor(0, 0, width, height)
    three.clear()
    for (const cell of cells) {
      const bottom = height - cell.y - cell.height
      three.setViewport(cell.x, bottom, cell.width, cell.height)
      three.setScissor(cell.x, bottom, cell.width, cell.height)
      const { view } = cell.part
      if (view.camera instanceof PerspectiveCamera) {
        view.camera.aspect = cell.width / cell.height
        view.camera.updateProjectionMatrix()
      }
      view.beforeRender?.(cell.width, cell.height)
      // A stage paints its own background (src/render/stage.ts): a transparent figure draws the scene without it.
      const background = view.scene.background
      if (options.transparent) view.scene.background = null
      try {
        three.render(view.scene, view.camera)
      } finally {
        view.scene.background = background
      }
    }
    gl.readPixels(0, 0, width, height, gl.RGBA, gl.UNSIGNED_BYTE, new Uint8Array(pixels.buffer))
  } finally {
    three.setPixelRatio(ratio)
    three.setSize(size.width, size.height, false)
    renderer.renderNow() // the views on screen again, their cameras' aspects as the window has them
  }
  flipAndUnpremultiply(pixels, width, height)
  return pixels
}

/** WebGL reads bottom-up and premultiplied (the canvas has alpha); ImageData is top-down and straight. */
function flipAndUnpremultiply(pixels: Uint8ClampedArray, width: number, height: number): void {
  const row = width * 4
  const swap = new Uint8ClampedArray(row)
  for (let top = 0, bottom = height - 1; top < bottom; top++, bottom--) {
    swap.set(pixels.subarray(top * row, top * row + row))
    pixels.copyWithin(top * row, bottom * row, bottom * row + row)
    pixels.set(swap, bottom * row)
  }
  for (let i = 0; i < pixels.length; i += 4) {
    const alpha = pixels[i + 3]
    if (alpha === 0 || alpha === 255) continue
    const scale = 255 / alpha
    pixels[i] *= scale
    pixels[i + 1] *= scale
    pixels[i + 2] *= scale
  }
}
