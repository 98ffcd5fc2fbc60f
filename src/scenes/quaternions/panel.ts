/**
 * The quaternion lab's panel: its two parts, the algebra (./algebra-panel.ts) and the rotation
 * (./rotation-panel.ts), placed in the frame's regions and following the scene's state. The scene (index.ts)
 * computes the rotation's numbers; each part shows them only while it is the part shown.
 */
import type { MountedScene, SceneContext } from '../../app/scene'
import type { FieldHandle } from '../../ui/controls'
import type { SceneState } from '../../ui/scene-state'
import { createAlgebraPanel } from './algebra-panel'
import type { Lab } from './fields'
import { panelTranslate } from './panel-strings'
import type { RotationLab } from './rotation-model'
import { createRotationPanel } from './rotation-panel'
import { ROTATION_KEYS, type QuaternionsState } from './state'

/** What the panel needs of the mounted scene (index.ts). */
export interface QuaternionsScene extends MountedScene<QuaternionsPanel> {
  readonly store: SceneState<QuaternionsState>
  /** The rotation's numbers for the current state. */
  rotationNumbers(): RotationLab
  /** Runs a computation; an error (a bug: inputs are validated) keeps the last good screen. */
  computeSafely(run: () => void): void
  /** θ turning on its own (space), which the export's clip pauses while it draws its frames. */
  readonly player: { readonly playing: boolean; setPlaying(on: boolean): void }
}

/** What the scene's inspect() reads of the panel. */
export interface QuaternionsPanel {
  /** The fields by name (data-field), for their error messages. */
  readonly fields: ReadonlyMap<string, FieldHandle<unknown>>
  /** The algebra's figures as inspect() reports them. */
  snapshot(): Record<string, unknown>
}

export function createPanel(
  context: SceneContext<QuaternionsState>,
  scene: QuaternionsScene,
): QuaternionsPanel {
  const { frame, lang, bag } = context
  const { store } = scene
  const fields = new Map<string, FieldHandle<unknown>>()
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
  const rotation = createRotationPanel(lab)
  bag.add(() => rotation.dispose())
  frame.readouts.append(rotation.readouts)
  frame.controls.append(rotation.controls)
  frame.notes.append(rotation.notes)
  const algebra = createAlgebraPanel(lab)
  rotation.controls.before(algebra.controls)
  // The notes: the definition and the properties (algebra), the rotation matrix and q p q⁻¹ in 4×4 form, history.
  const [definitionNote, propertiesNote, ...otherNotes] = algebra.notes
  rotation.notes.before(definitionNote, propertiesNote)
  rotation.notes.after(...otherNotes)

  const watch = (keys: readonly (keyof QuaternionsState)[], run: (state: QuaternionsState) => void): void =>
    void bag.add(store.watch({ keys, run }))
  watch(['part'], ({ part }) => {
    algebra.controls.hidden = part !== 'algebra'
    rotation.controls.hidden = part !== 'rotation'
    rotation.readouts.hidden = part !== 'rotation'
    // The part not shown leaves the views (the scene places the rotation's cell): a hidden .view would be an
    // invisible canvas for anyone looking for the scene's view, and the grid fits the cells that are there.
    if (part !== 'algebra') algebra.cell.remove()
    else if (!algebra.cell.isConnected) frame.views.append(algebra.cell)
  })
  watch(['qa', 'qb', 'lambda'], (state) => algebra.sync(state))
  watch(['qa', 'qb', 'lambda', 'part'], (state) => scene.computeSafely(() => algebra.update(state)))
  watch(ROTATION_KEYS, (state) => rotation.sync(state))
  watch(ROTATION_KEYS, (state) => scene.computeSafely(() => rotation.update(state, scene.rotationNumbers())))
  return { fields, snapshot: () => algebra.snapshot() }
}
