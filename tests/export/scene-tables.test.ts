/**
 * The tables the scenes declare for the export dialog (src/scenes/<id>/export.ts), against values known without
 * the scene's code: closed forms for #/interpolation, the rows of #/moon's error history as put in, and #/gimbal's
 * readouts each under its own name.
 */
import { describe, expect, it } from 'vitest'
import { formatCsv } from '../../src/app/export/csv'
import type { ExportTable } from '../../src/app/export/table'
import gimbalExport from '../../src/scenes/gimbal/export'
import type { GimbalScene } from '../../src/scenes/gimbal/panel'
import interpolationExport from '../../src/scenes/interpolation/export'
import { Interpolation, type MethodCurves } from '../../src/scenes/interpolation/model'
import type { InterpolationScene } from '../../src/scenes/interpolation/panel'
import { METHODS, type Method } from '../../src/scenes/interpolation/state'
import { ErrorHistory, SERIES } from '../../src/scenes/moon/history'
import moonExport from '../../src/scenes/moon/export'
import type { MoonScene } from '../../src/scenes/moon/panel'

const column = (table: ExportTable, name: string): number => table.columns.findIndex((c) => c.name === name)

describe('#/interpolation: angles and angular speed per method and sample', () => {
  // A quarter turn about x: from (0, 0, 0) to (90°, 0, 0), fixed axes x-y-z. Every method turns about x alone.
  const model = new Interpolation([0, 0, 0], [90, 0, 0], 'xyz', true)
  const curves = new Map<Method, MethodCurves>(METHODS.map((m) => [m, model.curves(m, [1, 0, 0], [0, 0, 1])]))
  const scene = { model: () => model, curves: () => curves } as unknown as InterpolationScene
  const table = interpolationExport.table!(scene, null, 'en')

  it('has t and, per method, three angles in degrees and the speed in degrees per unit of t', () => {
    expect(table.columns[0]).toEqual({ name: 't', unit: '' })
    expect(table.columns.filter((c) => c.unit === '°')).toHaveLength(3 * METHODS.length)
    expect(table.columns.filter((c) => c.unit === '°/t')).toHaveLength(METHODS.length)
    expect(table.rows).toHaveLength(121)
  })

  it('gives α = 90°·t and β = γ = 0 for every method, and slerp’s constant 90 °/t', () => {
    const alpha = column(table, 'Quaternions: slerp: angle α')
    const speed = column(table, 'Quaternions: slerp: angular speed on the segment from t')
    table.rows.forEach((row, i) => {
      const t = row[0] as number
      expect(t).toBeCloseTo(i / 120, 15)
      for (const method of [
        'Interpolating angles (fixed axes)',
        'Quaternions: slerp',
        'Quaternions: nlerp',
      ]) {
        const a = row[column(table, `${method}: angle α`)] as number
        // Measured max over the 121 samples: 2.8e-14 (2 ulps of 90: to radians, through the quaternion, back);
        // 3e-13 is that × 10. nlerp's uneven speed moves α itself, so it is held to 90°·t only at the ends.
        if (method !== 'Quaternions: nlerp' || i === 0 || i === 120)
          expect(Math.abs(a - 90 * t)).toBeLessThan(3e-13)
        expect(Math.abs(row[column(table, `${method}: angle β`)] as number)).toBeLessThan(1e-12)
      }
      if (i < 120) {
        // 0.75° a segment over Δt = 1/120: the segment angle's rounding is multiplied by 120. Measured max:
        // 2.8e-12 °/t; 3e-11 is that × 10.
        expect(Math.abs((row[speed] as number) - 90)).toBeLessThan(3e-11)
      } else expect(row[speed]).toBeNull()
      expect(row[alpha]).toBeTypeOf('number')
    })
  })

  it('writes 121 lines under the header in Polish, with the decimal comma', () => {
    const polish = formatCsv(interpolationExport.table!(scene, null, 'pl'), 'pl').split('\r\n')
    expect(polish).toHaveLength(1 + 121 + 1)
    expect(polish[61].split(';')[0]).toBe('0,5')
  })
})

describe('#/moon: the errors per frame for each method', () => {
  const history = new ErrorHistory(16)
  // Row f holds f + s/100 in series s: each number says where it must land.
  for (let frame = 0; frame < 12; frame++)
    history.push(
      frame,
      SERIES.map((_, s) => frame + s / 100),
    )
  const scene = { sim: () => ({ history }), simState: () => ({ step: 40 }) } as unknown as MoonScene
  const table = moonExport.table!(scene, null, 'pl')

  it('has a row a frame, the angle at 40° a frame within one turn, and each series in its named column', () => {
    expect(table.rows).toHaveLength(12)
    expect(table.columns[0].name).toBe('klatka')
    expect(table.columns[1]).toEqual({ name: 'kąt', unit: '°' })
    expect(table.rows.map((row) => row[1])).toEqual([0, 40, 80, 120, 160, 200, 240, 280, 320, 0, 40, 80])
    const named = (quantity: string, method: string): number =>
      table.columns.findIndex((c) => c.name.startsWith(quantity) && c.name.endsWith(`(${method})`))
    expect(table.rows[7][named('błąd kształtu', 'a')]).toBe(7 + SERIES.indexOf('shapeA') / 100)
    expect(table.rows[7][named('‖RᵀR − I‖', 'd')]).toBe(7 + SERIES.indexOf('orthoD') / 100)
    expect(table.rows[11][named('błąd promienia', 'c')]).toBe(11 + SERIES.indexOf('radiusC') / 100)
  })

  it('lasts one orbit as a clip: 360° / 5° = 72 frames at 30 fps', () => {
    const five = { simState: () => ({ step: 5 }) } as unknown as MoonScene
    expect(moonExport.motion!.seconds(five)).toBe(72 / 30)
  })
})

describe('#/gimbal: the readouts under their names', () => {
  const snapshot = {
    angles: [10, 20, -30],
    quaternion: [0.5, -0.5, 0.25, 0.75],
    matrix: [11, 12, 13, 21, 22, 23, 31, 32, 33],
    lock: { distanceDegrees: 70, nearestDegrees: 90 },
  }
  const scene = {
    store: { value: { angles: [10, 20, -30], order: 'xyz', kind: 'fixed' } },
  } as unknown as GimbalScene

  it('names the matrix entries by row and column (the math core is row-major)', () => {
    const table = gimbalExport.table!(scene, snapshot, 'en')
    const value = (name: string) => table.rows.find((row) => row[0] === name)
    expect(value('angle γ')).toEqual(['angle γ', -30, '°'])
    expect(value('quaternion z')).toEqual(['quaternion z', 0.75, ''])
    for (const ij of [11, 12, 13, 21, 22, 23, 31, 32, 33]) expect(value(`matrix R ${ij}`)?.[1]).toBe(ij)
    expect(value('distance to the lock')).toEqual(['distance to the lock', 70, '°'])
  })

  it('names the file by the angles, and its clip lasts the lock demonstration', () => {
    expect(gimbalExport.fileState!(scene)).toBe('10_20_-30')
    // 20° is 70° from the lock at 90°: the turn into it (1.2 s), then the three swings (2.4 + 2.4 + 3.2 s).
    expect(gimbalExport.motion!.seconds(scene)).toBeCloseTo(1.2 + 2.4 + 2.4 + 3.2, 12)
  })
})
