/**
 * Reading and writing a scene's state in URL parameters.
 *
 * `ParamReader` never throws: a missing parameter gives the default silently; a present but
 * invalid one (a letter, NaN, Infinity, 1e400, out of range, too long) gives the default and
 * is listed in `invalid`, which the shell shows as a notice. Values are parsed as numbers or
 * matched against fixed choices, never placed in the page as HTML.
 */
import type { Decoded } from './scene'

/** No real parameter is this long; longer ones are hostile or broken. */
const MAX_PARAM_LENGTH = 200

export interface NumberRange {
  min?: number
  max?: number
  integer?: boolean
}

function validNumber(text: string, range: NumberRange): number | null {
  if (text.length === 0 || text.length > MAX_PARAM_LENGTH) return null
  if (!/^[-+]?(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?$/.test(text.trim())) return null
  const value = Number(text)
  if (!Number.isFinite(value)) return null
  if (range.integer && !Number.isInteger(value)) return null
  if (range.min !== undefined && value < range.min) return null
  if (range.max !== undefined && value > range.max) return null
  return value
}

export class ParamReader {
  readonly invalid: string[] = []

  constructor(private readonly params: URLSearchParams) {}

  private reject<T>(name: string, fallback: T): T {
    if (!this.invalid.includes(name)) this.invalid.push(name)
    return fallback
  }

  has(name: string): boolean {
    return this.params.has(name)
  }

  number(name: string, fallback: number, range: NumberRange = {}): number {
    const text = this.params.get(name)
    if (text === null) return fallback
    return validNumber(text, range) ?? this.reject(name, fallback)
  }

  /** A comma-separated list of exactly `fallback.length` numbers. */
  numbers(name: string, fallback: readonly number[], range: NumberRange = {}): number[] {
    const text = this.params.get(name)
    if (text === null) return [...fallback]
    if (text.length > MAX_PARAM_LENGTH) return this.reject(name, [...fallback])
    const parts = text.split(',')
    if (parts.length !== fallback.length) return this.reject(name, [...fallback])
    const values = parts.map((part) => validNumber(part, range))
    if (values.some((v) => v === null)) return this.reject(name, [...fallback])
    return values as number[]
  }

  choice<T extends string>(name: string, options: readonly T[], fallback: T): T {
    const text = this.params.get(name)
    if (text === null) return fallback
    return (options as readonly string[]).includes(text) ? (text as T) : this.reject(name, fallback)
  }

  boolean(name: string, fallback: boolean): boolean {
    const text = this.params.get(name)
    if (text === null) return fallback
    if (text === '1' || text === 'true') return true
    if (text === '0' || text === 'false') return false
    return this.reject(name, fallback)
  }

  result<State>(state: State): Decoded<State> {
    return { state, invalid: [...this.invalid] }
  }
}

/** A number short enough for a URL: up to 10 significant digits, no trailing zeros. */
export function formatParamNumber(value: number): string {
  return String(Number(value.toPrecision(10)))
}

export function formatParamNumbers(values: readonly number[]): string {
  return values.map(formatParamNumber).join(',')
}
