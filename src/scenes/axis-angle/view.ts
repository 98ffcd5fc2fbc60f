/**
 * The axis–angle scene's three views on the shared renderer, cameras in step:
 * 1. the single axis and angle from the start to the end, and the aircraft turning about it (ghosts at both);
 * 2. the lecture's interpolation of axis–angle pairs (A₁, A₂, B = A₁ × A₂, Aₖ) beside slerp;
 * 3. two rotations in a row and their single equivalent.
 * The caption band under each view names it and gives its numbers at k (never over the aircraft).
 */
import {
  ConeGeometry,
  CylinderGeometry,
  Group,
  Mesh,
  MeshLambertMaterial,
  Quaternion,
  Sprite,
  Vector3,
} from 'three'
import { mergeIndexed } from '../../render/merge'
import type { SharedRenderer } from '../../render/renderer'
import {
  createAxes,
  createLabel,
  createStage,
  withVertexColor,
  type Stage,
  zUpStageOptions,
} from '../../render/stage'
import { labelRect, overlaps, placeLabels } from '../../render/labels'
import { guideSphere } from '../../render/sphere-grid'
import { AIRCRAFT_POINTS, createAircraft, type Aircraft } from '../../render/aircraft'
import { toThreeQuaternion, toThreeVector } from '../../render/convert'
import { TRAIL_POINT_STEP, WideLine, WideLineGeometry, WideLineMaterial } from '../../render/wide-line'
import { el } from '../../ui/dom'
import type { SceneFrame } from '../../ui/scene-frame'
import type { Quat } from '../../math'
import { SAMPLE_SEGMENTS, type Composition, type EulerTurn } from './model'
import type { Translate } from './strings'

export const COLORS = {
  axis: 0x7b2cbf,
  axisCss: '#7b2cbf',
  lecture: 0x7b2cbf,
  lectureCss: '#7b2cbf',
  lectureBody: 0xdcc8f0,
  slerp: 0x1f5fbf,
  slerpCss: '#1f5fbf',
  slerpBody: 0xc4d6f2,
  cross: 0xc2410c,
  stepwise: 0xc2410c,
  stepwiseBody: 0xf7d2b8,
  ghost: 0x9aa3b2,
  a1: 0x58606b,
  a2: 0x1b1f24,
} as const
const TRAIL_RADIUS = 1.7
const NOSE_BODY = [AIRCRAFT_POINTS.noseTip.x, AIRCRAFT_POINTS.noseTip.y, AIRCRAFT_POINTS.noseTip.z]
/** The camera frames the axes (2.3), the arrows and their labels (to about 2.4) in any aspect ratio. */
const FIT_RADIUS = 2.7
const CAMERA_POSITION: [number, number, number] = [5.6, 5.2, 3.4]
/** Pixels between an arrow's label and an axis's label it steps aside from: their white outlines apart. */
const LABEL_GAP = 2

/** A thick arrow along +y of its group (turned onto a direction with `pointArrow`), with a label at the tip. */
function createArrow(
  color: number,
  length: number,
  label: string,
  labelColor: string,
  through = false,
): Group {
  const group = new Group()
  // vertexColors (white): the same program as the aircraft's (withVertexColor).
  const material = new MeshLambertMaterial({ color, vertexColors: true })
  const shaftLength = through ? 2 * length : length
  // Shaft and head in one geometry: one draw call an arrow (the views show ten arrows).
  const shaft = new CylinderGeometry(0.03, 0.03, shaftLength, 12).translate(0, through ? 0 : length / 2, 0)
  const head = new ConeGeometry(0.09, 0.26, 16).translate(0, length + 0.13, 0)
  const geometry = mergeIndexed([shaft, head])
  shaft.dispose()
  head.dispose()
  const arrow = new Mesh(withVertexColor(geometry), material)
  const text = createLabel(label, labelColor, 0.32)
  text.position.y = length + 0.36
  group.add(arrow, text)
  return group
}
const Y_AXIS = new Vector3(0, 1, 0)
const scratchVector = new Vector3()
function pointArrow(arrow: Group, direction: ArrayLike<number>): void {
  scratchVector.set(direction[0], direction[1], direction[2])
  const length = scratchVector.length()
  arrow.visible = length > 1e-12
  if (arrow.visible) arrow.quaternion.setFromUnitVectors(Y_AXIS, scratchVector.multiplyScalar(1 / length))
}

interface TrailPair {
  full: WideLine
  done: WideLine
}

/** The text of a view's band: a short line always shown, and more lines where there is room. */
export interface BandText {
  main: string
  more: string[]
}

