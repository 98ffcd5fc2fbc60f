/**
 * #/quaternions: the quaternion lab (lecture, "Kwaterniony"; DIGEST.md §7).
 *
 * Two parts, one state: the algebra (a calculator for qa and qb with the product worked step by step as the slide
 * does it, its matrix form, the other operations and the i, j, k table: ./algebra-panel.ts) and the rotation
 * q p q⁻¹ in 3D (axis, angle, point, the lecture's matrix, the double cover and composition: ./rotation-panel.ts
 * and ./view.ts). Pure logic lives in parse.ts (text ↔ quaternion), model.ts (the derived numbers), format.ts
 * (numbers and TeX) and state.ts (the URL codec, the presets, the limits). This file wires them together. The
 * two panels load after the first frame (docs/scenes.md) and are built from the state as it is then; the view, its
 * caption band (./band.ts) and the numbers it shows (model.ts, rotationLab) are there from the start.
 */
import type { SceneDefinition, SceneInstance } from '../../app/scene'
import { loadLanguage, translator } from '../../app/i18n'
import { DisposeBag } from '../../render/dispose'
import { button, el } from '../../ui/dom'
import type { FieldHandle } from '../../ui/controls'
import { createParameterPlayer } from '../../ui/player'
import { createSceneState } from '../../ui/scene-state'
import type { AlgebraPanel } from './algebra-panel'
import { afterFirstFrame } from '../../ui/after-first-frame'
import type { Lab } from './fields'
import type { RotationPanel } from './rotation-panel'
import { createRotationBand } from './band'
import { rotationLab } from './rotation-model'
import { DEG } from '../../math/units'
import {
  ANGLE_LIMIT_DEGREES,
  decode,
  defaults,
  encode,
  LIMITS,
  PRESETS,
  type Part,
  type State,
} from './state'
import { strings, type SceneKey } from './strings'
import { createRotationView } from './view'
import './quaternions.css'

const ROTATION_KEYS = ['axis', 'thetaDegrees', 'point', 'axis2', 'theta2Degrees', 'showComposition'] as const

