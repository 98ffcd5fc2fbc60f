/**
 * #/quaternions, issue 14: the definition, the properties checked on the inputs, the rotation matrix and the 4×4
 * form of q p q⁻¹, [s; v] with semicolons in Polish TeX, and rounding noise shown as 0. Expected values come from
 * the lecture (DIGEST.md §7: qa qb = [−41, −4i + 9j − 20k]) and hand arithmetic, not from the scene's own output.
 */
import katex from 'katex'
import { describe, expect, it } from 'vitest'
import {
  definitionTex,
  productTex,
  ROTATION_MATRIX_TEX,
  sandwichMatrixTex,
  texQuaternion,
} from '../../src/scenes/quaternions/format'
import {
  displaySteps,
  productSteps,
  propertyChecks,
  rotationReadout,
} from '../../src/scenes/quaternions/model'
import { displayQuaternion } from '../../src/scenes/quaternions/format'
import { panelStrings } from '../../src/scenes/quaternions/panel-strings'

const QA = [2, -2, 3, -4]
const QB = [1, -2, 5, -6]
const valid = (tex: string): void => void katex.renderToString(tex, { throwOnError: true })

describe('[s; v] in Polish TeX', () => {
  it('the slide’s product ends in [−41; −4i + 9j − 20k] in Polish and [−41, …] in English', () => {
    const pl = productTex(productSteps(QA, QB), ['a', 'b'], 'pl')
    expect(pl).toContain('q_a q_b &= [-41;\\ -4i + 9j - 20k]')
    expect(pl).not.toContain('[-41,')
    expect(productTex(productSteps(QA, QB), ['a', 'b'], 'en')).toContain('[-41,\\ -4i + 9j - 20k]')
    valid(pl)
  })

  it('texQuaternion writes decimals with a comma and the parts with a semicolon', () => {
    expect(texQuaternion([0.5, 0.5, 0, -1.5], 'pl')).toBe('[0{,}5;\\ 0{,}5i - 1{,}5k]')
    expect(texQuaternion([0.5, 0.5, 0, -1.5], 'en')).toBe('[0.5,\\ 0.5i - 1.5k]')
  })
})

