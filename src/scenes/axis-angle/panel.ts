/**
 * The axis–angle scene's DOM: the time bar in the toolbar (play, k), the readouts (the numbers at k
 * first, then the single turn and the lecture's interpolation), the controls (the two orientations,
 * the two rotations to compose) and the notes (the slide's erratum, the frame, composition).
 */
import type { Lang } from '../../ui/i18n'
import type { MountedScene, SceneContext } from '../../app/scene'
import type { SceneState } from '../../ui/scene-state'
import type { ParameterPlayer } from '../../ui/player'
import { checkbox, el, numberField, readout, textField, type FieldHandle } from '../../ui/controls'
import { formatDegrees, formatQuaternion, formatTuple, formatValue } from '../../ui/format'
import { renderFormula } from '../../ui/formula'
import { createKeyframeRows } from '../../ui/keyframes'
import { createTimeBar } from '../../ui/player'
import type { SceneFrame } from '../../ui/scene-frame'
import { DEG, quat, type Quat } from '../../math'
import type { AxisAnglePair, Composition, EulerTurn } from './model'
import { parseAxis } from './panel-model'
import { COMPOSITION_KEYS, KEYFRAME_KEYS, LIMITS, ORDER_CHOICES, type AxisAngleState } from './state'
import { panelTranslate } from './panel-strings'
import { COLORS } from './view'
import type { AtK } from './bands'

/** What the panel needs of the mounted scene (index.ts). */
export interface AxisAngleScene extends MountedScene {
  readonly store: SceneState<AxisAngleState>
  readonly actions: PanelActions
  readonly player: ParameterPlayer
  /** The keyframes' turn, its largest deviation from slerp, and the composition, as the state gives them now. */
  turn(): EulerTurn
  maxDeviation(): number
  composition(): Composition
  atK(k: number): AtK
}

/** The panel follows the scene's state: the keyframes, the composition, the controls and the readouts at k. */
export function createPanel(context: SceneContext<AxisAngleState>, scene: AxisAngleScene): void {
  const { store } = scene
  const panel = buildPanel(context.frame, store.value, context.lang, scene.actions)
  scene.player.setButton(panel.playButton)
  const watch = (
    keys: readonly (keyof AxisAngleState)[] | 'any',
    run: (state: AxisAngleState) => void,
  ): void => void context.bag.add(store.watch({ keys, run }))
  watch(KEYFRAME_KEYS, () => panel.setKeyframes(scene.turn(), scene.maxDeviation()))
  watch(COMPOSITION_KEYS, () => panel.setComposition(scene.composition()))
  watch([...KEYFRAME_KEYS, ...COMPOSITION_KEYS, 'loop'], (state) => panel.sync(state))
  watch('any', (state) => panel.update(scene.turn(), scene.atK(state.k)))
}

interface AxisAnglePanel {
  readonly playButton: HTMLButtonElement
  sync(state: AxisAngleState): void
  setKeyframes(turn: EulerTurn, maxDeviation: number): void
  setComposition(composition: Composition): void
  /** The readouts at k (the bands' text is bands.ts'). */
  update(turn: EulerTurn, at: AtK): void
}

export interface PanelActions {
  set(patch: Partial<AxisAngleState>): void
  togglePlay(): void
  scrub(k: number): void
}

