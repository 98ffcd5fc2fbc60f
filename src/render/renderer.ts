/**
 * The page's one WebGL renderer.
 *
 * Browsers allow about eight WebGL contexts a page, so every scene and every side-by-side
 * view draws through this one (three.js manual, "Multiple Canvases, Multiple Scenes"): the
 * canvas is fixed over the viewport, transparent and click-through, and each view is a DOM
 * element whose rectangle we render into with a scissor test. Views get their pointer events
 * themselves (OrbitControls etc. attach to view.element).
 *
 * It renders on demand: `requestRender()` schedules one frame; `animate(callback)` keeps a
 * frame loop running only while some callback is registered. The canvas is resized by a
 * ResizeObserver, with the device pixel ratio capped at MAX_PIXEL_RATIO.
 *
 * A view that moves without changing size (the tour's band above it grows, a panel loads and pushes the views
 * down) must be redrawn too, or the canvas shows it in its old rectangle (issue 26, defect 4). A ResizeObserver
 * tells only of size. So the views' rectangles are looked at again on the next animation frame after anything
 * that can move them: a frame drawn, a change in the page's DOM (MutationObserver), a view's ancestor resized
 * (fonts, the window). Looking costs a getBoundingClientRect a view; only a view that moved is drawn again.
 */
import { WebGLRenderer, PerspectiveCamera, type Camera, type Scene } from 'three'

/** Above 2 the extra pixels cost fill rate on a lecture-hall laptop and are not seen from the back row. */
const MAX_PIXEL_RATIO = 2

/** The device pixel ratio the canvas is drawn at (capped at MAX_PIXEL_RATIO). */
const pixelRatio = (): number => Math.min(window.devicePixelRatio || 1, MAX_PIXEL_RATIO)

export interface View {
  /** The element whose on-screen rectangle the view fills; it receives the pointer events. */
  readonly element: HTMLElement
  scene: Scene
  camera: Camera
  /** Called before the view is drawn, with its size in CSS pixels. */
  beforeRender?(width: number, height: number): void
  /** The camera as the person left it (orbit, zoom), to restore after a re-mount. */
  saveCamera?(): unknown
  restoreCamera?(saved: unknown): void
}

/** The User Timing mark of the first frame that drew a view, in every build. */
const FIRST_FRAME_MARK = 'first-frame'

/** A rectangle of the canvas in its pixels, bottom-up (WebGL's viewport and scissor). */
interface CanvasArea {
  left: number
  bottom: number
  width: number
  height: number
}

const sameArea = (a: CanvasArea, b: CanvasArea): boolean =>
  a.left === b.left && a.bottom === b.bottom && a.width === b.width && a.height === b.height

export type FrameCallback = (deltaSeconds: number, timeSeconds: number) => void

export class SharedRenderer {
  readonly three: WebGLRenderer
  readonly canvas: HTMLCanvasElement
  private readonly views = new Set<View>()
  private readonly frameCallbacks = new Set<FrameCallback>()
  private readonly lostListeners = new Set<() => void>()
  private readonly restoredListeners = new Set<() => void>()
  /** The rectangles the last frame drew views into (cleared when a view leaves one). */
  private lastAreas: CanvasArea[] = []
  private readonly nextFrameCallbacks: ((viewsDrawn: number) => void)[] = []
  private readonly viewObserver: ResizeObserver
  /** How many views watch each ancestor element (the views' ancestors are observed for layout changes). */
  private readonly watchedAncestors = new Map<Element, number>()
  /** The rectangles (CSS pixels) the last frame drew, by view, for the check one frame later. */
  private readonly drawnRects = new Map<View, DOMRect>()
  private settleRequest = 0
  private readonly layoutObserver: MutationObserver
  private readonly canvasObserver: ResizeObserver
  private frameRequest = 0
  private lastFrameTime = 0
  private lost = false
  /** Frames drawn so far (tests wait on it). */
  framesRendered = 0
  /** How many views the last frame drew (a view off-screen or of no size is skipped): the bench checks it. */
  viewsDrawn = 0
  /** performance.now() of the first frame that drew a view (the benchmark's "first frame"; also FIRST_FRAME_MARK). */
  firstFrameAt = 0
  /** What the last frame drew, summed over its views (the bench prints it). */
  readonly lastFrame = { calls: 0, triangles: 0, lines: 0, points: 0 }

