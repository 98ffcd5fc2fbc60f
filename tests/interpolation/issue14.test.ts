/**
 * Issue 14 in #/interpolation: slerp's formula and name, the readout jump at the locked start, the naive midpoint's
 * distance from the true one, the 4D dot product written ⟨q₁, q₂⟩, and Polish plurals of the speed unit.
 * Expected values come from the lecture (DIGEST §4), three.js as an independent oracle, or closed forms.
 */
import { describe, expect, it } from 'vitest'
import katex from 'katex'
import { Euler, Quaternion } from 'three'
import { DEG } from '../../src/math'
import { Interpolation } from '../../src/scenes/interpolation/model'
import { countForm, slideMidpoint } from '../../src/scenes/interpolation/panel-model'
import { strings as sceneStrings } from '../../src/scenes/interpolation/strings'
import { FLIP_TEX, OMEGA_TEX, SLERP_TEX, panelStrings } from '../../src/scenes/interpolation/panel-strings'
import { interpolationExerciseStrings } from '../../src/scenes/interpolation/exercise-strings'
import {
  ORIENTATION_ERR,
  U,
  angleBetweenTolDegrees,
  degreesErr,
  fixedAnglesReadoutErr,
  anglePerturbationDistance,
  gamma,
  lockMissDistance,
  slerpErr,
  threeAngleTolDegrees,
} from '../bounds'

/** |actual − expected| ≤ bound. */
function within(actual: number, expected: number, bound: number): void {
  expect(Math.abs(actual - expected)).toBeLessThanOrEqual(bound)
}

/** three.js: fixed x-y-z angles (α, β, γ) are R = Rz(γ)Ry(β)Rx(α), three.js's intrinsic order 'ZYX'. */
/** The scene's text: the first frame's (strings.ts) and the panel's (panel-strings.ts). */
const strings = {
  pl: { ...sceneStrings.pl, ...panelStrings.pl },
  en: { ...sceneStrings.en, ...panelStrings.en },
}
const fixedXyz = (abc: number[]): Quaternion =>
  new Quaternion().setFromEuler(new Euler(abc[0] * DEG, abc[1] * DEG, abc[2] * DEG, 'ZYX'))
const angleDegrees = (a: Quaternion, b: Quaternion): number => {
  const d = a.clone().invert().multiply(b)
  return (2 * Math.atan2(Math.hypot(d.x, d.y, d.z), Math.abs(d.w))) / DEG
}

describe('the slide example’s naive midpoint', () => {
  it('is 22.5° from the start, 32.96° from the end and 17.1° off the true midpoint (DIGEST §4; three.js)', () => {
    const facts = slideMidpoint()
    // The true midpoint is 22.5° about the global x axis from the start: Rx(22.5°)·R_start, i.e. (90, 67.5, 90).
    const start = fixedXyz([0, 90, 0])
    const naive = fixedXyz([45, 67.5, 45])
    const trueMid = fixedXyz([90, 67.5, 90])
    // The scene's naive midpoint: lerp's angles (45°, 67.5°, 45°) in radians, each within 4u relative (two
    // conversions, products and a sum), on top of toQuat (tests/interpolation/model.test.ts lerpErr); its true
    // midpoint is slerp at ½ (θ = 22.5°). Each readout against three.js: both bounds.
    const lerp = ORIENTATION_ERR + anglePerturbationDistance(4 * U * (45 + 67.5 + 45) * DEG)
    const slerpMid = slerpErr(ORIENTATION_ERR, ORIENTATION_ERR, 22.5 * DEG, 0.5)
    const three = (degrees: number): number => threeAngleTolDegrees(ORIENTATION_ERR, ORIENTATION_ERR, degrees)
    within(
      facts.fromStartDegrees,
      angleDegrees(start, naive),
      angleBetweenTolDegrees(ORIENTATION_ERR, lerp, 22.5) + three(22.5),
    )
    within(facts.fromStartDegrees, 22.5, angleBetweenTolDegrees(ORIENTATION_ERR, lerp, 22.5))
    within(
      facts.toEndDegrees,
      angleDegrees(naive, fixedXyz([90, 45, 90])),
      angleBetweenTolDegrees(lerp, ORIENTATION_ERR, 32.96) + three(32.96),
    )
    expect(facts.toEndDegrees.toFixed(2)).toBe('32.96')
    within(
      facts.offTrueMidpointDegrees,
      angleDegrees(naive, trueMid),
      angleBetweenTolDegrees(lerp, slerpMid, 17.1) + three(17.1),
    )
    expect(facts.offTrueMidpointDegrees.toFixed(1)).toBe('17.1')
  })

  it('the note carries all three numbers, in both languages', () => {
    for (const lang of ['pl', 'en'] as const) {
      const note = strings[lang].noteSlide
      for (const key of ['{fromStart}', '{toEnd}', '{off}']) expect(note).toContain(key)
    }
    expect(strings.pl.noteSlide).toContain('od prawdziwego środka')
    expect(strings.en.noteSlide).toContain('off the true midpoint')
  })
})

