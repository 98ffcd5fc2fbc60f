/**
 * The tour's steps (src/tour/steps.ts) against the scenes' own codecs and the lecture digest.
 */
import { describe, expect, it } from 'vitest'
import type { SceneDefinition } from '../../src/app/scene'
import { SCENE_ORDER } from '../../src/app/scene-order'
import { SHELL_PARAMS } from '../../src/app/route'
import { LANGS } from '../../src/ui/i18n'
import { SECTIONS, SECTION_ORDER, STEPS } from '../../src/tour/steps'
import { clampStep, tourStepNumber } from '../../src/tour/tour'

// The scene definitions themselves, so each step decodes exactly as the shell will decode it.
const modules = import.meta.glob<{ default: SceneDefinition<unknown> }>('../../src/scenes/*/index.ts', {
  eager: true,
})
const definitions = new Map(
  Object.entries(modules).map(([path, module]) => [path.split('/').at(-2), module.default]),
)

/**
 * The `## ` headings of ../shared/lecture/DIGEST.md, copied here (the tests do not read ../shared).
 * If the digest gains a section, add it here and give it a step.
 */
const DIGEST_SECTIONS = [
  '1. Accumulation of rounding errors (Akumulacja błędów zaokrągleń)',
  '2. Orthonormalization (Ortonormalizacja)',
  '3. Scale problems (Problemy skalowania)',
  '4. Fixed angles (Reprezentacja z ustalonymi osiami)',
  '5. Euler angles (Kąty Eulera)',
  '6. Axis and angle (Kąt i oś obrotu)',
  '7. Quaternions (Kwaterniony)',
]

const label = (index: number): string => `step ${index + 1} (${STEPS[index].scene}?${STEPS[index].params})`

describe('every step is a valid state of its scene', () => {
  it('has 30 steps or more, each on a scene of the lecture', () => {
    expect(STEPS.length).toBeGreaterThanOrEqual(30)
    for (const [index, step] of STEPS.entries()) {
      expect(SCENE_ORDER, label(index)).toContain(step.scene)
      expect(definitions.get(step.scene), label(index)).toBeDefined()
    }
  })

  it("decodes through its scene's codec with no invalid parameter", () => {
    for (const [index, step] of STEPS.entries()) {
      const decoded = definitions.get(step.scene)!.decode(new URLSearchParams(step.params))
      expect(decoded.invalid, label(index)).toEqual([])
    }
  })

  it('names only parameters its codec reads (a garbage value in each is reported invalid)', () => {
    for (const [index, step] of STEPS.entries()) {
      const params = new URLSearchParams(step.params)
      expect([...params.keys()].length, label(index)).toBeGreaterThan(0)
      for (const name of params.keys()) {
        expect(SHELL_PARAMS as readonly string[], `${label(index)}: ${name} is the shell's`).not.toContain(
          name,
        )
        const spoiled = new URLSearchParams(params)
        spoiled.set(name, 'x?bogus')
        const decoded = definitions.get(step.scene)!.decode(spoiled)
        expect(decoded.invalid, `${label(index)}: is '${name}' a parameter of the scene?`).toContain(name)
      }
    }
  })
})

