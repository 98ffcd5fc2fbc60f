/**
 * A standard 3D view: scene, camera, lights, orbit controls, and a view on the shared renderer.
 * Every scene can build its views with this, so they look alike and clean up alike.
 */
import {
  AmbientLight,
  ArrowHelper,
  type BufferGeometry,
  CanvasTexture,
  Color,
  type Combine,
  DirectionalLight,
  EventDispatcher,
  Float32BufferAttribute,
  Group,
  type LineBasicMaterial,
  type Material,
  type Mesh,
  type MeshBasicMaterial,
  MultiplyOperation,
  PerspectiveCamera,
  Scene,
  SRGBColorSpace,
  Sprite,
  SpriteMaterial,
  Vector3,
} from 'three'
import type { OrbitControls } from 'three/addons/controls/OrbitControls.js'
import type { SharedRenderer, View } from './renderer'
import { afterFirstFrame } from './after-first-frame'
import { disposeObject } from './dispose'
import { orbitCamera, orbitMoveOf } from './keyboard-orbit'

/** Light and neutral: projectors wash out dark backgrounds, and the axis colours stay saturated on it. */
const STAGE_BACKGROUND = 0xf3f5f9

/** Axis colours used everywhere (x red, y green, z blue), matching the CSS variables --x, --y, --z. */
export const AXIS_COLORS = { x: 0xd62728, y: 0x1f9e3a, z: 0x1f5fbf } as const

export interface StageOptions {
  cameraPosition?: [number, number, number]
  target?: [number, number, number]
  /** The camera's up direction; the aircraft scenes use z up, like the lecture's roll-pitch-yaw frame. */
  up?: [number, number, number]
  fov?: number
  /** Orbit controls on the view element (mouse, touch, keyboard arrows when focused); default true. */
  controls?: boolean
  background?: number
  /**
   * Frame a sphere of this radius (about `target`) for any aspect ratio: before each draw whose aspect
   * changed, the camera moves along its line of sight to where the sphere fits both the vertical and
   * the horizontal field of view. A zoom the person made is kept as a ratio to that distance.
   */
  fitRadius?: number
  /**
   * Draws the scene's alpha-1 materials blended as well (see blendOpaqueMaterials), so they share shader
   * programs and pipeline state with its translucent ones: fewer to compile before the first frame.
   */
  blendOpaque?: boolean
}

/**
 * The camera's orbit controls as a view sees them, from the first frame on. three.js's OrbitControls
 * (5 kB gzip) is not needed to draw the first frame, so it loads after it (src/render/after-first-frame.ts) and
 * attaches a moment later: until then `target` and `enabled` are kept here and `update()` turns the camera
 * to the target; once attached they are the real controls' (the same Vector3), and its `change`, `start`
 * and `end` events are passed on.
 */
interface StageControls {
  readonly target: Vector3
  enabled: boolean
  update(): void
  addEventListener(type: ControlsEvent, listener: () => void): void
  removeEventListener(type: ControlsEvent, listener: () => void): void
  /** Resolves once the real OrbitControls listen to the view element (for tests and benchmarks). */
  readonly attached: Promise<void>
}

type ControlsEvent = 'change' | 'start' | 'end'

let orbitControlsModule: Promise<typeof import('three/addons/controls/OrbitControls.js')> | undefined

/** OrbitControls' module, loaded once, after the first frame. */
function loadOrbitControls(): Promise<typeof import('three/addons/controls/OrbitControls.js')> {
  orbitControlsModule ??= afterFirstFrame().then(() => import('three/addons/controls/OrbitControls.js'))
  return orbitControlsModule
}

