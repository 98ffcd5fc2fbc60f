/**
 * Small DOM helpers for scene controls (no framework: these are a few lines each).
 *
 * Every field validates what a person types. Bad input (a letter, an empty field, NaN,
 * Infinity, 1e400, a value out of range) shows a clear message beside the field, marks the
 * field aria-invalid, and does NOT call onChange: the scene's state stays as it was.
 * Nothing here ever sets innerHTML; text goes in as text.
 */
import { parseNumber, translator, type Lang } from './i18n'
import { controlStrings } from './strings'
import { formatValue } from './format'
import { el } from './dom'

export { el, button, scrollBox } from './dom'

let nextId = 0
/** A unique id for label/field pairs. */
export function uniqueId(prefix: string): string {
  return `${prefix}-${++nextId}`
}

export type ParseResult<T> = { ok: true; value: T } | { ok: false; message: string }

export interface FieldHandle<T> {
  readonly element: HTMLElement
  readonly input: HTMLInputElement
  /** Sets the shown value without calling onChange (clears any error). */
  set(value: T): void
  /** The last valid value. */
  get(): T
  /** Shows (or with null, clears) a message beside the field. */
  setError(message: string | null): void
}

export interface TextFieldOptions<T> {
  label: string
  value: T
  parse(text: string): ParseResult<T>
  format(value: T): string
  onChange(value: T): void
  /** 'input' validates as the person types; 'change' on Enter or leaving the field (default). */
  commitOn?: 'input' | 'change'
  className?: string
  /** Extra attributes for the <input> (inputmode, size, aria-describedby …). */
  inputAttrs?: Record<string, string>
}

/** A labelled text field with a parser and an error message beside it. */
export function textField<T>(options: TextFieldOptions<T>): FieldHandle<T> {
  const id = uniqueId('field')
  const input = el('input', {
    attrs: { id, type: 'text', autocomplete: 'off', spellcheck: 'false', ...options.inputAttrs },
  })
  const error = el('span', {
    className: 'field-error',
    attrs: { id: `${id}-error`, role: 'alert', 'aria-live': 'polite' },
  })
  const label = el('label', { text: options.label, attrs: { for: id } })
  const element = el('div', { className: `field ${options.className ?? ''}`.trim() }, [label, input, error])
  let current = options.value
  input.value = options.format(current)

  const setError = (message: string | null): void => {
    error.textContent = message ?? ''
    if (message) {
      input.setAttribute('aria-invalid', 'true')
      input.setAttribute('aria-describedby', error.id)
    } else {
      input.removeAttribute('aria-invalid')
      input.removeAttribute('aria-describedby')
    }
  }
  const commit = (): void => {
    const result = options.parse(input.value)
    if (!result.ok) {
      setError(result.message)
      return
    }
    setError(null)
    current = result.value
    // The field shows the value as the app writes it ("+5", " 5 " and "5." become "5"), unless the
    // person is still typing (commitOn 'input').
    if (options.commitOn !== 'input') input.value = options.format(current)
    options.onChange(current)
  }
  input.addEventListener(options.commitOn === 'input' ? 'input' : 'change', commit)
  input.addEventListener('keydown', (event) => {
    if (event.key === 'Enter') commit()
  })
  return {
    element,
    input,
    set(value) {
      current = value
      input.value = options.format(value)
      setError(null)
    },
    get: () => current,
    setError,
  }
}

export interface NumberRules {
  min?: number
  max?: number
  integer?: boolean
}

/** Parses a typed number with a clear message for each way it can be wrong. */
export function parseNumberField(text: string, rules: NumberRules, lang: Lang): ParseResult<number> {
  const t = translator(controlStrings, lang)
  // Limits in the UI's notation: "−360", "0,5".
  const min = rules.min === undefined ? '' : formatValue(rules.min, lang, { digits: 6, style: 'trim' })
  const max = rules.max === undefined ? '' : formatValue(rules.max, lang, { digits: 6, style: 'trim' })
  if (text.trim() === '') return { ok: false, message: t('empty') }
  const value = parseNumber(text)
  // A number too large for float64 (1e400, 3000 digits) reads as ±Infinity: say what the limit is.
  if (value === Infinity)
    return { ok: false, message: rules.max !== undefined ? t('tooLarge', { max }) : t('tooLargeAny') }
  if (value === -Infinity)
    return { ok: false, message: rules.min !== undefined ? t('tooSmall', { min }) : t('tooLargeAny') }
  if (!Number.isFinite(value)) return { ok: false, message: t('notANumber') }
  if (rules.integer && !Number.isInteger(value)) return { ok: false, message: t('notInteger') }
  if (rules.min !== undefined && value < rules.min) return { ok: false, message: t('tooSmall', { min }) }
  if (rules.max !== undefined && value > rules.max) return { ok: false, message: t('tooLarge', { max }) }
  return { ok: true, value }
}

