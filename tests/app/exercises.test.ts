import { describe, expect, it } from 'vitest'
import { Euler, Quaternion } from 'three'
import { checkAnswers, seededRandom, type ExerciseDefinition } from '../../src/app/exercise'
import { LANGS } from '../../src/ui/i18n'
import { SCENE_ORDER } from '../../src/app/scene-order'
import {
  ORIENTATION_ERR,
  U,
  angleBetweenTolDegrees,
  angleFromQuatErr,
  anglePerturbationDistance,
  degreesErr,
  expectAllWithin,
  expectWithin,
  gamma,
  rotationProductEntryErr,
  slerpErr,
} from '../bounds'
import { expectSameOrientation, sxyz } from '../gimbal/oracle'

/** tests/orthonormalization/model.test.ts MEASURED.slideDet (scripts/measure-bounds/scenes.ts repairs). */
const SLIDE_DET_MEASURED = 6.661e-16

/** A number as the exercises write it (the true minus sign) read back. */
const fromScreen = (text: string): number => Number(text.replace('−', '-'))

const modules = import.meta.glob<{ exercises: readonly ExerciseDefinition[] }>(
  '../../src/scenes/*/exercises.ts',
  {
    eager: true,
  },
)
const byScene = Object.fromEntries(
  Object.entries(modules).map(([file, module]) => [file.split('/').at(-2)!, module.exercises]),
)
const DEG = Math.PI / 180

describe('every exercise of every scene', () => {
  it('exists for each scene, 2–4 per scene', () => {
    for (const id of SCENE_ORDER) {
      expect(byScene[id]?.length ?? 0, id).toBeGreaterThanOrEqual(2)
      expect(byScene[id].length, id).toBeLessThanOrEqual(4)
    }
  })

  for (const [scene, exercises] of Object.entries(byScene)) {
    exercises.forEach((definition, index) => {
      it(`${scene} #${index + 1}: every seed gives complete text, finite answers, and a check that can fail`, () => {
        for (let seed = 1; seed <= 40; seed++) {
          for (const lang of LANGS) {
            const exercise = definition.create(seed, lang)
            const text = [exercise.title, ...exercise.prompt, ...exercise.hints, ...exercise.solution].join(
              '\n',
            )
            expect(text, `${scene} ${seed} ${lang}`).not.toMatch(/NaN|undefined|\{[a-zA-Z0-9]+\}/)
            expect(exercise.hints.length).toBeGreaterThan(0)
            expect(exercise.solution.length).toBeGreaterThan(0)
            const right: Record<string, number> = {}
            const wrong: Record<string, number> = {}
            for (const field of exercise.answers) {
              const expected = field.expected ?? 0
              expect(Number.isFinite(expected), `${field.id}`).toBe(true)
              right[field.id] = expected
              wrong[field.id] = expected * 3 + 1000 * (field.tolerance ?? 1) + 77.7
            }
            const graded = checkAnswers(exercise, right)
            const graded2 = checkAnswers(exercise, wrong)
            // The expected answers pass; answers far off fail at least one field.
            expect(Object.values(graded).every(Boolean), `${scene} #${index + 1} seed ${seed}`).toBe(true)
            expect(
              Object.values(graded2).some((ok) => !ok),
              `${scene} #${index + 1} seed ${seed}`,
            ).toBe(true)
            // Letters typed into a field arrive as NaN and never count.
            const garbage = Object.fromEntries(exercise.answers.map((f) => [f.id, NaN]))
            expect(Object.values(checkAnswers(exercise, garbage)).every(Boolean)).toBe(false)
          }
        }
      })
    })
  }

  it('the same seed gives the same variant, another seed usually another', () => {
    const product = byScene.quaternions[0]
    expect(product.create(17, 'en')).toEqual(product.create(17, 'en'))
    const prompts = new Set(Array.from({ length: 20 }, (_, i) => product.create(i + 2, 'en').prompt.join()))
    expect(prompts.size).toBeGreaterThan(15)
  })

  it('the seeded generator is uniform enough', () => {
    const random = seededRandom(42)
    const counts = [0, 0, 0, 0]
    for (let i = 0; i < 40000; i++) counts[Math.floor(random() * 4)]++
    for (const c of counts) expect(Math.abs(c - 10000)).toBeLessThan(400)
  })
})