function createControls(
  camera: PerspectiveCamera,
  element: HTMLElement,
  target: Vector3,
  onChange: () => void,
  /** Home: `capture` before the person's first move (a key, a drag), `restore` puts the camera back there. */
  home: { capture(): void; restore(): void },
): StageControls & { dispose(): void } {
  const events = new EventDispatcher<Record<ControlsEvent, object>>()
  let real: OrbitControls | null = null
  let enabled = true
  let disposed = false
  const forward = (type: ControlsEvent) => () => events.dispatchEvent({ type })
  const forwards = { change: forward('change'), start: forward('start'), end: forward('end') }
  events.addEventListener('change', onChange)
  // The keyboard's path (./keyboard-orbit.ts): heard on the window after the shell's handler, so a key the shell or
  // the scene took (its default prevented) stays theirs.
  const onKey = (event: KeyboardEvent): void => {
    if (event.target !== element || event.defaultPrevented || !(real?.enabled ?? enabled)) return
    const move = orbitMoveOf(event)
    if (!move) return
    event.preventDefault()
    home.capture()
    if (move === 'home') home.restore()
    else orbitCamera(camera, target, move)
    real?.update()
    events.dispatchEvent({ type: 'change' })
  }
  window.addEventListener('keydown', onKey)
  const attached = loadOrbitControls().then(({ OrbitControls }) => {
    if (disposed) return
    const controls = new OrbitControls(camera, element)
    // The view's target vector is the controls' own: whatever a view set on it before is kept.
    controls.target = target
    controls.enableDamping = false
    controls.enabled = enabled
    controls.update()
    controls.addEventListener('start', home.capture)
    for (const type of ['change', 'start', 'end'] as const) controls.addEventListener(type, forwards[type])
    real = controls
  })
  attached.catch((error: unknown) => console.warn('orbit controls failed to load', error))
  return {
    target,
    get enabled() {
      return real?.enabled ?? enabled
    },
    set enabled(on: boolean) {
      enabled = on
      if (real) real.enabled = on
    },
    update() {
      if (real) real.update()
      else camera.lookAt(target)
    },
    addEventListener: (type, listener) => events.addEventListener(type, listener),
    removeEventListener: (type, listener) => events.removeEventListener(type, listener),
    attached: attached.catch(() => undefined),
    dispose() {
      disposed = true
      window.removeEventListener('keydown', onKey)
      events.removeEventListener('change', onChange)
      real?.dispose()
      real = null
    },
  }
}

/**
 * The options of a view in the lecture's roll-pitch-yaw frame (the aircraft, the gimbal, the quaternion lab): z up,
 * seen from `cameraPosition`, framed to hold a sphere of `fitRadius` in any aspect ratio, blended as one pipeline.
 */
export function zUpStageOptions(
  cameraPosition: [number, number, number],
  fitRadius: number,
  fov = 40,
): StageOptions {
  return { blendOpaque: true, up: [0, 0, 1], cameraPosition, fov, fitRadius }
}

export interface Stage {
  readonly scene: Scene
  readonly camera: PerspectiveCamera
  readonly controls: StageControls | null
  readonly view: View
  /** Redraws once (use after changing the scene while nothing animates). */
  requestRender(): void
  /** Removes the view and disposes everything in the scene. */
  dispose(): void
}

export function createStage(
  renderer: SharedRenderer,
  element: HTMLElement,
  options: StageOptions = {},
): Stage {
  const scene = new Scene()
  scene.background = new Color(options.background ?? STAGE_BACKGROUND)
  const camera = new PerspectiveCamera(options.fov ?? 45, 1, 0.01, 1000)
  if (options.up) camera.up.set(...options.up)
  camera.position.set(...(options.cameraPosition ?? [4, 3, 5]))
  const target = new Vector3(...(options.target ?? [0, 0, 0]))
  camera.lookAt(target)
  scene.add(new AmbientLight(0xffffff, 1.2))
  const sun = new DirectionalLight(0xffffff, 2.2)
  sun.position.set(3, 5, 4)
  scene.add(sun)
  const fill = new DirectionalLight(0xffffff, 0.8)
  fill.position.set(-4, -2, -3)
  scene.add(fill)

  /** The camera's offset from its target before the person first moved it (the scene had placed it by then). */
  let startOffset: Vector3 | null = null
  const controls =
    options.controls === false
      ? null
      : createControls(camera, element, target, renderer.requestRender, {
          capture: () => void (startOffset ??= camera.position.clone().sub(target)),
          restore: () => {
            if (!startOffset) return
            // The direction and distance it started at, about the target as the scene has it now (the scale
            // scene's follows the airport); at the distance the fit chose for this aspect (a zoom is forgotten).
            const offset = startOffset.clone()
            if (fitted.distance > 0) offset.setLength(fitted.distance)
            camera.position.copy(target).add(offset)
            camera.lookAt(target)
          },
        })
  if (options.blendOpaque) blendOpaqueMaterials(scene)
  shareUnlitProgram(scene)
  const view: View = { element, scene, camera }
  /** The aspect and distance the camera was last fitted for (fitRadius), so a zoom is kept as a ratio. */
  let fitted = { aspect: 0, distance: 0 }
  if (options.fitRadius !== undefined) {
    const radius = options.fitRadius
    const offset = new Vector3()
    view.beforeRender = (width, height) => {
      const aspect = width / height
      if (aspect === fitted.aspect || !(aspect > 0)) return
      const distance = fitDistance(radius, camera.fov, aspect)
      const pivot = target
      offset.subVectors(camera.position, pivot)
      const zoom = fitted.distance > 0 ? offset.length() / fitted.distance : 1
      offset.setLength(distance * zoom)
      camera.position.copy(pivot).add(offset)
      camera.lookAt(pivot)
      fitted = { aspect, distance }
    }
  }
  view.saveCamera = () => ({
    position: camera.position.toArray(),
    quaternion: camera.quaternion.toArray(),
    target: target.toArray(),
    fitted: { ...fitted },
  })
  view.restoreCamera = (saved) => {
    const camera0 = saved as {
      position: [number, number, number]
      quaternion: [number, number, number, number]
      target: [number, number, number]
      fitted: { aspect: number; distance: number }
    }
    camera.position.fromArray(camera0.position)
    camera.quaternion.fromArray(camera0.quaternion)
    if (controls) target.fromArray(camera0.target)
    fitted = { ...camera0.fitted }
    controls?.update()
  }
  const removeView = renderer.addView(view)
  return {
    scene,
    camera,
    controls,
    view,
    requestRender: renderer.requestRender,
    dispose() {
      removeView()
      controls?.dispose()
      for (const child of [...scene.children]) disposeObject(child)
    },
  }
}

