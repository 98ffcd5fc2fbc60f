/**
 * #/orthonormalization — "Ortonormalizacja" (lecture, DIGEST.md §2).
 *
 * One matrix three ways (its numbers, its rows and columns as arrows, the unit cube it transforms); perturb it
 * (seeded noise, or R from the moon after N frames of R = R·Rdy at k-bit precision, or a rotation with a
 * non-uniform scale); repair it with the math core's orthonormalize() — the lecture's recipe on rows and on
 * columns, Gram–Schmidt, the uniform-scale variants — and walk the recipe step by step, including the slide's
 * erratum (row1 × row3 gives det −1).
 *
 * The state and presets are in ./state.ts, the logic in ./model.ts, the 3D view in ./view.ts, the controls in
 * ./panel.ts, the readouts and the recipe in ./readouts.ts; this file wires them. The frame loads the controls and
 * the readouts after the first frame (docs/scenes.md).
 */
import { defineScene } from '../../app/scene'
import { createSignal } from '../../ui/signal'
import { translator } from '../../ui/i18n'
import { mat3 } from '../../math'
import { createSceneState } from '../../ui/scene-state'
import { frobeniusDistance, orthonormalityErrorScaled, derive, COMPARED, type Repair } from './model'
import { LIMITS, PRESETS, decode, defaults, encode, presetState, type OrthonormalizationState } from './state'
import type { OrthonormalizationPanel, OrthonormalizationScene, PanelActions } from './panel'
import { describe } from './describe'
import { meta } from './meta'
import { strings } from './strings'
import { createOrthoView } from './view'
import './orthonormalization.css'

const SUBSCRIPTS = ['₁', '₂', '₃']

export default defineScene<OrthonormalizationState, OrthonormalizationScene, OrthonormalizationPanel>(
  meta,
  { defaults, decode, encode, describe },
  (context, initial) => {
    const t = translator(strings, context.lang)
    let derived = derive(initial)

    const { view: viewElement, band } = context.frame.addView({ label: t('view') })
    const view = createOrthoView(
      context.renderer,
      viewElement,
      SUBSCRIPTS.map((s) => t('rowSymbol') + s),
      SUBSCRIPTS.map((s) => t('columnSymbol') + s),
    )
    context.bag.add(() => view.dispose())
    const presetApplied = createSignal<[OrthonormalizationState]>()

    const store = createSceneState<OrthonormalizationState>(structuredClone(initial), {
      effects: [
        {
          keys: 'any',
          run: (state) => {
            derived = derive(state)
            view.update(state, derived)
          },
        },
      ],
      report: context.stateChanged,
    })
    const setStep = (step: number): void => {
      store.set({ step: Math.max(LIMITS.step.min, Math.min(LIMITS.step.max, step)) })
    }
    const newSeed = (): void => {
      store.set({ seed: (store.value.seed + 1) % (LIMITS.seed.max + 1) })
    }
    const actions: PanelActions = {
      set: (patch) => store.set(patch),
      setCell(index, value) {
        const matrix = [...derived.a]
        matrix[index] = value
        store.set({ source: 'grid', matrix })
      },
      setSource: (source) =>
        store.set({ source, matrix: source === 'grid' ? [...derived.a] : store.value.matrix }),
      setStep,
      newSeed,
      state: () => store.value,
    }

    const applyPreset = (index: number): void => {
      const next = presetState(index)
      presetApplied.emit(next)
      store.set(next)
    }

    store.refresh()

    const summary = (r: Repair | null): unknown =>
      r && {
        matrix: r.matrix,
        orthonormalityError: r.orthonormalityError,
        determinant: r.determinant,
        angleToTrue: r.angleToTrue,
      }
    return {
      store,
      band,
      t,
      actions,
      derived: () => derived,
      presetApplied,
      presets: PRESETS.map((p) => t(p.label)),
      applyPreset,
      step: (direction) => setStep(store.value.step + direction),
      keys: [
        {
          keys: [' '],
          shown: t('keySpaceName'),
          label: t('keyNextStep'),
          run(event) {
            // Space steps through the recipe, 0 → 1 → 2 → 3 → 0; on a button it presses the button.
            if ((event.target as HTMLElement | null)?.closest?.('button, a, summary')) return false
            const { min, max } = LIMITS.step
            setStep(store.value.step >= max ? min : store.value.step + 1)
          },
        },
        { keys: ['n'], label: t('keyNewSeed'), run: newSeed },
      ],
      inspect: (panel) => ({
        state: store.value,
        source: derived.a,
        input: {
          matrix: derived.m,
          orthonormalityError: mat3.orthonormalityError(derived.m),
          determinant: mat3.determinant(derived.m),
        },
        shown: derived.steps && {
          step: store.value.step,
          matrix: derived.shown,
          orthonormalityError: orthonormalityErrorScaled(derived.shown, derived.length),
          determinant: mat3.determinant(derived.shown),
        },
        rows: summary(derived.rows),
        columns: summary(derived.columns),
        rowsMinusColumns:
          derived.rows && derived.columns
            ? frobeniusDistance(derived.rows.matrix, derived.columns.matrix)
            : null,
        repairs: derived.all.map((r, i) => ({ ...COMPARED[i], ...(summary(r) as object) })),
        mirror: panel?.mirror ?? null,
        readouts: panel?.texts ?? null,
      }),
    }
  },
)