describe('every step speaks Polish and English', () => {
  it('has a title, one to three sentences and speaker notes in both languages', () => {
    for (const [index, step] of STEPS.entries()) {
      for (const lang of LANGS) {
        expect(step.title[lang].trim(), label(index)).not.toBe('')
        expect(step.notes[lang].trim(), label(index)).not.toBe('')
        expect(step.text[lang].length, label(index)).toBeGreaterThanOrEqual(1)
        expect(step.text[lang].length, label(index)).toBeLessThanOrEqual(3)
        for (const sentence of step.text[lang]) expect(sentence.trim(), label(index)).not.toBe('')
      }
      expect(step.text.pl.length, label(index)).toBe(step.text.en.length)
      expect(step.title.pl, `${label(index)}: translated`).not.toBe(step.title.en)
    }
  })

  it('writes numbers as the lecture does: true minus; in Polish decimal commas and tuples with semicolons', () => {
    for (const [index, step] of STEPS.entries()) {
      for (const lang of LANGS) {
        const shown = [step.title[lang], ...step.text[lang], step.notes[lang]]
        if (step.erratum) shown.push(step.erratum.slide[lang], step.erratum.correct[lang])
        for (const text of shown) {
          expect(text, `${label(index)} ${lang}: a hyphen for a minus`).not.toMatch(/(^|[\s([;,=])-\d/)
          if (lang === 'pl') {
            expect(text, `${label(index)}: a decimal point`).not.toMatch(/\d\.\d/)
            expect(text, `${label(index)}: a tuple with commas`).not.toMatch(/\(−?\d+(,\d+)?, −?\d/)
          }
        }
      }
    }
  })
})

describe('the steps cover the lecture in its order', () => {
  it('gives every digest section at least one step', () => {
    const covered = new Set(
      STEPS.flatMap((step) => [step.section, ...(step.also ?? [])]).map((s) => SECTIONS[s].digest),
    )
    for (const heading of DIGEST_SECTIONS) expect([...covered], heading).toContain(heading)
    for (const section of SECTION_ORDER) expect(DIGEST_SECTIONS).toContain(SECTIONS[section].digest)
  })

  it("follows the lecture's order of sections", () => {
    const order = STEPS.map((step) => SECTION_ORDER.indexOf(step.section))
    expect(order).toEqual([...order].sort((a, b) => a - b))
    expect(new Set(STEPS.map((step) => step.section)).size).toBe(SECTION_ORDER.length)
  })

  it("shows the slides' worked examples", () => {
    const has = (scene: string, params: RegExp): boolean =>
      STEPS.some((step) => step.scene === scene && params.test(step.params))
    // The moon's three methods, each its own step.
    for (const method of ['(a)', '(b)', '(c)'])
      expect(
        STEPS.some((s) => s.scene === 'moon' && s.title.en.startsWith(method)),
        method,
      ).toBe(true)
    expect(has('gimbal', /angles=10,45,90/)).toBe(true)
    expect(has('gimbal', /angles=0,90,0/)).toBe(true)
    expect(has('gimbal', /angles=90,45,90/)).toBe(true)
    expect(has('interpolation', /from=0,90,0&to=90,45,90/)).toBe(true)
    expect(has('quaternions', /qa=2,-2,3,-4&qb=1,-2,5,-6/)).toBe(true) // qa·qb
    expect(has('quaternions', /qa=1,-2,5,-6&qb=2,-2,3,-4/)).toBe(true) // qb·qa
    expect(has('euler', /angles=10,45,90/)).toBe(true)
    expect(has('orthonormalization', /method=slide-literal/)).toBe(true)
    expect(has('scale', /d=1000000&/)).toBe(true)
    expect(has('scale', /d=10000000&/)).toBe(true)
  })

  it('gives every erratum its own step with the slide’s value and the correct one', () => {
    const errata = STEPS.filter((step) => step.erratum)
    for (const step of errata)
      for (const lang of LANGS) {
        expect(step.erratum!.slide[lang].trim()).not.toBe('')
        expect(step.erratum!.correct[lang].trim()).not.toBe('')
        expect(step.erratum!.slide[lang]).not.toBe(step.erratum!.correct[lang])
      }
    const corrections = errata.map((step) => step.erratum!.correct.en)
    // DIGEST: orthonormalization step 3, the interpolation midpoint, Euler's century, "unit" quaternion.
    expect(corrections.some((c) => c.includes('row3 × row1'))).toBe(true)
    expect(corrections.some((c) => c.includes('(90, 67.5, 90)'))).toBe(true)
    expect(corrections.some((c) => c.includes('1776'))).toBe(true)
    expect(corrections.some((c) => c.includes('unit pure'))).toBe(true)
    expect(errata.find((s) => s.erratum!.correct.pl.includes('(90; 67,5; 90)'))?.erratum!.slide.pl).toBe(
      '(90; 22,5; 90)',
    )
  })
})

describe('the tour route', () => {
  it('reads #/tour/N, counting from 1, and keeps N within the steps', () => {
    expect(tourStepNumber('tour')).toBe(1)
    expect(tourStepNumber('tour/6')).toBe(6)
    expect(tourStepNumber('tour/x')).toBeNaN()
    expect(tourStepNumber('gimbal')).toBeNull()
    expect(tourStepNumber('tourist')).toBeNull()
    expect(clampStep(0)).toBe(1)
    expect(clampStep(Number.NaN)).toBe(1)
    expect(clampStep(10_000)).toBe(STEPS.length)
  })
})
