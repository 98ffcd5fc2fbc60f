/**
 * The rotation view's caption band: the legend (the colours of p, q p q⁻¹, q⁻¹ p q, the axis and, with the
 * composition on, q₂q₁ and q₁q₂) and the drag hint. Shown from the first frame; the rotation panel loads later.
 */
import type { Translate } from '../../ui/i18n'
import { el } from '../../ui/dom'
import type { SceneKey } from './strings'
import { CSS_COLORS } from './view'

export interface RotationBand {
  /** Shows or hides the composition's two entries. */
  showComposition(on: boolean): void
}

export function createRotationBand(t: Translate<SceneKey>, band: HTMLElement): RotationBand {
  const swatch = (color: string, text: string): HTMLElement => {
    const dot = el('span', { className: 'quat-swatch' })
    dot.style.setProperty('background-color', color) // the CSSOM: allowed under style-src 'self'
    return el('span', { className: 'quat-legend-item' }, [dot, text])
  }
  const compositionLegend = el('span', { className: 'quat-legend-composition' }, [
    swatch(CSS_COLORS.composed, t('legendComposed')),
    swatch(CSS_COLORS.otherOrder, t('legendOtherOrder')),
  ])
  band.append(
    el('span', { className: 'quat-legend' }, [
      swatch(CSS_COLORS.point, t('legendPoint')),
      swatch(CSS_COLORS.rotated, t('legendRotated')),
      swatch(CSS_COLORS.inverse, t('legendInverse')),
      swatch(CSS_COLORS.axis, t('legendAxis')),
      compositionLegend,
    ]),
    el('span', { className: 'quat-drag-hint', text: t('dragHint') }),
  )
  return {
    showComposition(on) {
      compositionLegend.hidden = !on
    },
  }
}
