/**
 * An own path through the lecture (issue 25): the lecturer's choice of steps, in their order, each with an
 * optional note of their own. Pure data and its two codecs, the address and a JSON file; no DOM.
 *
 * In the address, `#/tour/N?path=<id>,<id>,…&note=<id>,<s|p>,<text>&note=…`: `path` names the steps by their
 * ids (src/tour/steps.ts, listed in docs/tour.md), N is the position in the path, and one `note` per noted
 * step says where it shows (`s` on screen and in the presenter view, `p` only in the presenter view) and the
 * text (everything after the second comma, so a note may hold commas). Without `path`, `#/tour/N` is the
 * built-in tour, as every old link is.
 *
 * Decoding never throws and never trusts: an unknown or repeated id is dropped and named (the shell's notice
 * for bad addresses shows it), a note for a step not on the path or with a bad place is dropped, a note is cut
 * to MAX_NOTE_LENGTH, and a path left with no step is no path (the built-in tour plays, with the notice).
 */
import { STEPS, type TourStep } from './steps'

export type NotePlace = 'screen' | 'presenter'

interface OwnNote {
  readonly text: string
  readonly place: NotePlace
}

export interface PathStop {
  /** A step's id (TourStep.id). */
  readonly id: string
  readonly note?: OwnNote
}

export type OwnPath = readonly PathStop[]

/** A step as a path plays it: the built-in step, and the lecturer's own note if any. */
export interface PlayedStep {
  readonly step: TourStep
  readonly note?: OwnNote
}

/** A note longer than a presenter's paragraph is cut: 50 steps of it still make a file, not a book. */
export const MAX_NOTE_LENGTH = 400

/** What the notice quotes of a bad value, and how many of them: a hostile address cannot flood the notice. */
const QUOTE_LENGTH = 24
const MAX_QUOTED = 3

const STEP_INDEX = new Map(STEPS.map((step, index) => [step.id, index]))

/** The 0-based index in STEPS of a step id, or undefined for an unknown one. */
export function stepIndex(id: string): number | undefined {
  return STEP_INDEX.get(id)
}

const PLACE_CODE: Record<NotePlace, string> = { screen: 's', presenter: 'p' }

/** The steps a path plays, in its order; without a path, the built-in tour's. */
export function playedSteps(path: OwnPath | null): readonly PlayedStep[] {
  if (!path) return STEPS.map((step) => ({ step }))
  return path.flatMap((stop) => {
    const index = stepIndex(stop.id)
    if (index === undefined) return []
    return [stop.note ? { step: STEPS[index], note: stop.note } : { step: STEPS[index] }]
  })
}

function placeOf(code: string): NotePlace | null {
  return code === 's' ? 'screen' : code === 'p' ? 'presenter' : null
}

/** A note's text as kept: no control characters but line breaks, no lone surrogates, trimmed, at most MAX_NOTE_LENGTH characters. */
export function cleanNoteText(text: string): string {
  const plain = text
    .replace(/\r\n?/g, '\n')
    .replace(/[\u0000-\u0009\u000b-\u001f\u007f]/g, '')
    // A lone surrogate cannot be written into an address (it becomes U+FFFD) nor a file: it goes.
    .replace(/[\ud800-\udbff](?![\udc00-\udfff])|(?<![\ud800-\udbff])[\udc00-\udfff]/g, '')
  return [...plain.trim()].slice(0, MAX_NOTE_LENGTH).join('').trim()
}

function quote(value: string): string {
  const chars = [...value]
  return chars.length > QUOTE_LENGTH ? `${chars.slice(0, QUOTE_LENGTH).join('')}…` : value
}

export interface DecodedPath {
  /** The path to play; null when the address names none, or none of its steps is known. */
  readonly path: OwnPath | null
  /** The bad values, quoted short for the notice (`path=xyz`, `note=…`); empty when all was well. */
  readonly invalid: readonly string[]
}

/** Reads `path` and `note` from a tour address's own parameters. */
export function decodePathParams(params: URLSearchParams): DecodedPath {
  const text = params.get('path')
  if (text === null) return { path: null, invalid: [] }
  const bad: string[] = []
  const ids: string[] = []
  for (const part of text.split(',')) {
    const id = part.trim()
    if (id === '') continue
    if (stepIndex(id) === undefined || ids.includes(id)) bad.push(`path=${quote(id)}`)
    else ids.push(id)
  }
  const notes = new Map<string, OwnNote>()
  for (const value of params.getAll('note')) {
    const first = value.indexOf(',')
    const second = first < 0 ? -1 : value.indexOf(',', first + 1)
    const id = first < 0 ? value : value.slice(0, first).trim()
    const place = second < 0 ? null : placeOf(value.slice(first + 1, second).trim())
    const note = second < 0 ? '' : cleanNoteText(value.slice(second + 1))
    if (!ids.includes(id) || place === null || notes.has(id)) bad.push(`note=${quote(value)}`)
    else if (note !== '') notes.set(id, { text: note, place })
  }
  // An empty path names nothing to play: the built-in tour plays, and the notice says why.
  if (ids.length === 0 && !bad.some((value) => value.startsWith('path='))) bad.unshift('path')
  const invalid = bad.length > MAX_QUOTED ? [...bad.slice(0, MAX_QUOTED), `… (${bad.length})`] : bad
  if (ids.length === 0) return { path: null, invalid }
  return { path: ids.map((id) => withNote(id, notes.get(id))), invalid }
}