  /** Returns null where the browser cannot give a WebGL2 context. */
  static create(): SharedRenderer | null {
    try {
      // The app makes the context itself and hands it to three.js: where there is none, three.js never
      // tries (it would log a console error before the app could show its own message).
      const canvas = document.createElement('canvas')
      // Its drawing buffer made at the size it will have (100vw × 100vh, the viewport's) at once: made at 300×150 and
      // resized, it was allocated twice, and with software GL the second allocation (multisampled) took 20–35 ms
      // before the first frame. The ResizeObserver corrects it where the CSS size turns out other.
      const ratio = pixelRatio()
      canvas.width = Math.max(1, Math.floor(window.innerWidth * ratio))
      canvas.height = Math.max(1, Math.floor(window.innerHeight * ratio))
      const context = canvas.getContext('webgl2', { antialias: true, alpha: true })
      if (!context) return null
      return new SharedRenderer(canvas, context)
    } catch {
      return null
    }
  }

  private constructor(canvas: HTMLCanvasElement, context: WebGL2RenderingContext) {
    this.canvas = canvas
    this.canvas.className = 'shared-canvas'
    this.canvas.setAttribute('aria-hidden', 'true')
    document.body.appendChild(this.canvas)
    this.three = new WebGLRenderer({ canvas: this.canvas, context, antialias: true, alpha: true })
    // The size the canvas was made with (its CSS size is the viewport's), so that nothing is allocated again.
    const ratio = pixelRatio()
    this.three.setDrawingBufferSize(canvas.width / ratio, canvas.height / ratio, ratio)
    this.three.setScissorTest(true)
    // One frame draws several views: its counts are summed over them (renderNow resets them).
    this.three.info.autoReset = false
    this.canvasObserver = new ResizeObserver(() => this.resizeCanvas())
    this.canvasObserver.observe(this.canvas)
    this.viewObserver = new ResizeObserver((entries) => {
      if (entries.some((entry) => this.isView(entry.target))) this.requestRender()
      else this.scheduleCheck()
    })
    this.layoutObserver = new MutationObserver(() => this.scheduleCheck())
    this.layoutObserver.observe(document.body, {
      childList: true,
      subtree: true,
      attributes: true,
      characterData: true,
    })
    this.resizeCanvas()
    this.canvas.addEventListener('webglcontextlost', this.handleLost)
    this.canvas.addEventListener('webglcontextrestored', this.handleRestored)
    window.addEventListener('scroll', this.requestRender, { passive: true, capture: true })
    // A view that moves without resizing (a <details> opening above it) must be redrawn too.
    document.addEventListener('toggle', this.requestRender, { capture: true })
  }

  get contextLost(): boolean {
    return this.lost
  }

  /** Adds a view; returns the function that removes it. */
  addView(view: View): () => void {
    this.views.add(view)
    this.viewObserver.observe(view.element)
    const ancestors = this.ancestorsOf(view.element)
    for (const ancestor of ancestors) {
      const count = this.watchedAncestors.get(ancestor) ?? 0
      if (count === 0) this.viewObserver.observe(ancestor)
      this.watchedAncestors.set(ancestor, count + 1)
    }
    this.requestRender()
    return () => {
      this.views.delete(view)
      this.drawnRects.delete(view)
      this.viewObserver.unobserve(view.element)
      for (const ancestor of ancestors) {
        const count = (this.watchedAncestors.get(ancestor) ?? 1) - 1
        if (count > 0) this.watchedAncestors.set(ancestor, count)
        else {
          this.watchedAncestors.delete(ancestor)
          this.viewObserver.unobserve(ancestor)
        }
      }
      this.requestRender()
    }
  }

