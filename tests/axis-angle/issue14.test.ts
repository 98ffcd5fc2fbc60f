/**
 * Issue 14 in #/axis-angle: the orientations are "start"/"end" (B is only the lecture's B = A₁ × A₂), the product
 * is written q₂q₁, R_B and the arccos are typeset by KaTeX with the denominator in brackets, and an orientation at
 * the identity (θ = 0) borrows the other's axis, A₁ := A₂, so the lecture's method follows slerp (closed form).
 */
import { describe, expect, it } from 'vitest'
import katex from 'katex'
import { DEG, quat } from '../../src/math'
import { EulerTurn } from '../../src/scenes/axis-angle/model'
import { PRESETS } from '../../src/scenes/axis-angle/state'
import { strings as sceneStrings } from '../../src/scenes/axis-angle/strings'
import { panelStrings } from '../../src/scenes/axis-angle/panel-strings'
import { axisAngleExerciseStrings } from '../../src/scenes/axis-angle/exercise-strings'
import { keyframeStrings } from '../../src/ui/strings'
import { LECTURE_AXIS_TEX, exercises } from '../../src/scenes/axis-angle/exercises'
import {
  NORMALIZE_ERR,
  ORIENTATION_360_ERR,
  ORIENTATION_ERR,
  angleBetweenTolDegrees,
  axisFromQuatErr,
  expectAllWithin,
  reformedTurnErr,
  slerpErr,
} from '../bounds'

const langs = ['pl', 'en'] as const
/** The scene's text: the first frame's (strings.ts), the panel's (panel-strings.ts) and its keyframe rows'. */
const strings = {
  pl: { ...sceneStrings.pl, ...panelStrings.pl, ...keyframeStrings.pl },
  en: { ...sceneStrings.en, ...panelStrings.en, ...keyframeStrings.en },
}
const allTexts = (): string[] =>
  langs.flatMap((lang) => [...Object.values(strings[lang]), ...Object.values(axisAngleExerciseStrings[lang])])

describe('start and end, not A and B', () => {
  it('no string names an orientation A or B; B is only the lecture’s B = A₁ × A₂', () => {
    const english =
      /\b(orientations?|from|to|at) [AB](?![₁₂ₖ\w])|\b[AB] (to|→|and) [AB](?![₁₂ₖ\w])|·A(?![₁₂ₖ\w])/
    for (const text of allTexts()) expect(text).not.toMatch(english)
    for (const text of [...Object.values(strings.pl), ...Object.values(axisAngleExerciseStrings.pl)]) {
      // Polish has no article "A": "A" or "B" standing alone (not A₁, A₂, Aₖ, A_k, not inside a word or TeX command).
      const bare = text.match(/(?<![\p{L}\\_])[AB](?![\p{L}₁₂ₖ_])/gu) ?? []
      for (const match of bare) expect(match, text).toBe('B')
      if (bare.length > 0) expect(text, text).toMatch(/B = (A₁ × A₂|A_1 \\times A_2|0)|B\b.*A₁ × A₂|R_B/)
    }
    expect(strings.pl.start).toBe('Początek')
    expect(strings.pl.end).toBe('Koniec')
    expect(strings.en.start).toBe('Start')
    expect(strings.en.end).toBe('End')
    expect(strings.pl.fromStart).toBe('od początku')
    expect(strings.pl.toEnd).toBe('do końca')
  })

  it('the exercises’ worked texts use no A/B orientation names either', () => {
    for (const lang of langs)
      for (const seed of [1, 2, 3, 7])
        for (const exercise of exercises) {
          const e = exercise.create(seed, lang)
          for (const text of [e.title, ...e.prompt, ...e.hints, ...e.solution])
            expect(text).not.toMatch(
              lang === 'pl'
                ? /(?<![\p{L}\\_])A(?![\p{L}₁₂ₖ_])|położeni[ae] [AB]\b/u
                : /\borientations? [AB]\b/,
            )
        }
  })
})

