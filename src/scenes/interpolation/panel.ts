/**
 * The interpolation scene's DOM: the time bar in the toolbar (play, t), the readout table, the
 * controls (keyframes, what to show, time), and the notes (the slide's erratum, the shorter arc, the plots).
 */
import type { Lang } from '../../ui/i18n'
import type { MountedScene, SceneContext } from '../../app/scene'
import type { ParameterPlayer } from '../../ui/player'
import type { SceneState } from '../../ui/scene-state'
import type { Signal } from '../../ui/signal'
import { checkbox, el, numberField, selectField } from '../../ui/controls'
import { formatQuaternion, formatTuple, formatValue } from '../../ui/format'
import { renderFormula } from '../../ui/formula'
import { createKeyframeRows } from '../../ui/keyframes'
import { createTimeBar } from '../../ui/player'
import type { SceneFrame } from '../../ui/scene-frame'
import { DEG } from '../../math'
import type { Interpolation, MethodCurves, MethodSample } from './model'
import { createInterpolationPlots } from './plots'
import { attachKeyframeDrag } from './keyframe-drag'
import { countForm, nearGimbalLock, slideMidpoint } from './panel-model'
import {
  KEYFRAME_KEYS,
  LIMITS,
  ORDER_CHOICES,
  VIEW_KEYS,
  shownMethods,
  type InterpolationState,
  type Method,
} from './state'
import { FLIP_TEX, OMEGA_TEX, SLERP_TEX, panelTranslate } from './panel-strings'
import { METHOD_COLORS, degrees, type DragTarget, type InterpolationViews } from './view'

/** What the panel needs of the mounted scene (index.ts). */
export interface InterpolationScene extends MountedScene {
  readonly store: SceneState<InterpolationState>
  readonly player: ParameterPlayer
  readonly views: InterpolationViews
  readonly actions: PanelActions
  model(): Interpolation
  curves(): Map<Method, MethodCurves>
  samplesAt(state: InterpolationState): Map<Method, MethodSample>
  /** True while a keyframe is dragged (the plots wait for its end). */
  dragging(): boolean
  readonly dragEnded: Signal<[]>
}

/** The controls, the readouts and the plots, following the scene's state; the keyframes become draggable. */
export function createPanel(context: SceneContext<InterpolationState>, scene: InterpolationScene): void {
  const { lang, bag } = context
  const { store } = scene
  // Before the panel, where a keyframe is chosen to drag.
  scene.views.enableKeyframeDrag(attachKeyframeDrag)
  const plots = createInterpolationPlots({ lang, time: () => store.value.t })
  bag.add(() => plots.dispose())
  const panel = buildPanel(context.frame, store.value, lang, scene.actions, plots.element)
  scene.player.setButton(panel.playButton)
  const build = (): void => plots.build(shownMethods(store.value), scene.curves())
  const watch = (
    keys: readonly (keyof InterpolationState)[] | 'any',
    run: (state: InterpolationState) => void,
  ) => void bag.add(store.watch({ keys, run }))
  bag.add(scene.dragEnded.listen(build))
  watch(KEYFRAME_KEYS, (state) => panel.updateKeyframes(state, scene.model()))
  watch([...KEYFRAME_KEYS, ...VIEW_KEYS], () => {
    if (!scene.dragging()) build()
  })
  watch([...KEYFRAME_KEYS, ...VIEW_KEYS, 'trails', 'speed', 'loop'], (state) => panel.sync(state))
  watch('any', (state) => {
    panel.updateTime(state, scene.samplesAt(state))
    plots.redraw()
  })
}

interface InterpolationPanel {
  readonly playButton: HTMLButtonElement
  /** Shows the state in the controls (after a preset, a key, a drag). */
  sync(state: InterpolationState): void
  /** t, and the readout table at t. */
  updateTime(state: InterpolationState, samples: Map<Method, MethodSample>): void
  /** The keyframes' separation, gimbal-lock notes and the shorter-arc derivation. */
  updateKeyframes(state: InterpolationState, model: Interpolation): void
}

export interface PanelActions {
  set(patch: Partial<InterpolationState>): void
  togglePlay(): void
  /** The t slider moved: stop playing, then set t. */
  scrub(t: number): void
  setDragTarget(target: DragTarget): void
}

const orderName = (order: string): string => order.split('').join('-')