  /** The views, in the order they were added (the export dialog draws them off screen, src/app/export). */
  viewList(): readonly View[] {
    return [...this.views]
  }

  /**
   * The cameras of the views, in the order the views were added: a language switch re-mounts the scene,
   * and the person's orbit and zoom should survive it.
   */
  saveCameras(): unknown[] {
    return [...this.views].map((view) => view.saveCamera?.())
  }

  /** Puts saved cameras back, view by view, where the new views are as many as the saved ones. */
  restoreCameras(saved: readonly unknown[]): void {
    const views = [...this.views]
    if (views.length !== saved.length) return
    views.forEach((view, index) => {
      if (saved[index] !== undefined) view.restoreCamera?.(saved[index])
    })
    this.requestRender()
  }

  /** Calls `callback` every animation frame (then draws) until the returned function is called. */
  animate(callback: FrameCallback): () => void {
    this.frameCallbacks.add(callback)
    this.requestRender()
    return () => {
      this.frameCallbacks.delete(callback)
    }
  }

  /** The element's ancestors up to <body> (the canvas is fixed: <html> and above never move a view). */
  private ancestorsOf(element: HTMLElement): Element[] {
    const ancestors: Element[] = []
    for (
      let node = element.parentElement;
      node && node !== document.documentElement;
      node = node.parentElement
    )
      ancestors.push(node)
    return ancestors
  }

  private isView(element: Element): boolean {
    for (const view of this.views) if (view.element === element) return true
    return false
  }

  /** Looks at the views' rectangles on the next animation frame (after the layout has settled for it). */
  private scheduleCheck(): void {
    if (this.settleRequest === 0 && this.views.size > 0)
      this.settleRequest = requestAnimationFrame(this.checkSettled)
  }

  /** Draws again if a view's rectangle is not where the last frame drew it. */
  private readonly checkSettled = (): void => {
    this.settleRequest = 0
    if (this.frameRequest !== 0 || this.lost) return // a frame is coming anyway
    for (const view of this.views) {
      const drawn = this.drawnRects.get(view)
      const now = view.element.getBoundingClientRect()
      if (!drawn) {
        this.requestRender()
        return
      }
      if (
        now.left !== drawn.left ||
        now.top !== drawn.top ||
        now.width !== drawn.width ||
        now.height !== drawn.height
      ) {
        this.requestRender()
        return
      }
    }
  }

  readonly requestRender = (): void => {
    if (this.frameRequest === 0) this.frameRequest = requestAnimationFrame(this.frame)
  }

  /** Calls `callback` once, after the next frame is drawn, with how many views it drew. */
  afterNextFrame(callback: (viewsDrawn: number) => void): void {
    this.nextFrameCallbacks.push(callback)
    this.requestRender()
  }

  onContextLost(listener: () => void): () => void {
    this.lostListeners.add(listener)
    return () => this.lostListeners.delete(listener)
  }

  onContextRestored(listener: () => void): () => void {
    this.restoredListeners.add(listener)
    return () => this.restoredListeners.delete(listener)
  }

