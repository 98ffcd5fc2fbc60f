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
import { translator } from '../../ui/i18n'
import { createParameterPlayer } from '../../ui/player'
import { createSceneState } from '../../ui/scene-state'
import type { QuaternionsPanel, QuaternionsScene } from './panel'
import { describe } from './describe'
import { meta } from './meta'
import { computeSafely, createRotationDisplay } from './rotation-display'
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
import { mountRotationCell } from './rotation-cell'
import { snapshot } from './inspect'
import { createPartSwitch } from './toolbar'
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
        { keys: ROTATION_KEYS, run: (s) => display.show(s) },
        { keys: 'any', run: () => context.renderer.requestRender() },
      ],
      report: (s) => context.stateChanged(structuredClone(s)),
    })

    // ----- the regions: each part has its cell in the views and its share of the side panel -----
    const partSwitch = createPartSwitch(t, frame, {
      setPart: (part) => setPart(part),
      togglePlay: () => togglePlay(),
    })
    const { cell: rotationCell, band, view } = mountRotationCell(context, t, (axis) => store.set({ axis }))

    // ----- state → screen -----
    const display = createRotationDisplay(band, view)

    function showPart(part: Part): void {
      partSwitch.show(part)
      // The part not shown leaves the views (the panel places the algebra's cell): a hidden .view would be an
      // invisible canvas for anyone looking for the scene's view (the renderer skips detached views).
      if (part === 'algebra') rotationCell.remove()
      else if (!rotationCell.isConnected) frame.views.append(rotationCell)
    }

    const setPart = (part: Part): void => {
      if (part === 'algebra') player.setPlaying(false)
      store.set({ part })
      partSwitch.focus(part)
    }

    // ----- play: θ turns on its own (space), for the lecture; the one player, θ as a fraction of a turn -----
    const player = createParameterPlayer({
      renderer: context.renderer,
      button: partSwitch.playButton,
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
      rotationNumbers: () => display.numbers!,
      computeSafely,
      player,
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
        { keys: [], shown: '← → ↑ ↓', label: t('shortcutKnob'), run: () => false },
      ],
      inspect: (panel) =>
        snapshot({
          state: store.value,
          panel,
          rotation: display.figures,
          dragging: view.dragging,
          knob: view.knobClientPosition(),
        }),
    }
  },
)
