/**
 * The interpolation scene's 3D views: one per method side by side (cameras in step), or all methods
 * overlaid in one. Each shows the aircraft at t, the trails of its nose and right wing tip on a sphere,
 * and (where slerp is not shown) slerp's trails, dashed, as the reference. The caption band under each
 * view names its method(s) and gives the numbers at t.
 *
 * Dragging in a view turns the start or the end keyframe when the panel asks for it.
 */
import { Mesh, MeshBasicMaterial, Quaternion, SphereGeometry, Vector3 } from 'three'
import type { SharedRenderer } from '../../render/renderer'
import type { Lang } from '../../ui/i18n'
import { createStage, createAxes, type Stage, zUpStageOptions } from '../../render/stage'
import { guideSphere } from '../../render/sphere-grid'
import { DisposeBag, disposeObject } from '../../render/dispose'
import { createAircraft, AIRCRAFT_POINTS, type Aircraft } from '../../render/aircraft'
import { toThreeQuaternion } from '../../render/convert'
import { TRAIL_POINT_STEP, WideLine, WideLineGeometry, WideLineMaterial } from '../../render/wide-line'
import { computeLineDistances } from '../../render/wide-line-dashes'
import { el } from '../../ui/dom'
import type { SceneFrame } from '../../ui/scene-frame'
import { formatDegrees, formatTuple } from '../../ui/format'
import type { Quat } from '../../math'
import { SAMPLE_SEGMENTS, type Interpolation, type MethodCurves, type MethodSample } from './model'
import { shownMethods, type InterpolationState, type Method } from './state'
import type { Translate } from './strings'

/** Colours per method (also in interpolation.css): saturated enough for a projector, distinct for colour-blind eyes. */
export const METHOD_COLORS: Record<Method, { line: number; css: string; body: number }> = {
  lerp: { line: 0xc2410c, css: '#c2410c', body: 0xf7d2b8 },
  slerp: { line: 0x1f5fbf, css: '#1f5fbf', body: 0xc4d6f2 },
  axisAngle: { line: 0x7b2cbf, css: '#7b2cbf', body: 0xdcc8f0 },
  nlerp: { line: 0x0b7a75, css: '#0b7a75', body: 0xbfe3e0 },
}

/** The trails lie on a sphere a little larger than the aircraft (nose tip at 1.35), so they stay visible. */
const TRAIL_RADIUS = 1.85
export const NOSE_BODY = [AIRCRAFT_POINTS.noseTip.x, AIRCRAFT_POINTS.noseTip.y, AIRCRAFT_POINTS.noseTip.z]
export const WING_BODY = [
  AIRCRAFT_POINTS.rightWingTip.x,
  AIRCRAFT_POINTS.rightWingTip.y,
  AIRCRAFT_POINTS.rightWingTip.z,
]
/** The camera frames the trail sphere and the axes (2.3 long, labels beyond) in any aspect ratio. */
const FIT_RADIUS = 2.7
const CAMERA_POSITION: [number, number, number] = [6.2, 2.5, 3.0]
export type DragTarget = 'camera' | 'from' | 'to'

interface TrailObjects {
  full: WideLine
  done: WideLine
  marker: Mesh
}

interface ViewRecord {
  stage: Stage
  cell: HTMLElement
  /** The element the stage draws in (and a drag starts on). */
  view: HTMLElement
  methods: Method[]
  aircraft: Map<Method, Aircraft>
  trails: Map<Method, { nose: TrailObjects; wing: TrailObjects }>
  materials: WideLineMaterial[]
  /** slerp's trails, drawn thin in views that do not show slerp. */
  references: WideLine[]
  numbers: HTMLElement
}

export interface KeyframeDrag {
  /** The keyframe a drag turns (or the camera). */
  target(): DragTarget
  /** The keyframe's quaternion when a drag starts. */
  start(which: 'from' | 'to'): Quat
  /** The turned keyframe's fixed angles, in degrees (rounded to 0.1°). */
  move(which: 'from' | 'to', degrees: number[]): void
  end(): void
  order(): InterpolationState['order']
}

/** Lets a drag on `element` turn the keyframe `drag` names (./keyframe-drag.ts); its listeners go in `bag`. */
export type AttachKeyframeDrag = (
  element: HTMLElement,
  stage: Stage,
  bag: DisposeBag,
  drag: KeyframeDrag,
) => void

export interface InterpolationViews {
  /** Builds the views for the methods and layout of `state`, then their trails. */
  rebuild(state: InterpolationState, curves: Map<Method, MethodCurves>): void
  /** New trails for new keyframes (the same views). */
  rebuildTrails(curves: Map<Method, MethodCurves>): void
  /** The aircraft, the trails' progress and the bands at t. */
  update(state: InterpolationState, model: Interpolation, samples: Map<Method, MethodSample>): void
  /** Dragging turns the camera only when the panel says so. */
  setDragTarget(target: DragTarget): void
  /** Lets a drag turn a keyframe (./keyframe-drag.ts, loaded with the panel): in the views there are and to come. */
  enableKeyframeDrag(attach: AttachKeyframeDrag): void
  readonly count: number
  dispose(): void
}