  /** Draws every view now (also used by tests and screenshots). */
  renderNow(): void {
    if (this.lost) return
    const renderer = this.three
    const viewportHeight = this.canvas.clientHeight
    renderer.info.reset()
    // Where each view goes this frame, in the canvas's pixels (bottom-up, as WebGL counts them).
    const placed: { view: View; rect: DOMRect; area: CanvasArea }[] = []
    this.drawnRects.clear()
    for (const view of this.views) {
      const rect = view.element.getBoundingClientRect()
      this.drawnRects.set(view, rect) // where it was looked at, drawn or not (off-screen, no size)
      if (rect.width <= 0 || rect.height <= 0) continue
      if (
        rect.bottom < 0 ||
        rect.top > viewportHeight ||
        rect.right < 0 ||
        rect.left > this.canvas.clientWidth
      )
        continue
      // Whole pixels that cover the element: a fractional rectangle would be rounded inwards and leave
      // a one-pixel line of the page (the view's border) showing between views.
      const left = Math.floor(rect.left)
      const top = Math.floor(rect.top)
      const width = Math.ceil(rect.right) - left
      const height = Math.ceil(rect.bottom) - top
      placed.push({ view, rect, area: { left, bottom: viewportHeight - top - height, width, height } })
    }
    // Only what the views leave is cleared, not the whole canvas: each view clears its own rectangle (three's
    // autoClear, under the scissor) and nothing draws outside the views, so the rest of the canvas stays
    // transparent, except where a view was in the last frame and is not now (the page scrolled, a panel
    // opened). The browser keeps the drawing buffer between frames here, so those rectangles are cleared.
    // With software GL the whole-canvas clear was 2–4 ms of a 22–35 ms frame (bench/browser.bench.ts).
    renderer.setClearColor(0x000000, 0)
    // Set every frame: a restored context starts with three's state reset, the scissor test off.
    renderer.setScissorTest(true)
    for (const old of this.lastAreas) {
      if (placed.some(({ area }) => sameArea(area, old))) continue
      renderer.setScissor(old.left, old.bottom, old.width, old.height)
      renderer.clear()
    }
    this.lastAreas = placed.map(({ area }) => area)
    this.scheduleCheck()
    let drawnViews = 0
    for (const { view, rect, area } of placed) {
      renderer.setViewport(area.left, area.bottom, area.width, area.height)
      renderer.setScissor(area.left, area.bottom, area.width, area.height)
      const camera = view.camera
      if (camera instanceof PerspectiveCamera) {
        const aspect = rect.width / rect.height
        if (camera.aspect !== aspect) {
          camera.aspect = aspect
          camera.updateProjectionMatrix()
        }
      }
      view.beforeRender?.(rect.width, rect.height)
      renderer.render(view.scene, camera)
      drawnViews++
    }
    this.viewsDrawn = drawnViews
    const { calls, triangles, lines, points } = renderer.info.render
    Object.assign(this.lastFrame, { calls, triangles, lines, points })
    this.framesRendered++
    // A frame that drew no view (every view still of no size, or off-screen) is not the first frame. It is marked
    // with the standard User Timing call, which anyone can read: performance.getEntriesByName('first-frame').
    if (this.firstFrameAt === 0 && drawnViews > 0) {
      this.firstFrameAt = performance.now()
      performance.mark(FIRST_FRAME_MARK, { startTime: this.firstFrameAt })
    }
    for (const callback of this.nextFrameCallbacks.splice(0)) callback(drawnViews)
  }

  private readonly frame = (time: number): void => {
    this.frameRequest = 0
    const delta = this.lastFrameTime ? Math.min((time - this.lastFrameTime) / 1000, 0.1) : 1 / 60
    this.lastFrameTime = time
    if (this.frameCallbacks.size > 0) {
      for (const callback of [...this.frameCallbacks]) callback(delta, time / 1000)
    }
    this.renderNow()
    if (this.frameCallbacks.size > 0) this.requestRender()
    else this.lastFrameTime = 0
  }

  private resizeCanvas(): void {
    const width = this.canvas.clientWidth
    const height = this.canvas.clientHeight
    if (width === 0 || height === 0) return
    this.three.setPixelRatio(pixelRatio())
    this.three.setSize(width, height, false)
    this.renderNow()
  }

  private readonly handleLost = (event: Event): void => {
    event.preventDefault() // tells the browser we want the context back
    this.lost = true
    for (const listener of [...this.lostListeners]) listener()
  }

  private readonly handleRestored = (): void => {
    this.lost = false
    for (const listener of [...this.restoredListeners]) listener()
    this.requestRender()
  }
}
