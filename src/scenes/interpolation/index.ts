/**
 * #/interpolation: the same start and end orientation, interpolated two ways (lecture, "Reprezentacja z ustalonymi
 * osiami": the (0, 90, 0) → (90, 45, 90) example; slerp, Shoemake 1985), optionally also by the lecture's axis–angle
 * interpolation and by nlerp. Side by side (one view per method, cameras in step) or overlaid as ghosts.
 *
 * The numbers come from model.ts (pure, unit-tested); this file builds the DOM, the views and the plots.
 */
import {
  LineBasicMaterial,
  LineSegments,
  Mesh,
  MeshBasicMaterial,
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
import { createStage, createAxes, type Stage } from '../../render/stage'
import { DisposeBag, disposeObject } from '../../render/dispose'
import { createAircraft, AIRCRAFT_POINTS, type Aircraft } from '../../render/aircraft'
import { toThreeQuaternion } from '../../render/convert'
import { el, numberField, selectField, button, checkbox, type FieldHandle } from '../../ui/controls'
import { loadUPlot } from '../../ui/plot'
import { angles, quat, type Order } from '../../math'
import { strings } from './strings'
import {
  ANGLE_LIMIT_DEGREES,
  DEG,
  Interpolation,
  ORDER_CHOICES,
  PRESETS,
  SAMPLE_SEGMENTS,
  SLIDE_FROM,
  SLIDE_TO,
  SPEED_RANGE,
  T_STEP,
  decode,
  defaults,
  encode,
  maxTrailSeparation,
  nearGimbalLock,
  randomPair,
  shownMethods,
  summarizeSpeed,
  type InterpolationState,
  type Method,
  type MethodCurves,
} from './model'
import './interpolation.css'
import { createParameterPlayer } from '../../ui/player'

/** Colours per method (also in interpolation.css): saturated enough for a projector, distinct for colour-blind eyes. */
const METHOD_COLORS: Record<Method, { line: number; css: string; body: number }> = {
  lerp: { line: 0xc2410c, css: '#c2410c', body: 0xf7d2b8 },
  slerp: { line: 0x1f5fbf, css: '#1f5fbf', body: 0xc4d6f2 },
  axisAngle: { line: 0x7b2cbf, css: '#7b2cbf', body: 0xdcc8f0 },
  nlerp: { line: 0x0b7a75, css: '#0b7a75', body: 0xbfe3e0 },
}

/** The trails lie on a sphere a little larger than the aircraft (nose tip at 1.35), so they stay visible. */
const TRAIL_RADIUS = 1.85
const NOSE_BODY = [AIRCRAFT_POINTS.noseTip.x, AIRCRAFT_POINTS.noseTip.y, AIRCRAFT_POINTS.noseTip.z]
const WING_BODY = [
  AIRCRAFT_POINTS.rightWingTip.x,
  AIRCRAFT_POINTS.rightWingTip.y,
  AIRCRAFT_POINTS.rightWingTip.z,
]
const CAMERA_POSITION: [number, number, number] = [6.2, 2.5, 3.0]
/** Dragging a keyframe: a 300-pixel drag turns it by about 86°. */
const DRAG_RADIANS_PER_PIXEL = 0.005

type DragTarget = 'camera' | 'from' | 'to'

/** Up to two decimals, trailing zeros dropped: 67.5 shows as "67.5", 45 as "45", 32.96 as "32.96". */
/** Rounding noise far below the shown digits (e.g. 7·10⁻¹⁷ for an exact 0) reads as 0. */
const NOISE = 1e-9

function formatShort(value: number, lang: Lang, digits = 2): string {
  const text = formatNumber(Math.abs(value) < NOISE ? 0 : value, lang, digits)
  if (!/[.,]/.test(text) || text.includes('·')) return text
  return text.replace(/0+$/, '').replace(/[.,]$/, '')
}

function formatTuple(values: ArrayLike<number>, lang: Lang, digits = 2): string {
  return `(${Array.from(values, (v) => formatShort(v, lang, digits)).join(lang === 'pl' ? '; ' : ', ')})`
}

function formatQuat(q: ArrayLike<number>, lang: Lang): string {
  return `[${Array.from(q, (v) => formatNumber(Math.abs(v) < NOISE ? 0 : v, lang, 3)).join(lang === 'pl' ? '; ' : ', ')}]`
}

interface TrailObjects {
  full: Line2
  done: Line2
  marker: Mesh
}

interface ViewRecord {
  stage: Stage
  methods: Method[]
  aircraft: Map<Method, Aircraft>
  trails: Map<Method, { nose: TrailObjects; wing: TrailObjects }>
  materials: LineMaterial[]
  /** slerp's trails, drawn thin in views that do not show slerp. */
  references: Line2[]
  numbers: HTMLElement
}

const definition: SceneDefinition<InterpolationState> = {
  id: 'interpolation',
  defaults,
  decode,
  encode,
  mount(context, initial) {
    const lang = context.lang
    const t = translator(strings, lang)
    const bag = new DisposeBag()
    let state: InterpolationState = {
      ...initial,
      fromDegrees: [...initial.fromDegrees],
      toDegrees: [...initial.toDegrees],
    }
    let model = new Interpolation(state.fromDegrees, state.toDegrees, state.order, state.shortest)
    let curves = new Map<Method, MethodCurves>()
    let randomSeed = 1
    let disposed = false

    // ----- DOM -----
    const views = el('div', { className: 'views interp-views' })
    const tSlider = el('input', {
      className: 't-slider',
      attrs: { type: 'range', min: '0', max: '1', step: '0.005', 'aria-label': t('t') },
    })
    const tValue = el('output', { className: 't-value', attrs: { 'aria-live': 'off' } })
    const playButton = button(t('play'), () => togglePlay(), {
      'aria-pressed': 'false',
      class: 'play-button',
    })
    const timeBar = el('div', { className: 'time-bar' }, [
      playButton,
      el('span', { text: 't =' }),
      tValue,
      tSlider,
    ])
    const readoutTitle = el('h2', { className: 'readouts-title' })
    const readoutBody = el('tbody')
    const readoutTable = el('table', { className: 'data readout-table' }, [
      el('thead', {}, [
        el('tr', {}, [
          el('th', { text: t('colMethod') }),
          el('th', {
            text: t('colAngles', { order: state.order.split('').join('-') }),
            attrs: { class: 'col-angles' },
          }),
          el('th', { text: t('colFromStart') }),
          el('th', { text: t('colToEnd') }),
          el('th', { text: t('colQuat') }),
        ]),
      ]),
      readoutBody,
    ])
    const speedPlot = el('div', { className: 'plot plot-speed' }, [el('h3', { text: t('plotSpeed') })])
    const toEndPlot = el('div', { className: 'plot plot-to-end' }, [el('h3', { text: t('plotToEnd') })])
    const main = el('div', { className: 'interp-main' }, [
      views,
      timeBar,
      readoutTitle,
      el('div', { className: 'table-scroll' }, [readoutTable]),
      el('div', { className: 'plots' }, [speedPlot, toEndPlot]),
    ])

    // Panel: presets, keyframes, options, notes, the shorter arc.
    const presetLabels = PRESETS.map((p) => t(`preset.${p.id}`))
    const presetButtons = el(
      'div',
      { className: 'preset-buttons' },
      PRESETS.map((_, i) =>
        button(`${i + 1}. ${presetLabels[i]}`, () => applyPreset(i), { 'data-preset': String(i) }),
      ),
    )
    const angleFields: { from: FieldHandle<number>[]; to: FieldHandle<number>[] } = { from: [], to: [] }
    const keyframeRow = (which: 'from' | 'to'): HTMLElement => {
      const row = el('div', { className: `keyframe-row keyframe-${which}` }, [
        el('span', { className: 'keyframe-name', text: which === 'from' ? t('start') : t('end') }),
      ])
      for (let i = 0; i < 3; i++) {
        const field = numberField({
          label: greekName(i),
          value: (which === 'from' ? state.fromDegrees : state.toDegrees)[i],
          lang,
          min: -ANGLE_LIMIT_DEGREES,
          max: ANGLE_LIMIT_DEGREES,
          digits: 3,
          onChange: (value) => {
            const target = which === 'from' ? 'fromDegrees' : 'toDegrees'
            const next = [...state[target]]
            next[i] = value
            setState({ [target]: next }, true)
          },
        })
        field.input.setAttribute(
          'aria-label',
          `${which === 'from' ? t('start') : t('end')} ${greekName(i)} (°)`,
        )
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
    const axisToggle = checkbox(t('showAxisAngle'), state.showAxisAngle, (on) =>
      setState({ showAxisAngle: on }, true, true),
    )
    const nlerpToggle = checkbox(t('showNlerp'), state.showNlerp, (on) =>
      setState({ showNlerp: on }, true, true),
    )
    const shortestToggle = checkbox(t('shortest'), state.shortest, (on) => setState({ shortest: on }, true))
    const trailsToggle = checkbox(t('trails'), state.trails, (on) => setState({ trails: on }))
    const layoutSelect = selectField<InterpolationState['layout']>({
      label: t('layout'),
      value: state.layout,
      options: [
        { value: 'side', label: t('layoutSide') },
        { value: 'overlay', label: t('layoutOverlay') },
      ],
      onChange: (layout) => setState({ layout }, false, true),
    })
    let dragTarget: DragTarget = 'camera'
    let dragging = false
    const dragSelect = selectField<DragTarget>({
      label: t('dragTurns'),
      value: dragTarget,
      options: [
        { value: 'camera', label: t('dragCamera') },
        { value: 'from', label: t('dragStart') },
        { value: 'to', label: t('dragEnd') },
      ],
      onChange: (target) => {
        dragTarget = target
        for (const record of viewRecords)
          if (record.stage.controls) record.stage.controls.enabled = target === 'camera'
      },
    })
    const speedField = numberField({
      label: t('speed'),
      value: state.speed,
      lang,
      min: SPEED_RANGE.min,
      max: SPEED_RANGE.max,
      digits: 1,
      unit: t('speedUnit'),
      onChange: (speed) => setState({ speed }),
    })
    const loopToggle = checkbox(t('loop'), state.loop, (on) => setState({ loop: on }))
    const lockNote = el('p', { className: 'note lock-note', attrs: { hidden: '' } })
    const arcBox = el('div', { className: 'arc-box mono' })
    const separationLine = el('p', { className: 'separation' })
    const panel = el('div', { className: 'panel' }, [
      el('h2', { text: t('presets') }),
      presetButtons,
      el('h2', { text: t('keyframes') }),
      keyframeRow('from'),
      keyframeRow('to'),
      orderSelect.element,
      separationLine,
      lockNote,
      el('h2', { text: t('show') }),
      axisToggle.element,
      nlerpToggle.element,
      trailsToggle.element,
      layoutSelect.element,
      dragSelect.element,
      el('p', { className: 'drag-hint', text: t('dragHint') }),
      el('h2', { text: t('time') }),
      speedField.element,
      loopToggle.element,
      el('p', { className: 'note slide-note' }, [el('strong', { text: t('noteTitle') }), t('noteSlide')]),
      el('p', { className: 'note why-note' }, [el('strong', { text: t('noteTitle') }), t('noteWhy')]),
      el('p', { className: 'slerp-note', text: t('slerpArcNote') }),
      el('h2', { text: t('arcTitle') }),
      el('p', { text: t('arcExplain') }),
      shortestToggle.element,
      arcBox,
    ])
    context.root.append(el('div', { className: 'scene-layout' }, [main, panel]))

    // ----- views -----
    let viewRecords: ViewRecord[] = []
    let syncingCameras = false

    const makeTrail = (
      positions: Float64Array,
      color: number,
      width: number,
      materials: LineMaterial[],
    ): TrailObjects => {
      const points = new Float32Array(positions.length)
      for (let i = 0; i < positions.length; i++) points[i] = positions[i] * TRAIL_RADIUS
      const fullMaterial = new LineMaterial({
        color,
        linewidth: Math.max(1.5, width * 0.4),
        transparent: true,
        opacity: 0.45,
      })
      const doneMaterial = new LineMaterial({ color, linewidth: width })
      materials.push(fullMaterial, doneMaterial)
      const fullGeometry = new LineGeometry()
      fullGeometry.setPositions(points)
      const doneGeometry = new LineGeometry()
      doneGeometry.setPositions(points)
      const marker = new Mesh(new SphereGeometry(width * 0.018, 16, 10), new MeshBasicMaterial({ color }))
      return {
        full: new Line2(fullGeometry, fullMaterial),
        done: new Line2(doneGeometry, doneMaterial),
        marker,
      }
    }

    const makeReferenceLine = (positions: Float64Array, materials: LineMaterial[]): Line2 => {
      const points = new Float32Array(positions.length)
      for (let i = 0; i < positions.length; i++) points[i] = positions[i] * TRAIL_RADIUS
      const material = new LineMaterial({
        color: METHOD_COLORS.slerp.line,
        linewidth: 2.5,
        dashed: true,
        dashSize: 0.08,
        gapSize: 0.06,
        transparent: true,
        opacity: 0.8,
      })
      materials.push(material)
      const geometry = new LineGeometry()
      geometry.setPositions(points)
      const line = new Line2(geometry, material)
      line.computeLineDistances()
      return line
    }

    /**
     * Dragging in a view turns the start or the end keyframe (when chosen in the panel): horizontal motion turns it
     * about the camera's up direction, vertical motion about the camera's right direction, both through the origin.
     * The keyframe's quaternion is accumulated during the drag and its fixed angles are read back by the math core.
     */
    const attachKeyframeDrag = (element: HTMLElement, stage: Stage): void => {
      let last: { x: number; y: number } | null = null
      let keyframe: number[] = [1, 0, 0, 0]
      const onDown = (event: PointerEvent): void => {
        if (dragTarget === 'camera' || !event.isPrimary) return
        setPlaying(false)
        element.setPointerCapture(event.pointerId)
        last = { x: event.clientX, y: event.clientY }
        keyframe = [...(dragTarget === 'from' ? model.qFrom : model.qTo)]
        dragging = true
        event.preventDefault()
      }
      const onMove = (event: PointerEvent): void => {
        if (!last || dragTarget === 'camera') return
        const dx = event.clientX - last.x
        const dy = event.clientY - last.y
        if (dx === 0 && dy === 0) return
        last = { x: event.clientX, y: event.clientY }
        const camera = stage.camera.matrixWorld.elements
        const right = [camera[0], camera[1], camera[2]]
        const up = [camera[4], camera[5], camera[6]]
        const turn = quat.multiply(
          quat.fromAxisAngle(up, dx * DRAG_RADIANS_PER_PIXEL),
          quat.fromAxisAngle(right, dy * DRAG_RADIANS_PER_PIXEL),
        )
        keyframe = quat.normalize(quat.multiply(turn, keyframe))
        const degrees = angles
          .fromQuat(keyframe, state.order, 'fixed')
          .map((a) => Math.round((a / DEG) * 10) / 10)
        setState(
          dragTarget === 'from' ? { fromDegrees: degrees } : { toDegrees: degrees },
          true,
          false,
          false,
        )
      }
      const onUp = (): void => {
        if (!last) return
        last = null
        dragging = false
        void buildPlots()
        context.stateChanged(state)
      }
      bag.listen(element, 'pointerdown', onDown)
      bag.listen(element, 'pointermove', onMove)
      bag.listen(element, 'pointerup', onUp)
      bag.listen(element, 'pointercancel', onUp)
    }

    const buildViews = (): void => {
      for (const record of viewRecords) record.stage.dispose()
      viewRecords = []
      views.replaceChildren()
      const methods = shownMethods(state)
      const groups: Method[][] = state.layout === 'overlay' ? [methods] : methods.map((m) => [m])
      const columns = groups.length === 4 ? 2 : groups.length
      views.style.setProperty('--columns', String(columns))
      views.style.setProperty('--columns-embed', String(groups.length === 1 ? 1 : 2))
      for (const group of groups) {
        const single = group.length === 1
        const label = single ? t('viewLabel', { method: t(`method.${group[0]}`) }) : t('overlayLabel')
        const caption = el(
          'div',
          { className: 'view-overlay view-caption' },
          single ? [t(`method.${group[0]}`)] : [group.map((m) => t(`short.${m}`)).join(' · ')],
        )
        if (single) caption.style.setProperty('--method-color', METHOD_COLORS[group[0]].css)
        const numbers = el('div', { className: 'view-overlay view-numbers' })
        const element = el(
          'div',
          {
            className: 'view',
            attrs: { tabindex: '0', 'aria-label': label, 'data-methods': group.join(',') },
          },
          [caption, numbers],
        )
        views.append(element)
        const stage = createStage(context.renderer, element, {
          up: [0, 0, 1],
          cameraPosition: CAMERA_POSITION,
          fov: 40,
        })
        stage.scene.add(createAxes(2.3))
        const sphere = new LineSegments(
          new WireframeGeometry(new SphereGeometry(TRAIL_RADIUS, 24, 12)),
          new LineBasicMaterial({ color: 0x8a94a6, transparent: true, opacity: 0.16, depthWrite: false }),
        )
        stage.scene.add(sphere)
        const record: ViewRecord = {
          stage,
          methods: group,
          aircraft: new Map(),
          trails: new Map(),
          materials: [],
          references: [],
          numbers,
        }
        for (const method of group) {
          const aircraft = createAircraft({
            bodyColor: METHOD_COLORS[method].body,
            opacity: single ? 1 : 0.6,
          })
          stage.scene.add(aircraft.object)
          record.aircraft.set(method, aircraft)
        }
        stage.view.beforeRender = (width, height) => {
          for (const material of record.materials) material.resolution.set(width, height)
        }
        stage.controls?.addEventListener('change', () => syncCameras(record))
        if (stage.controls) stage.controls.enabled = dragTarget === 'camera'
        attachKeyframeDrag(element, stage)
        viewRecords.push(record)
      }
      rebuildTrails()
    }

    const syncCameras = (source: ViewRecord): void => {
      if (syncingCameras) return
      syncingCameras = true
      for (const record of viewRecords) {
        if (record === source || !record.stage.controls || !source.stage.controls) continue
        record.stage.camera.position.copy(source.stage.camera.position)
        record.stage.controls.target.copy(source.stage.controls.target)
        record.stage.controls.update()
      }
      syncingCameras = false
    }

    const rebuildTrails = (): void => {
      for (const record of viewRecords) {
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

    // ----- plots -----
    type UPlotInstance = InstanceType<Awaited<ReturnType<typeof loadUPlot>>>
    let plots: UPlotInstance[] = []
    let plotsGeneration = 0
    const plotLoading = el('p', { className: 'plot-loading', text: t('plotLoading') })
    speedPlot.append(plotLoading)

    const buildPlots = async (): Promise<void> => {
      const generation = ++plotsGeneration
      const UPlot = await loadUPlot()
      if (disposed || generation !== plotsGeneration) return
      plotLoading.remove()
      for (const plot of plots) plot.destroy()
      plots = []
      const methods = shownMethods(state)
      const cursorLine = {
        hooks: {
          draw: [
            (u: UPlotInstance) => {
              const x = u.valToPos(state.t, 'x', true)
              const ctx = u.ctx
              ctx.save()
              ctx.strokeStyle = '#111'
              ctx.lineWidth = 2 * devicePixelRatio
              ctx.setLineDash([6, 4])
              ctx.beginPath()
              ctx.moveTo(x, u.bbox.top)
              ctx.lineTo(x, u.bbox.top + u.bbox.height)
              ctx.stroke()
              ctx.restore()
            },
          ],
        },
      }
      const make = (
        container: HTMLElement,
        xs: Float64Array,
        ys: Float64Array[],
        yLabel: string,
      ): UPlotInstance => {
        const width = Math.max(200, container.clientWidth - 8)
        const maxY = Math.max(1, ...ys.map((y) => Math.max(...y)))
        return new UPlot(
          {
            width,
            height: 190,
            scales: { x: { time: false, range: [0, 1] }, y: { range: [0, maxY * 1.1] } },
            axes: [
              { label: 't', font: '14px system-ui, sans-serif', labelFont: '14px system-ui, sans-serif' },
              {
                label: yLabel,
                font: '14px system-ui, sans-serif',
                labelFont: '14px system-ui, sans-serif',
                size: 56,
              },
            ],
            legend: { show: true, live: false },
            cursor: { drag: { x: false, y: false } },
            series: [
              { label: 't' },
              ...methods.map((m) => ({
                label: t(`short.${m}`),
                stroke: METHOD_COLORS[m].css,
                width: 3,
                value: (_u: unknown, v: number | null) => (v === null ? '—' : formatNumber(v, lang, 2)),
              })),
            ],
            plugins: [cursorLine],
          },
          [Array.from(xs), ...ys.map((y) => Array.from(y))],
          container,
        )
      }
      const speedX = curves.get('slerp')!.speedT
      plots.push(
        make(
          speedPlot,
          speedX,
          methods.map((m) => curves.get(m)!.speedDegrees),
          '°',
        ),
      )
      const tX = curves.get('slerp')!.t
      plots.push(
        make(
          toEndPlot,
          tX,
          methods.map((m) => curves.get(m)!.toEndDegrees),
          '°',
        ),
      )
    }

    const resizePlots = new ResizeObserver(() => {
      const containers = [speedPlot, toEndPlot]
      plots.forEach((plot, i) =>
        plot.setSize({ width: Math.max(200, containers[i].clientWidth - 8), height: 190 }),
      )
    })
    resizePlots.observe(speedPlot)
    bag.add(() => resizePlots.disconnect())

    // ----- updates -----
    const recompute = (): void => {
      model = new Interpolation(state.fromDegrees, state.toDegrees, state.order, state.shortest)
      curves = new Map(shownMethodsAll().map((m) => [m, model.curves(m, NOSE_BODY, WING_BODY)]))
    }
    // Curves for all four methods are cheap (4 × 121 samples) and keep inspect() complete whatever is shown.
    const shownMethodsAll = (): Method[] => ['lerp', 'slerp', 'axisAngle', 'nlerp']

    const scratchQuat = [0, 0, 0, 0]
    const threeQuat = new Quaternion()
    const scratchVector = new Vector3()

    const updateTime = (): void => {
      const tNow = state.t
      tSlider.value = String(tNow)
      tValue.textContent = formatNumber(tNow, lang, 3)
      const done = Math.round(tNow * SAMPLE_SEGMENTS)
      for (const record of viewRecords) {
        for (const line of record.references) line.visible = state.trails
        for (const [method, aircraft] of record.aircraft) {
          model.orientationInto(scratchQuat, method, tNow)
          aircraft.object.quaternion.copy(toThreeQuaternion(scratchQuat, threeQuat))
          const trail = record.trails.get(method)
          if (trail) {
            for (const [objects, body] of [
              [trail.nose, NOSE_BODY],
              [trail.wing, WING_BODY],
            ] as const) {
              objects.full.visible = state.trails
              objects.done.visible = state.trails && done > 0
              objects.marker.visible = state.trails
              ;(objects.done.geometry as LineGeometry).instanceCount = done
              scratchVector
                .set(body[0], body[1], body[2])
                .normalize()
                .applyQuaternion(threeQuat)
                .multiplyScalar(TRAIL_RADIUS)
              objects.marker.position.copy(scratchVector)
            }
          }
        }
      }
      updateReadouts()
      for (const plot of plots) plot.redraw(false, false)
      context.renderer.requestRender()
    }

    const methodRow = new Map<Method, HTMLTableRowElement>()
    const updateReadouts = (): void => {
      const methods = shownMethods(state)
      readoutTitle.textContent = t('readoutsTitle', { t: formatShort(state.t, lang, 3) })
      if (methodRow.size !== methods.length || methods.some((m) => !methodRow.has(m))) {
        methodRow.clear()
        readoutBody.replaceChildren(
          ...methods.map((m) => {
            const row = el('tr', { attrs: { 'data-method': m } }, [
              el('td', {}, [el('span', { className: 'swatch' }), t(`method.${m}`)]),
              el('td', { className: 'angles big' }),
              el('td', { className: 'from-start big' }),
              el('td', { className: 'to-end big' }),
              el('td', { className: 'quaternion' }),
            ])
            row.style.setProperty('--method-color', METHOD_COLORS[m].css)
            methodRow.set(m, row)
            return row
          }),
        )
      }
      const samples = new Map(methods.map((m) => [m, model.sample(m, state.t)]))
      for (const m of methods) {
        const sample = samples.get(m)!
        const cells = methodRow.get(m)!.children
        cells[1].textContent = formatTuple(sample.anglesDegrees, lang)
        cells[2].textContent = `${formatShort(sample.fromStartDegrees, lang)}°`
        cells[3].textContent = `${formatShort(sample.toEndDegrees, lang)}°`
        cells[4].textContent = formatQuat(sample.quaternion, lang)
      }
      for (const record of viewRecords) {
        // One line per method, created once per view and then only rewritten.
        if (record.numbers.children.length !== record.methods.length) {
          record.numbers.replaceChildren(
            ...record.methods.map((m) => {
              const line = el('span', { className: 'method-line' })
              line.style.setProperty('--method-color', METHOD_COLORS[m].css)
              return line
            }),
          )
        }
        record.methods.forEach((m, i) => {
          const sample = samples.get(m)!
          const prefix = record.methods.length > 1 ? `${t(`short.${m}`)}: ` : ''
          record.numbers.children[i].textContent =
            `${prefix}${formatTuple(sample.anglesDegrees, lang)} · ${t('fromStart')} ${formatShort(sample.fromStartDegrees, lang)}° · ${t('toEnd')} ${formatShort(sample.toEndDegrees, lang)}°`
        })
      }
    }

    const updateKeyframeInfo = (): void => {
      separationLine.textContent = `${t('separation')}: ${formatShort(model.separation / DEG, lang)}°`
      const lockedStart = nearGimbalLock(state.fromDegrees, state.order)
      const lockedEnd = nearGimbalLock(state.toDegrees, state.order)
      const lockText = [lockedStart ? t('lockedStart') : '', lockedEnd ? t('lockedEnd') : '']
        .filter(Boolean)
        .join(' ')
      lockNote.hidden = lockText === ''
      lockNote.replaceChildren(el('strong', { text: t('noteTitle') }), lockText)
      const negated = model.qTo.map((v) => -v)
      const travelWithout = model.dot < 0 ? 360 - model.separation / DEG : model.separation / DEG
      arcBox.replaceChildren(
        el('div', { text: `q₁ = ${formatQuat(model.qFrom, lang)}` }),
        el('div', { text: `q₂ = ${formatQuat(model.qTo, lang)}` }),
        el('div', { text: `−q₂ = ${formatQuat(negated, lang)}` }),
        el('div', { className: 'arc-dot', text: `${t('arcDot')} = ${formatNumber(model.dot, lang, 4)}` }),
        el('div', {
          className: 'arc-flip',
          text:
            `${model.flipped ? t('arcFlip') : t('arcNoFlip')} · ${t('arcTravel')}: ${formatShort(model.slerpTravel / DEG, lang)}°` +
            (model.dot < 0
              ? ` (${state.shortest ? formatShort(travelWithout, lang) : formatShort(model.separation / DEG, lang)}° ${state.shortest ? t('arcNoFlip') : t('arcFlip')})`
              : ''),
        }),
      )
    }

    const syncControls = (): void => {
      for (let i = 0; i < 3; i++) {
        angleFields.from[i].set(state.fromDegrees[i])
        angleFields.to[i].set(state.toDegrees[i])
      }
      orderSelect.set(state.order)
      axisToggle.input.checked = state.showAxisAngle
      nlerpToggle.input.checked = state.showNlerp
      shortestToggle.input.checked = state.shortest
      trailsToggle.input.checked = state.trails
      layoutSelect.set(state.layout)
      speedField.set(state.speed)
      loopToggle.input.checked = state.loop
      const anglesHeader = readoutTable.querySelector('.col-angles')
      if (anglesHeader) anglesHeader.textContent = t('colAngles', { order: state.order.split('').join('-') })
    }

    /** The one way the state changes: `keyframes` recomputes the curves, `views` rebuilds the views and plots. */
    const setState = (
      patch: Partial<InterpolationState>,
      keyframes = false,
      rebuild = false,
      report = true,
    ): void => {
      state = { ...state, ...patch }
      if (keyframes) recompute()
      if (keyframes || rebuild) {
        if (rebuild) buildViews()
        else rebuildTrails()
        if (!dragging) void buildPlots()
        updateKeyframeInfo()
        syncControls()
      }
      updateTime()
      if (report) context.stateChanged(state)
    }

    // ----- time -----
    const player = createParameterPlayer({
      renderer: context.renderer,
      button: playButton,
      labels: { play: t('play'), pause: t('pause') },
      get: () => state.t,
      // While playing the URL is not rewritten every frame; pausing reports the state.
      set: (value) => setState({ t: value }, false, false, false),
      rate: () => state.speed / 10,
      loop: () => state.loop,
      onStop: () => context.stateChanged(state),
    })
    const setPlaying = player.setPlaying
    const togglePlay = player.toggle
    bag.add(() => player.dispose())
    bag.listen(tSlider, 'input', () => {
      setPlaying(false)
      setState({ t: Number(tSlider.value) })
    })

    const applyPreset = (index: number): void => {
      const preset = PRESETS[index]
      if (!preset) return
      setPlaying(false)
      const pair = preset.id === 'random' ? randomPair(randomSeed++) : preset
      setState(
        { fromDegrees: [...pair.fromDegrees], toDegrees: [...pair.toDegrees], order: 'xyz', t: 0.5 },
        true,
      )
    }

    // ----- start -----
    recompute()
    buildViews()
    void buildPlots()
    updateKeyframeInfo()
    syncControls()
    updateTime()
    context.stateChanged(state)

    const inspect = (): unknown => {
      const methods = shownMethods(state)
      const perMethod: Record<string, unknown> = {}
      for (const m of shownMethodsAll()) {
        const sample = model.sample(m, state.t)
        const curve = curves.get(m)!
        perMethod[m] = {
          shown: methods.includes(m),
          anglesDegrees: sample.anglesDegrees,
          quaternion: sample.quaternion,
          fromStartDegrees: sample.fromStartDegrees,
          toEndDegrees: sample.toEndDegrees,
          speed: summarizeSpeed(curve.speedDegrees),
          travelDegrees: curve.travelDegrees,
          trail: {
            noseLengthDegrees: curve.trail.noseLengthDegrees,
            wingLengthDegrees: curve.trail.wingLengthDegrees,
            noseMaxSeparationFromSlerpDegrees: maxTrailSeparation(
              curve.trail.nose,
              curves.get('slerp')!.trail.nose,
            ),
            wingMaxSeparationFromSlerpDegrees: maxTrailSeparation(
              curve.trail.wing,
              curves.get('slerp')!.trail.wing,
            ),
            noseEnd: Array.from(curve.trail.nose.slice(-3)),
          },
        }
      }
      return {
        state,
        shownMethods: methods,
        views: viewRecords.length,
        playing: player.playing,
        separationDegrees: model.separation / DEG,
        shortestArc: { dot: model.dot, flipped: model.flipped, slerpTravelDegrees: model.slerpTravel / DEG },
        slerpSpeedMaxDeviation: summarizeSpeed(curves.get('slerp')!.speedDegrees).maxDeviation,
        methods: perMethod,
        isSlideExample:
          state.order === 'xyz' &&
          SLIDE_FROM.every((v, i) => v === state.fromDegrees[i]) &&
          SLIDE_TO.every((v, i) => v === state.toDegrees[i]),
      }
    }

    const instance: SceneInstance = {
      presets: presetLabels,
      applyPreset,
      togglePlay,
      step(direction) {
        setPlaying(false)
        const next = Math.min(1, Math.max(0, Math.round((state.t + direction * T_STEP) / T_STEP) * T_STEP))
        setState({ t: Number(next.toFixed(6)) })
      },
      shortcuts: [
        { key: 'o', label: t('keyOverlay') },
        { key: 'a', label: t('keyAxis') },
        { key: 'n', label: t('keyNlerp') },
        { key: 's', label: t('keyShortest') },
        { key: 'Home / End', label: t('keyHome') },
      ],
      onKey(event) {
        switch (event.key) {
          case 'o':
            setState({ layout: state.layout === 'side' ? 'overlay' : 'side' }, false, true)
            return true
          case 'a':
            setState({ showAxisAngle: !state.showAxisAngle }, true, true)
            return true
          case 'n':
            setState({ showNlerp: !state.showNlerp }, true, true)
            return true
          case 's':
            setState({ shortest: !state.shortest }, true)
            return true
          case 'Home':
            setPlaying(false)
            setState({ t: 0 })
            return true
          case 'End':
            setPlaying(false)
            setState({ t: 1 })
            return true
        }
        return false
      },
      inspect,
      dispose() {
        disposed = true
        bag.dispose()
        for (const plot of plots) plot.destroy()
        plots = []
        for (const record of viewRecords) record.stage.dispose()
        viewRecords = []
        context.root.replaceChildren()
      },
    }
    return instance
  },
}

function greekName(index: number): string {
  return ['α', 'β', 'γ'][index]
}

/** A lighter shade of a colour (for the wing trail beside the nose trail of the same method). */
function lighten(color: number): number {
  const mix = (c: number): number => Math.round(c + (255 - c) * 0.45)
  return (mix((color >> 16) & 255) << 16) | (mix((color >> 8) & 255) << 8) | mix(color & 255)
}

export default definition
