/**
 * #/quaternions: the quaternion lab (lecture, "Kwaterniony"; DIGEST.md §7).
 *
 * Two parts, one state: the algebra (a calculator for qa and qb with the product worked step by step as the slide
 * does it, its matrix form, the other operations and the i, j, k table: ./algebra-panel.ts) and the rotation
 * q p q⁻¹ in 3D (axis, angle, point, the lecture's matrix, the double cover and composition: ./rotation-panel.ts
 * and ./view.ts). Pure logic lives in parse.ts (text ↔ quaternion), model.ts (the derived numbers), format.ts
 * (numbers and TeX) and state.ts (the URL codec, the presets, the limits). This file wires them together. The
 * frame loads the two panels (./panel.ts) after the first frame (docs/scenes.md); the view, its caption band
 * (./band.ts) and the numbers it shows (model.ts, rotationLab) are there from the start.
 */
import { defineScene } from '../../app/scene'
import { translator } from '../../app/i18n'
import { button, el } from '../../ui/dom'
import { createParameterPlayer } from '../../ui/player'
import { createSceneState } from '../../ui/scene-state'
import type { QuaternionsPanel, QuaternionsScene } from './panel'
import { createRotationBand } from './band'
import { describe } from './describe'
import { meta } from './meta'
import { rotationLab, type RotationLab } from './rotation-model'
import { DEG } from '../../math/units'
import {
  ANGLE_LIMIT_DEGREES,
  decode,
  defaults,
  encode,
  LIMITS,
  PRESETS,
  ROTATION_KEYS,
  type Part,
  type QuaternionsState,
} from './state'
import { strings, type SceneKey } from './strings'
import { createRotationView } from './view'
import './quaternions.css'

export default defineScene<QuaternionsState, QuaternionsScene, QuaternionsPanel>(
  meta,
  { defaults, decode, encode, describe },
  (context, initial) => {
    const lang = context.lang
    const t = translator(strings, lang)
    const frame = context.frame
    const { bag } = context
    // Every region of the lab is scoped by this class (its CSS, and the tests' view of "the lab").
    context.root.classList.add('quat-lab')
    bag.add(() => context.root.classList.remove('quat-lab'))
    const store = createSceneState<QuaternionsState>(structuredClone(initial), {
      effects: [
        { keys: ['part'], run: (s) => showPart(s.part) },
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
    const rotationCell = frame.addView({ label: t('view'), className: 'quat-view' })
    rotationCell.band.classList.add('quat-band')
    const band = createRotationBand(t, rotationCell.band)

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
    let numbers: RotationLab | null = null
    const compute = (run: () => void): void => {
      try {
        run()
      } catch (error) {
        // Every input is validated before it reaches the state, so this is a bug: keep the last good screen.
        console.warn('quaternions: could not compute', error)
      }
    }
    const computeRotation = (s: QuaternionsState): void =>
      compute(() => {
        numbers = rotationLab({
          ...s,
          thetaRadians: s.thetaDegrees * DEG,
          theta2Radians: s.theta2Degrees * DEG,
        })
        const { rotation: r, composition: c, orderMatters } = numbers
        band.showComposition(s.showComposition)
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
      // The part not shown leaves the views (the panel places the algebra's cell): a hidden .view would be an
      // invisible canvas for anyone looking for the scene's view (the renderer skips detached views).
      if (part === 'algebra') rotationCell.cell.remove()
      else if (!rotationCell.cell.isConnected) frame.views.append(rotationCell.cell)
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

    store.refresh()
    return {
      store,
      rotationNumbers: () => numbers!,
      computeSafely: compute,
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
      keys: [
        { keys: ['a'], label: t('shortcutAlgebra'), run: () => setPart('algebra') },
        { keys: ['r'], label: t('shortcutRotation'), run: () => setPart('rotation') },
        { keys: [], shown: '← →', label: t('shortcutAngle'), run: () => false },
      ],
      inspect(panel) {
        const errors: Record<string, string> = {}
        for (const [name, field] of panel?.fields ?? []) {
          const message = field.element.querySelector('.field-error')?.textContent
          if (message) errors[name] = message
        }
        const { selectedCell, ...algebraSnapshot } = panel?.snapshot() ?? { selectedCell: null }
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
    }
  },
)
