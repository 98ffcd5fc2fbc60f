/**
 * The keyframe rows shared by #/interpolation and #/axis-angle: two orientations as fixed angles
 * (α, β, γ in degrees), one row each, and the axis order they are read in.
 *
 * Each angle is a validated number field (src/ui/controls.ts): bad input shows a message beside
 * the field and changes nothing. An edit calls `onChange(which, angles)` with the row's three
 * angles; `set()` shows new values without calling it.
 */
import type { Lang } from './i18n'
import type { Order } from '../math'
import { el, numberField, selectField, type FieldHandle } from './controls'
import './keyframes.css'

export type Keyframe = 'from' | 'to'

const ANGLE_NAMES = ['α', 'β', 'γ'] as const

export interface KeyframeRowsOptions {
  lang: Lang
  /** The rows' names: "Start" / "End" ("Początek" / "Koniec"). */
  names: Record<Keyframe, string>
  from: readonly number[]
  to: readonly number[]
  /** Angles stay within ± this many degrees. */
  limitDegrees: number
  onChange(which: Keyframe, degrees: number[]): void
  /** The axis order select under the rows. */
  order: {
    label: string
    value: Order
    choices: readonly Order[]
    onChange(order: Order): void
  }
}

export interface KeyframeRows {
  /** The two rows and the order select, in that order. */
  readonly elements: readonly HTMLElement[]
  set(from: readonly number[], to: readonly number[], order: Order): void
}

export function createKeyframeRows(options: KeyframeRowsOptions): KeyframeRows {
  const current: Record<Keyframe, number[]> = { from: [...options.from], to: [...options.to] }
  const fields: Record<Keyframe, FieldHandle<number>[]> = { from: [], to: [] }
  const row = (which: Keyframe): HTMLElement => {
    const element = el('div', { className: `keyframe-row keyframe-${which}` }, [
      el('span', { className: 'keyframe-name', text: options.names[which] }),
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
          options.onChange(which, [...next])
        },
      })
      field.input.setAttribute('aria-label', `${options.names[which]} ${name} (°)`)
      field.input.dataset.angle = `${which}-${i}`
      fields[which].push(field)
      element.append(field.element)
    })
    return element
  }
  const orderSelect = selectField<Order>({
    label: options.order.label,
    value: options.order.value,
    options: options.order.choices.map((o) => ({ value: o, label: o.split('').join('-') })),
    onChange: options.order.onChange,
    className: 'keyframe-order',
  })
  return {
    elements: [row('from'), row('to'), orderSelect.element],
    set(from, to, order) {
      current.from = [...from]
      current.to = [...to]
      for (let i = 0; i < 3; i++) {
        fields.from[i].set(from[i])
        fields.to[i].set(to[i])
      }
      orderSelect.set(order)
    },
  }
}
