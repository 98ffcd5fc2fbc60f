/**
 * Own paths through the lecture (src/tour/path.ts): the steps' ids against docs/tour.md, and the two codecs (the
 * address, the JSON file) against hostile input and as round trips through the app's own route parser.
 */
import { readFileSync } from 'node:fs'
import { describe, expect, it } from 'vitest'
import fc from 'fast-check'
import { formatRoute, parseRoute } from '../../src/app/route'
import {
  MAX_NOTE_LENGTH,
  PATH_FILE_FORMAT,
  cleanNoteText,
  decodePathParams,
  encodePathParams,
  parsePathFile,
  pathToFile,
  playedSteps,
  type OwnPath,
  type PathStop,
} from '../../src/tour/path'
import { stepCount } from '../../src/tour/path-editor'
import { STEPS } from '../../src/tour/steps'

const IDS = STEPS.map((step) => step.id)
/** A slug: lowercase ASCII words of letters and digits joined by single hyphens, short enough for a link. */
const SLUG = /^[a-z0-9]+(?:-[a-z0-9]+)*$/

describe('every step has a stable id', () => {
  it('unique, slug-shaped, at most 32 characters', () => {
    expect(new Set(IDS).size).toBe(STEPS.length)
    for (const id of IDS) {
      expect(id, id).toMatch(SLUG)
      expect(id.length, id).toBeLessThanOrEqual(32)
    }
  })

  it("docs/tour.md's table lists exactly the steps, in order, with their Polish and English titles", () => {
    const doc = readFileSync(new URL('../../docs/tour.md', import.meta.url), 'utf8')
    const rows = doc
      .split('\n')
      .filter((line) => line.startsWith('| `'))
      .map((line) =>
        line
          .slice(1, -1)
          .split(/(?<!\\)\|/)
          .map((cell) => cell.trim().replaceAll('\\|', '|')),
      )
    expect(rows.map(([id]) => id)).toEqual(IDS.map((id) => `\`${id}\``))
    expect(rows.map(([, n]) => n)).toEqual(STEPS.map((_, index) => String(index + 1)))
    expect(rows.map(([, , pl]) => pl)).toEqual(STEPS.map((step) => step.title.pl))
    expect(rows.map(([, , , en]) => en)).toEqual(STEPS.map((step) => step.title.en))
  })
})

/** Through the whole address: encode into the tour's parameters, format the hash, parse it as the router does. */
function throughAddress(path: OwnPath): ReturnType<typeof decodePathParams> {
  const hash = formatRoute(
    'tour/1',
    encodePathParams(path, new URLSearchParams()),
    new URLSearchParams({ lang: 'pl' }),
  )
  const route = parseRoute(hash)
  expect(route.path).toBe('tour/1')
  expect(route.shellParams.get('lang')).toBe('pl')
  return decodePathParams(route.sceneParams)
}

/** A note's text: any characters (commas, %, &, #, =, +, line breaks, astral ones, lone surrogates). */
const noteText = fc.string({
  unit: fc.oneof(
    fc.constantFrom(
      ',',
      '%',
      '%2C',
      '&',
      '#',
      '=',
      '+',
      '?',
      '\n',
      '\r',
      ' ',
      '\u0000',
      '\ud83d',
      '\ude00',
      'ą',
    ),
    fc.string({ unit: 'binary', minLength: 1, maxLength: 1 }),
  ),
  maxLength: 60,
})
const place = fc.constantFrom('screen' as const, 'presenter' as const)
const ownPath = fc
  .uniqueArray(fc.constantFrom(...IDS), { minLength: 1, maxLength: 12 })
  .chain((ids) =>
    fc.tuple(
      ...ids.map((id) =>
        fc.option(fc.record({ text: noteText, place }), { nil: undefined }).map((note) => ({ id, note })),
      ),
    ),
  )
  .map((stops): PathStop[] => stops.map(({ id, note }) => (note ? { id, note } : { id })))

/** What a path is once kept: notes cleaned, an empty note none. */
function kept(path: OwnPath): OwnPath {
  return path.map(({ id, note }) => {
    const text = note ? cleanNoteText(note.text) : ''
    return note && text !== '' ? { id, note: { text, place: note.place } } : { id }
  })
}

