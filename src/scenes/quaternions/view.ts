/**
 * The quaternion lab's 3D view: the unit sphere, the axis v̂ with a knob to drag, the point p, and the arcs of
 * q p q⁻¹ (by θ) and q⁻¹ p q (by −θ) on the circle p moves on. One view on the shared renderer (createStage).
 *
 * The arcs are tubes with a fixed number of vertices, rewritten in place when the rotation changes, so dragging
 * allocates nothing on the GPU side (three.js manual, "How to update things").
 */
import {
  BufferAttribute,
  BufferGeometry,
  CanvasTexture,
  ConeGeometry,
  CylinderGeometry,
  DoubleSide,
  Group,
  LineBasicMaterial,
  LineLoop,
  Mesh,
  MeshBasicMaterial,
  MeshLambertMaterial,
  Ray,
  SRGBColorSpace,
  Raycaster,
  Sphere,
  SphereGeometry,
  Sprite,
  SpriteMaterial,
  Vector2,
  Vector3,
} from 'three'
import type { SharedRenderer } from '../../render/renderer'
import { toThreeVector } from '../../render/convert'
import { createAxes, createStage, zUpStageOptions } from '../../render/stage'
import type { DisposeBag } from '../../render/dispose'
import { rotationCircleInto } from './rotation-model'

export const COLORS = {
  axis: 0x7b2cbf,
  point: 0x222222,
  rotated: 0xe8590c,
  inverse: 0x0c8599,
  composed: 0xc2255c,
  otherOrder: 0x5c940d,
} as const

const css = (color: number): string => `#${color.toString(16).padStart(6, '0')}`
export const CSS_COLORS = Object.fromEntries(Object.entries(COLORS).map(([k, v]) => [k, css(v)])) as Record<
  keyof typeof COLORS,
  string
>

const ARC_SEGMENTS = 96
const TUBE_SIDES = 8
const TUBE_RADIUS = 0.022
const CIRCLE_POINTS = 128
/**
 * The facets of the point markers and the axis knob: they are 20–30 px across at 1280×720 (about 45 in the lecture's
 * 1920×1080), shaded smooth, so a 12 × 8 sphere's outline stays within 0.5 px of a circle at 1280 (1 − cos 15° of a
 * 15 px radius) with 176 triangles each instead of 16 × 12's 352: software GL pays for every triangle.
 */
const MARKER_SEGMENTS = [12, 8] as const
const KNOB_RADIUS = 0.09
/** The knob is easier to grab than it looks (a touch is a blunt pointer). */
const KNOB_PICK_RADIUS = 0.2

/** A camera-facing text label sized to its text (stage.createLabel has a fixed 128-pixel canvas). */
function textSprite(text: string, color: string, height = 0.2): Sprite {
  const canvas = document.createElement('canvas')
  const fontSize = 48
  // In memory, not on the GPU, as stage.createLabel's (drawn once, uploaded once).
  const context = canvas.getContext('2d', { willReadFrequently: true })
  const font = `bold ${fontSize}px system-ui, 'DejaVu Sans', sans-serif`
  let width = 64
  if (context) {
    context.font = font
    width = Math.ceil(context.measureText(text).width) + 16
  }
  canvas.width = width
  canvas.height = 64
  if (context) {
    context.font = font
    context.textAlign = 'center'
    context.textBaseline = 'middle'
    context.lineWidth = 8
    context.strokeStyle = 'rgba(255,255,255,0.95)'
    context.strokeText(text, width / 2, 34)
    context.fillStyle = color
    context.fillText(text, width / 2, 34)
  }
  const texture = new CanvasTexture(canvas)
  texture.colorSpace = SRGBColorSpace // canvas colours are sRGB; without this they come out washed out
  const sprite = new Sprite(new SpriteMaterial({ map: texture, depthTest: false, transparent: true }))
  sprite.scale.set((height * width) / 64, height, 1)
  sprite.renderOrder = 10
  return sprite
}

/** A tube along an arc of a rotation circle, rewritten in place. */
class ArcTube {
  readonly mesh: Mesh
  readonly head: Mesh
  private readonly positions: Float32Array
  private readonly normals: Float32Array
  private readonly geometry = new BufferGeometry()
  private readonly tangent = new Vector3()
  private readonly up = new Vector3(0, 1, 0)

