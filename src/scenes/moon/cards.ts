/** #/moon's regions: a card per method in the frame's views, each with its 3D view and its caption band. */
import type { SceneContext } from '../../app/scene'
import type { Translate } from '../../ui/i18n'
import { METHOD_COLORS, paintMethod } from './colors'
import type { MoonMesh } from './mesh'
import { METHODS, type MethodId } from './settings'
import type { MoonState } from './state'
import type { MoonKey } from './strings'
import { createMoonViews, type MoonViews } from './view'

export interface MoonCards {
  readonly elements: Readonly<Record<MethodId, HTMLElement>>
  readonly bands: Readonly<Record<MethodId, HTMLElement>>
  readonly views: MoonViews
}

/** The four cards and their linked views; the views are disposed with the scene (context.bag). */
export function mountMoonViews(
  context: SceneContext<MoonState>,
  t: Translate<MoonKey>,
  mesh: MoonMesh,
): MoonCards {
  context.frame.views.classList.add('moon-views')
  context.frame.views.setAttribute('aria-label', t('views'))
  const elements = {} as Record<MethodId, HTMLElement>
  const bands = {} as Record<MethodId, HTMLElement>
  for (const method of METHODS) {
    const cell = context.frame.addView({
      label: t('view', { method: t(`method${method.toUpperCase()}` as 'methodA') }),
    })
    cell.cell.classList.add('moon-card', `moon-card-${method}`)
    paintMethod(cell.cell, method)
    elements[method] = cell.view
    bands[method] = cell.band
  }
  const views = createMoonViews(context.renderer, elements, mesh, METHOD_COLORS)
  context.bag.add(() => views.dispose())
  return { elements, bands, views }
}