describe('variant 1 is the lecture’s own example', () => {
  const expected = (scene: string, n: number, lang: 'pl' | 'en' = 'en') =>
    byScene[scene][n - 1].create(1, lang).answers.map((a) => a.expected)

  it('quaternions: qb·qa = [−41, −8, 17, −12] (lecture)', () => {
    expect(expected('quaternions', 1)).toEqual([-41, -8, 17, -12])
  })
  it('interpolation: the angle midpoint is (45, 67.5, 45), 22.5° from the start; slerp halfway is 22.5° (lecture)', () => {
    expect(expected('interpolation', 1)).toEqual([45, 67.5, 45])
    // The naive midpoint (lerp's angles, 4u relative each, on toQuat) and slerp at ½ (θ = 22.5°), each an
    // angleBetween from the start (tests/bounds.ts; as in tests/interpolation/issue14.test.ts).
    const lerp = ORIENTATION_ERR + anglePerturbationDistance(4 * U * (45 + 67.5 + 45) * DEG)
    const slerpMid = slerpErr(ORIENTATION_ERR, ORIENTATION_ERR, 22.5 * DEG, 0.5)
    expectWithin(expected('interpolation', 2)[0]!, 22.5, angleBetweenTolDegrees(ORIENTATION_ERR, lerp, 22.5))
    expectWithin(
      expected('interpolation', 3)[0]!,
      22.5,
      angleBetweenTolDegrees(ORIENTATION_ERR, slerpMid, 22.5),
    )
  })
  it('gimbal: (90, 90, 90) is (0, 90, 0) (lecture)', () => {
    expect(expected('gimbal', 3)[0]).toBe(0)
  })
  it('scale: float32 spacing at 1000 km is 6.25 cm (lecture); 1 cm holds to 2^17 m', () => {
    expect(expected('scale', 1)[0]).toBe(6.25)
    expect(expected('scale', 2)[0]).toBe(131.072)
  })
  it('moon: 5° a frame is 72 frames an orbit', () => {
    expect(expected('moon', 1)[0]).toBe(72)
  })
  it('orthonormalization: the slide-literal recipe gives det −1 (erratum)', () => {
    for (let seed = 1; seed < 20; seed++) {
      // A rotation with a few per cent of noise: within the family of scripts/measure-bounds/scenes.ts repairs
      // (slide-literal |det + 1| measured, tests/orthonormalization/model.test.ts), margin 4.
      expectWithin(
        byScene.orthonormalization[2].create(seed, 'en').answers[0].expected!,
        -1,
        4 * SLIDE_DET_MEASURED,
      )
    }
  })
  it('axis-angle: 90° about x then 90° about y is one turn of 120°', () => {
    // q₂q₁ of two axis quaternions of 90° (u·θ + 2u each) and the product's 2γ₄, read off (tests/bounds.ts).
    const productErr = 2 * (U * 90 * DEG + 2 * U) + 2 * gamma(4)
    expectWithin(expected('axis-angle', 3)[0]!, 120, degreesErr(angleFromQuatErr(productErr, 120 * DEG), 120))
  })
})