describe('the address codec', () => {
  it('round trip: any path with any notes comes back the same through the hash', () => {
    fc.assert(
      fc.property(ownPath, (path) => {
        const decoded = throughAddress(path)
        expect(decoded.invalid).toEqual([])
        expect(decoded.path).toEqual(kept(path))
      }),
      { numRuns: 300 },
    )
  })

  it('plays the named steps in the named order', () => {
    const decoded = decodePathParams(
      new URLSearchParams('path=slerp-vs-fixed,moon-float32,fixed-gimbal-lock'),
    )
    expect(playedSteps(decoded.path).map(({ step }) => STEPS.indexOf(step) + 1)).toEqual([46, 6, 23])
    expect(decoded.invalid).toEqual([])
  })

  it('no path is the built-in tour, unnamed', () => {
    expect(decodePathParams(new URLSearchParams(''))).toEqual({ path: null, invalid: [] })
    expect(playedSteps(null)).toHaveLength(STEPS.length)
  })

  it('drops an unknown or repeated id and names it; the rest plays', () => {
    const decoded = decodePathParams(new URLSearchParams('path=moon-float32,nope,moon-float32,scale-1000-km'))
    expect(decoded.path).toEqual([{ id: 'moon-float32' }, { id: 'scale-1000-km' }])
    expect(decoded.invalid).toEqual(['path=nope', 'path=moon-float32'])
  })

  it('an empty or all-unknown path is none (the built-in tour), and says so', () => {
    for (const query of [
      'path=',
      'path=,,,',
      'path=%20',
      'path=a,b,c',
      'path=__proto__,constructor,toString',
    ]) {
      const decoded = decodePathParams(new URLSearchParams(query))
      expect(decoded.path, query).toBeNull()
      expect(decoded.invalid.length, query).toBeGreaterThan(0)
    }
  })

  it('drops a note for a step not on the path, with a bad place, or repeated', () => {
    const decoded = decodePathParams(
      new URLSearchParams([
        ['path', 'moon-float32,scale-1000-km'],
        ['note', 'moon-float32,s,one, with a comma'],
        ['note', 'moon-float32,s,again'],
        ['note', 'scale-1000-km,x,bad place'],
        ['note', 'euler-rx-alpha,p,not on the path'],
        ['note', 'garbage'],
      ]),
    )
    expect(decoded.path).toEqual([
      { id: 'moon-float32', note: { text: 'one, with a comma', place: 'screen' } },
      { id: 'scale-1000-km' },
    ])
    // Four bad notes: three quoted, then the count.
    expect(decoded.invalid).toHaveLength(4)
    expect(decoded.invalid.at(-1)).toBe('… (4)')
  })

  it('any values decode without throwing, to known unique ids, notes within their limit, and a short notice', () => {
    fc.assert(
      fc.property(
        fc.string({ unit: 'binary', maxLength: 300 }),
        fc.array(fc.string({ unit: 'binary' }), { maxLength: 5 }),
        (pathText, notes) => {
          const params = new URLSearchParams()
          params.set('path', pathText)
          for (const note of notes) params.append('note', note)
          const decoded = decodePathParams(params)
          const ids = (decoded.path ?? []).map((stop) => stop.id)
          expect(new Set(ids).size).toBe(ids.length)
          for (const stop of decoded.path ?? []) {
            expect(IDS).toContain(stop.id)
            expect([...(stop.note?.text ?? '')].length).toBeLessThanOrEqual(MAX_NOTE_LENGTH)
          }
          expect(decoded.path === null || decoded.path.length > 0).toBe(true)
          // At most three quoted values (24 characters and "path=" or "note=" and an ellipsis) and the count.
          expect(decoded.invalid.length).toBeLessThanOrEqual(4)
          for (const value of decoded.invalid) expect([...value].length).toBeLessThanOrEqual(5 + 24 + 1)
        },
      ),
      { numRuns: 500 },
    )
  })

  it('any hash parses and decodes without throwing', () => {
    fc.assert(
      fc.property(fc.string({ unit: 'binary', maxLength: 400 }), (text) => {
        const route = parseRoute(`#/tour/1?path=${text}`)
        decodePathParams(route.sceneParams)
      }),
      { numRuns: 500 },
    )
  })

  it('a note is cut to its limit and loses control characters, keeping line breaks', () => {
    expect(cleanNoteText(`  a\u0000b\r\nc\u0007  `)).toBe('ab\nc')
    expect([...cleanNoteText('ż'.repeat(MAX_NOTE_LENGTH + 50))].length).toBe(MAX_NOTE_LENGTH)
    // Cut by code points: an astral character is never split into a lone surrogate.
    expect(cleanNoteText('😀'.repeat(MAX_NOTE_LENGTH + 1))).toBe('😀'.repeat(MAX_NOTE_LENGTH))
    // A lone surrogate goes (an address would turn it into U+FFFD); a pair stays.
    expect(cleanNoteText('a\ud83d b\ude00c\ud83d\ude00')).toBe('a bc😀')
  })
})