  constructor(color: number) {
    const vertices = (ARC_SEGMENTS + 1) * TUBE_SIDES
    this.positions = new Float32Array(vertices * 3)
    this.normals = new Float32Array(vertices * 3)
    const index: number[] = []
    for (let i = 0; i < ARC_SEGMENTS; i++) {
      for (let j = 0; j < TUBE_SIDES; j++) {
        const a = i * TUBE_SIDES + j
        const b = i * TUBE_SIDES + ((j + 1) % TUBE_SIDES)
        const c = a + TUBE_SIDES
        const d = b + TUBE_SIDES
        index.push(a, c, b, b, c, d)
      }
    }
    this.geometry.setIndex(index)
    this.geometry.setAttribute('position', new BufferAttribute(this.positions, 3))
    this.geometry.setAttribute('normal', new BufferAttribute(this.normals, 3))
    const material = new MeshLambertMaterial({ color, side: DoubleSide })
    this.mesh = new Mesh(this.geometry, material)
    this.mesh.frustumCulled = false
    this.head = new Mesh(new ConeGeometry(0.06, 0.16, 16), material)
  }

  /** The arc from angle 0 to `sweep` on the circle (c, u, w, r) about the unit axis. */
  update(circle: ArrayLike<number>, r: number, sweep: number, axis: ArrayLike<number>): void {
    const visible = r > 0 && Math.abs(sweep) > 1e-6
    this.mesh.visible = visible
    this.head.visible = visible
    if (!visible) return
    const [cx, cy, cz, ux, uy, uz, wx, wy, wz] = [
      circle[0],
      circle[1],
      circle[2],
      circle[3],
      circle[4],
      circle[5],
      circle[6],
      circle[7],
      circle[8],
    ]
    const p = this.positions
    const n = this.normals
    for (let i = 0; i <= ARC_SEGMENTS; i++) {
      const alpha = (sweep * i) / ARC_SEGMENTS
      const ca = Math.cos(alpha),
        sa = Math.sin(alpha)
      // radial direction at this point, and the point itself
      const rx = ca * ux + sa * wx,
        ry = ca * uy + sa * wy,
        rz = ca * uz + sa * wz
      const px = cx + r * rx,
        py = cy + r * ry,
        pz = cz + r * rz
      for (let j = 0; j < TUBE_SIDES; j++) {
        const phi = (2 * Math.PI * j) / TUBE_SIDES
        const cp = Math.cos(phi),
          sp = Math.sin(phi)
        const nx = cp * rx + sp * axis[0],
          ny = cp * ry + sp * axis[1],
          nz = cp * rz + sp * axis[2]
        const k = 3 * (i * TUBE_SIDES + j)
        p[k] = px + TUBE_RADIUS * nx
        p[k + 1] = py + TUBE_RADIUS * ny
        p[k + 2] = pz + TUBE_RADIUS * nz
        n[k] = nx
        n[k + 1] = ny
        n[k + 2] = nz
      }
    }
    this.geometry.attributes.position.needsUpdate = true
    this.geometry.attributes.normal.needsUpdate = true
    // The arrowhead at the end, pointing along the motion.
    const ce = Math.cos(sweep),
      se = Math.sin(sweep),
      direction = Math.sign(sweep)
    this.tangent.set(
      direction * (-se * ux + ce * wx),
      direction * (-se * uy + ce * wy),
      direction * (-se * uz + ce * wz),
    )
    this.head.quaternion.setFromUnitVectors(this.up, this.tangent)
    this.head.position.set(
      cx + r * (ce * ux + se * wx),
      cy + r * (ce * uy + se * wy),
      cz + r * (ce * uz + se * wz),
    )
    this.head.position.addScaledVector(this.tangent, -0.06)
  }
}

export interface ViewLabels {
  point: string
  rotated: string
  inverse: string
  axis: string
  composed: string
  otherOrder: string
  /** The accessible name of the knob's keyboard handle (what its arrows do). */
  knobHandle: string
}

interface ViewInput {
  axis: ArrayLike<number>
  thetaRadians: number
  point: ArrayLike<number>
  rotated: ArrayLike<number>
  rotatedInverse: ArrayLike<number>
  composition: { show: boolean; inOneGo: ArrayLike<number>; otherOrder: ArrayLike<number> } | null
}