describe('the definition', () => {
  it('q = s + ia + jb + kc, the set ℍ, and [s, v], with qa in both notations', () => {
    const tex = definitionTex(QA, 'pl')
    expect(tex).toContain('q = s + ia + jb + kc')
    expect(tex).toContain('\\mathbb{H}')
    // The parts of [s, v] take the semicolon in Polish, with letters as with numbers; English keeps the comma.
    expect(tex).toContain('q = [s; \\mathbf{v}]')
    expect(tex).toContain('q = [s; xi + yj + zk]')
    expect(tex).not.toMatch(/\[s,/)
    expect(definitionTex(QA, 'en')).toContain('q = [s, \\mathbf{v}]')
    expect(tex).toContain('q_a = 2 - 2i + 3j - 4k = [2;\\ -2i + 3j - 4k]')
    valid(tex)
    expect(panelStrings.pl.definitionText).toContain('ℍ')
  })
})

describe('the properties, each checked on the inputs', () => {
  const byId = Object.fromEntries(propertyChecks(QA, QB).map((c) => [c.id, c]))

  it('qq* = q*q = |q|²: |qa|² = 4 + 4 + 9 + 16 = 33, |qb|² = 1 + 4 + 25 + 36 = 66', () => {
    expect(byId.conjugateA.sides).toEqual([[33, 0, 0, 0], [33, 0, 0, 0], expect.closeTo(33, 12)])
    expect(byId.conjugateB.sides).toEqual([[66, 0, 0, 0], [66, 0, 0, 0], expect.closeTo(66, 12)])
    expect(byId.conjugateA.holds && byId.conjugateB.holds).toBe(true)
  })

  it('(qa qb)* = qb* qa* = [−41, 4, −9, 20] (the conjugate of the slide’s qa qb)', () => {
    expect(byId.conjugateProduct.sides).toEqual([
      [-41, 4, -9, 20],
      [-41, 4, -9, 20],
    ])
    expect(byId.conjugateProduct.holds).toBe(true)
  })

  it('|qa qb|² = 41² + 4² + 9² + 20² = 2178 = 33 · 66', () => {
    expect(byId.normProduct.sides).toEqual([2178, 2178])
    expect(byId.normProduct.holds).toBe(true)
  })

  it('(qa qb)⁻¹ = qb⁻¹ qa⁻¹ = [−41, 4, −9, 20] / 2178', () => {
    const expected = [-41, 4, -9, 20].map((v) => v / 2178)
    // qa⁻¹ and qb⁻¹ are rounded once per component (u relative); each component of their product sums 4 products
    // with Σ|bᵢ||aⱼ| ≤ |qb⁻¹||qa⁻¹| = 1/√2178 (Cauchy–Schwarz): within (2u + γ₄)/√2178, and the reference v/2178 within
    // u·|v|/2178. (qa qb)⁻¹ of the exact integer product is one rounding per component.
    const u = 2 ** -53
    const gamma4 = (4 * u) / (1 - 4 * u)
    for (const side of byId.inverseProduct.sides as number[][])
      side.forEach((v, i) =>
        expect(Math.abs(v - expected[i])).toBeLessThanOrEqual(
          (2 * u + gamma4) / Math.sqrt(2178) + u * Math.abs(expected[i]),
        ),
      )
    expect(byId.inverseProduct.holds).toBe(true)
  })

  it('all five hold on decimal inputs too (to float64 rounding)', () => {
    const checks = propertyChecks([0.3, 0.1, 0.7, -0.2], [1.5, -0.4, 0.25, 2])
    expect(checks.every((c) => c.holds)).toBe(true)
    expect(checks).toHaveLength(5)
  })
})

describe('the rotation matrix and q p q⁻¹ in 4×4 form', () => {
  it('the symbolic matrix is the slide’s', () => {
    expect(ROTATION_MATRIX_TEX).toContain('1 - 2(y^2 + z^2) & 2(xy - sz) & 2(xz + sy)')
    expect(ROTATION_MATRIX_TEX).toContain('2(xz - sy) & 2(yz + sx) & 1 - 2(x^2 + y^2)')
    valid(ROTATION_MATRIX_TEX)
  })

  it('120° about (1, 1, 1)/√3: q = [0,5; 0,5i + 0,5j + 0,5k], R takes x to y, noise shown as 0', () => {
    const r = rotationReadout([1, 1, 1], (2 * Math.PI) / 3, [1, 0, 0])
    const tex = sandwichMatrixTex(r.q, r.matrix, [1, 0, 0], r.rotated, 'pl')
    expect(tex).toContain('[0{,}5;\\ 0{,}5i + 0{,}5j + 0{,}5k]')
    expect(tex).toContain('q = [s; xi + yj + zk]')
    expect(tex).toContain('p = [0; x_p i + y_p j + z_p k]')
    // The slide's 4×4 form, symbolically: first row and column 1, 0, 0, 0.
    expect(tex).toContain('qpq^{-1} = \\begin{bmatrix}1 & 0 & 0 & 0\\\\ 0 & 1 - 2(y^2 + z^2)')
    // With the numbers: R = [[0, 0, 1], [1, 0, 0], [0, 1, 0]] by hand (s = x = y = z = 1/2), and R p = (0, 1, 0).
    expect(tex).toContain(
      '\\begin{bmatrix}1 & 0 & 0 & 0\\\\ 0 & 0 & 0 & 1\\\\ 0 & 1 & 0 & 0\\\\ 0 & 0 & 1 & 0\\end{bmatrix}',
    )
    expect(tex).toContain('= \\begin{bmatrix}0\\\\ 0\\\\ 1\\\\ 0\\end{bmatrix}')
    expect(tex).not.toMatch(/10\^\{-1[0-9]\}/)
    valid(tex)
  })
})

describe('floating-point noise shows as 0', () => {
  it('a × b of parallel vector parts is 0, not 10⁻¹⁷', () => {
    // a = (0.3, 0.6, 0.9), b = (0.1, 0.2, 0.3) = a/3: a × b = 0 exactly; float64 leaves about 10⁻¹⁷.
    const steps = displaySteps(productSteps([0.1, 0.3, 0.6, 0.9], [0.2, 0.1, 0.2, 0.3]))
    expect(steps.cross).toEqual([0, 0, 0])
    expect(displayQuaternion(steps.product, 'pl')).toBe('[−0,4; 0,07; 0,14; 0,21]')
    const tex = productTex(steps, ['a', 'b'], 'pl')
    expect(tex).not.toContain('10^{')
  })
})

describe('the rotation exercise’s worked solution', () => {
  it('shows no rounding noise (seed 2: 180° about x, cos 90° is 0)', async () => {
    const { exercises } = await import('../../src/scenes/quaternions/exercises')
    for (let seed = 1; seed <= 60; seed++)
      for (const line of exercises[2].create(seed, 'pl').solution) expect(line).not.toMatch(/10⁻1\d/)
  })
})