describe('the JSON file', () => {
  it('round trip: any path comes back the same through its file', () => {
    fc.assert(
      fc.property(ownPath, (path) => {
        const parsed = parsePathFile(JSON.stringify(pathToFile(path)))
        expect(parsed).toEqual({ ok: true, path: kept(path), skipped: [] })
      }),
      { numRuns: 300 },
    )
  })

  it('link → file → link gives the same address', () => {
    fc.assert(
      fc.property(ownPath, (path) => {
        const link = formatRoute(
          'tour/1',
          encodePathParams(path, new URLSearchParams()),
          new URLSearchParams(),
        )
        const fromLink = decodePathParams(parseRoute(link).sceneParams).path!
        const parsed = parsePathFile(JSON.stringify(pathToFile(fromLink)))
        if (!parsed.ok) throw new Error(parsed.problem)
        expect(
          formatRoute('tour/1', encodePathParams(parsed.path, new URLSearchParams()), new URLSearchParams()),
        ).toBe(link)
      }),
      { numRuns: 200 },
    )
  })

  it('names what is wrong with a file that is not a path', () => {
    const file = (value: unknown): string => JSON.stringify(value)
    const cases: [string, string][] = [
      ['', 'notJson'],
      ['{"format":', 'notJson'],
      ['<html></html>', 'notJson'],
      ['null', 'notPath'],
      ['[]', 'notPath'],
      ['42', 'notPath'],
      [file({}), 'notPath'],
      [file({ format: 'something-else', version: 1, steps: [] }), 'notPath'],
      [file({ format: PATH_FILE_FORMAT, version: 1, steps: 'moon-float32' }), 'notPath'],
      [file({ format: PATH_FILE_FORMAT, version: 1, steps: [42] }), 'notPath'],
      [file({ format: PATH_FILE_FORMAT, version: 1, steps: [{ id: 7 }] }), 'notPath'],
      [file({ format: PATH_FILE_FORMAT, version: 1, steps: [{ id: 'moon-float32', note: 'x' }] }), 'notPath'],
      [
        file({
          format: PATH_FILE_FORMAT,
          version: 1,
          steps: [{ id: 'moon-float32', note: { text: 'x', place: 'wall' } }],
        }),
        'notPath',
      ],
      [file({ format: PATH_FILE_FORMAT, steps: [{ id: 'moon-float32' }] }), 'notPath'],
      [file({ format: PATH_FILE_FORMAT, version: 2, steps: [{ id: 'moon-float32' }] }), 'newerVersion'],
      [file({ format: PATH_FILE_FORMAT, version: 1, steps: [] }), 'noKnownStep'],
      [
        file({ format: PATH_FILE_FORMAT, version: 1, steps: [{ id: 'gone' }, { id: '__proto__' }] }),
        'noKnownStep',
      ],
    ]
    for (const [text, problem] of cases) expect(parsePathFile(text), text).toEqual({ ok: false, problem })
  })

  it('loads the known steps of a file with unknown or repeated ones, and names them', () => {
    const text = JSON.stringify({
      format: PATH_FILE_FORMAT,
      version: 1,
      steps: [
        { id: 'euler-rx-alpha' },
        { id: 'retired-step' },
        { id: 'euler-rx-alpha' },
        { id: 'moon-float64' },
      ],
    })
    expect(parsePathFile(text)).toEqual({
      ok: true,
      path: [{ id: 'euler-rx-alpha' }, { id: 'moon-float64' }],
      skipped: ['retired-step', 'euler-rx-alpha'],
    })
  })

  it('any text parses without throwing', () => {
    fc.assert(
      fc.property(
        fc.oneof(
          fc.string({ unit: 'binary' }),
          fc.json(),
          fc.jsonValue().map((v) => JSON.stringify({ format: PATH_FILE_FORMAT, version: 1, steps: v })),
        ),
        (text) => {
          const parsed = parsePathFile(text)
          if (parsed.ok) expect(parsed.path.length).toBeGreaterThan(0)
        },
      ),
      { numRuns: 500 },
    )
  })
})

describe('counting steps', () => {
  it('in Polish: one krok, few kroki, many kroków (the grammar: 2–4 and 22–24 few, 5–21 and 12–14 many)', () => {
    const expected: [number, string][] = [
      [1, '1 krok'],
      [2, '2 kroki'],
      [4, '4 kroki'],
      [5, '5 kroków'],
      [12, '12 kroków'],
      [14, '14 kroków'],
      [21, '21 kroków'],
      [22, '22 kroki'],
      [50, '50 kroków'],
    ]
    for (const [n, text] of expected) expect(stepCount(n, 'pl')).toBe(text)
  })
  it('in English', () => {
    expect(stepCount(1, 'en')).toBe('1 step')
    expect(stepCount(3, 'en')).toBe('3 steps')
  })
})
