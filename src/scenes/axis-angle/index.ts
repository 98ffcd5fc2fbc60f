/**
 * #/axis-angle: Kąt i oś obrotu (lecture; Euler's rotation theorem, 1776). Three views on the shared renderer:
 * 1. the single axis and angle between two orientations, the start and the end, and the aircraft turning about it;
 * 2. the lecture's interpolation of axis–angle pairs (B = A₁ × A₂, φ, Aₖ, θₖ) beside slerp on the same pair;
 * 3. two rotations in a row and their single equivalent via quaternions (q₂q₁).
 *
 * Wiring only: the numbers come from model.ts (pure, unit-tested), the state from state.ts, the views from
 * view.ts, the views' band text from bands.ts, the DOM from panel.ts (which the frame loads after the first frame: docs/scenes.md).
 */
import { defineScene } from '../../app/scene'
import { translator } from '../../ui/i18n'
import { createParameterPlayer } from '../../ui/player'
import { createSceneState } from '../../ui/scene-state'
import { strings } from './strings'
import { createDerived } from './derived'
import {
  COMPOSITION_KEYS,
  KEYFRAME_KEYS,
  K_STEP,
  LIMITS,
  PRESETS,
  decode,
  defaults,
  encode,
  type AxisAngleState,
} from './state'
import { createAxisAngleViews } from './view'
import type { AxisAngleScene } from './panel'
import { bandTexts } from './bands'
import { snapshot } from './inspect'
import { describe } from './describe'
import { meta } from './meta'
import './axis-angle.css'

export default defineScene<AxisAngleState, AxisAngleScene>(
  meta,
  { defaults, decode, encode, describe },
  (context, initial) => {
    const t = translator(strings, context.lang)
    const derived = createDerived(initial)
    const { atK, turn, composition, maxDeviation } = derived

    const views = createAxisAngleViews({ renderer: context.renderer, frame: context.frame, t })
    context.bag.add(() => views.dispose())

    const store = createSceneState<AxisAngleState>(initial, {
      effects: [
        {
          keys: KEYFRAME_KEYS,
          run: (state) => views.setKeyframes(derived.setKeyframes(state)),
        },
        {
          keys: COMPOSITION_KEYS,
          run: (state) =>
            views.setComposition(state.firstAxis, state.secondAxis, derived.setComposition(state)),
        },
        {
          keys: 'any',
          run(state) {
            const at = atK(state.k)
            const stepped = derived.compositionAt(state)
            views.update({
              k: state.k,
              turning: turn().turnedAt(state.k),
              lecture: at.lecture,
              slerp: at.slerp,
              stepwise: stepped.stepwise,
              single: stepped.single,
            })
            views.setBands(...bandTexts(turn(), composition(), at, t, context.lang))
          },
        },
      ],
      report: context.stateChanged,
    })

    const player = createParameterPlayer({
      renderer: context.renderer,
      labels: { play: t('play'), pause: t('pause') },
      get: () => store.value.k,
      set: (k) => store.set({ k }),
      rate: () => 1 / LIMITS.passSeconds,
      loop: () => store.value.loop,
      onStop: () => undefined,
    })
    context.bag.add(() => player.dispose())

    const applyPreset = (index: number): void => {
      const preset = PRESETS[index]
      if (!preset) return
      player.setPlaying(false)
      store.set({
        fromDegrees: [...preset.fromDegrees],
        toDegrees: [...preset.toDegrees],
        order: 'xyz',
        k: 0.5,
      })
    }

    store.refresh()

    return {
      store,
      player,
      actions: {
        set: (patch) => store.set(patch),
        togglePlay: () => player.toggle(),
        scrub(k) {
          player.setPlaying(false)
          store.set({ k })
        },
      },
      turn,
      maxDeviation,
      composition,
      atK,
      presets: PRESETS.map((p) => t(`preset.${p.id}`)),
      applyPreset,
      togglePlay: () => player.toggle(),
      get playing() {
        return player.playing
      },
      step(direction) {
        player.setPlaying(false)
        const k = store.value.k
        const next = Math.min(1, Math.max(0, Math.round((k + direction * K_STEP) / K_STEP) * K_STEP))
        store.set({ k: Number(next.toFixed(6)) })
      },
      inspect: () =>
        snapshot({
          state: store.value,
          playing: player.playing,
          turn: turn(),
          composition: composition(),
          maxDeviation: maxDeviation(),
          atK,
          views,
        }),
    }
  },
)