describe('slerp’s formula', () => {
  it('the TeX typesets, and is the lecture’s formula with cos Ω = ⟨q₁, q₂⟩ and the sign flip', () => {
    for (const tex of [SLERP_TEX, OMEGA_TEX, FLIP_TEX])
      expect(() => katex.renderToString(tex, { throwOnError: true, displayMode: true })).not.toThrow()
    expect(SLERP_TEX).toContain('\\frac{\\sin((1 - t)\\,\\Omega)}{\\sin \\Omega}\\, q_1')
    expect(SLERP_TEX).toContain('\\frac{\\sin(t\\,\\Omega)}{\\sin \\Omega}\\, q_2')
    expect(OMEGA_TEX).toBe('\\cos \\Omega = \\langle q_1, q_2 \\rangle')
    expect(FLIP_TEX).toContain('q_2 \\to -q_2')
  })

  it('the formula gives the scene’s slerp: Ω is half the rotation between the keyframes', () => {
    for (const [from, to] of [
      [
        [0, 90, 0],
        [90, 45, 90],
      ],
      [
        [10, 20, 30],
        [-120, 50, 160],
      ],
      [
        [170, 0, 0],
        [-170, 0, 0],
      ],
    ]) {
      const model = new Interpolation(from, to, 'xyz', true)
      const omega = model.omega
      // Ω = acos|q₁·q₂|: the dot of the two computed quaternions carries γ₄ (and their norms 2u), which acos
      // divides by sin Ω, plus its ulp; the separation (4·atan2 form) is accurate to angleBetweenTolDegrees of the
      // same two quaternions (errors 0 against themselves).
      const dOmega = (gamma(4) + 2 * U) / Math.sin(omega) + 2 * U * omega
      within(2 * omega, model.separation, 2 * dOmega + angleBetweenTolDegrees(0, 0, (2 * omega) / DEG) * DEG)
      const sign = model.dot < 0 ? -1 : 1
      for (const t of [0.1, 0.5, 0.8]) {
        const a = Math.sin((1 - t) * omega) / Math.sin(omega)
        const b = Math.sin(t * omega) / Math.sin(omega)
        const q = model.sample('slerp', t).quaternion
        // The weights move by ≤ 2·dΩ/sin²Ω (|∂a/∂Ω|, |∂b/∂Ω| ≤ ((1 − t) + 1)/sin²Ω) and carry 6u of
        // their own (sin, sin, division); the 2-term combination 3u; src's slerp of the same two quaternions
        // is within slerpErr(0, 0, Ω, t) of the exact one.
        const weights = (2 * dOmega) / Math.sin(omega) ** 2 + 6 * U
        const bound = 2 * weights + 3 * U + slerpErr(0, 0, omega, t)
        model.qFrom.forEach((_, i) => within(q[i], a * model.qFrom[i] + b * sign * model.qTo[i], bound))
      }
    }
  })

  it('“slerp” is spelled out once: sferyczna interpolacja liniowa / spherical linear interpolation', () => {
    const count = (lang: 'pl' | 'en', phrase: string): number =>
      Object.values(strings[lang]).filter((text) => text.toLowerCase().includes(phrase)).length
    expect(count('pl', 'sferyczna interpolacja liniowa')).toBe(1)
    expect(count('en', 'spherical linear interpolation')).toBe(1)
    expect(strings.pl.slerpTitle).toContain('sferyczna interpolacja liniowa')
    expect(strings.en.slerpTitle).toContain('spherical linear interpolation')
  })
})

