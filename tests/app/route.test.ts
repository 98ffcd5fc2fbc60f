import { describe, expect, it } from 'vitest'
import fc from 'fast-check'
import { halfTenthDigit } from '../bounds'
import { formatRoute, parseRoute, MAX_HASH_LENGTH } from '../../src/app/route'
import { ParamReader, formatParamNumber } from '../../src/app/params'

describe('routes', () => {
  it('splits the path, the scene parameters and the shell parameters', () => {
    const route = parseRoute('#/interpolation?from=0,90,0&to=90,45,90&t=0.5&lang=pl&embed=1')
    expect(route.path).toBe('interpolation')
    expect(route.sceneParams.get('from')).toBe('0,90,0')
    expect(route.sceneParams.get('t')).toBe('0.5')
    expect(route.sceneParams.has('lang')).toBe(false)
    expect(route.shellParams.get('lang')).toBe('pl')
    expect(route.shellParams.get('embed')).toBe('1')
  })
  it('drops invalid shell parameters and names them, so they are neither used nor written back', () => {
    const route = parseRoute(`#/moon?lang=abc&embed=NaN&seed=${'9'.repeat(3000)}&lecture=1&exercise=2`)
    expect(route.invalidShell.sort()).toEqual(['embed', 'lang', 'seed'])
    expect([...route.shellParams]).toEqual([
      ['lecture', '1'],
      ['exercise', '2'],
    ])
    const hostile = parseRoute('#/moon?lang=%22%3E%3Cimg%20src%3Dx%3E')
    expect(hostile.invalidShell).toEqual(['lang'])
    expect(formatRoute(hostile.path, hostile.sceneParams, hostile.shellParams)).toBe('#/moon')
    for (const bad of ['0', '-1', '1.5', '01', '100000', ' 1']) {
      expect(parseRoute(`#/gimbal?seed=${encodeURIComponent(bad)}`).invalidShell).toEqual(['seed'])
    }
  })
  it('takes the first of repeated parameters, in the shell as in the scenes', () => {
    const route = parseRoute('#/gimbal?lang=pl&lang=en&angles=1,2,3&angles=4,5,6')
    expect(route.shellParams.get('lang')).toBe('pl')
    expect(new ParamReader(route.sceneParams).numbers('angles', [0, 0, 0])).toEqual([1, 2, 3])
    // The hash wins over the page query.
    expect(parseRoute('#/gimbal?lang=en', '?lang=pl').shellParams.get('lang')).toBe('en')
  })
  it('takes shell parameters from the page query too', () => {
    expect(parseRoute('#/moon', '?lang=en').shellParams.get('lang')).toBe('en')
  })
  it('gives the home page for an empty or absent hash', () => {
    expect(parseRoute('').path).toBe('')
    expect(parseRoute('#/').path).toBe('')
    expect(parseRoute('#').path).toBe('')
  })
  it('keeps the path of an absurdly long hash but drops its parameters', () => {
    const route = parseRoute(`#/moon?x=${'9'.repeat(MAX_HASH_LENGTH)}`)
    expect(route.path).toBe('moon')
    expect(route.tooLong).toBe(true)
    expect([...route.sceneParams.keys()]).toEqual([])
    expect(parseRoute('#/moon?x=1').tooLong).toBe(false)
  })
  it('round-trips any parameters', () => {
    fc.assert(
      fc.property(
        fc.constantFrom('moon', 'gimbal', 'interpolation'),
        fc.dictionary(fc.stringMatching(/^[a-z]{1,8}$/), fc.string({ maxLength: 20 })),
        (path, params) => {
          for (const name of ['lang', 'embed', 'lecture', 'exercise', 'seed']) delete params[name]
          const scene = new URLSearchParams(params)
          const hash = formatRoute(path, scene, new URLSearchParams({ lang: 'en' }))
          const route = parseRoute(hash)
          expect(route.path).toBe(path)
          expect(Object.fromEntries(route.sceneParams)).toEqual(Object.fromEntries(scene))
          expect(route.shellParams.get('lang')).toBe('en')
        },
      ),
      { numRuns: 500 },
    )
  })
  it('never throws on hostile hashes', () => {
    fc.assert(
      fc.property(fc.string({ maxLength: 300 }), (text) => {
        expect(() => parseRoute(`#/${text}`)).not.toThrow()
      }),
      { numRuns: 2000 },
    )
    expect(() => parseRoute('#/%E0%A4%A')).not.toThrow()
  })
})

describe('ParamReader', () => {
  it('reads valid values and falls back, listing what was invalid', () => {
    const read = new ParamReader(
      new URLSearchParams('a=1.5&b=abc&c=1e400&d=1,2,3&e=1,2&f=xyz&g=fixed&h=NaN&i=Infinity&j=<script>'),
    )
    expect(read.number('a', 0)).toBe(1.5)
    expect(read.number('b', 7)).toBe(7)
    expect(read.number('c', 7)).toBe(7)
    expect(read.numbers('d', [0, 0, 0])).toEqual([1, 2, 3])
    expect(read.numbers('e', [0, 0, 0])).toEqual([0, 0, 0])
    expect(read.choice('f', ['fixed', 'euler'] as const, 'euler')).toBe('euler')
    expect(read.choice('g', ['fixed', 'euler'] as const, 'euler')).toBe('fixed')
    expect(read.number('h', 1)).toBe(1)
    expect(read.number('i', 1)).toBe(1)
    expect(read.choice('j', ['a'] as const, 'a')).toBe('a')
    expect(read.number('missing', 3)).toBe(3)
    expect(read.invalid).toEqual(['b', 'c', 'e', 'f', 'h', 'i', 'j'])
  })
  it('applies ranges and integer rules', () => {
    const read = new ParamReader(new URLSearchParams('a=5&b=2.5&c=-1'))
    expect(read.number('a', 0, { max: 4 })).toBe(0)
    expect(read.number('b', 0, { integer: true })).toBe(0)
    expect(read.number('c', 0, { min: 0 })).toBe(0)
    expect(read.invalid).toEqual(['a', 'b', 'c'])
  })
  it('writes numbers that read back to the same value up to 10 digits', () => {
    fc.assert(
      fc.property(fc.double({ min: -1e6, max: 1e6, noNaN: true }), (x) => {
        const back = new ParamReader(new URLSearchParams({ x: formatParamNumber(x) })).number('x', NaN)
        // toPrecision(10) is within half a unit of the 10th significant digit, and the decimal read back is the
        // nearest double: within u relative, or half the subnormal spacing (2⁻¹⁰⁷⁵) below 2⁻¹⁰²².
        const halfDigit = halfTenthDigit(x)
        expect(Math.abs(back - x)).toBeLessThanOrEqual(
          halfDigit + Math.max(2 ** -53 * Math.abs(x), 2 ** -1075),
        )
      }),
    )
  })
})
