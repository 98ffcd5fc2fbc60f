/**
 * The CSV of the export dialog (src/app/export/csv.ts): RFC 4180 quoting, `;` and the decimal comma in Polish,
 * `,` and the point in English, the ASCII hyphen-minus (spreadsheets read "−1" as text), and every float64 written
 * so that it reads back as itself.
 */
import fc from 'fast-check'
import { describe, expect, it } from 'vitest'
import { csvNumber, csvSeparator, csvText, formatCsv, headerCell } from '../../src/app/export/csv'
import { fileName } from '../../src/app/export/file-name'

describe('numbers for a spreadsheet', () => {
  it('write the decimal comma in Polish, the point in English, and the hyphen-minus', () => {
    expect(csvNumber(-0.5, 'pl')).toBe('-0,5')
    expect(csvNumber(-0.5, 'en')).toBe('-0.5')
    expect(csvNumber(67.5, 'pl')).toBe('67,5')
    expect(csvNumber(1.5e-7, 'pl')).toBe('1,5e-7')
    expect(csvNumber(2 ** -52, 'en')).toBe('2.220446049250313e-16')
    // Excel and LibreOffice read 1e21, not 1e+21, in both languages.
    expect(csvNumber(1e21, 'en')).toBe('1e21')
    expect(csvNumber(720000, 'pl')).toBe('720000') // no digit groups: a spreadsheet would read text
  })

  it('write −0 as 0, and NaN and the infinities as words a spreadsheet keeps', () => {
    expect(csvNumber(-0, 'pl')).toBe('0')
    expect(csvNumber(NaN, 'en')).toBe('NaN')
    expect(csvNumber(-Infinity, 'pl')).toBe('-Infinity')
  })

  it('read back as the same float64, in either language, for any finite number', () => {
    fc.assert(
      fc.property(fc.double({ noNaN: true, noDefaultInfinity: true }), (x) => {
        const en = csvNumber(x, 'en')
        const pl = csvNumber(x, 'pl')
        expect(en).not.toMatch(/[−\s]/)
        expect(pl).not.toContain('.')
        expect(pl).not.toContain(';')
        expect(Number(en)).toBe(x === 0 ? 0 : x)
        expect(Number(pl.replace(',', '.'))).toBe(x === 0 ? 0 : x)
      }),
    )
  })
})

describe('cells and the table', () => {
  it('quote a text only where it holds the separator, a quote or a line break', () => {
    expect(csvSeparator('pl')).toBe(';')
    expect(csvSeparator('en')).toBe(',')
    expect(csvText('kąt α', ';')).toBe('kąt α')
    expect(csvText('(45; 67,5; 45)', ';')).toBe('"(45; 67,5; 45)"')
    expect(csvText('(45; 67,5; 45)', ',')).toBe('"(45; 67,5; 45)"')
    expect(csvText('a, b', ';')).toBe('a, b')
    expect(csvText('the "slerp"', ',')).toBe('"the ""slerp"""')
    expect(csvText('two\nlines', ',')).toBe('"two\nlines"')
  })

  it('give the header the units in brackets', () => {
    expect(headerCell('angle α', '°')).toBe('angle α [°]')
    expect(headerCell('frame', '')).toBe('frame')
  })

  const table = {
    columns: [
      { name: 'frame', unit: '' },
      { name: 'x, y', unit: 'm' },
      { name: 'note', unit: '' },
    ],
    rows: [
      [0, -1.25, 'start; go'],
      [1, null, 'a "b"'],
    ],
  }

  it('is a header and a line a row, CRLF, in Polish', () => {
    expect(formatCsv(table, 'pl')).toBe('frame;x, y [m];note\r\n0;-1,25;"start; go"\r\n1;;"a ""b"""\r\n')
  })

  it('is a header and a line a row, CRLF, in English', () => {
    expect(formatCsv(table, 'en')).toBe('frame,"x, y [m]",note\r\n0,-1.25,start; go\r\n1,,"a ""b"""\r\n')
  })
})

describe('file names', () => {
  it('say the scene and the state, and are safe on any disk', () => {
    expect(fileName('gimbal', '10_90_90', 'png')).toBe('gimbal-10_90_90.png')
    expect(fileName('moon', 'bits_8_frame=30/..', 'csv')).toBe('moon-bits_8_frame_30.csv')
    expect(fileName('scale', '', 'webm')).toBe('scale.webm')
    expect(fileName('euler', '-30,45', 'png')).toBe('euler--30_45.png')
  })
})