export interface AxisAngleViews {
  /** New start and end orientations: the ghosts, the fixed arrows and the trails. */
  setKeyframes(turn: EulerTurn): void
  /** New rotations to compose: their arrows. */
  setComposition(firstAxis: readonly number[], secondAxis: readonly number[], composition: Composition): void
  /** The moving parts at k. */
  update(poses: {
    k: number
    turning: Quat
    lecture: { axis: ArrayLike<number>; quaternion: Quat }
    slerp: Quat
    stepwise: Quat
    single: Quat
  }): void
  /** The bands' text: the turn, the lecture's interpolation, the composition. */
  setBands(turn: BandText, lecture: BandText, compose: BandText): void
  /** Where the turn view's axis arrow points (for tests). */
  axisArrowDirection(): number[]
  /** Arrow labels drawn over a coordinate axis's label, as "oś on x" (for tests). */
  labelOverlaps(): string[]
  readonly count: number
  dispose(): void
}

export function createAxisAngleViews(options: {
  renderer: SharedRenderer
  frame: SceneFrame
  t: Translate
}): AxisAngleViews {
  const { renderer, frame, t } = options
  const stages: Stage[] = []
  const materials: WideLineMaterial[] = []
  const bands: { main: HTMLElement; more: HTMLElement }[] = []
  /** Each stage's coordinate axis labels, and its arrows' labels that keep clear of them. */
  const labels = new Map<Stage, { axes: Sprite[]; arrows: Sprite[] }>()

  /** A view, its caption long and short, and its name: the strings `<view>`, `<view>Short`, `<view>Label`. */
  const makeStage = (key: 'viewTurn' | 'viewLecture' | 'viewCompose', className: string): Stage => {
    const { view, band } = frame.addView({ label: t(`${key}Label`), className: `aa-view ${className}` })
    band.classList.add(`${className}-band`)
    const main = el('span', { className: 'number-line band-main' })
    const more = el('span', { className: 'band-more' })
    band.append(
      el('span', { className: 'view-caption' }, [
        el('span', { className: 'caption-long', text: t(key) }),
        el('span', { className: 'caption-short', text: t(`${key}Short`) }),
      ]),
      main,
      more,
    )
    bands.push({ main, more })
    const stage = createStage(renderer, view, zUpStageOptions(CAMERA_POSITION, FIT_RADIUS))
    const axes = createAxes(2.3)
    stage.scene.add(axes)
    labels.set(stage, { axes: axes.children.filter((c): c is Sprite => c instanceof Sprite), arrows: [] })
    stage.scene.add(guideSphere(TRAIL_RADIUS, 0.14))
    const fit = stage.view.beforeRender
    stage.view.beforeRender = (width, height) => {
      fit?.(width, height)
      for (const material of materials) material.resolution.set(width, height)
      // The arrows' labels step aside from the axes' labels (at the default pose the axis is x).
      const own = labels.get(stage)!
      placeLabels(own.arrows, own.axes, stage.camera, width, height, LABEL_GAP)
    }
    stages.push(stage)
    return stage
  }
  const addAircraft = (stage: Stage, aircraftOptions: { bodyColor?: number; opacity?: number }): Aircraft => {
    const aircraft = createAircraft(aircraftOptions)
    stage.scene.add(aircraft.object)
    return aircraft
  }
  const makeTrail = (stage: Stage, color: number, width: number): TrailPair => {
    const full = new WideLine(
      new WideLineGeometry(),
      new WideLineMaterial({ color, linewidth: 2, transparent: true, opacity: 0.45 }),
    )
    const done = new WideLine(new WideLineGeometry(), new WideLineMaterial({ color, linewidth: width }))
    materials.push(full.material, done.material)
    stage.scene.add(full, done)
    return { full, done }
  }
  const addArrows = (stage: Stage, ...arrows: Group[]): void => {
    stage.scene.add(...arrows)
    for (const arrow of arrows) labels.get(stage)!.arrows.push(arrow.children[1] as Sprite)
  }
  const setTrail = (trail: TrailPair, points: Float64Array): void => {
    const scaled = new Float32Array(points.length)
    for (let i = 0; i < points.length; i++) scaled[i] = points[i] * TRAIL_RADIUS
    for (const line of [trail.full, trail.done]) line.geometry.setPositions(scaled, TRAIL_POINT_STEP)
  }

  const turnStage = makeStage('viewTurn', 'aa-view-turn')
  const ghostStart = addAircraft(turnStage, { bodyColor: COLORS.ghost, opacity: 0.22 })
  const ghostEnd = addAircraft(turnStage, { bodyColor: 0x5b6b82, opacity: 0.22 })
  const turning = addAircraft(turnStage, {})
  const turnAxisArrow = createArrow(COLORS.axis, 2.0, t('axisShort'), COLORS.axisCss, true)
  addArrows(turnStage, turnAxisArrow)
  const turnTrail = makeTrail(turnStage, COLORS.axis, 6)

  const lectureStage = makeStage('viewLecture', 'aa-view-lecture')
  const lectureCraft = addAircraft(lectureStage, { bodyColor: COLORS.lectureBody, opacity: 0.65 })
  const slerpCraft = addAircraft(lectureStage, { bodyColor: COLORS.slerpBody, opacity: 0.65 })
  const arrowA1 = createArrow(COLORS.a1, 1.75, 'A₁', '#333')
  const arrowA2 = createArrow(COLORS.a2, 1.75, 'A₂', '#000')
  const arrowAk = createArrow(COLORS.lecture, 2.0, 'Aₖ', COLORS.lectureCss)
  const arrowB = createArrow(COLORS.cross, 1.4, 'B', '#a8360b')
  addArrows(lectureStage, arrowA1, arrowA2, arrowAk, arrowB)
  const lectureTrail = makeTrail(lectureStage, COLORS.lecture, 6)
  const slerpTrail = makeTrail(lectureStage, COLORS.slerp, 6)

  const composeStage = makeStage('viewCompose', 'aa-view-compose')
  const stepwiseCraft = addAircraft(composeStage, { bodyColor: COLORS.stepwiseBody })
  const singleCraft = addAircraft(composeStage, { bodyColor: COLORS.slerpBody, opacity: 0.45 })
  const arrowFirst = createArrow(COLORS.a1, 1.75, '1', '#333')
  const arrowSecond = createArrow(COLORS.a2, 1.75, '2', '#000')
  const arrowEquivalent = createArrow(COLORS.axis, 2.0, '=', COLORS.axisCss, true)
  addArrows(composeStage, arrowFirst, arrowSecond, arrowEquivalent)

  // Keep the cameras of the three views in step, so the poses compare at a glance.
  let syncing = false
  for (const source of stages) {
    source.controls?.addEventListener('change', () => {
      if (syncing) return
      syncing = true
      for (const other of stages) {
        if (other === source || !other.controls || !source.controls) continue
        other.camera.position.copy(source.camera.position)
        other.controls.target.copy(source.controls.target)
        other.controls.update()
      }
      syncing = false
    })
  }

  const threeQuat = new Quaternion()
  const orient = (aircraft: Aircraft, q: Quat): void => {
    aircraft.object.quaternion.copy(toThreeQuaternion(q, threeQuat))
  }

  return {
    setKeyframes(turn) {
      orient(ghostStart, turn.qFrom)
      orient(ghostEnd, turn.qTo)
      pointArrow(turnAxisArrow, turn.turn.axis)
      pointArrow(arrowA1, turn.first.axis)
      pointArrow(arrowA2, turn.second.axis)
      pointArrow(arrowB, turn.lectureB)
      const trails = turn.trails(NOSE_BODY)
      setTrail(turnTrail, trails.turn)
      setTrail(lectureTrail, trails.lecture)
      setTrail(slerpTrail, trails.slerp)
    },
    setComposition(firstAxis, secondAxis, composition) {
      pointArrow(arrowFirst, firstAxis)
      pointArrow(arrowSecond, secondAxis)
      pointArrow(arrowEquivalent, composition.equivalent.axis)
    },
    update(poses) {
      const done = Math.round(poses.k * SAMPLE_SEGMENTS)
      for (const trail of [turnTrail, lectureTrail, slerpTrail]) {
        trail.done.geometry.pointsDrawn = done
        trail.done.visible = done > 0
      }
      orient(turning, poses.turning)
      orient(lectureCraft, poses.lecture.quaternion)
      orient(slerpCraft, poses.slerp)
      pointArrow(arrowAk, poses.lecture.axis)
      orient(stepwiseCraft, poses.stepwise)
      orient(singleCraft, poses.single)
      renderer.requestRender()
    },
    setBands(...texts) {
      texts.forEach((text, i) => {
        bands[i].main.textContent = text.main
        bands[i].more.replaceChildren(
          ...text.more.map((line) => el('span', { className: 'number-line', text: line })),
        )
      })
    },
    axisArrowDirection: () => toThreeVector([0, 1, 0]).applyQuaternion(turnAxisArrow.quaternion).toArray(),
    labelOverlaps() {
      const found: string[] = []
      for (const stage of stages) {
        const { width, height } = stage.view.element.getBoundingClientRect()
        const { axes, arrows } = labels.get(stage)!
        stage.camera.updateMatrixWorld()
        stage.scene.updateMatrixWorld()
        const rect = (s: Sprite) => labelRect(s, stage.camera, width, height)
        for (const arrow of arrows) {
          const a = rect(arrow)
          for (const axis of axes) {
            const b = rect(axis)
            if (a && b && overlaps(a, b)) found.push(`${arrow.userData.text} on ${axis.userData.text}`)
          }
        }
      }
      return found
    },
    get count() {
      return stages.length
    },
    dispose() {
      for (const stage of stages) stage.dispose()
      stages.length = 0
    },
  }
}