describe('notation', () => {
  it('the quaternion product is juxtaposition, q₂q₁, never “q₂·q₁”', () => {
    for (const text of allTexts()) expect(text).not.toMatch(/q[₁₂]\s*·\s*q[₁₂]/)
    expect(strings.pl.product).toBe('q₂q₁')
    expect(strings.pl.composeExplain).toContain('q₂q₁')
    expect(axisAngleExerciseStrings.pl.composeHint1).toContain('q = q₂q₁')
  })

  it('no literal underscores in plain text; R_B and the arccos are TeX that KaTeX typesets', () => {
    for (const lang of langs) {
      for (const [key, text] of Object.entries(strings[lang]))
        if (!key.startsWith('tex')) expect(text, key).not.toContain('_')
      for (const text of Object.values(axisAngleExerciseStrings[lang])) expect(text).not.toContain('_')
    }
    const tex = [
      strings.pl.texCrossB,
      strings.pl.texPhi,
      strings.pl.texAxisK,
      strings.pl.texThetaK,
      LECTURE_AXIS_TEX,
    ]
    for (const t of tex) expect(() => katex.renderToString(t, { throwOnError: true })).not.toThrow()
    expect(strings.pl.texAxisK).toContain('R_B(k\\varphi)')
    // The denominator in brackets: arccos(A₁·A₂ / (‖A₁‖‖A₂‖)).
    expect(strings.pl.texPhi).toMatch(/\/\\,\s*\(\\lVert A_1 \\rVert\\,\s*\\lVert A_2 \\rVert\)/)
    expect(katex.renderToString(strings.pl.texAxisK, { output: 'mathml' })).toContain(
      '<msub><mi>R</mi><mi>B</mi></msub>',
    )
  })
})

/**
 * With one end at the identity the lecture's method turns about the other end's axis by k·θ: that pair is read off
 * an orientation within ORIENTATION_360_ERR (the starts include 360°) and re-formed (reformedTurnErr); slerp between the
 * two ends (4D angle θ/2) is within slerpErr. maxLectureDeviation is quat.angleBetween of the two, in degrees.
 */
function identityDeviationTol(theta: number): number {
  const lecture = reformedTurnErr(ORIENTATION_360_ERR, theta)
  const slerp = slerpErr(ORIENTATION_360_ERR, ORIENTATION_360_ERR, theta / 2, 1)
  return angleBetweenTolDegrees(lecture, slerp, 0)
}

describe('an orientation at the identity borrows the other’s axis (A₁ := A₂)', () => {
  it('preset 2 starts at the identity: θ₁ = 0, A₁ = A₂, B = 0, φ = 0', () => {
    const preset = PRESETS[1]
    expect(preset.fromDegrees).toEqual([0, 0, 0])
    const turn = new EulerTurn(preset.fromDegrees, preset.toDegrees, 'xyz')
    expect(turn.first.angle).toBe(0)
    expect(turn.borrowedAxis).toBe('first')
    // A₁ is a copy of A₂, so A₁ × A₂ is 0 and φ = atan2(0, A₁·A₂ > 0) = 0, exactly.
    expect(turn.first.axis).toEqual(turn.second.axis)
    turn.lectureB.forEach((v) => expect(Math.abs(v)).toBe(0))
    expect(turn.lecturePhi).toBe(0)
  })

  it('then the lecture’s method is slerp from the identity: a turn about A₂ by kθ₂ (it was 41.8° off)', () => {
    for (const [from, to] of [
      [
        [0, 0, 0],
        [10, 45, 90],
      ],
      [
        [0, 0, 0],
        [90, 0, 180],
      ],
      [
        [360, 0, 0],
        [-40, 50, 60],
      ],
    ]) {
      const turn = new EulerTurn(from, to, 'xyz')
      expect(turn.borrowedAxis).toBe('first')
      expect(turn.maxLectureDeviation() / DEG).toBeLessThanOrEqual(identityDeviationTol(turn.second.angle))
      for (const k of [0.25, 0.5, 0.75]) {
        // θ_k = (1 − k)·0 + k·θ₂ is k·θ₂ bit for bit; the axis is A₂ normalized once more (3u), and fromAxisAngle
        // normalizes it again: the two quaternions are within 2·NORMALIZE_ERR.
        const closed = quat.fromAxisAngle(turn.second.axis, k * turn.second.angle)
        expect(quat.angleBetween(turn.lectureAt(k).quaternion, closed) / DEG).toBeLessThanOrEqual(
          angleBetweenTolDegrees(0, 2 * NORMALIZE_ERR, 0),
        )
      }
    }
  })

  it('the end at the identity borrows the start’s axis (A₂ := A₁)', () => {
    const turn = new EulerTurn([10, 45, 90], [0, 0, 0], 'xyz')
    expect(turn.borrowedAxis).toBe('second')
    expect(turn.maxLectureDeviation() / DEG).toBeLessThanOrEqual(identityDeviationTol(turn.first.angle))
  })

  it('other pairs keep their own axes', () => {
    const turn = new EulerTurn([0, 90, 0], [90, 45, 90], 'xyz')
    expect(turn.borrowedAxis).toBeNull()
    expectAllWithin(turn.first.axis, [0, 1, 0], axisFromQuatErr(ORIENTATION_ERR, 90 * DEG))
  })

  it('the scene says so, in both languages', () => {
    expect(strings.pl.identityStart).toContain('A₁ := A₂')
    expect(strings.pl.identityStart).toContain('θ₁ = 0')
    expect(strings.en.identityStart).toContain('A₁ := A₂')
    expect(strings.pl.identityEnd).toContain('A₂ := A₁')
  })
})
