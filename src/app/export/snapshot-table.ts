/**
 * The frame's table for a scene that declares none: every number of its inspect() snapshot (the readouts, the
 * matrix, the quaternion, the angles, the errors), one a row, named by its path ("readouts.matrix.3"), with the
 * unit its name says (…Degrees: °, …Radians: rad). The numbers are inspect()'s own.
 */
import type { Lang } from '../../ui/i18n'
import { readoutTable, type ExportTable } from './table'

/** Units read from the end of a key, as the scenes name their quantities. */
const UNIT_SUFFIXES: readonly [RegExp, string][] = [
  [/degrees?$/i, '°'],
  [/radians?$/i, 'rad'],
  [/seconds?$/i, 's'],
]

function unitOf(path: readonly string[]): string {
  for (let i = path.length - 1; i >= 0; i--) {
    if (/^\d+$/.test(path[i])) continue // an index: the unit is its array's
    for (const [pattern, unit] of UNIT_SUFFIXES) if (pattern.test(path[i])) return unit
    return ''
  }
  return ''
}

/** The numbers of `value`, depth first, with their paths. */
function numbersOf(
  value: unknown,
  path: string[] = [],
  out: [string[], number][] = [],
): [string[], number][] {
  if (typeof value === 'number') out.push([path, value])
  else if (Array.isArray(value)) value.forEach((item, i) => numbersOf(item, [...path, String(i)], out))
  else if (value && typeof value === 'object')
    for (const [key, item] of Object.entries(value)) numbersOf(item, [...path, key], out)
  return out
}

export function snapshotTable(snapshot: unknown, lang: Lang): ExportTable {
  return readoutTable(
    numbersOf(snapshot).map(([path, value]) => [path.join('.'), value, unitOf(path)] as const),
    lang,
  )
}