describe('the readout jump at the locked start', () => {
  it('slerp reads (0, 90, 0) at t = 0 and (90, 90 − 45t, 90) just after (DIGEST §4)', () => {
    const model = new Interpolation([0, 90, 0], [90, 45, 90], 'xyz', true)
    // Read off slerp's quaternion (tests/bounds.ts fixedAnglesReadoutErr): at t = 0 it is q_from itself, in the lock
    // (A := 0); after it, within slerpErr, near the lock for small t. 90 − 45t rounds once (u·90).
    const start = model.sample('slerp', 0)
    const [, dB0, dC0] = fixedAnglesReadoutErr(ORIENTATION_ERR, start.quaternion, 90 * DEG, true)
    within(start.anglesDegrees[0], 0, 0)
    within(start.anglesDegrees[1], 90, degreesErr(dB0, 90))
    within(start.anglesDegrees[2], 0, degreesErr(dC0, 0))
    for (const t of [0.001, 0.005, 0.25, 0.5, 0.9]) {
      const sample = model.sample('slerp', t)
      const beta = 90 - 45 * t
      const [dA, dB, dC] = fixedAnglesReadoutErr(
        slerpErr(ORIENTATION_ERR, ORIENTATION_ERR, 22.5 * DEG, t),
        sample.quaternion,
        beta * DEG,
      )
      within(sample.anglesDegrees[0], 90, degreesErr(dA, 90))
      within(sample.anglesDegrees[1], beta, degreesErr(dB, beta) + U * 90)
      within(sample.anglesDegrees[2], 90, degreesErr(dC, 90))
    }
    // One orientation, two names: (0, 90, 0) and (90, 90, 90).
    expect(angleDegrees(fixedXyz([0, 90, 0]), fixedXyz([90, 90, 90]))).toBeLessThanOrEqual(
      threeAngleTolDegrees(ORIENTATION_ERR + lockMissDistance(90 * DEG), ORIENTATION_ERR, 0),
    )
  })

  it('the note explains it in both languages', () => {
    expect(strings.pl.noteJump).toContain('(0; 90; 0)')
    expect(strings.pl.noteJump).toContain('(90; 90 − 45t; 90)')
    expect(strings.pl.noteJump).toContain('blokadzie przegubu')
    expect(strings.pl.noteJump).toContain('wiele nazw')
    expect(strings.en.noteJump).toContain('(0, 90, 0)')
    expect(strings.en.noteJump).toContain('(90, 90 − 45t, 90)')
  })
})

describe('notation', () => {
  it('the 4D dot product is ⟨q₁, q₂⟩, never “q₁·q₂”', () => {
    for (const table of [strings, interpolationExerciseStrings])
      for (const lang of ['pl', 'en'] as const)
        for (const text of Object.values(table[lang])) expect(text).not.toMatch(/q₁\s*·\s*q₂/)
    expect(strings.pl.arcDot).toBe('⟨q₁, q₂⟩')
    expect(strings.pl.shortest).toContain('⟨q₁, q₂⟩ < 0')
    expect(strings.en.arcExplain).toContain('⟨q₁, q₂⟩ ≥ 0')
  })
})

describe('Polish plurals of the speed unit', () => {
  const form = (n: number, lang: 'pl' | 'en'): string => countForm(n, lang, (rule) => rule)
  it('1, 2–4, 5–21, 22–24 and fractions', () => {
    expect(form(1, 'pl')).toBe('one')
    for (const n of [2, 3, 4, 22, 23, 24]) expect(form(n, 'pl')).toBe('few')
    for (const n of [5, 11, 12, 13, 14, 20, 21]) expect(form(n, 'pl')).toBe('many')
    for (const n of [0.5, 2.5, 1.5]) expect(form(n, 'pl')).toBe('other')
    expect(form(1, 'en')).toBe('one')
    expect(form(2.5, 'en')).toBe('other')
  })
  it('the forms read as Polish: 1 przejście, 2 przejścia, 5 przejść, 2,5 przejścia', () => {
    const word = (n: number): string => countForm(n, 'pl', (rule) => strings.pl[`pass.${rule as 'one'}`])
    expect(word(1)).toBe('przejście')
    expect(word(2)).toBe('przejścia')
    expect(word(22)).toBe('przejścia')
    expect(word(5)).toBe('przejść')
    expect(word(12)).toBe('przejść')
    expect(word(2.5)).toBe('przejścia')
    expect(strings.pl.speedUnit).toBe('{form} / 10 s')
  })
})
