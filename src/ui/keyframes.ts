/**
 * The keyframe rows shared by #/interpolation and #/axis-angle: two orientations as fixed angles
 * (α, β, γ in degrees), one row each, and the axis order they are read in.
 *
 * Each angle is a validated number field (src/ui/controls.ts): bad input shows a message beside
 * the field and changes nothing. An edit calls `onChange(which, angles)` with the row's three
 * angles; `set()` shows new values without calling it.
 */
import { translator, type Lang } from './i18n'
import { keyframeStrings } from './strings'
import type { Order } from '../math'
import { el, numberField, selectField, type FieldHandle } from './controls'
import './keyframes.css'

type Keyframe = 'from' | 'to'

const ANGLE_NAMES = ['α', 'β', 'γ'] as const

/** The keyframes as a scene keeps them in its state (axis–angle, interpolation). */
interface KeyframeState {
  readonly fromDegrees: readonly number[]
  readonly toDegrees: readonly number[]
  readonly order: Order
}

export interface KeyframeRowsOptions {
  lang: Lang
  initial: KeyframeState
  /** Angles stay within ± this many degrees. */
  limitDegrees: number
  /** The orders the select under the rows offers. */
  orders: readonly Order[]
  /** Each field changes its part of the state: `fromDegrees`, `toDegrees` or `order`. */
  set(patch: { fromDegrees: number[] } | { toDegrees: number[] } | { order: Order }): void
}

export interface KeyframeRows {
  /** The two rows and the order select, in that order. */
  readonly elements: readonly HTMLElement[]
  /** Shows the keyframes of a new state (the fields take no focus and fire no change). */
  set(state: KeyframeState): void
}

export function createKeyframeRows(options: KeyframeRowsOptions): KeyframeRows {
  const t = translator(keyframeStrings, options.lang)
  const names: Record<Keyframe, string> = { from: t('start'), to: t('end') }
  const { initial } = options
  const current: Record<Keyframe, number[]> = { from: [...initial.fromDegrees], to: [...initial.toDegrees] }
  const fields: Record<Keyframe, FieldHandle<number>[]> = { from: [], to: [] }
  const row = (which: Keyframe): HTMLElement => {
    const element = el('div', { className: `keyframe-row keyframe-${which}` }, [
      el('span', { className: 'keyframe-name', text: names[which] }),
    ])
    ANGLE_NAMES.forEach((name, i) => {
      const field = numberField({
        label: name,
        value: current[which][i],
        lang: options.lang,
        min: -options.limitDegrees,
        max: options.limitDegrees,
        digits: 3,
        onChange: (value) => {
          const next = [...current[which]]
          next[i] = value
          current[which] = next
          options.set(which === 'from' ? { fromDegrees: [...next] } : { toDegrees: [...next] })
        },
      })
      field.input.setAttribute('aria-label', `${names[which]} ${name} (°)`)
      field.input.dataset.angle = `${which}-${i}`
      fields[which].push(field)
      element.append(field.element)
    })
    return element
  }
  const orderSelect = selectField<Order>({
    label: t('order'),
    value: initial.order,
    options: options.orders.map((o) => ({ value: o, label: o.split('').join('-') })),
    onChange: (order) => options.set({ order }),
    className: 'keyframe-order',
  })
  return {
    elements: [row('from'), row('to'), orderSelect.element],
    set(state) {
      current.from = [...state.fromDegrees]
      current.to = [...state.toDegrees]
      for (let i = 0; i < 3; i++) {
        fields.from[i].set(state.fromDegrees[i])
        fields.to[i].set(state.toDegrees[i])
      }
      orderSelect.set(state.order)
    },
  }
}