export interface NumberFieldOptions extends NumberRules {
  label: string
  value: number
  lang: Lang
  onChange(value: number): void
  /** Decimals shown; default 2. */
  digits?: number
  /** A unit after the field (e.g. "°"). */
  unit?: string
  /** Adds a range slider beside the field, with this step. */
  slider?: { step: number; min?: number; max?: number }
  className?: string
}

/** A number field, optionally with a slider; both stay in sync. */
export function numberField(options: NumberFieldOptions): FieldHandle<number> {
  const digits = options.digits ?? 2
  const format = (value: number): string => {
    const text = Number.isInteger(value) ? String(value) : value.toFixed(digits).replace(/\.?0+$/, '')
    return options.lang === 'pl' ? text.replace('.', ',') : text
  }
  let slider: HTMLInputElement | null = null
  const field = textField({
    label: options.label,
    value: options.value,
    parse: (text) => parseNumberField(text, options, options.lang),
    format,
    onChange: (value) => {
      if (slider) slider.value = String(value)
      options.onChange(value)
    },
    className: `number-field ${options.className ?? ''}`,
    inputAttrs: { inputmode: 'decimal', size: '7' },
  })
  if (options.unit) field.input.after(el('span', { className: 'unit', text: options.unit }))
  if (options.slider) {
    const min = options.slider.min ?? options.min ?? 0
    const max = options.slider.max ?? options.max ?? 1
    slider = el('input', {
      attrs: {
        type: 'range',
        min: String(min),
        max: String(max),
        step: String(options.slider.step),
        'aria-label': options.label,
      },
    })
    slider.value = String(options.value)
    slider.addEventListener('input', () => {
      const value = Number(slider!.value)
      field.set(value)
      options.onChange(value)
    })
    field.element.append(slider)
  }
  const set = field.set
  return {
    ...field,
    set(value: number) {
      set(value)
      if (slider) slider.value = String(value)
    },
  }
}

export interface SelectOptions<T extends string> {
  label: string
  value: T
  options: readonly { value: T; label: string }[]
  onChange(value: T): void
  className?: string
}

export function selectField<T extends string>(
  options: SelectOptions<T>,
): { element: HTMLElement; select: HTMLSelectElement; set(value: T): void } {
  const id = uniqueId('select')
  const select = el(
    'select',
    { attrs: { id } },
    options.options.map((o) => el('option', { text: o.label, attrs: { value: o.value } })),
  )
  select.value = options.value
  select.addEventListener('change', () => options.onChange(select.value as T))
  const element = el('div', { className: `field ${options.className ?? ''}`.trim() }, [
    el('label', { text: options.label, attrs: { for: id } }),
    select,
  ])
  return { element, select, set: (value) => (select.value = value) }
}

export function checkbox(
  label: string,
  checked: boolean,
  onChange: (checked: boolean) => void,
): { element: HTMLElement; input: HTMLInputElement } {
  const input = el('input', { attrs: { type: 'checkbox' } })
  input.checked = checked
  input.addEventListener('change', () => onChange(input.checked))
  return { element: el('label', { className: 'checkbox' }, [input, ` ${label}`]), input }
}

/**
 * A labelled read-only value, updated with set(). The large variant (`{ large: true }`) puts the label over a big
 * value, for the one or two numbers a scene is about (readable from the back of a lecture hall).
 */
export function readout(
  label: string,
  className = '',
  options: { large?: boolean } = {},
): { element: HTMLElement; value: HTMLOutputElement; set(text: string): void } {
  const value = el('output', { className: 'readout-value' })
  const classes = ['readout', options.large ? 'readout-large' : '', className].filter(Boolean).join(' ')
  const element = el('div', { className: classes }, [
    el('span', { className: 'readout-label', text: label }),
    value,
  ])
  return { element, value, set: (text) => (value.textContent = text) }
}