function buildPanel(
  frame: SceneFrame,
  initial: InterpolationState,
  lang: Lang,
  actions: PanelActions,
  plots: HTMLElement,
): InterpolationPanel {
  const t = panelTranslate(lang)
  const quaternion = (q: ArrayLike<number>): string => formatQuaternion(q, lang, { digits: 3 })
  /** "2,5 przejścia / 10 s", "5 przejść / 10 s": the unit agrees with the number in the field. */
  const speedUnit = (speed: number): string =>
    t('speedUnit', {
      form: countForm(speed, lang, (rule) => t(`pass.${rule === 'zero' || rule === 'two' ? 'other' : rule}`)),
    })

  // ----- toolbar: play and t -----
  const bar = { name: 't', step: LIMITS.tSlider, sliderLabel: t('t'), playLabel: t('play'), actions }
  const { playButton, slider: tSlider, value: tValue } = createTimeBar(frame.toolbar, bar)

  // ----- readouts: the table at t -----
  const readoutTitle = el('h2', { className: 'readouts-title' })
  const readoutBody = el('tbody')
  const anglesHeader = el('th', { className: 'col-angles' })
  const readoutTable = el('table', { className: 'data readout-table' }, [
    el('thead', {}, [
      el('tr', {}, [
        el('th', { text: t('colMethod') }),
        anglesHeader,
        el('th', { text: t('colFromStart') }),
        el('th', { text: t('colToEnd') }),
        el('th', { text: t('colQuat') }),
      ]),
    ]),
    readoutBody,
  ])
  frame.readouts.append(readoutTitle, readoutTable)

  // ----- controls -----
  const keyframeLimits = { limitDegrees: LIMITS.angleDegrees, orders: ORDER_CHOICES }
  const keyframes = createKeyframeRows({ lang, initial, set: actions.set, ...keyframeLimits })

  const axisToggle = checkbox(t('showAxisAngle'), initial.showAxisAngle, (on) =>
    actions.set({ showAxisAngle: on }),
  )
  const nlerpToggle = checkbox(t('showNlerp'), initial.showNlerp, (on) => actions.set({ showNlerp: on }))
  const shortestToggle = checkbox(t('shortest'), initial.shortest, (on) => actions.set({ shortest: on }))
  const trailsToggle = checkbox(t('trails'), initial.trails, (on) => actions.set({ trails: on }))
  const layoutSelect = selectField<InterpolationState['layout']>({
    label: t('layout'),
    value: initial.layout,
    options: [
      { value: 'side', label: t('layoutSide') },
      { value: 'overlay', label: t('layoutOverlay') },
    ],
    onChange: (layout) => actions.set({ layout }),
  })
  const dragSelect = selectField<DragTarget>({
    label: t('dragTurns'),
    value: 'camera',
    options: [
      { value: 'camera', label: t('dragCamera') },
      { value: 'from', label: t('dragStart') },
      { value: 'to', label: t('dragEnd') },
    ],
    onChange: actions.setDragTarget,
  })
  const speedField = numberField({
    label: t('speed'),
    value: initial.speed,
    lang,
    min: LIMITS.speed.min,
    max: LIMITS.speed.max,
    digits: 1,
    unit: speedUnit(initial.speed),
    onChange: (speed) => actions.set({ speed }),
  })
  const speedUnitElement = speedField.element.querySelector<HTMLElement>('.unit')!
  const loopToggle = checkbox(t('loop'), initial.loop, (on) => actions.set({ loop: on }))
  const lockNote = el('p', { className: 'note lock-note', attrs: { hidden: '' } })
  const separationLine = el('p', { className: 'separation' })
  frame.controls.append(
    el('h2', { text: t('keyframes') }),
    ...keyframes.elements,
    separationLine,
    lockNote,
    el('h2', { text: t('show') }),
    axisToggle.element,
    nlerpToggle.element,
    shortestToggle.element,
    trailsToggle.element,
    layoutSelect.element,
    dragSelect.element,
    el('p', { className: 'drag-hint', text: t('dragHint') }),
    el('h2', { text: t('time') }),
    speedField.element,
    loopToggle.element,
  )

  // ----- notes: the slide's erratum, why, slerp's formula, the shorter arc, the plots -----
  const arcBox = el('div', { className: 'arc-box mono' })
  const facts = slideMidpoint()
  const slerpFormula = el('div', { className: 'slerp-formula' })
  const omegaFormula = el('div', { className: 'slerp-omega-formula' })
  const flipFormula = el('div', { className: 'slerp-flip-formula' })
  for (const [element, tex] of [
    [slerpFormula, SLERP_TEX],
    [omegaFormula, OMEGA_TEX],
    [flipFormula, FLIP_TEX],
  ] as const)
    void renderFormula(element, tex, true).catch(() => undefined)
  frame.notes.append(
    el('p', { className: 'note slide-note' }, [
      el('strong', { text: t('noteTitle') }),
      t('noteSlide', {
        fromStart: formatValue(facts.fromStartDegrees, lang, { digits: 2, style: 'trim' }),
        toEnd: formatValue(facts.toEndDegrees, lang, { digits: 2, style: 'trim' }),
        off: formatValue(facts.offTrueMidpointDegrees, lang, { digits: 1 }),
      }),
    ]),
    el('p', { className: 'note why-note' }, [el('strong', { text: t('noteTitle') }), t('noteWhy')]),
    el('p', { className: 'note jump-note' }, [el('strong', { text: t('noteTitle') }), t('noteJump')]),
    el('section', { className: 'slerp-section' }, [
      el('h2', { text: t('slerpTitle') }),
      el('p', { text: t('slerpIntro') }),
      slerpFormula,
      omegaFormula,
      el('p', { text: t('slerpOmega') }),
      el('p', { text: t('slerpFlip') }),
      flipFormula,
    ]),
    el('p', { className: 'slerp-note', text: t('slerpArcNote') }),
    el('section', { className: 'arc-section' }, [
      el('h2', { text: t('arcTitle') }),
      el('p', { text: t('arcExplain') }),
      arcBox,
    ]),
    plots,
  )

  const methodRow = new Map<Method, HTMLTableRowElement>()
  let anglesLabel = t('colAngles', { order: orderName(initial.order) })
  const updateTime = (state: InterpolationState, samples: Map<Method, MethodSample>): void => {
    tSlider.value = String(state.t)
    tValue.textContent = formatValue(state.t, lang, { digits: 3 })
    readoutTitle.textContent = t('readoutsTitle', {
      t: formatValue(state.t, lang, { digits: 3, style: 'trim' }),
    })
    const methods = shownMethods(state)
    if (methodRow.size !== methods.length || methods.some((m) => !methodRow.has(m))) {
      methodRow.clear()
      readoutBody.replaceChildren(
        ...methods.map((m) => {
          const row = el('tr', { attrs: { 'data-method': m } }, [
            el('td', {}, [el('span', { className: 'swatch' }), t(`method.${m}`)]),
            el('td', { className: 'angles big', attrs: { 'data-label': anglesLabel } }),
            el('td', { className: 'from-start big', attrs: { 'data-label': t('colFromStart') } }),
            el('td', { className: 'to-end big', attrs: { 'data-label': t('colToEnd') } }),
            el('td', { className: 'quaternion', attrs: { 'data-label': t('colQuat') } }),
          ])
          row.style.setProperty('--method-color', METHOD_COLORS[m].css)
          methodRow.set(m, row)
          return row
        }),
      )
    }
    for (const m of methods) {
      const sample = samples.get(m)!
      const cells = methodRow.get(m)!.children
      cells[1].textContent = formatTuple(sample.anglesDegrees, lang, { digits: 2, style: 'trim' })
      cells[2].textContent = degrees(sample.fromStartDegrees, lang)
      cells[3].textContent = degrees(sample.toEndDegrees, lang)
      cells[4].textContent = quaternion(sample.quaternion)
    }
  }

  const updateKeyframes = (state: InterpolationState, model: Interpolation): void => {
    separationLine.textContent = `${t('separation')}: ${degrees(model.separation / DEG, lang)}`
    const lockText = [
      nearGimbalLock(state.fromDegrees, state.order) ? t('lockedStart') : '',
      nearGimbalLock(state.toDegrees, state.order) ? t('lockedEnd') : '',
    ]
      .filter(Boolean)
      .join(' ')
    lockNote.hidden = lockText === ''
    lockNote.replaceChildren(el('strong', { text: t('noteTitle') }), lockText)
    const negated = model.qTo.map((v) => -v)
    const separation = model.separation / DEG
    const travelWithout = model.dot < 0 ? 360 - separation : separation
    const number = (value: number): string => formatValue(value, lang, { digits: 2, style: 'trim' })
    arcBox.replaceChildren(
      el('div', { text: `q₁ = ${quaternion(model.qFrom)}` }),
      el('div', { text: `q₂ = ${quaternion(model.qTo)}` }),
      el('div', { text: `−q₂ = ${quaternion(negated)}` }),
      el('div', {
        className: 'arc-dot',
        text: `${t('arcDot')} = ${formatValue(model.dot, lang, { digits: 4 })}`,
      }),
      el('div', { className: 'arc-omega', text: `${t('arcOmega')} = ${number(model.omega / DEG)}°` }),
      el('div', {
        className: 'arc-flip',
        text:
          `${model.flipped ? t('arcFlip') : t('arcNoFlip')} · ${t('arcTravel')}: ${number(model.slerpTravel / DEG)}°` +
          (model.dot < 0
            ? ` (${state.shortest ? number(travelWithout) : number(separation)}° ${state.shortest ? t('arcNoFlip') : t('arcFlip')})`
            : ''),
      }),
    )
  }

  return {
    playButton,
    sync(state) {
      keyframes.set(state)
      axisToggle.input.checked = state.showAxisAngle
      nlerpToggle.input.checked = state.showNlerp
      shortestToggle.input.checked = state.shortest
      trailsToggle.input.checked = state.trails
      layoutSelect.set(state.layout)
      speedField.set(state.speed)
      speedUnitElement.textContent = speedUnit(state.speed)
      loopToggle.input.checked = state.loop
      anglesLabel = t('colAngles', { order: orderName(state.order) })
      anglesHeader.textContent = anglesLabel
      for (const row of methodRow.values())
        row.querySelector<HTMLElement>('.angles')!.dataset.label = anglesLabel
    },
    updateTime,
    updateKeyframes,
  }
}
