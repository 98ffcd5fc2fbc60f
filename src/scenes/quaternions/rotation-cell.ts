/** The rotation part's cell in the frame's views: its 3D view (./view.ts) and its caption band (./band.ts). */
import type { SceneContext } from '../../app/scene'
import type { Translate } from '../../ui/i18n'
import { createRotationBand, type RotationBand } from './band'
import type { QuaternionsState } from './state'
import type { SceneKey } from './strings'
import { createRotationView, type RotationView } from './view'

export interface RotationCell {
  readonly cell: HTMLElement
  readonly band: RotationBand
  readonly view: RotationView
}

/** `onAxis` receives a unit axis while the knob is dragged, or turned by its keyboard handle. */
export function mountRotationCell(
  context: SceneContext<QuaternionsState>,
  t: Translate<SceneKey>,
  onAxis: (axis: number[]) => void,
): RotationCell {
  const rotationCell = context.frame.addView({ label: t('view'), className: 'quat-view' })
  rotationCell.band.classList.add('quat-band')
  const band = createRotationBand(t, rotationCell.band)
  const view = createRotationView(
    context.renderer,
    rotationCell.view,
    rotationCell.cell,
    {
      point: 'p',
      rotated: 'qpq⁻¹',
      inverse: 'q⁻¹pq',
      axis: 'v̂',
      composed: 'q₂q₁',
      otherOrder: 'q₁q₂',
      knobHandle: t('knobHandle'),
    },
    context.bag,
    onAxis,
  )
  return { cell: rotationCell.cell, band, view }
}
