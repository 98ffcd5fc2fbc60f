/** What #/quaternions' inspect() reports: the state, the algebra's and the rotation's figures, field errors, the knob. */
import type { QuaternionsPanel } from './panel'
import type { QuaternionsState } from './state'

export interface QuaternionsSnapshotParts {
  readonly state: Readonly<QuaternionsState>
  /** The panel, once it has loaded (null before). */
  readonly panel: QuaternionsPanel | null
  /** The rotation's figures as the view shows them (rotation, composition, orderMatters). */
  readonly rotation: Record<string, unknown>
  readonly dragging: boolean
  readonly knob: unknown
}

/** A JSON-clean copy (no typed arrays, no undefined) of what the scene shows. */
export function snapshot(parts: QuaternionsSnapshotParts): unknown {
  const errors: Record<string, string> = {}
  for (const [name, field] of parts.panel?.fields ?? []) {
    const message = field.element.querySelector('.field-error')?.textContent
    if (message) errors[name] = message
  }
  const { selectedCell, ...algebraSnapshot } = parts.panel?.snapshot() ?? { selectedCell: null }
  return JSON.parse(
    JSON.stringify({
      state: parts.state,
      ...algebraSnapshot,
      ...parts.rotation,
      errors,
      selectedCell,
      dragging: parts.dragging,
      knob: parts.knob,
    }),
  ) as unknown
}
