/**
 * The interpolation scene's numbers that only its panel shows (the panel loads after the first frame, docs/scenes.md):
 * the slide's example at t = ½, the plural form of a count, and the gimbal-lock test of a keyframe. Pure like
 * model.ts (no three.js, no DOM), and unit-tested with it (tests/interpolation).
 */
import { DEG, angles, quat, type Order } from '../../math'
import type { Lang } from '../../ui/i18n'
import { Interpolation } from './model'
import { SLIDE_FROM, SLIDE_TO } from './state'

/**
 * The slide's example at t = ½ (lecture, "Reprezentacja z ustalonymi osiami"; DIGEST §4): how far the naive
 * angle midpoint (45, 67.5, 45) lies from the start, from the end and from the true midpoint (slerp's), in degrees.
 */
export function slideMidpoint(): {
  fromStartDegrees: number
  toEndDegrees: number
  offTrueMidpointDegrees: number
} {
  const slide = new Interpolation(SLIDE_FROM, SLIDE_TO, 'xyz', true)
  const naive = slide.sample('lerp', 0.5)
  const slerp = slide.sample('slerp', 0.5)
  return {
    fromStartDegrees: naive.fromStartDegrees,
    toEndDegrees: naive.toEndDegrees,
    offTrueMidpointDegrees: quat.angleBetween(naive.quaternion, slerp.quaternion) / DEG,
  }
}

/**
 * The plural form of a count as the number field shows it (an integer, or one decimal): Intl.PluralRules, so Polish
 * has "1 przejście", "2 przejścia", "5 przejść", "22 przejścia" and "2,5 przejścia".
 */
export function countForm<T>(count: number, lang: Lang, forms: (rule: Intl.LDMLPluralRule) => T): T {
  const digits = Number.isInteger(count) ? 0 : 1
  const rules = new Intl.PluralRules(lang, { minimumFractionDigits: digits, maximumFractionDigits: digits })
  return forms(rules.select(count))
}

/** Whether an orientation given by fixed angles is in (or within `toleranceDegrees` of) gimbal lock. */
export function nearGimbalLock(
  abcDegrees: readonly number[],
  order: Order,
  toleranceDegrees = 1e-9,
): boolean {
  return (
    angles.gimbalLock(
      abcDegrees.map((a) => a * DEG),
      order,
      'fixed',
    ).distance <=
    toleranceDegrees * DEG
  )
}
