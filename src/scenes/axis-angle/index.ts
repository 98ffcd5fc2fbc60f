/**
 * #/axis-angle: Kąt i oś obrotu (lecture; Euler's rotation theorem, 1776). Three views on the shared renderer:
 * 1. the single axis and angle between two orientations A and B, and the aircraft turning about it;
 * 2. the lecture's interpolation of axis–angle pairs (B = A₁ × A₂, φ, Aₖ, θₖ) beside slerp on the same pair;
 * 3. two rotations in a row and their single equivalent via quaternions (q₂·q₁).
 * The numbers come from model.ts (pure, unit-tested).
 */
import {
  ConeGeometry,
  CylinderGeometry,
  Group,
  LineBasicMaterial,
  LineSegments,
  Mesh,
  MeshStandardMaterial,
  Quaternion,
  SphereGeometry,
  Vector3,
  WireframeGeometry,
} from 'three'
import { Line2 } from 'three/addons/lines/Line2.js'
import { LineGeometry } from 'three/addons/lines/LineGeometry.js'
import { LineMaterial } from 'three/addons/lines/LineMaterial.js'
import type { SceneDefinition, SceneInstance } from '../../app/scene'
import { formatNumber, translator, type Lang } from '../../app/i18n'
import { createAxes, createLabel, createStage, type Stage } from '../../render/stage'
import { DisposeBag } from '../../render/dispose'
import { AIRCRAFT_POINTS, createAircraft, type Aircraft } from '../../render/aircraft'
import { toThreeQuaternion, toThreeVector } from '../../render/convert'
import {
  button,
  checkbox,
  el,
  numberField,
  readout,
  selectField,
  textField,
  type FieldHandle,
} from '../../ui/controls'
import { quat, type Order, type Quat } from '../../math'
import { strings } from './strings'
import {
  ANGLE_LIMIT_DEGREES,
  DEG,
  EulerTurn,
  K_STEP,
  ORDER_CHOICES,
  PRESETS,
  SAMPLE_SEGMENTS,
  compose,
  compositionAt,
  decode,
  defaults,
  encode,
  parseAxis,
  sphericalZUp,
  type AxisAngleState,
  type Composition,
} from './model'
import './axis-angle.css'
import { createParameterPlayer } from '../../ui/player'