/**
 * The camera distance at which a sphere of `radius` fits a perspective view of vertical field of view
 * `fovDegrees` and this aspect ratio: r / sin(φ/2), with φ the narrower of the vertical and the
 * horizontal field of view (tan(φh/2) = aspect · tan(φv/2)).
 */
export function fitDistance(radius: number, fovDegrees: number, aspect: number): number {
  const vertical = (fovDegrees * Math.PI) / 180
  const horizontal = 2 * Math.atan(Math.tan(vertical / 2) * aspect)
  return radius / Math.sin(Math.min(vertical, horizontal) / 2)
}

/** The white outline around a label's text, in canvas pixels. */
const LABEL_STROKE = 6

/** A text label that always faces the camera (a sprite with a canvas texture). */
export function createLabel(text: string, color = '#111', size = 0.35): Sprite {
  const font = 'bold 44px system-ui, sans-serif'
  const canvas = document.createElement('canvas')
  // A canvas in memory, not on the GPU: an accelerated 2D canvas costs the first frame a GPU command buffer of its
  // own, and the texture upload a read back from it; the label is drawn once and uploaded once.
  const context = canvas.getContext('2d', { willReadFrequently: true })
  if (context) context.font = font
  // The canvas fits the text (a fixed width cut longer labels such as "oś obrotu").
  const textWidth = context ? context.measureText(text).width : 100
  // Resizing the canvas resets its context's state (the font among it), so the drawing sets it again.
  canvas.width = Math.max(128, Math.ceil(textWidth + 24))
  canvas.height = 64
  if (context) {
    context.font = font
    context.textAlign = 'center'
    context.textBaseline = 'middle'
    context.lineWidth = LABEL_STROKE
    context.strokeStyle = 'rgba(255,255,255,0.9)'
    context.strokeText(text, canvas.width / 2, 34)
    context.fillStyle = color
    context.fillText(text, canvas.width / 2, 34)
  }
  const texture = new CanvasTexture(canvas)
  texture.colorSpace = SRGBColorSpace // the canvas is drawn in sRGB; without this the colours wash out
  const sprite = new Sprite(new SpriteMaterial({ map: texture, depthTest: false, transparent: true }))
  sprite.scale.set((size * canvas.width) / 64, size, 1)
  sprite.renderOrder = 10
  // What labels.ts needs to tell where the text is drawn: its width as a share of the sprite's (stroke included).
  sprite.userData.text = text
  sprite.userData.inkWidth = Math.min(1, (textWidth + LABEL_STROKE) / canvas.width)
  return sprite
}

/** Three coloured arrows with labels; `names` overrides the labels (e.g. x′, y′, z′ for local axes). */
export function createAxes(length = 1.5, names: [string, string, string] = ['x', 'y', 'z']): Group {
  const group = new Group()
  const directions: [Vector3, number, string][] = [
    [new Vector3(1, 0, 0), AXIS_COLORS.x, '#b01e1e'],
    [new Vector3(0, 1, 0), AXIS_COLORS.y, '#167a2c'],
    [new Vector3(0, 0, 1), AXIS_COLORS.z, '#1a4f9e'],
  ]
  directions.forEach(([direction, color, css], i) => {
    group.add(new ArrowHelper(direction, new Vector3(), length, color, length * 0.12, length * 0.06))
    const label = createLabel(names[i], css)
    label.position.copy(direction).multiplyScalar(length * 1.12)
    group.add(label)
  })
  return group
}

/** The render order of an alpha-1 mesh drawn blended: before every translucent object (order 0), as if opaque. */
const ALPHA_ONE_ORDER = -1