export function createInterpolationViews(options: {
  renderer: SharedRenderer
  frame: SceneFrame
  lang: Lang
  t: Translate
  drag: KeyframeDrag
}): InterpolationViews {
  const { renderer, frame, lang, t, drag } = options
  let records: ViewRecord[] = []
  let recordBag = new DisposeBag()
  let syncingCameras = false

  const makeTrail = (
    positions: Float64Array,
    color: number,
    width: number,
    materials: WideLineMaterial[],
  ): TrailObjects => {
    const points = new Float32Array(positions.length)
    for (let i = 0; i < positions.length; i++) points[i] = positions[i] * TRAIL_RADIUS
    const fullMaterial = new WideLineMaterial({
      color,
      linewidth: Math.max(1.5, width * 0.4),
      transparent: true,
      opacity: 0.45,
    })
    const doneMaterial = new WideLineMaterial({ color, linewidth: width })
    materials.push(fullMaterial, doneMaterial)
    const fullGeometry = new WideLineGeometry()
    fullGeometry.setPositions(points, TRAIL_POINT_STEP)
    const doneGeometry = new WideLineGeometry()
    doneGeometry.setPositions(points, TRAIL_POINT_STEP)
    // A dot 5–8 px across at 1280×720: a 10 × 6 sphere's outline is within 0.4 px of a circle there, with 120
    // triangles instead of 16 × 10's 288 (software GL pays for each).
    const marker = new Mesh(new SphereGeometry(width * 0.018, 10, 6), new MeshBasicMaterial({ color }))
    return {
      full: new WideLine(fullGeometry, fullMaterial),
      done: new WideLine(doneGeometry, doneMaterial),
      marker,
    }
  }

  const makeReferenceLine = (positions: Float64Array, materials: WideLineMaterial[]): WideLine => {
    const points = new Float32Array(positions.length)
    for (let i = 0; i < positions.length; i++) points[i] = positions[i] * TRAIL_RADIUS
    const material = new WideLineMaterial({
      color: METHOD_COLORS.slerp.line,
      linewidth: 2.5,
      dashed: { dashSize: 0.08, gapSize: 0.06 },
      transparent: true,
      opacity: 0.8,
    })
    materials.push(material)
    const geometry = new WideLineGeometry()
    computeLineDistances(geometry.setPositions(points, TRAIL_POINT_STEP))
    return new WideLine(geometry, material)
  }

  /**
   * The keyframe drag (./keyframe-drag.ts) arrives with the panel, where a keyframe is chosen to drag: until then a
   * drag turns the camera, as it does whenever the panel says "camera".
   */
  let attachKeyframeDrag: AttachKeyframeDrag | null = null

  const syncCameras = (source: ViewRecord): void => {
    if (syncingCameras) return
    syncingCameras = true
    for (const record of records) {
      if (record === source || !record.stage.controls || !source.stage.controls) continue
      record.stage.camera.position.copy(source.stage.camera.position)
      record.stage.controls.target.copy(source.stage.controls.target)
      record.stage.controls.update()
    }
    syncingCameras = false
  }

  const clear = (): void => {
    recordBag.dispose()
    recordBag = new DisposeBag()
    for (const record of records) {
      record.stage.dispose()
      record.cell.remove()
    }
    records = []
  }

  const rebuildTrails = (curves: Map<Method, MethodCurves>): void => {
    for (const record of records) {
      for (const trail of record.trails.values()) {
        for (const objects of [trail.nose, trail.wing])
          for (const o of [objects.full, objects.done, objects.marker]) disposeObject(o)
      }
      record.trails.clear()
      for (const line of record.references) disposeObject(line)
      record.references.length = 0
      record.materials.length = 0
      // A view without slerp also shows slerp's trail, thin, as the reference the detour is measured against.
      const reference = curves.get('slerp')
      if (reference && !record.methods.includes('slerp')) {
        for (const points of [reference.trail.nose, reference.trail.wing]) {
          const line = makeReferenceLine(points, record.materials)
          record.stage.scene.add(line)
          record.references.push(line)
        }
      }
      for (const method of record.methods) {
        const curve = curves.get(method)
        if (!curve) continue
        const color = METHOD_COLORS[method].line
        const nose = makeTrail(curve.trail.nose, color, 6, record.materials)
        const wing = makeTrail(curve.trail.wing, lighten(color), 4, record.materials)
        for (const o of [nose.full, nose.done, nose.marker, wing.full, wing.done, wing.marker])
          record.stage.scene.add(o)
        record.trails.set(method, { nose, wing })
      }
    }
  }

  const rebuild = (state: InterpolationState, curves: Map<Method, MethodCurves>): void => {
    clear()
    const methods = shownMethods(state)
    const groups: Method[][] = state.layout === 'overlay' ? [methods] : methods.map((m) => [m])
    for (const group of groups) {
      const single = group.length === 1
      const { cell, view, band } = frame.addView({
        label: single ? t('viewLabel', { method: t(`method.${group[0]}`) }) : t('overlayLabel'),
        className: 'interp-view',
      })
      view.dataset.methods = group.join(',')
      const caption = el(
        'span',
        { className: 'view-caption' },
        single ? [t(`method.${group[0]}`)] : [group.map((m) => t(`short.${m}`)).join(' · ')],
      )
      if (single) caption.style.setProperty('--method-color', METHOD_COLORS[group[0]].css)
      band.classList.add(single ? 'band-single' : 'band-overlay')
      const numbers = el('span', { className: 'view-numbers' })
      band.append(caption, numbers)
      const stage = createStage(renderer, view, zUpStageOptions(CAMERA_POSITION, FIT_RADIUS))
      stage.scene.add(createAxes(2.3))
      stage.scene.add(guideSphere(TRAIL_RADIUS, 0.16))
      const record: ViewRecord = {
        stage,
        cell,
        view,
        methods: group,
        aircraft: new Map(),
        trails: new Map(),
        materials: [],
        references: [],
        numbers,
      }
      for (const method of group) {
        const aircraft = createAircraft({ bodyColor: METHOD_COLORS[method].body, opacity: single ? 1 : 0.6 })
        stage.scene.add(aircraft.object)
        record.aircraft.set(method, aircraft)
      }
      const fit = stage.view.beforeRender
      stage.view.beforeRender = (width, height) => {
        fit?.(width, height)
        for (const material of record.materials) material.resolution.set(width, height)
      }
      stage.controls?.addEventListener('change', () => syncCameras(record))
      if (stage.controls) stage.controls.enabled = drag.target() === 'camera'
      attachKeyframeDrag?.(view, stage, recordBag, drag)
      records.push(record)
    }
    rebuildTrails(curves)
  }

  const scratchQuat = [0, 0, 0, 0]
  const threeQuat = new Quaternion()
  const scratchVector = new Vector3()

  const update = (
    state: InterpolationState,
    model: Interpolation,
    samples: Map<Method, MethodSample>,
  ): void => {
    const done = Math.round(state.t * SAMPLE_SEGMENTS)
    for (const record of records) {
      for (const line of record.references) line.visible = state.trails
      for (const [method, aircraft] of record.aircraft) {
        model.orientationInto(scratchQuat, method, state.t)
        aircraft.object.quaternion.copy(toThreeQuaternion(scratchQuat, threeQuat))
        const trail = record.trails.get(method)
        if (!trail) continue
        for (const [objects, body] of [
          [trail.nose, NOSE_BODY],
          [trail.wing, WING_BODY],
        ] as const) {
          objects.full.visible = state.trails
          objects.done.visible = state.trails && done > 0
          objects.marker.visible = state.trails
          objects.done.geometry.pointsDrawn = done
          scratchVector
            .set(body[0], body[1], body[2])
            .normalize()
            .applyQuaternion(threeQuat)
            .multiplyScalar(TRAIL_RADIUS)
          objects.marker.position.copy(scratchVector)
        }
      }
      // One line per method, created once per view and then only rewritten.
      if (record.numbers.children.length !== record.methods.length) {
        record.numbers.replaceChildren(
          ...record.methods.map((m) => {
            const line = el('span', { className: 'method-line' }, [
              el('span', { className: 'method-short', text: `${t(`short.${m}`)}: ` }),
              el('span', { className: 'method-angles' }),
              el('span', { className: 'method-distances' }),
            ])
            line.style.setProperty('--method-color', METHOD_COLORS[m].css)
            return line
          }),
        )
      }
      record.methods.forEach((m, i) => {
        const sample = samples.get(m)
        if (!sample) return
        const [, anglesPart, distancesPart] = record.numbers.children[i].children
        anglesPart.textContent = formatTuple(sample.anglesDegrees, lang, { digits: 2, style: 'trim' })
        distancesPart.textContent = `${t('fromStart')} ${degrees(sample.fromStartDegrees, lang)} · ${t('toEnd')} ${degrees(sample.toEndDegrees, lang)}`
      })
    }
    renderer.requestRender()
  }

  return {
    rebuild,
    rebuildTrails,
    update,
    enableKeyframeDrag(attach) {
      if (attachKeyframeDrag) return
      attachKeyframeDrag = attach
      for (const record of records) attach(record.view, record.stage, recordBag, drag)
    },
    setDragTarget(target) {
      for (const record of records)
        if (record.stage.controls) record.stage.controls.enabled = target === 'camera'
    },
    get count() {
      return records.length
    },
    dispose: clear,
  }
}

/** Degrees as the readouts show them: up to two decimals, trailing zeros dropped ("67.5°", "32.96°"). */
export function degrees(value: number, lang: Lang): string {
  return formatDegrees(value, lang, { digits: 2, style: 'trim', scale: 360 })
}

/** A lighter shade of a colour (for the wing trail beside the nose trail of the same method). */
function lighten(color: number): number {
  const mix = (c: number): number => Math.round(c + (255 - c) * 0.45)
  return (mix((color >> 16) & 255) << 16) | (mix((color >> 8) & 255) << 8) | mix(color & 255)
}