const COLORS = {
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
const CAMERA_POSITION: [number, number, number] = [5.6, 5.2, 3.4]
/** Playback: one pass of k from 0 to 1 in four seconds. */
const PASS_SECONDS = 4

/** Rounding noise far below the shown digits (e.g. 7·10⁻¹⁷ for an exact 0) reads as 0. */
const NOISE = 1e-9

function formatShort(value: number, lang: Lang, digits = 2): string {
  const text = formatNumber(Math.abs(value) < NOISE ? 0 : value, lang, digits)
  if (!/[.,]/.test(text) || text.includes('·')) return text
  return text.replace(/0+$/, '').replace(/[.,]$/, '')
}
function formatTuple(values: ArrayLike<number>, lang: Lang, digits = 3): string {
  return `(${Array.from(values, (v) => formatShort(v, lang, digits)).join(lang === 'pl' ? '; ' : ', ')})`
}
function formatQuat(q: ArrayLike<number>, lang: Lang): string {
  return `[${Array.from(q, (v) => formatNumber(Math.abs(v) < NOISE ? 0 : v, lang, 3)).join(lang === 'pl' ? '; ' : ', ')}]`
}
function degrees(radians: number, lang: Lang): string {
  return `${formatShort(radians / DEG, lang)}°`
}

/** A thick arrow along +y of its group (turned onto a direction with `pointArrow`), with a label at the tip. */
function createArrow(
  color: number,
  length: number,
  label: string,
  labelColor: string,
  through = false,
): Group {
  const group = new Group()
  const material = new MeshStandardMaterial({ color, roughness: 0.5 })
  const shaftLength = through ? 2 * length : length
  const shaft = new Mesh(new CylinderGeometry(0.03, 0.03, shaftLength, 12), material)
  shaft.position.y = through ? 0 : length / 2
  const head = new Mesh(new ConeGeometry(0.09, 0.26, 16), material.clone())
  head.position.y = length + 0.13
  const text = createLabel(label, labelColor, 0.32)
  text.position.y = length + 0.36
  group.add(shaft, head, text)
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
  full: Line2
  done: Line2
}

const definition: SceneDefinition<AxisAngleState> = {
  id: 'axis-angle',
  defaults,
  decode,
  encode,
  mount(context, initial) {
    const lang = context.lang
    const t = translator(strings, lang)
    const bag = new DisposeBag()
    let state: AxisAngleState = {
      ...initial,
      fromDegrees: [...initial.fromDegrees],
      toDegrees: [...initial.toDegrees],
      firstAxis: [...initial.firstAxis],
      secondAxis: [...initial.secondAxis],
    }
    let turn = new EulerTurn(state.fromDegrees, state.toDegrees, state.order)
    let composition: Composition = compose(
      state.firstAxis,
      state.firstAngleDegrees * DEG,
      state.secondAxis,
      state.secondAngleDegrees * DEG,
    )
    let maxDeviation = turn.maxLectureDeviation()

    // ----- DOM -----
    const makeView = (caption: string, label: string): { element: HTMLElement; numbers: HTMLElement } => {
      const numbers = el('div', { className: 'view-overlay view-numbers' })
      const element = el('div', { className: 'view', attrs: { tabindex: '0', 'aria-label': label } }, [
        el('div', { className: 'view-overlay view-caption', text: caption }),
        numbers,
      ])
      return { element, numbers }
    }
    const turnView = makeView(t('viewTurn'), t('viewTurnLabel'))
    const lectureView = makeView(t('viewLecture'), t('viewLectureLabel'))
    const composeView = makeView(t('viewCompose'), t('viewComposeLabel'))
    const kSlider = el('input', {
      className: 'k-slider',
      attrs: { type: 'range', min: '0', max: '1', step: '0.005', 'aria-label': t('k') },
    })
    const kValue = el('output', { className: 'k-value' })
    const playButton = button(t('play'), () => togglePlay(), {
      'aria-pressed': 'false',
      class: 'play-button',
    })
    const loopToggle = checkbox(t('loop'), state.loop, (on) => setState({ loop: on }))
    const timeBar = el('div', { className: 'time-bar' }, [
      playButton,
      el('span', { text: 'k =' }),
      kValue,
      kSlider,
      loopToggle.element,
    ])

    // Readouts: the single turn.
    const turnAxis = readout(t('axis'), 'big-readout turn-axis')
    const turnLongitude = readout(t('longitude'), 'big-readout turn-longitude')
    const turnLatitude = readout(t('latitude'), 'big-readout turn-latitude')
    const turnAngle = readout(t('angle'), 'big-readout turn-angle')
    const turnCheck = el('p', { className: 'turn-check' })
    const turnSummary = el('p', { className: 'turn-summary' })
    // Readouts: the lecture's interpolation.
    const pairA = readout(t('pairA'), 'lecture-pair-a')
    const pairB = readout(t('pairB'), 'lecture-pair-b')
    const crossB = readout(t('crossB'), 'lecture-b')
    const phi = readout(t('phi'), 'lecture-phi')
    const axisK = readout(t('axisK'), 'lecture-axis-k')
    const thetaK = readout(t('thetaK'), 'lecture-theta-k')
    const versus = readout(t('lectureVsSlerp'), 'big-readout lecture-vs-slerp')
    const maxDev = readout(t('maxDeviation'), 'lecture-max-deviation')
    const lectureNote = el('p', { className: 'note lecture-special', attrs: { hidden: '' } })
    const methodTable = el('table', { className: 'data method-table' })
    // Readouts: composition.
    const axisFields: FieldHandle<number[]>[] = []
    const compositionFields = (which: 1 | 2): HTMLElement => {
      const axisField = textField<number[]>({
        label: t('axisField'),
        value: which === 1 ? state.firstAxis : state.secondAxis,
        parse: (text) => {
          const result = parseAxis(text)
          return result.ok
            ? result
            : { ok: false, message: result.reason === 'zero' ? t('zeroAxis') : t('badAxis') }
        },
        format: (v) => formatTuple(v, lang, 4).slice(1, -1),
        onChange: (value) => setState(which === 1 ? { firstAxis: value } : { secondAxis: value }, true),
        className: `axis-field axis-field-${which}`,
      })
      axisFields.push(axisField)
      const angleField = numberField({
        label: t('angleField'),
        value: which === 1 ? state.firstAngleDegrees : state.secondAngleDegrees,
        lang,
        min: -ANGLE_LIMIT_DEGREES,
        max: ANGLE_LIMIT_DEGREES,
        digits: 3,
        onChange: (value) =>
          setState(which === 1 ? { firstAngleDegrees: value } : { secondAngleDegrees: value }, true),
        className: `angle-field-${which}`,
      })
      compositionAngleFields.push(angleField)
      return el('div', { className: 'composition-rotation' }, [
        el('h3', { text: which === 1 ? t('firstRotation') : t('secondRotation') }),
        axisField.element,
        angleField.element,
      ])
    }
    const compositionAngleFields: FieldHandle<number>[] = []
    const productReadout = readout(t('product'), 'composition-product')
    const equivalentReadout = readout(t('equivalent'), 'big-readout composition-equivalent')
    const otherOrderReadout = readout(t('otherOrder'), 'composition-other')
    const naiveReadout = readout(t('naive'), 'composition-naive')

    const main = el('div', { className: 'aa-main' }, [
      el('div', { className: 'views aa-views' }, [turnView.element, lectureView.element]),
      timeBar,
      el('div', { className: 'aa-readouts' }, [
        el('section', { className: 'readouts turn-readouts' }, [
          el('h2', { text: t('turnTitle') }),
          turnAxis.element,
          turnLongitude.element,
          turnLatitude.element,
          turnAngle.element,
          turnSummary,
          turnCheck,
          el('p', { className: 'frame-note', text: t('frameNote') }),
        ]),
        el('section', { className: 'readouts lecture-readouts' }, [
          el('h2', { text: t('lectureTitle') }),
          pairA.element,
          pairB.element,
          crossB.element,
          phi.element,
          axisK.element,
          thetaK.element,
          versus.element,
          maxDev.element,
          lectureNote,
          methodTable,
        ]),
      ]),
      el('section', { className: 'aa-compose' }, [
        composeView.element,
        el('div', { className: 'readouts compose-readouts' }, [
          el('h2', { text: t('composeTitle') }),
          el('p', { text: t('composeExplain') }),
          compositionFields(1),
          compositionFields(2),
          productReadout.element,
          equivalentReadout.element,
          otherOrderReadout.element,
          naiveReadout.element,
        ]),
      ]),
    ])

    const presetLabels = PRESETS.map((p) => t(`preset.${p.id}`))
    const angleFields: { from: FieldHandle<number>[]; to: FieldHandle<number>[] } = { from: [], to: [] }
    const keyframeRow = (which: 'from' | 'to'): HTMLElement => {
      const row = el('div', { className: `keyframe-row keyframe-${which}` }, [
        el('span', { className: 'keyframe-name', text: which === 'from' ? t('start') : t('end') }),
      ])
      for (let i = 0; i < 3; i++) {
        const name = ['α', 'β', 'γ'][i]
        const field = numberField({
          label: name,
          value: (which === 'from' ? state.fromDegrees : state.toDegrees)[i],
          lang,
          min: -ANGLE_LIMIT_DEGREES,
          max: ANGLE_LIMIT_DEGREES,
          digits: 3,
          onChange: (value) => {
            const key = which === 'from' ? 'fromDegrees' : 'toDegrees'
            const next = [...state[key]]
            next[i] = value
            setState({ [key]: next }, true)
          },
        })
        field.input.setAttribute('aria-label', `${which === 'from' ? t('start') : t('end')} ${name} (°)`)
        field.input.dataset.angle = `${which}-${i}`
        angleFields[which].push(field)
        row.append(field.element)
      }
      return row
    }
    const orderSelect = selectField<Order>({
      label: t('order'),
      value: state.order,
      options: ORDER_CHOICES.map((o) => ({ value: o, label: o.split('').join('-') })),
      onChange: (order) => setState({ order }, true),
    })
    const panel = el('div', { className: 'panel' }, [
      el('h2', { text: t('presets') }),
      el(
        'div',
        { className: 'preset-buttons' },
        presetLabels.map((label, i) =>
          button(`${i + 1}. ${label}`, () => applyPreset(i), { 'data-preset': String(i) }),
        ),
      ),
      el('h2', { text: t('orientations') }),
      keyframeRow('from'),
      keyframeRow('to'),
      orderSelect.element,
      el('p', { className: 'note euler-note' }, [el('strong', { text: t('noteTitle') }), t('noteEuler')]),
    ])
    context.root.append(el('div', { className: 'scene-layout' }, [main, panel]))

    // ----- views -----
    const stages: Stage[] = []
    const materials: LineMaterial[] = []
    const makeStage = (element: HTMLElement): Stage => {
      const stage = createStage(context.renderer, element, {
        up: [0, 0, 1],
        cameraPosition: CAMERA_POSITION,
        fov: 40,
      })
      stage.scene.add(createAxes(2.3))
      stage.scene.add(
        new LineSegments(
          new WireframeGeometry(new SphereGeometry(TRAIL_RADIUS, 24, 12)),
          new LineBasicMaterial({ color: 0x8a94a6, transparent: true, opacity: 0.14, depthWrite: false }),
        ),
      )
      stage.view.beforeRender = (width, height) => {
        for (const material of materials) material.resolution.set(width, height)
      }
      stages.push(stage)
      bag.add(() => stage.dispose())
      return stage
    }
    const addAircraft = (stage: Stage, options: { bodyColor?: number; opacity?: number }): Aircraft => {
      const aircraft = createAircraft(options)
      stage.scene.add(aircraft.object)
      return aircraft
    }
    const makeTrail = (stage: Stage, color: number, width: number): TrailPair => {
      const full = new Line2(
        new LineGeometry(),
        new LineMaterial({ color, linewidth: 2, transparent: true, opacity: 0.45 }),
      )
      const done = new Line2(new LineGeometry(), new LineMaterial({ color, linewidth: width }))
      materials.push(full.material, done.material)
      stage.scene.add(full, done)
      return { full, done }
    }
    const setTrail = (trail: TrailPair, points: Float64Array): void => {
      const scaled = new Float32Array(points.length)
      for (let i = 0; i < points.length; i++) scaled[i] = points[i] * TRAIL_RADIUS
      for (const line of [trail.full, trail.done]) {
        line.geometry.dispose()
        line.geometry = new LineGeometry()
        line.geometry.setPositions(scaled)
      }
    }

    const turnStage = makeStage(turnView.element)
    const ghostA = addAircraft(turnStage, { bodyColor: COLORS.ghost, opacity: 0.22 })
    const ghostB = addAircraft(turnStage, { bodyColor: 0x5b6b82, opacity: 0.22 })
    const turning = addAircraft(turnStage, {})
    const turnAxisArrow = createArrow(COLORS.axis, 2.0, t('axisShort'), COLORS.axisCss, true)
    turnStage.scene.add(turnAxisArrow)
    const turnTrail = makeTrail(turnStage, COLORS.axis, 6)

    const lectureStage = makeStage(lectureView.element)
    const lectureCraft = addAircraft(lectureStage, { bodyColor: COLORS.lectureBody, opacity: 0.65 })
    const slerpCraft = addAircraft(lectureStage, { bodyColor: COLORS.slerpBody, opacity: 0.65 })
    const arrowA1 = createArrow(COLORS.a1, 1.75, 'A₁', '#333')
    const arrowA2 = createArrow(COLORS.a2, 1.75, 'A₂', '#000')
    const arrowAk = createArrow(COLORS.lecture, 2.0, 'Aₖ', COLORS.lectureCss)
    const arrowB = createArrow(COLORS.cross, 1.4, 'B', '#a8360b')
    lectureStage.scene.add(arrowA1, arrowA2, arrowAk, arrowB)
    const lectureTrail = makeTrail(lectureStage, COLORS.lecture, 6)
    const slerpTrail = makeTrail(lectureStage, COLORS.slerp, 6)

    const composeStage = makeStage(composeView.element)
    const stepwiseCraft = addAircraft(composeStage, { bodyColor: COLORS.stepwiseBody })
    const singleCraft = addAircraft(composeStage, { bodyColor: COLORS.slerpBody, opacity: 0.45 })
    const arrowFirst = createArrow(COLORS.a1, 1.75, '1', '#333')
    const arrowSecond = createArrow(COLORS.a2, 1.75, '2', '#000')
    const arrowEquivalent = createArrow(COLORS.axis, 2.0, '=', COLORS.axisCss, true)
    composeStage.scene.add(arrowFirst, arrowSecond, arrowEquivalent)

    // ----- updates -----
    const threeQuat = new Quaternion()
    const orient = (aircraft: Aircraft, q: Quat): void => {
      aircraft.object.quaternion.copy(toThreeQuaternion(q, threeQuat))
    }

    const updateKeyframes = (): void => {
      turn = new EulerTurn(state.fromDegrees, state.toDegrees, state.order)
      maxDeviation = turn.maxLectureDeviation()
      orient(ghostA, turn.qFrom)
      orient(ghostB, turn.qTo)
      pointArrow(turnAxisArrow, turn.turn.axis)
      pointArrow(arrowA1, turn.first.axis)
      pointArrow(arrowA2, turn.second.axis)
      pointArrow(arrowB, turn.lectureB)
      const trails = turn.trails(NOSE_BODY)
      setTrail(turnTrail, trails.turn)
      setTrail(lectureTrail, trails.lecture)
      setTrail(slerpTrail, trails.slerp)
      const { longitude, latitude } = turn.spherical
      turnAxis.set(formatTuple(turn.turn.axis, lang))
      turnLongitude.set(degrees(longitude, lang))
      turnLatitude.set(degrees(latitude, lang))
      turnAngle.set(degrees(turn.turn.angle, lang))
      turnSummary.textContent = t('threeNumbers', {
        lon: degrees(longitude, lang),
        lat: degrees(latitude, lang),
        angle: degrees(turn.turn.angle, lang),
      })
      const error = quat.angleBetween(turn.turnedAt(1), turn.qTo)
      turnCheck.textContent = t('check', { error: formatNumber(error / DEG, lang, 3) })
      pairA.set(`${formatTuple(turn.first.axis, lang)}, ${degrees(turn.first.angle, lang)}`)
      pairB.set(`${formatTuple(turn.second.axis, lang)}, ${degrees(turn.second.angle, lang)}`)
      crossB.set(formatTuple(turn.lectureB, lang))
      phi.set(degrees(turn.lecturePhi, lang))
      maxDev.set(degrees(maxDeviation, lang))
      const special =
        Math.hypot(...turn.lectureB) < 1e-12
          ? turn.lecturePhi > Math.PI / 2
            ? t('oppositeAxes')
            : t('parallelAxes')
          : ''
      lectureNote.hidden = special === ''
      lectureNote.replaceChildren(el('strong', { text: t('noteTitle') }), special)
    }

    const updateComposition = (): void => {
      composition = compose(
        state.firstAxis,
        state.firstAngleDegrees * DEG,
        state.secondAxis,
        state.secondAngleDegrees * DEG,
      )
      pointArrow(arrowFirst, state.firstAxis)
      pointArrow(arrowSecond, state.secondAxis)
      pointArrow(arrowEquivalent, composition.equivalent.axis)
      productReadout.set(formatQuat(composition.product, lang))
      equivalentReadout.set(
        `${degrees(composition.equivalent.angle, lang)} · ${formatTuple(composition.equivalent.axis, lang)}`,
      )
      otherOrderReadout.set(
        `${degrees(composition.otherOrder.angle, lang)} · ${formatTuple(composition.otherOrder.axis, lang)}`,
      )
      naiveReadout.set(
        `${degrees(composition.naive.angle, lang)} · ${formatTuple(composition.naive.axis, lang)} — ${t('naiveError', { error: formatShort(composition.naiveErrorRadians / DEG, lang) })}`,
      )
    }

    const updateK = (): void => {
      const k = state.k
      kSlider.value = String(k)
      kValue.textContent = formatNumber(k, lang, 3)
      const done = Math.round(k * SAMPLE_SEGMENTS)
      for (const trail of [turnTrail, lectureTrail, slerpTrail]) {
        trail.done.geometry.instanceCount = done
        trail.done.visible = done > 0
      }
      orient(turning, turn.turnedAt(k))
      const lecture = turn.lectureAt(k)
      const slerp = turn.slerpAt(k)
      orient(lectureCraft, lecture.quaternion)
      orient(slerpCraft, slerp)
      pointArrow(arrowAk, lecture.axis)
      axisK.set(formatTuple(lecture.axis, lang))
      thetaK.set(degrees(lecture.angle, lang))
      const deviation = quat.angleBetween(lecture.quaternion, slerp)
      versus.set(degrees(deviation, lang))
      const rows: [string, string, Quat][] = [
        [t('lectureMethod'), COLORS.lectureCss, lecture.quaternion],
        [t('slerpMethod'), COLORS.slerpCss, slerp],
      ]
      methodTable.replaceChildren(
        el('tr', {}, [
          el('th', { text: t('colMethod') }),
          el('th', { text: t('fromStart') }),
          el('th', { text: t('toEnd') }),
        ]),
        ...rows.map(([name, css, q]) => {
          const row = el('tr', {}, [
            el('td', { text: name }),
            el('td', { text: degrees(quat.angleBetween(turn.qFrom, q), lang) }),
            el('td', { text: degrees(quat.angleBetween(q, turn.qTo), lang) }),
          ])
          row.style.color = css
          return row
        }),
      )
      turnView.numbers.replaceChildren(
        el('span', {
          className: 'number-line',
          text: `${t('angle')} θ = ${degrees(turn.turn.angle, lang)} · ${t('turnedBy', { angle: formatShort((k * turn.turn.angle) / DEG, lang) })}`,
        }),
        el('span', {
          className: 'number-line',
          text: `${t('longitude')} ${degrees(turn.spherical.longitude, lang)} · ${t('latitude')} ${degrees(turn.spherical.latitude, lang)}`,
        }),
      )
      lectureView.numbers.replaceChildren(
        el('span', {
          className: 'number-line lecture-line',
          text: `Aₖ = ${formatTuple(lecture.axis, lang, 2)} · θₖ = ${degrees(lecture.angle, lang)}`,
        }),
        el('span', { className: 'number-line', text: `${t('lectureVsSlerp')}: ${degrees(deviation, lang)}` }),
      )
      const stepped = compositionAt(
        composition,
        state.firstAxis,
        state.firstAngleDegrees * DEG,
        state.secondAxis,
        state.secondAngleDegrees * DEG,
        k,
      )
      orient(stepwiseCraft, stepped.stepwise)
      orient(singleCraft, stepped.single)
      composeView.numbers.replaceChildren(
        el('span', {
          className: 'number-line',
          text: `${t('equivalent')}: ${degrees(composition.equivalent.angle, lang)}`,
        }),
      )
      context.renderer.requestRender()
    }

    const syncControls = (): void => {
      for (let i = 0; i < 3; i++) {
        angleFields.from[i].set(state.fromDegrees[i])
        angleFields.to[i].set(state.toDegrees[i])
      }
      orderSelect.set(state.order)
      axisFields[0].set(state.firstAxis)
      axisFields[1].set(state.secondAxis)
      compositionAngleFields[0].set(state.firstAngleDegrees)
      compositionAngleFields[1].set(state.secondAngleDegrees)
      loopToggle.input.checked = state.loop
    }

    const setState = (patch: Partial<AxisAngleState>, recompute = false, report = true): void => {
      state = { ...state, ...patch }
      if (recompute) {
        updateKeyframes()
        updateComposition()
        syncControls()
      }
      updateK()
      if (report) context.stateChanged(state)
    }

    // ----- time -----
    const player = createParameterPlayer({
      renderer: context.renderer,
      button: playButton,
      labels: { play: t('play'), pause: t('pause') },
      get: () => state.k,
      set: (k) => setState({ k }, false, false),
      rate: () => 1 / PASS_SECONDS,
      loop: () => state.loop,
      onStop: () => context.stateChanged(state),
    })
    const setPlaying = player.setPlaying
    const togglePlay = player.toggle
    bag.add(() => player.dispose())
    bag.listen(kSlider, 'input', () => {
      setPlaying(false)
      setState({ k: Number(kSlider.value) })
    })
    const applyPreset = (index: number): void => {
      const preset = PRESETS[index]
      if (!preset) return
      setPlaying(false)
      setState(
        { fromDegrees: [...preset.fromDegrees], toDegrees: [...preset.toDegrees], order: 'xyz', k: 0.5 },
        true,
      )
    }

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

    setState({}, true)

    const instance: SceneInstance = {
      presets: presetLabels,
      applyPreset,
      togglePlay,
      step(direction) {
        setPlaying(false)
        const next = Math.min(1, Math.max(0, Math.round((state.k + direction * K_STEP) / K_STEP) * K_STEP))
        setState({ k: Number(next.toFixed(6)) })
      },
      inspect() {
        const lecture = turn.lectureAt(state.k)
        const slerp = turn.slerpAt(state.k)
        const spherical = sphericalZUp(turn.turn.axis)
        return {
          state,
          playing: player.playing,
          turn: {
            axis: turn.turn.axis,
            angleDegrees: turn.turn.angle / DEG,
            longitudeDegrees: spherical.longitude / DEG,
            latitudeDegrees: spherical.latitude / DEG,
            quaternionAtK: turn.turnedAt(state.k),
            endErrorDegrees: quat.angleBetween(turn.turnedAt(1), turn.qTo) / DEG,
          },
          lecture: {
            a1: turn.first.axis,
            theta1Degrees: turn.first.angle / DEG,
            a2: turn.second.axis,
            theta2Degrees: turn.second.angle / DEG,
            b: turn.lectureB,
            phiDegrees: turn.lecturePhi / DEG,
            axisAtK: lecture.axis,
            thetaAtKDegrees: lecture.angle / DEG,
            quaternionAtK: lecture.quaternion,
            slerpAtK: slerp,
            deviationFromSlerpDegrees: quat.angleBetween(lecture.quaternion, slerp) / DEG,
            maxDeviationFromSlerpDegrees: maxDeviation / DEG,
          },
          composition: {
            q1: composition.q1,
            q2: composition.q2,
            product: composition.product,
            equivalentAxis: composition.equivalent.axis,
            equivalentAngleDegrees: composition.equivalent.angle / DEG,
            otherOrderAngleDegrees: composition.otherOrder.angle / DEG,
            otherOrderAxis: composition.otherOrder.axis,
            naiveAngleDegrees: composition.naive.angle / DEG,
            naiveErrorDegrees: composition.naiveErrorRadians / DEG,
          },
          views: stages.length,
          axisArrowDirection: toThreeVector([0, 1, 0]).applyQuaternion(turnAxisArrow.quaternion).toArray(),
        }
      },
      dispose() {
        bag.dispose()
        context.root.replaceChildren()
      },
    }
    return instance
  },
}

export default definition