function withNote(id: string, note: OwnNote | undefined): PathStop {
  return note ? { id, note } : { id }
}

/** Writes a path into a tour address's own parameters (replacing any path there). */
export function encodePathParams(path: OwnPath, params: URLSearchParams): URLSearchParams {
  params.delete('path')
  params.delete('note')
  if (path.length === 0) return params
  params.set('path', path.map((stop) => stop.id).join(','))
  for (const stop of path) {
    const text = stop.note ? cleanNoteText(stop.note.text) : ''
    if (stop.note && text !== '') params.append('note', `${stop.id},${PLACE_CODE[stop.note.place]},${text}`)
  }
  return params
}

// ----- the JSON file -----

/** The file's `format`: what says that a JSON file is a path of this app. */
export const PATH_FILE_FORMAT = 'animation-lab-tour-path'
const PATH_FILE_VERSION = 1

export interface PathFile {
  format: typeof PATH_FILE_FORMAT
  version: typeof PATH_FILE_VERSION
  steps: { id: string; title?: { pl: string; en: string }; note?: { text: string; place: NotePlace } }[]
}

/** The file for a path; the titles are for a person reading it, and are ignored when it is loaded. */
export function pathToFile(path: OwnPath): PathFile {
  return {
    format: PATH_FILE_FORMAT,
    version: PATH_FILE_VERSION,
    steps: path.map((stop) => {
      const step = STEPS[stepIndex(stop.id) ?? 0]
      return {
        id: stop.id,
        title: { pl: step.title.pl, en: step.title.en },
        ...(stop.note && cleanNoteText(stop.note.text) !== ''
          ? { note: { text: cleanNoteText(stop.note.text), place: stop.note.place } }
          : {}),
      }
    }),
  }
}

type PathFileProblem = 'notJson' | 'notPath' | 'newerVersion' | 'noKnownStep'

export type ParsedPathFile =
  | { readonly ok: true; readonly path: OwnPath; readonly skipped: readonly string[] }
  | { readonly ok: false; readonly problem: PathFileProblem }

/** The largest file read: 50 steps with the longest notes are about 60 kB. */
export const MAX_PATH_FILE_BYTES = 200_000

function isRecord(value: unknown): value is Record<string, unknown> {
  return typeof value === 'object' && value !== null && !Array.isArray(value)
}

/**
 * Reads a path file. A file that is not JSON, or JSON that is not a path, is a problem and nothing else; a path
 * with some unknown or repeated ids loads without them and names them (`skipped`); one with no known step is a problem.
 */
export function parsePathFile(text: string): ParsedPathFile {
  let data: unknown
  try {
    data = JSON.parse(text)
  } catch {
    return { ok: false, problem: 'notJson' }
  }
  if (!isRecord(data) || data.format !== PATH_FILE_FORMAT || !Array.isArray(data.steps))
    return { ok: false, problem: 'notPath' }
  if (data.version !== PATH_FILE_VERSION)
    return { ok: false, problem: typeof data.version === 'number' ? 'newerVersion' : 'notPath' }
  const path: PathStop[] = []
  const skipped: string[] = []
  for (const entry of data.steps as unknown[]) {
    if (!isRecord(entry) || typeof entry.id !== 'string') return { ok: false, problem: 'notPath' }
    const id = entry.id
    if (stepIndex(id) === undefined || path.some((stop) => stop.id === id)) {
      skipped.push(quote(id))
      continue
    }
    const note = entry.note
    if (note !== undefined) {
      if (
        !isRecord(note) ||
        typeof note.text !== 'string' ||
        (note.place !== 'screen' && note.place !== 'presenter')
      )
        return { ok: false, problem: 'notPath' }
      const clean = cleanNoteText(note.text)
      path.push(withNote(id, clean === '' ? undefined : { text: clean, place: note.place }))
    } else path.push({ id })
  }
  if (path.length === 0) return { ok: false, problem: 'noKnownStep' }
  return { ok: true, path, skipped }
}
