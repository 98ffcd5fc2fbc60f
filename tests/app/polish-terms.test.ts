/**
 * The Polish text keeps the slides' own terms (issue 26, "Polish, against the slides' own terms").
 *
 * Every Polish string the app can show is collected: each dictionary (every *strings.ts: the shell's, the
 * controls', the tour's, SCORM's, each scene's strings, panel strings and exercise strings), the tour's steps and
 * sections, and the scenes' titles and home cards. Each is checked against a list of calques and slips, each with
 * the slides' term (../shared/lecture/000_*.txt) or the rule it breaks.
 */
import { describe, expect, it } from 'vitest'
import { SECTIONS, STEPS } from '../../src/tour/steps'

const dictionaryModules = import.meta.glob<Record<string, unknown>>('../../src/**/*strings.ts', {
  eager: true,
})
const metaModules = import.meta.glob<Record<string, unknown>>('../../src/scenes/*/meta.ts', { eager: true })
const cardModules = import.meta.glob<Record<string, unknown>>('../../src/scenes/*/card.ts', { eager: true })

/** Every string under a `pl` key, anywhere in `value`, with where it was found. */
function polishStrings(value: unknown, where: string, inPolish = false, found: [string, string][] = []) {
  if (typeof value === 'string') {
    if (inPolish) found.push([where, value])
  } else if (Array.isArray(value)) {
    value.forEach((item, index) => polishStrings(item, `${where}[${index}]`, inPolish, found))
  } else if (value && typeof value === 'object') {
    for (const [key, item] of Object.entries(value))
      if (key !== 'en') polishStrings(item, `${where}.${key}`, inPolish || key === 'pl', found)
  }
  return found
}

const modules = { ...dictionaryModules, ...metaModules, ...cardModules }
const ALL: [string, string][] = [
  ...Object.entries(modules).flatMap(([file, module]) =>
    polishStrings(module, file.replace('../../src/', '')),
  ),
  ...polishStrings(STEPS, 'tour/steps.ts:STEPS'),
  ...polishStrings(SECTIONS, 'tour/steps.ts:SECTIONS'),
]

/** Letters, so that a "word boundary" works for Polish (JavaScript's \b knows only ASCII letters). */
const NOT_LETTER_BEFORE = '(?<![\\p{L}\\d])'
const NOT_LETTER_AFTER = '(?![\\p{L}\\d])'
const word = (pattern: string): RegExp =>
  new RegExp(`${NOT_LETTER_BEFORE}(?:${pattern})${NOT_LETTER_AFTER}`, 'iu')

const FORBIDDEN: { pattern: RegExp; instead: string }[] = [
  {
    pattern: word('kąt\\p{L}* ustalon\\p{L}*|ustalon\\p{L}* kąt\\p{L}*'),
    instead: 'the slides: „reprezentacja z ustalonymi osiami”, „ustalone osie”',
  },
  {
    pattern: word('reprezentacj\\p{L}* orientacji'),
    instead: 'the slides: „Reprezentowanie położeń kątowych”',
  },
  { pattern: word('nos|nosa|nosem|nosie|nosowi'), instead: 'one word for the aircraft’s nose: „dziób”' },
  { pattern: /Grama?-Schmidt/u, instead: 'an en dash between two names: „Grama–Schmidta”' },
  {
    pattern: word('slerp(?:a|u|em|ie|owi)'),
    instead: '„slerp” is not declined: „interpolacja slerp”, „z interpolacją slerp”',
  },
  {
    pattern: word('(?:ze|z|obok|od|do|między|przez|dla|przy) slerp'),
    instead: 'an oblique case needs a declined head noun: „obok interpolacji slerp”',
  },
  { pattern: /R_start|R_end/u, instead: 'Polish subscripts: R_początek, R_koniec' },
  {
    pattern: /(?<![\d\u00a0\u202f])(?<!\d )\d[ \u00a0\u202f]\d{3}(?!\d)/u,
    instead: 'Polish groups digits only from five digits on: „1000 km”, „10 000 km”',
  },
  {
    pattern: /(?<![\d,.\p{L}])[01][ijk](?![\p{L}\d])/u,
    instead: 'quaternion terms: „−6i − j”, zero terms left out, never „1j” or „0i”',
  },
  { pattern: /jest (?:\{\w+\}|[\d,]+)° od/u, instead: '„jest odległe o … od”' },
  {
    pattern: /\[(?:s|0|sa|sb|s_a|s_b|cos[^\]]*), [^\]]*\]/u,
    instead: 'tuples [s; v] take the semicolon in Polish (the decimal comma)',
  },
  { pattern: /„jednostkowa”/u, instead: 'the option is „Długość wektorów” → „1 (normowanie)”' },
]

describe('Polish keeps the slides’ terms', () => {
  it('collects the Polish text of every dictionary, tour step, scene title and home card', () => {
    const sources = new Set(ALL.map(([where]) => where.split(/[.:]/)[0]))
    // Each kind of source must contribute, or the check below would pass on nothing.
    for (const expected of [
      'app/strings',
      'tour/steps',
      'tour/strings',
      'scenes/moon/exercise-strings',
      'scenes/quaternions/panel-strings',
      'scenes/gimbal/meta',
      'scenes/interpolation/card',
    ])
      expect(
        [...sources].some((source) => source.startsWith(expected)),
        expected,
      ).toBe(true)
    expect(ALL.length).toBeGreaterThan(1000)
  })

  it.each(FORBIDDEN)('no Polish string matches $pattern ($instead)', ({ pattern }) => {
    const offending = ALL.filter(([, text]) => pattern.test(text)).map(([where, text]) => `${where}: ${text}`)
    expect(offending).toEqual([])
  })

  it('each pattern catches the slip it is there for', () => {
    const slips = [
      'Interpolacja: kąty ustalone a kwaterniony',
      'Reprezentacja orientacji',
      'ślady pokazują drogę nosa',
      'ortogonalizacja Grama-Schmidta',
      'kwaternionów i slerpa',
      'pokrywa się ze slerp',
      'R_koniec = Rx(45°)·R_start',
      'przy 1 000 km',
      '[1; −6i − 1j + 0k]',
      'kąt środkowy jest {distance}° od blokady',
      'q = [s, v]',
      'Przełącz „długość” na „jednostkowa”',
    ]
    FORBIDDEN.forEach(({ pattern }, index) => expect(pattern.test(slips[index]), String(pattern)).toBe(true))
    // …and lets the right forms through.
    for (const fine of [
      'ustalone osie x-y-z',
      'dziób',
      'Grama–Schmidta',
      'z interpolacją slerp',
      '10 000 km',
      '1000 km',
      '−6i − j',
      '[s; v]',
      'jest odległy o 67,5° od',
    ])
      expect(
        FORBIDDEN.filter(({ pattern }) => pattern.test(fine)).map(({ pattern }) => String(pattern)),
        fine,
      ).toEqual([])
  })

  it('names the second half of the lecture as the slides do', () => {
    const shell = dictionaryModules['../../src/app/strings.ts'].shellStrings as { pl: Record<string, string> }
    expect(shell.pl.partOrientation).toBe('Reprezentowanie położeń kątowych')
  })
})
