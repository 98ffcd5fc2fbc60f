/**
 * A table as CSV for a spreadsheet in the dialog's language (RFC 4180 quoting, CRLF line ends):
 * - Polish: `;` between cells and the decimal comma, as Excel and LibreOffice in Polish read it;
 * - English: `,` and the decimal point.
 *
 * Numbers are written in full (the shortest text that reads back as the same float64, as JavaScript's
 * String(number) writes it), so the file holds exactly the numbers inspect() and the view hold; the screen rounds
 * them for reading. Unlike the screen (src/ui/format.ts, the true minus "−"), a negative number gets the ASCII
 * hyphen-minus "-": spreadsheets parse "-0,5" as a number and "−0,5" as text.
 */
import type { Lang } from '../../ui/i18n'
import type { ExportCell, ExportTable } from './table'

export function csvSeparator(lang: Lang): string {
  return lang === 'pl' ? ';' : ','
}

/** A number as a spreadsheet in this language reads it: "-1,5e-7" in Polish, "-1.5e-7" in English. */
export function csvNumber(value: number, lang: Lang): string {
  if (Number.isNaN(value)) return 'NaN'
  if (value === Infinity) return 'Infinity'
  if (value === -Infinity) return '-Infinity'
  const text = String(value === 0 ? 0 : value).replace('e+', 'e') // −0 is 0 in a table
  return lang === 'pl' ? text.replace('.', ',') : text
}

/** A text cell, quoted where it holds the separator, a quote or a line break (quotes doubled). */
export function csvText(text: string, separator: string): string {
  return text.includes(separator) || /["\r\n]/.test(text) ? `"${text.replace(/"/g, '""')}"` : text
}

function cell(value: ExportCell, lang: Lang, separator: string): string {
  if (value === null) return ''
  return typeof value === 'number' ? csvNumber(value, lang) : csvText(value, separator)
}

/** The header cell: the name, and the unit in brackets where there is one ("angle α [°]"). */
export function headerCell(name: string, unit: string): string {
  return unit ? `${name} [${unit}]` : name
}

export function formatCsv(table: ExportTable, lang: Lang): string {
  const separator = csvSeparator(lang)
  const lines = [
    table.columns.map((column) => csvText(headerCell(column.name, column.unit), separator)).join(separator),
    ...table.rows.map((row) => row.map((value) => cell(value, lang, separator)).join(separator)),
  ]
  return `${lines.join('\r\n')}\r\n`
}