export interface RotationView {
  update(input: ViewInput): void
  /** Whether the axis knob is being dragged (for inspect()). */
  readonly dragging: boolean
  /** Where the knob is on screen, in client pixels (for tests and the exercise checker). */
  knobClientPosition(): { x: number; y: number }
}

/**
 * Builds the view in `element`. `onAxisDrag` receives a unit axis while the knob is dragged.
 * Everything is registered in `bag` (the stage, its scene, the listeners).
 */
export function createRotationView(
  renderer: SharedRenderer,
  element: HTMLElement,
  listenOn: HTMLElement,
  labels: ViewLabels,
  bag: DisposeBag,
  onAxisDrag: (axis: number[]) => void,
): RotationView {
  // fitRadius: the unit sphere, the axes (1.45) and their labels, for any aspect ratio.
  const stage = createStage(renderer, element, zUpStageOptions([3.3, 2.3, 1.9], 1.8))
  bag.add(() => stage.dispose())
  const { scene, camera } = stage
  scene.add(createAxes(1.45))

  // The unit sphere (v̂ lives on it): a faint shell and three great circles.
  scene.add(
    new Mesh(
      // 32 × 16: at opacity 0.1 its outline, off the circle by at most 1 − cos(π/32) ≈ 0.5% of the radius, is not seen.
      new SphereGeometry(1, 32, 16),
      new MeshBasicMaterial({ color: 0x8fa3bf, transparent: true, opacity: 0.1, depthWrite: false }),
    ),
  )
  const circleGeometry = (): BufferGeometry => {
    const points = new Float32Array(CIRCLE_POINTS * 3)
    const g = new BufferGeometry()
    g.setAttribute('position', new BufferAttribute(points, 3))
    return g
  }
  const greatCircleMaterial = new LineBasicMaterial({ color: 0xa6b3c6 })
  for (let plane = 0; plane < 3; plane++) {
    const g = circleGeometry()
    const position = g.attributes.position as BufferAttribute
    for (let i = 0; i < CIRCLE_POINTS; i++) {
      const a = (2 * Math.PI * i) / CIRCLE_POINTS
      const v = [Math.cos(a), Math.sin(a), 0]
      position.setXYZ(i, v[(3 - plane) % 3], v[(4 - plane) % 3], v[(5 - plane) % 3])
    }
    scene.add(new LineLoop(g, greatCircleMaterial))
  }

  // The axis: a rod through the origin, the knob at v̂, and its label. The closed meshes are double-sided like the
  // open arc tubes (their back faces are hidden behind their front faces): one lit program for all of them.
  const axisGroup = new Group()
  const rod = new Mesh(
    new CylinderGeometry(0.018, 0.018, 3.2, 12),
    new MeshLambertMaterial({ color: COLORS.axis, side: DoubleSide }),
  )
  axisGroup.add(rod)
  scene.add(axisGroup)
  const knob = new Mesh(
    new SphereGeometry(KNOB_RADIUS, MARKER_SEGMENTS[0], MARKER_SEGMENTS[1]),
    new MeshLambertMaterial({ color: COLORS.axis, emissive: 0x2a0a45, side: DoubleSide }),
  )
  scene.add(knob)
  const axisLabel = textSprite(labels.axis, css(COLORS.axis))
  scene.add(axisLabel)

  // The rotation circle of p (faint), the arcs, and the points.
  const orbit = circleGeometry()
  scene.add(new LineLoop(orbit, new LineBasicMaterial({ color: 0x9aa0a8 })))
  const forward = new ArcTube(COLORS.rotated)
  const backward = new ArcTube(COLORS.inverse)
  scene.add(forward.mesh, forward.head, backward.mesh, backward.head)

  const marker = (color: number, radius: number): Mesh =>
    new Mesh(
      new SphereGeometry(radius, MARKER_SEGMENTS[0], MARKER_SEGMENTS[1]),
      new MeshLambertMaterial({ color, side: DoubleSide }),
    )
  const pointMarker = marker(COLORS.point, 0.065)
  const rotatedMarker = marker(COLORS.rotated, 0.07)
  const inverseMarker = marker(COLORS.inverse, 0.07)
  const composedMarker = marker(COLORS.composed, 0.06)
  const otherOrderMarker = marker(COLORS.otherOrder, 0.06)
  scene.add(pointMarker, rotatedMarker, inverseMarker, composedMarker, otherOrderMarker)
  const pointLabel = textSprite(labels.point, css(COLORS.point))
  const rotatedLabel = textSprite(labels.rotated, css(COLORS.rotated))
  const inverseLabel = textSprite(labels.inverse, css(COLORS.inverse))
  const composedLabel = textSprite(labels.composed, css(COLORS.composed), 0.17)
  const otherOrderLabel = textSprite(labels.otherOrder, css(COLORS.otherOrder), 0.17)
  scene.add(pointLabel, rotatedLabel, inverseLabel, composedLabel, otherOrderLabel)

  const circle = new Float64Array(9)
  const yAxis = new Vector3(0, 1, 0)
  const scratch = new Vector3()
  const unitAxis = new Vector3(0, 0, 1)
  const placeLabel = (label: Sprite, at: ArrayLike<number>, lift = 0.16): void => {
    toThreeVector(at, label.position)
    // Lift labels away from the origin, so they sit beside their marker rather than on it.
    scratch.copy(label.position)
    if (scratch.lengthSq() < 1e-12) scratch.set(0, 0, 1)
    label.position.addScaledVector(scratch.normalize(), lift)
    label.position.z += 0.05
  }

  const update = (input: ViewInput): void => {
    toThreeVector(input.axis, unitAxis).normalize()
    rod.quaternion.setFromUnitVectors(yAxis, unitAxis)
    knob.position.copy(unitAxis)
    axisLabel.position.copy(unitAxis).multiplyScalar(1.3)

    const r = rotationCircleInto(circle, input.axis, input.point)
    const orbitPositions = orbit.attributes.position as BufferAttribute
    for (let i = 0; i < CIRCLE_POINTS; i++) {
      const a = (2 * Math.PI * i) / CIRCLE_POINTS
      const ca = Math.cos(a),
        sa = Math.sin(a)
      orbitPositions.setXYZ(
        i,
        circle[0] + r * (ca * circle[3] + sa * circle[6]),
        circle[1] + r * (ca * circle[4] + sa * circle[7]),
        circle[2] + r * (ca * circle[5] + sa * circle[8]),
      )
    }
    orbitPositions.needsUpdate = true
    forward.update(circle, r, input.thetaRadians, input.axis)
    backward.update(circle, r, -input.thetaRadians, input.axis)

    toThreeVector(input.point, pointMarker.position)
    toThreeVector(input.rotated, rotatedMarker.position)
    toThreeVector(input.rotatedInverse, inverseMarker.position)
    placeLabel(pointLabel, input.point)
    placeLabel(rotatedLabel, input.rotated)
    placeLabel(inverseLabel, input.rotatedInverse)

    const composition = input.composition
    const showComposition = composition !== null && composition.show
    for (const object of [composedMarker, otherOrderMarker, composedLabel, otherOrderLabel])
      object.visible = showComposition
    if (composition && showComposition) {
      toThreeVector(composition.inOneGo, composedMarker.position)
      toThreeVector(composition.otherOrder, otherOrderMarker.position)
      placeLabel(composedLabel, composition.inOneGo, 0.34)
      placeLabel(otherOrderLabel, composition.otherOrder, 0.34)
    }
    stage.requestRender()
    placeHandle()
  }

  // ----- dragging the knob (mouse, pen, touch) -----
  const raycaster = new Raycaster()
  const pointer = new Vector2()
  const unitSphere = new Sphere(new Vector3(), 1)
  const knobSphere = new Sphere(new Vector3(), KNOB_PICK_RADIUS)
  const hit = new Vector3()
  let dragging: number | null = null

  const setRay = (event: PointerEvent): Ray => {
    const rect = element.getBoundingClientRect()
    pointer.set(
      ((event.clientX - rect.left) / rect.width) * 2 - 1,
      -((event.clientY - rect.top) / rect.height) * 2 + 1,
    )
    raycaster.setFromCamera(pointer, camera)
    return raycaster.ray
  }
  const overKnob = (event: PointerEvent): boolean => {
    knobSphere.center.copy(knob.position)
    return setRay(event).intersectsSphere(knobSphere)
  }

  bag.listen(
    listenOn,
    'pointerdown',
    (event) => {
      const e = event as PointerEvent
      if (!element.contains(e.target as Node) || !overKnob(e)) return
      // Capture phase on an ancestor: OrbitControls (on the view element) never sees this press.
      e.stopPropagation()
      e.preventDefault()
      dragging = e.pointerId
      if (stage.controls) stage.controls.enabled = false
      element.setPointerCapture?.(e.pointerId)
    },
    { capture: true },
  )
  bag.listen(element, 'pointermove', (event) => {
    const e = event as PointerEvent
    if (dragging === null) {
      element.style.cursor = e.pointerType === 'mouse' && overKnob(e) ? 'grab' : ''
      return
    }
    if (e.pointerId !== dragging) return
    const ray = setRay(e)
    // On the sphere where the ray meets it; past its edge, the sphere's outline nearest the ray.
    if (!ray.intersectSphere(unitSphere, hit)) ray.closestPointToPoint(unitSphere.center, hit)
    if (hit.lengthSq() < 1e-12) return
    hit.normalize()
    onAxisDrag([hit.x, hit.y, hit.z])
  })
  const endDrag = (event: Event): void => {
    const e = event as PointerEvent
    if (dragging === null || e.pointerId !== dragging) return
    dragging = null
    if (stage.controls) stage.controls.enabled = true
    element.style.cursor = ''
  }
  bag.listen(element, 'pointerup', endDrag)
  bag.listen(element, 'pointercancel', endDrag)

  // ----- the knob by keyboard (WCAG 2.1.1): a focusable handle over it, whose arrows turn v̂ by 5° a press -----
  // (← → about the screen's vertical, ↑ ↓ about its horizontal, through the centre), as a drag across the sphere.
  const handle = document.createElement('button')
  handle.type = 'button'
  handle.className = 'quat-knob-handle'
  handle.setAttribute('aria-label', labels.knobHandle)
  handle.title = labels.knobHandle
  listenOn.append(handle)
  bag.add(() => handle.remove())
  // Only while it has the focus: it is unseen otherwise, and placing it reads the layout, which every frame of a
  // turning θ would pay for.
  const placeHandle = (): void => {
    if (document.activeElement !== handle) return
    const at = knobAt()
    const box = listenOn.getBoundingClientRect()
    handle.style.setProperty('left', `${at.x - box.left}px`)
    handle.style.setProperty('top', `${at.y - box.top}px`)
  }
  const KEY_TURN = (5 * Math.PI) / 180
  const turns: Record<string, [number, number]> = {
    ArrowLeft: [-1, 0],
    ArrowRight: [1, 0],
    ArrowUp: [0, -1],
    ArrowDown: [0, 1],
  }
  bag.listen(handle, 'focus', placeHandle)
  bag.listen(handle, 'keydown', (event) => {
    const e = event as KeyboardEvent
    const step = turns[e.key]
    if (!step || e.altKey || e.ctrlKey || e.metaKey) return
    e.preventDefault()
    e.stopPropagation() // the arrows are the knob's here: not θ's (← →) nor the camera's
    camera.updateMatrixWorld()
    const up = new Vector3().setFromMatrixColumn(camera.matrixWorld, 1)
    const right = new Vector3().setFromMatrixColumn(camera.matrixWorld, 0)
    const next = knob.position.clone().normalize()
    next
      .applyAxisAngle(up, step[0] * KEY_TURN)
      .applyAxisAngle(right, step[1] * KEY_TURN)
      .normalize()
    onAxisDrag([next.x, next.y, next.z])
  })
  const knobAt = (): { x: number; y: number } => {
    const rect = element.getBoundingClientRect()
    camera.updateMatrixWorld()
    scratch.copy(knob.position).project(camera)
    return {
      x: rect.left + ((scratch.x + 1) / 2) * rect.width,
      y: rect.top + ((1 - scratch.y) / 2) * rect.height,
    }
  }
  // The handle follows the knob: after each update, and when the camera turns.
  stage.controls?.addEventListener('change', placeHandle)
  bag.add(() => stage.controls?.removeEventListener('change', placeHandle))

  return {
    update,
    get dragging() {
      return dragging !== null
    },
    knobClientPosition: knobAt,
  }
}