function buildPanel(
  frame: SceneFrame,
  initial: AxisAngleState,
  lang: Lang,
  actions: PanelActions,
): AxisAnglePanel {
  const t = panelTranslate(lang)
  const degrees = (radians: number): string =>
    formatDegrees(radians / DEG, lang, { digits: 2, style: 'trim', scale: 360 })
  const tuple = (values: ArrayLike<number>, digits = 3): string =>
    formatTuple(values, lang, { digits, style: 'trim' })
  const pair = (p: AxisAnglePair): string => `${tuple(p.axis)}, ${degrees(p.angle)}`

  // ----- toolbar: play and k -----
  const bar = { name: 'k', step: LIMITS.kSlider, sliderLabel: t('k'), playLabel: t('play'), actions }
  const { playButton, slider: kSlider, value: kValue } = createTimeBar(frame.toolbar, bar)

  // ----- readouts -----
  const turnAxis = readout(t('axis'), 'big-readout turn-axis')
  const turnLongitude = readout(t('longitude'), 'big-readout turn-longitude')
  const turnLatitude = readout(t('latitude'), 'big-readout turn-latitude')
  const turnAngle = readout(t('angle'), 'big-readout turn-angle')
  const turnedBy = readout('kθ', 'big-readout turn-turned')
  const turnCheck = el('p', { className: 'turn-check' })
  const turnSummary = el('p', { className: 'turn-summary' })
  const pairA = readout(t('pairA'), 'lecture-pair-a')
  const pairB = readout(t('pairB'), 'lecture-pair-b')
  const crossB = readout(t('texCrossB'), 'lecture-b')
  const phi = readout(t('texPhi'), 'lecture-phi')
  const axisK = readout(t('texAxisK'), 'big-readout lecture-axis-k')
  const thetaK = readout(t('texThetaK'), 'big-readout lecture-theta-k')
  // The lecture's formulas as the slides typeset them: R_B with a subscript, the denominator in brackets.
  for (const [handle, key] of [
    [crossB, 'texCrossB'],
    [phi, 'texPhi'],
    [axisK, 'texAxisK'],
    [thetaK, 'texThetaK'],
  ] as const) {
    const label = handle.element.querySelector<HTMLElement>('.readout-label')!
    void renderFormula(label, t(key)).catch(() => undefined)
  }
  const versus = readout(t('lectureVsSlerp'), 'big-readout lecture-vs-slerp')
  const maxDev = readout(t('maxDeviation'), 'lecture-max-deviation')
  const lectureNote = el('p', { className: 'note lecture-special', attrs: { hidden: '' } })
  const methodTable = el('table', { className: 'data method-table' })
  const productReadout = readout(t('product'), 'composition-product')
  const equivalentReadout = readout(t('equivalent'), 'big-readout composition-equivalent')
  const otherOrderReadout = readout(t('otherOrder'), 'composition-other')
  const naiveReadout = readout(t('naive'), 'composition-naive')
  const section = (name: string, title: string, parts: readonly HTMLElement[]): HTMLElement =>
    el('section', { className: `aa-section ${name}` }, [el('h2', { text: title }), ...parts])
  const elements = (...handles: { element: HTMLElement }[]): HTMLElement[] => handles.map((h) => h.element)
  const turnParts = elements(turnAngle, turnedBy, turnAxis, turnLongitude, turnLatitude)
  const lectureParts = elements(thetaK, axisK, versus, maxDev, pairA, pairB, crossB, phi)
  const composeParts = elements(equivalentReadout, productReadout, otherOrderReadout, naiveReadout)
  frame.readouts.append(
    section('turn-readouts', t('turnTitle'), [...turnParts, turnSummary, turnCheck]),
    section('lecture-readouts', t('lectureTitle'), [...lectureParts, lectureNote, methodTable]),
    section('compose-readouts', t('composeTitle'), composeParts),
  )

  // ----- controls -----
  const keyframeLimits = { limitDegrees: LIMITS.angleDegrees, orders: ORDER_CHOICES }
  const keyframes = createKeyframeRows({ lang, initial, set: actions.set, ...keyframeLimits })

  const loopToggle = checkbox(t('loop'), initial.loop, (on) => actions.set({ loop: on }))
  const axisFields: FieldHandle<number[]>[] = []
  const angleFields: FieldHandle<number>[] = []
  const rotationFields = (which: 1 | 2): HTMLElement => {
    const axisField = textField<number[]>({
      label: t('axisField'),
      value: which === 1 ? initial.firstAxis : initial.secondAxis,
      parse: (text) => {
        const result = parseAxis(text)
        return result.ok
          ? result
          : { ok: false, message: result.reason === 'zero' ? t('zeroAxis') : t('badAxis') }
      },
      format: (v) => tuple(v, 4).slice(1, -1),
      onChange: (value) => actions.set(which === 1 ? { firstAxis: value } : { secondAxis: value }),
      className: `axis-field axis-field-${which}`,
    })
    const angleField = numberField({
      label: t('angleField'),
      value: which === 1 ? initial.firstAngleDegrees : initial.secondAngleDegrees,
      lang,
      min: -LIMITS.angleDegrees,
      max: LIMITS.angleDegrees,
      digits: 3,
      onChange: (value) =>
        actions.set(which === 1 ? { firstAngleDegrees: value } : { secondAngleDegrees: value }),
      className: `angle-field-${which}`,
    })
    axisFields.push(axisField)
    angleFields.push(angleField)
    return el('div', { className: 'composition-rotation' }, [
      el('h3', { text: which === 1 ? t('firstRotation') : t('secondRotation') }),
      axisField.element,
      angleField.element,
    ])
  }
  frame.controls.append(
    el('h2', { text: t('orientations') }),
    ...keyframes.elements,
    loopToggle.element,
    el('h2', { text: t('composeTitle') }),
    rotationFields(1),
    rotationFields(2),
  )

  // ----- notes -----
  frame.notes.append(
    el('p', { className: 'note euler-note' }, [el('strong', { text: t('noteTitle') }), t('noteEuler')]),
    el('p', { className: 'frame-note', text: t('frameNote') }),
    el('p', { className: 'compose-note', text: t('composeExplain') }),
  )

  return {
    playButton,
    sync(state) {
      keyframes.set(state)
      axisFields[0].set(state.firstAxis)
      axisFields[1].set(state.secondAxis)
      angleFields[0].set(state.firstAngleDegrees)
      angleFields[1].set(state.secondAngleDegrees)
      loopToggle.input.checked = state.loop
    },
    setKeyframes(turn, maxDeviation) {
      const { longitude, latitude } = turn.spherical
      turnAxis.set(tuple(turn.turn.axis))
      turnLongitude.set(degrees(longitude))
      turnLatitude.set(degrees(latitude))
      turnAngle.set(degrees(turn.turn.angle))
      turnSummary.textContent = t('threeNumbers', {
        lon: degrees(longitude),
        lat: degrees(latitude),
        angle: degrees(turn.turn.angle),
      })
      const error = quat.angleBetween(turn.turnedAt(1), turn.qTo)
      // An error of 10⁻¹⁵° is rounding noise against a turn of up to 360°: shown as 0.
      turnCheck.textContent = t('check', { error: formatValue(error / DEG, lang, { digits: 3, scale: 360 }) })
      pairA.set(pair(turn.first))
      pairB.set(pair(turn.second))
      crossB.set(tuple(turn.lectureB))
      phi.set(degrees(turn.lecturePhi))
      maxDev.set(degrees(maxDeviation))
      const special =
        turn.borrowedAxis === 'first'
          ? t('identityStart')
          : turn.borrowedAxis === 'second'
            ? t('identityEnd')
            : Math.hypot(...turn.lectureB) < 1e-12
              ? turn.lecturePhi > Math.PI / 2
                ? t('oppositeAxes')
                : t('parallelAxes')
              : ''
      lectureNote.hidden = special === ''
      lectureNote.replaceChildren(el('strong', { text: t('noteTitle') }), special)
    },
    setComposition(composition) {
      const turnText = (p: AxisAnglePair): string => `${degrees(p.angle)} · ${tuple(p.axis)}`
      productReadout.set(formatQuaternion(composition.product, lang, { digits: 3 }))
      equivalentReadout.set(turnText(composition.equivalent))
      otherOrderReadout.set(turnText(composition.otherOrder))
      naiveReadout.set(
        `${turnText(composition.naive)} — ${t('naiveError', {
          error: formatValue(composition.naiveErrorRadians / DEG, lang, { digits: 2, style: 'trim' }),
        })}`,
      )
    },
    update(turn, at) {
      kSlider.value = String(at.k)
      kValue.textContent = formatValue(at.k, lang, { digits: 3 })
      const turned = degrees(at.k * turn.turn.angle)
      turnedBy.set(turned)
      axisK.set(tuple(at.lecture.axis))
      thetaK.set(degrees(at.lecture.angle))
      versus.set(degrees(at.deviation))
      const rows: [string, string, Quat][] = [
        [t('lectureMethod'), COLORS.lectureCss, at.lecture.quaternion],
        [t('slerpMethod'), COLORS.slerpCss, at.slerp],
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
            el('td', { text: degrees(quat.angleBetween(turn.qFrom, q)) }),
            el('td', { text: degrees(quat.angleBetween(q, turn.qTo)) }),
          ])
          row.style.color = css
          return row
        }),
      )
    },
  }
}