describe('answers agree with three.js', () => {
  it('euler: the reversed fixed angles name the Euler orientation (three.js intrinsic Euler)', () => {
    const reverse = byScene.euler[0]
    for (let seed = 1; seed <= 40; seed++) {
      const exercise = reverse.create(seed, 'en')
      const prompt = exercise.prompt[0]
      const [, order] = /order ([xyz]-[xyz]-[xyz])/.exec(prompt)!
      const abc = /\(([−-]?\d+), ([−-]?\d+), ([−-]?\d+)\)°/.exec(prompt)!.slice(1).map(fromScreen)
      // three.js Euler(a, b, c, 'XYZ') is intrinsic: R = Rx(a)·Ry(b)·Rz(c), the Euler angles of the lecture.
      // Its arguments are the angles about x, y and z whatever the order, so place each by its axis.
      const axes = order.split('-')
      const about = (axis: string) => abc[axes.indexOf(axis)] * DEG
      const threeOrder = axes.join('').toUpperCase() as 'XYZ'
      const target = new Quaternion().setFromEuler(new Euler(about('x'), about('y'), about('z'), threeOrder))
      // Fixed angles in the reversed order: turn about the first global axis, then the second, then the third.
      const reversed = order.split('-').reverse()
      const answer = exercise.answers.map((a) => a.expected!)
      const q = new Quaternion()
      reversed.forEach((axis, i) => {
        const turn = new Quaternion().setFromEuler(
          new Euler(
            axis === 'x' ? answer[i] * DEG : 0,
            axis === 'y' ? answer[i] * DEG : 0,
            axis === 'z' ? answer[i] * DEG : 0,
          ),
        )
        q.premultiply(turn)
      })
      // Three axis turns against three.js's Euler: two orientations from three angles (tests/bounds.ts).
      expectSameOrientation(sxyz(q), sxyz(target))
    }
  })

  it('gimbal: the nose direction matches three.js (fixed x-y-z = three.js intrinsic ZYX)', () => {
    for (let seed = 1; seed <= 40; seed++) {
      const exercise = byScene.gimbal[1].create(seed, 'en')
      const abc = /\(([−-]?\d+), ([−-]?\d+), ([−-]?\d+)\)°/.exec(exercise.prompt[0])!.slice(1).map(fromScreen)
      const euler = new Euler(abc[0] * DEG, abc[1] * DEG, abc[2] * DEG, 'ZYX')
      const nose = new Quaternion().setFromEuler(euler)
      const v = new (class {
        x = 1
        y = 0
        z = 0
      })()
      const rotated = { ...v }
      // v' = q v q*, written out with three.js's quaternion algebra
      const p = new Quaternion(v.x, v.y, v.z, 0)
      const r = nose.clone().multiply(p).multiply(nose.clone().conjugate())
      Object.assign(rotated, { x: r.x, y: r.y, z: r.z })
      const expected = exercise.answers.map((a) => a.expected!)
      // Both rotate x̂ by an orientation within ORIENTATION_ERR (a point moves by ≤ 2|Δq|): three.js's q p q* adds two
      // products (2·2γ₄); the exercise's own rotation is bounded the same way or as toMat3's first column
      // (rotationProductEntryErr(3)), whichever is larger.
      const threeErr = 2 * ORIENTATION_ERR + 4 * gamma(4)
      const bound = threeErr + Math.max(threeErr, rotationProductEntryErr(3))
      expectAllWithin(expected as number[], [rotated.x, rotated.y, rotated.z], bound)
    }
  })
})

describe('the exercises write numbers as Polish and English readers expect', () => {
  for (const [scene, exercises] of Object.entries(byScene)) {
    it(`${scene}: a true minus, semicolons between the items of Polish tuples, brackets round a negative factor`, () => {
      for (const [index, definition] of exercises.entries()) {
        for (let seed = 1; seed <= 40; seed++) {
          for (const lang of LANGS) {
            const exercise = definition.create(seed, lang)
            const texts = [exercise.title, ...exercise.prompt, ...exercise.hints, ...exercise.solution]
            for (const text of texts) {
              const where = `${scene} #${index + 1} seed ${seed} ${lang}: ${text}`
              // A hyphen before a digit is a minus written wrong ("-45", "·-20"); "x-y-z" and "1-2-3" are orders.
              expect(text, where).not.toMatch(/(^|[\s([·=+−,;])-\d/)
              // A negative number right after a product or a minus sign needs brackets: "·(−20)", "− (−30)".
              expect(text, where).not.toMatch(/[·]\s?−\d|\s−\s−\d/)
              if (lang === 'pl') {
                // "(45, 67,5, 45)": with the decimal comma, the items of a tuple take semicolons.
                expect(text, where).not.toMatch(/[([]\s*[−]?\d+(,\d+)?, [−]?\d/)
              }
            }
          }
        }
      }
    })
  }
})