const definition: SceneDefinition<State> = {
  id: 'quaternions',
  defaults,
  decode,
  encode,
  mount(context, initial) {
    const lang = context.lang
    const t = translator(strings, lang)
    const frame = context.frame
    const bag = new DisposeBag()
    // Every region of the lab is scoped by this class (its CSS, and the tests' view of "the lab").
    context.root.classList.add('quat-lab')
    const fields = new Map<string, FieldHandle<unknown>>()
    const store = createSceneState<State>(structuredClone(initial), {
      effects: [
        { keys: ['part'], run: (s) => showPart(s.part) },
        { keys: ['qa', 'qb', 'lambda'], run: (s) => algebra?.sync(s) },
        { keys: ['qa', 'qb', 'lambda', 'part'], run: (s) => computeAlgebra(s) },
        { keys: ROTATION_KEYS, run: (s) => rotation?.sync(s) },
        { keys: ROTATION_KEYS, run: (s) => computeRotation(s) },
        { keys: 'any', run: () => context.renderer.requestRender() },
      ],
      report: (s) => context.stateChanged(structuredClone(s)),
    })

    // ----- the regions: each part has its cell in the views and its share of the side panel -----
    // The toolbar's part switch: short names (the whole one is the title).
    const partButton = (part: Part, label: string, title: string): HTMLButtonElement =>
      button(label, () => setPart(part), { 'aria-pressed': 'false', class: 'quat-tab', title })
    const partButtons: Record<Part, HTMLButtonElement> = {
      algebra: partButton('algebra', t('tabAlgebra'), t('partAlgebra')),
      rotation: partButton('rotation', t('tabRotation'), t('partRotation')),
    }
    const playButton = button(t('play'), () => togglePlay(), { 'aria-pressed': 'false', class: 'quat-play' })
    frame.toolbar.append(
      el('div', { className: 'quat-tabs', attrs: { role: 'group', 'aria-label': t('parts') } }, [
        partButtons.algebra,
        partButtons.rotation,
      ]),
      playButton,
    )
    /** The panels, once they have loaded (after the first frame); until then what they would show is skipped. */
    let algebra: AlgebraPanel | null = null
    let rotation: RotationPanel | null = null
    let disposed = false
    const rotationCell = frame.addView({ label: t('view'), className: 'quat-view' })
    rotationCell.band.classList.add('quat-band')
    const band = createRotationBand(t, rotationCell.band)
    bag.add(() => rotation?.dispose())

    const view = createRotationView(
      context.renderer,
      rotationCell.view,
      rotationCell.cell,
      { point: 'p', rotated: 'qpq⁻¹', inverse: 'q⁻¹pq', axis: 'v̂', composed: 'q₂q₁', otherOrder: 'q₁q₂' },
      bag,
      (axis) => store.set({ axis }),
    )

    // ----- state → screen -----
    let snapshot: Record<string, unknown> = {}
    const compute = (run: () => void): void => {
      try {
        run()
      } catch (error) {
        // Every input is validated before it reaches the state, so this is a bug: keep the last good screen.
        console.warn('quaternions: could not compute', error)
      }
    }
    const computeAlgebra = (s: State): void => compute(() => algebra?.update(s))
    const computeRotation = (s: State): void =>
      compute(() => {
        const numbers = rotationLab({
          ...s,
          thetaRadians: s.thetaDegrees * DEG,
          theta2Radians: s.theta2Degrees * DEG,
        })
        const { rotation: r, composition: c, orderMatters } = numbers
        band.showComposition(s.showComposition)
        rotation?.update(s, numbers)
        view.update({
          axis: r.axis,
          thetaRadians: r.thetaRadians,
          point: s.point,
          rotated: r.rotated,
          rotatedInverse: r.rotatedInverse,
          composition: { show: s.showComposition, inOneGo: c.inOneGo, otherOrder: c.otherOrder },
        })
        snapshot = { rotation: r, composition: c, orderMatters }
      })

    function showPart(part: Part): void {
      for (const name of ['algebra', 'rotation'] as const)
        partButtons[name].setAttribute('aria-pressed', String(part === name))
      if (algebra) algebra.controls.hidden = part !== 'algebra'
      if (rotation) {
        rotation.controls.hidden = part !== 'rotation'
        rotation.readouts.hidden = part !== 'rotation'
      }
      // The part not shown leaves the views: a hidden .view would be an invisible canvas for anyone looking for
      // the scene's view (the renderer skips detached views), and the grid fits the cells that are there.
      const [shown, gone] =
        part === 'algebra' ? [algebra?.cell, rotationCell.cell] : [rotationCell.cell, algebra?.cell]
      gone?.remove()
      if (shown && !shown.isConnected) frame.views.append(shown)
    }

    const setPart = (part: Part): void => {
      if (part === 'algebra') player.setPlaying(false)
      store.set({ part })
      partButtons[part].focus()
    }

    // ----- play: θ turns on its own (space), for the lecture; the one player, θ as a fraction of a turn -----
    const player = createParameterPlayer({
      renderer: context.renderer,
      button: playButton,
      labels: { play: t('play'), pause: t('pause') },
      get: () => store.value.thetaDegrees / ANGLE_LIMIT_DEGREES,
      // 360° is the identity rotation again: the turn wraps there. θ shows to a tenth of a degree.
      set: (value) => store.set({ thetaDegrees: Math.round(value * ANGLE_LIMIT_DEGREES * 10) / 10 }),
      rate: () => LIMITS.playDegreesPerSecond / ANGLE_LIMIT_DEGREES,
      loop: () => true,
      onStop: () => undefined,
    })
    bag.add(() => player.dispose())
    const togglePlay = (): void => {
      if (!player.playing && store.value.part !== 'rotation') store.set({ part: 'rotation' })
      player.toggle()
    }

    const loaded = afterFirstFrame()
      .then(() =>
        Promise.all([import('./algebra-panel'), import('./rotation-panel'), import('./panel-strings')]),
      )
      .then(async ([{ createAlgebraPanel }, { createRotationPanel }, { panelTranslate }]) => {
        // The panels' own text (panel-strings.ts) arrives with them: its table in this language first.
        await loadLanguage(lang)
        if (disposed) return
        const lab: Lab = {
          t: panelTranslate(lang),
          lang,
          store,
          register(name, field) {
            fields.set(name, field as FieldHandle<unknown>)
            field.element.dataset.field = name
            return field
          },
        }
        const turning = createRotationPanel(lab)
        rotation = turning
        frame.readouts.append(turning.readouts)
        frame.controls.append(turning.controls)
        frame.notes.append(turning.notes)
        const shown = createAlgebraPanel(lab)
        algebra = shown
        turning.controls.before(shown.controls)
        // The notes: the definition and the properties (algebra), the rotation matrix and q p q⁻¹ in 4×4 form,
        // history.
        const [definitionNote, propertiesNote, ...otherNotes] = shown.notes
        turning.notes.before(definitionNote, propertiesNote)
        turning.notes.after(...otherNotes)
        const state = store.value
        showPart(state.part)
        shown.sync(state)
        computeAlgebra(state)
        turning.sync(state)
        computeRotation(state)
      })

    const instance: SceneInstance = {
      presets: PRESETS.map((p) =>
        t(p.label as SceneKey)
          .replace(/q_a/g, 'qa')
          .replace(/q_b/g, 'qb'),
      ),
      applyPreset(index) {
        const preset = PRESETS[index]
        if (!preset) return
        player.setPlaying(false)
        store.set(structuredClone(preset.patch))
      },
      togglePlay,
      step(direction) {
        if (store.value.part !== 'rotation') return
        player.setPlaying(false)
        const theta = store.value.thetaDegrees + LIMITS.stepDegrees * direction
        store.set({ thetaDegrees: Math.max(-ANGLE_LIMIT_DEGREES, Math.min(ANGLE_LIMIT_DEGREES, theta)) })
      },
      shortcuts: [
        { key: 'a', label: t('shortcutAlgebra') },
        { key: 'r', label: t('shortcutRotation') },
        { key: '← →', label: t('shortcutAngle') },
      ],
      onKey(event) {
        if (event.key === 'a' || event.key === 'r') {
          setPart(event.key === 'a' ? 'algebra' : 'rotation')
          return true
        }
        return false
      },
      inspect() {
        const errors: Record<string, string> = {}
        for (const [name, field] of fields) {
          const message = field.element.querySelector('.field-error')?.textContent
          if (message) errors[name] = message
        }
        const { selectedCell, ...algebraSnapshot } = algebra?.snapshot() ?? { selectedCell: null }
        return JSON.parse(
          JSON.stringify({
            state: store.value,
            ...algebraSnapshot,
            ...snapshot,
            errors,
            selectedCell,
            dragging: view.dragging,
            knob: view.knobClientPosition(),
          }),
        )
      },
      loaded,
      dispose() {
        disposed = true
        bag.dispose()
        context.root.classList.remove('quat-lab')
      },
    }
    store.refresh()
    return instance
  },
}

export default definition