/**
 * Makes every material in the scene draw with blending (three's `transparent`), checked before each render.
 *
 * Why: three compiles an opaque and a blended variant of a material type as two programs, and SwiftShader
 * compiles one more pipeline for each (program, blend state) on its first draw; both come before the first
 * frame. A material of opacity 1 drawn blended looks the same: each sample becomes the source colour with
 * alpha 1, whatever was behind it. Its object is drawn with render order −1, before the translucent objects
 * (order 0, sorted back to front among themselves as before) and the labels (10), so the translucent objects
 * still blend over everything that was opaque. While such a material's opacity is below 1 (a scene fades
 * it), its object is drawn at order 0 among the translucent ones again.
 *
 * A double-sided one is drawn in a single pass (forceSinglePass), as it was opaque.
 *
 * The cost: alpha-1 objects are sorted back to front instead of front to back, so hidden surfaces are shaded
 * more often. Scenes with much overdraw should not use it.
 */
export function blendOpaqueMaterials(scene: Scene): void {
  const before = scene.onBeforeRender
  scene.onBeforeRender = (...args) => {
    before.apply(scene, args)
    scene.traverse((node) => {
      const material = (node as { material?: Material | Material[] }).material
      if (!material || Array.isArray(material)) return
      if (!material.transparent) {
        material.transparent = true
        // Drawn in one pass, as when opaque: three draws a blended double-sided material as its back faces, then
        // its front faces, with two programs (flipped and not) instead of the one double-sided program.
        material.forceSinglePass = true
        material.userData.drawnBlended = true
      }
      if (
        material.userData.drawnBlended &&
        (node.renderOrder === 0 || node.renderOrder === ALPHA_ONE_ORDER)
      ) {
        node.renderOrder = material.opacity >= 1 ? ALPHA_ONE_ORDER : 0
      }
    })
  }
}

/**
 * Gives a geometry a vertex colour (white by default: it leaves the material's colour as it is), so a plain mesh
 * can share the vertex-coloured aircraft's program (`vertexColors: true`). Returns the geometry.
 */
export function withVertexColor<T extends BufferGeometry>(geometry: T, hex = 0xffffff): T {
  const count = geometry.getAttribute('position').count
  const color = new Color(hex)
  const colors = new Float32Array(count * 3)
  for (let i = 0; i < count; i++) color.toArray(colors, 3 * i)
  geometry.setAttribute('color', new Float32BufferAttribute(colors, 3))
  return geometry
}

/**
 * Puts the scene's unlit meshes (MeshBasicMaterial) and its lines (LineBasicMaterial) in one shader program, once,
 * before the scene's first render.
 *
 * Why: three.js keys a program by the shader and its parameters, and the two materials share the 'basic' shader but
 * differ in two parameters that change nothing they draw, so each gets a program of its own (SwiftShader compiles and
 * links each in 80–135 ms before the first frame):
 * - `combine` (how an environment map mixes in): MeshBasicMaterial has MultiplyOperation, LineBasicMaterial none;
 *   the shader reads it only with an envMap. The lines are given the meshes' value.
 * - a normal attribute in the geometry (`#define HAS_NORMAL`): the basic shader reads normals only with an envMap or
 *   for shadow maps (none here). A mesh's normals are dropped when every mesh of the scene that draws its geometry is
 *   unlit without an envMap, before the geometry reaches the GPU (the cones of the axis arrows, markers, guides).
 * Objects added after the first render are left as they are (a program they need is compiled when they appear).
 */
export function shareUnlitProgram(scene: Scene): void {
  let done = false
  const before = scene.onBeforeRender
  scene.onBeforeRender = (...args) => {
    if (!done) {
      done = true
      const lit = new Set<BufferGeometry>()
      const unlit = new Set<BufferGeometry>()
      scene.traverse((node) => {
        const { material, geometry } = node as { material?: Material | Material[]; geometry?: BufferGeometry }
        if (!material || !geometry) return
        const materials = Array.isArray(material) ? material : [material]
        for (const m of materials) {
          if ((m as LineBasicMaterial).isLineBasicMaterial && !('combine' in m)) {
            ;(m as LineBasicMaterial & { combine: Combine }).combine = MultiplyOperation
          }
        }
        const basic = materials.every(
          (m) => (m as MeshBasicMaterial).isMeshBasicMaterial && !(m as MeshBasicMaterial).envMap,
        )
        if ((node as Mesh).isMesh && basic) unlit.add(geometry)
        else lit.add(geometry)
      })
      for (const geometry of unlit) {
        if (!lit.has(geometry) && geometry.getAttribute('normal')) geometry.deleteAttribute('normal')
      }
    }
    before.apply(scene, args)
  }
}
