/**
 * Bad input gets a clear message (team brief): every checked function of the math core names itself and the
 * parameter at fault, and says what is wrong with it. The expected texts are the API's own names (the function as
 * students call it, the parameter as its signature and JSDoc call it), written out here by hand, so a message that
 * named another function, another parameter or nothing at all fails.
 */
import { describe, expect, it } from 'vitest'
import { angles, axisAngle, mat3, orthonormalize, precision, quat, vec3 } from '../../src/math'

const I3 = [1, 0, 0, 0, 1, 0, 0, 0, 1]
const V = [1, 2, 3]
const V2 = [0, 1, 0]
const Q = [0.5, 0.5, 0.5, 0.5]

/** A parameter: its name in the message and its kind (an array of so many numbers, or one number). */
type Param = { name: string; length: number } | { name: string; length: 'number' }
/** A checked function: its name in messages, a call, valid arguments, and which of them are checked (by index). */
interface Checked {
  fn: string
  call: (...args: never[]) => unknown
  args: unknown[]
  params: [index: number, param: Param][]
}

const arr = (name: string, length: number): Param => ({ name, length })
const num = (name: string): Param => ({ name, length: 'number' })

const CHECKED: Checked[] = [
  {
    fn: 'vec3.add',
    call: vec3.add,
    args: [V, V2],
    params: [
      [0, arr('a', 3)],
      [1, arr('b', 3)],
    ],
  },
  {
    fn: 'vec3.sub',
    call: vec3.sub,
    args: [V, V2],
    params: [
      [0, arr('a', 3)],
      [1, arr('b', 3)],
    ],
  },
  {
    fn: 'vec3.scale',
    call: vec3.scale,
    args: [V, 2],
    params: [
      [0, arr('v', 3)],
      [1, num('lambda')],
    ],
  },
  {
    fn: 'vec3.dot',
    call: vec3.dot,
    args: [V, V2],
    params: [
      [0, arr('a', 3)],
      [1, arr('b', 3)],
    ],
  },
  {
    fn: 'vec3.cross',
    call: vec3.cross,
    args: [V, V2],
    params: [
      [0, arr('a', 3)],
      [1, arr('b', 3)],
    ],
  },
  { fn: 'vec3.length', call: vec3.length, args: [V], params: [[0, arr('v', 3)]] },
  {
    fn: 'vec3.distance',
    call: vec3.distance,
    args: [V, V2],
    params: [
      [0, arr('a', 3)],
      [1, arr('b', 3)],
    ],
  },
  { fn: 'vec3.normalize', call: vec3.normalize, args: [V], params: [[0, arr('v', 3)]] },
  {
    fn: 'mat3.fromRows',
    call: mat3.fromRows,
    args: [V, V2, V],
    params: [
      [0, arr('r0', 3)],
      [1, arr('r1', 3)],
      [2, arr('r2', 3)],
    ],
  },
  {
    fn: 'mat3.fromColumns',
    call: mat3.fromColumns,
    args: [V, V2, V],
    params: [
      [0, arr('c0', 3)],
      [1, arr('c1', 3)],
      [2, arr('c2', 3)],
    ],
  },
  { fn: 'mat3.row', call: mat3.row, args: [I3, 1], params: [[0, arr('m', 9)]] },
  { fn: 'mat3.column', call: mat3.column, args: [I3, 1], params: [[0, arr('m', 9)]] },
  { fn: 'mat3.clone', call: mat3.clone, args: [I3], params: [[0, arr('m', 9)]] },
  {
    fn: 'mat3.multiply',
    call: mat3.multiply,
    args: [I3, I3],
    params: [
      [0, arr('a', 9)],
      [1, arr('b', 9)],
    ],
  },
  {
    fn: 'mat3.multiplyScalar',
    call: mat3.multiplyScalar,
    args: [I3, 2],
    params: [
      [0, arr('m', 9)],
      [1, num('lambda')],
    ],
  },
  { fn: 'mat3.transpose', call: mat3.transpose, args: [I3], params: [[0, arr('m', 9)]] },
  { fn: 'mat3.determinant', call: mat3.determinant, args: [I3], params: [[0, arr('m', 9)]] },
  {
    fn: 'mat3.apply',
    call: mat3.apply,
    args: [I3, V],
    params: [
      [0, arr('m', 9)],
      [1, arr('v', 3)],
    ],
  },
  { fn: 'mat3.orthonormalityError', call: mat3.orthonormalityError, args: [I3], params: [[0, arr('m', 9)]] },
  { fn: 'mat3.rotationX', call: mat3.rotationX, args: [1], params: [[0, num('theta')]] },
  { fn: 'mat3.rotationY', call: mat3.rotationY, args: [1], params: [[0, num('theta')]] },
  { fn: 'mat3.rotationZ', call: mat3.rotationZ, args: [1], params: [[0, num('theta')]] },
  {
    fn: 'mat3.rotationAxis',
    call: mat3.rotationAxis,
    args: [V, 1],
    params: [
      [0, arr('axis', 3)],
      [1, num('theta')],
    ],
  },
  // axisAngle.toMat3 is mat3.rotationAxis under another name, and says so.
  {
    fn: 'mat3.rotationAxis',
    call: axisAngle.toMat3,
    args: [V, 1],
    params: [
      [0, arr('axis', 3)],
      [1, num('theta')],
    ],
  },
  {
    fn: 'quat.multiply',
    call: quat.multiply,
    args: [Q, Q],
    params: [
      [0, arr('a', 4)],
      [1, arr('b', 4)],
    ],
  },
  {
    fn: 'quat.compose',
    call: quat.compose,
    args: [Q, Q],
    params: [
      [0, arr('q1', 4)],
      [1, arr('q2', 4)],
    ],
  },
  { fn: 'quat.productMatrix', call: quat.productMatrix, args: [Q], params: [[0, arr('a', 4)]] },
  {
    fn: 'quat.add',
    call: quat.add,
    args: [Q, Q],
    params: [
      [0, arr('a', 4)],
      [1, arr('b', 4)],
    ],
  },
  {
    fn: 'quat.sub',
    call: quat.sub,
    args: [Q, Q],
    params: [
      [0, arr('a', 4)],
      [1, arr('b', 4)],
    ],
  },
  {
    fn: 'quat.scale',
    call: quat.scale,
    args: [Q, 2],
    params: [
      [0, arr('q', 4)],
      [1, num('lambda')],
    ],
  },
  { fn: 'quat.negate', call: quat.negate, args: [Q], params: [[0, arr('q', 4)]] },
  {
    fn: 'quat.dot',
    call: quat.dot,
    args: [Q, Q],
    params: [
      [0, arr('a', 4)],
      [1, arr('b', 4)],
    ],
  },
  { fn: 'quat.conjugate', call: quat.conjugate, args: [Q], params: [[0, arr('q', 4)]] },
  { fn: 'quat.norm', call: quat.norm, args: [Q], params: [[0, arr('q', 4)]] },
  { fn: 'quat.normalize', call: quat.normalize, args: [Q], params: [[0, arr('q', 4)]] },
  { fn: 'quat.inverse', call: quat.inverse, args: [Q], params: [[0, arr('q', 4)]] },
  {
    fn: 'quat.fromAxisAngle',
    call: quat.fromAxisAngle,
    args: [V, 1],
    params: [
      [0, arr('axis', 3)],
      [1, num('theta')],
    ],
  },
  // axisAngle.toQuat is quat.fromAxisAngle under another name, and says so.
  {
    fn: 'quat.fromAxisAngle',
    call: axisAngle.toQuat,
    args: [V, 1],
    params: [
      [0, arr('axis', 3)],
      [1, num('theta')],
    ],
  },
  {
    fn: 'quat.rotate',
    call: quat.rotate,
    args: [Q, V],
    params: [
      [0, arr('q', 4)],
      [1, arr('p', 3)],
    ],
  },
  {
    fn: 'quat.rotateInverse',
    call: quat.rotateInverse,
    args: [Q, V],
    params: [
      [0, arr('q', 4)],
      [1, arr('p', 3)],
    ],
  },
  { fn: 'quat.toMat3', call: quat.toMat3, args: [Q], params: [[0, arr('q', 4)]] },
  { fn: 'quat.fromMat3', call: quat.fromMat3, args: [I3], params: [[0, arr('m', 9)]] },
  // axisAngle.fromMat3 goes through quat.fromMat3, and says so.
  { fn: 'quat.fromMat3', call: axisAngle.fromMat3, args: [I3], params: [[0, arr('m', 9)]] },
  {
    fn: 'quat.slerp',
    call: quat.slerp,
    args: [Q, [1, 0, 0, 0], 0.5],
    params: [
      [0, arr('a', 4)],
      [1, arr('b', 4)],
      [2, num('t')],
    ],
  },
  {
    fn: 'quat.nlerp',
    call: quat.nlerp,
    args: [Q, [1, 0, 0, 0], 0.5],
    params: [
      [0, arr('a', 4)],
      [1, arr('b', 4)],
      [2, num('t')],
    ],
  },
  {
    fn: 'quat.angleBetween',
    call: quat.angleBetween,
    args: [Q, [1, 0, 0, 0]],
    params: [
      [0, arr('a', 4)],
      [1, arr('b', 4)],
    ],
  },
  { fn: 'angles.toMat3', call: angles.toMat3, args: [V, 'xyz', 'fixed'], params: [[0, arr('abc', 3)]] },
  { fn: 'angles.toQuat', call: angles.toQuat, args: [V, 'zxz', 'euler'], params: [[0, arr('abc', 3)]] },
  { fn: 'angles.fromMat3', call: angles.fromMat3, args: [I3, 'xyz', 'euler'], params: [[0, arr('m', 9)]] },
  { fn: 'angles.fromQuat', call: angles.fromQuat, args: [Q, 'zxz', 'fixed'], params: [[0, arr('q', 4)]] },
  {
    fn: 'angles.lerp',
    call: angles.lerp,
    args: [V, V2, 0.5],
    params: [
      [0, arr('abc1', 3)],
      [1, arr('abc2', 3)],
      [2, num('t')],
    ],
  },
  {
    fn: 'angles.gimbalLock',
    call: angles.gimbalLock,
    args: [V, 'xyz', 'fixed'],
    params: [[0, arr('abc', 3)]],
  },
  { fn: 'axisAngle.fromQuat', call: axisAngle.fromQuat, args: [Q], params: [[0, arr('q', 4)]] },
  {
    fn: 'axisAngle.interpolate',
    call: axisAngle.interpolate,
    args: [V, 1, V2, 2, 0.5],
    params: [
      [0, arr('axis1', 3)],
      [1, num('theta1')],
      [2, arr('axis2', 3)],
      [3, num('theta2')],
      [4, num('k')],
    ],
  },
  { fn: 'axisAngle.toSpherical', call: axisAngle.toSpherical, args: [V], params: [[0, arr('axis', 3)]] },
  {
    fn: 'axisAngle.fromSpherical',
    call: axisAngle.fromSpherical,
    args: [1, 0.5],
    params: [
      [0, num('longitude')],
      [1, num('latitude')],
    ],
  },
  { fn: 'orthonormalize', call: orthonormalize, args: [I3], params: [[0, arr('m', 9)]] },
]

/** Calls `c` with argument `index` replaced by `value`, and returns the message of what it threw. */
function messageOf(c: Checked, index: number, value: unknown): string {
  const args = c.args.slice()
  args[index] = value
  try {
    ;(c.call as (...a: unknown[]) => unknown)(...args)
  } catch (error) {
    expect(error).toBeInstanceOf(RangeError)
    return (error as Error).message
  }
  throw new Error(`${c.fn} accepted ${String(value)} for argument ${index}`)
}

describe('every checked function names itself, the parameter and the fault', () => {
  for (const c of CHECKED) {
    it(`${c.fn} (called as ${c.call.name})`, () => {
      // The valid call goes through: the checks reject only what is wrong.
      expect(() => (c.call as (...a: unknown[]) => unknown)(...c.args)).not.toThrow()
      for (const [index, p] of c.params) {
        if (p.length === 'number') {
          for (const bad of [NaN, Infinity, -Infinity]) {
            expect(messageOf(c, index, bad)).toBe(`${c.fn}: ${p.name} is ${bad}; it must be a finite number`)
          }
          continue
        }
        const n = p.length
        // The fault at the first, a middle and the last entry the function reads; any entry past them is not read.
        for (const at of [0, n >> 1, n - 1]) {
          for (const bad of [NaN, -Infinity]) {
            const value = Array.from({ length: n + 1 }, (_, i) => (i === at ? bad : 0.25))
            expect(messageOf(c, index, value)).toBe(
              `${c.fn}: ${p.name}[${at}] is ${bad}; every entry must be a finite number`,
            )
          }
        }
        const tooShort = Array.from({ length: n - 1 }, () => 0.25)
        expect(messageOf(c, index, tooShort)).toBe(
          `${c.fn}: ${p.name} must have at least ${n} numbers (got ${n - 1})`,
        )
        expect(messageOf(c, index, [])).toBe(`${c.fn}: ${p.name} must have at least ${n} numbers (got 0)`)
        expect(messageOf(c, index, undefined)).toBe(
          `${c.fn}: ${p.name} must have at least ${n} numbers (got undefined)`,
        )
        expect(messageOf(c, index, null)).toBe(
          `${c.fn}: ${p.name} must have at least ${n} numbers (got null)`,
        )
        // An entry that is not a number at all (a hole, a string): named too.
        const hole = Array.from({ length: n }, () => 0.25) as unknown[]
        hole[n - 1] = undefined
        expect(messageOf(c, index, hole)).toBe(
          `${c.fn}: ${p.name}[${n - 1}] is undefined; every entry must be a finite number`,
        )
      }
    })
  }
  it('the table covers every checked function of the math core once per name it is called by', () => {
    const called = new Set(CHECKED.map((c) => c.call))
    for (const [module, fns] of Object.entries({ vec3, mat3, quat, angles, axisAngle })) {
      for (const [name, f] of Object.entries(fns)) {
        // The …Into variants are the unchecked hot-loop forms; identity/create take no input; isProper and the
        // order lists are not checked entry points.
        if (
          typeof f !== 'function' ||
          name.endsWith('Into') ||
          ['identity', 'create', 'isProper'].includes(name)
        )
          continue
        expect(called.has(f as never), `${module}.${name}`).toBe(true)
      }
    }
  })
})

describe('the other faults are named in words', () => {
  const ORDER_LIST = 'xyz, xzy, yxz, yzx, zxy, zyx, xyx, xzx, yxy, yzy, zxz, zyz'
  it('an unknown order or kind lists the orders and kinds there are', () => {
    const cases: [() => unknown, string, string, string][] = [
      [
        () => angles.toMat3Into(new Array(9), V, 'xxy' as never, 'fixed'),
        'angles.toMat3Into',
        'xxy',
        'fixed',
      ],
      [
        () => angles.toQuatInto([0, 0, 0, 0], V, 'xyz', 'intrinsic' as never),
        'angles.toQuatInto',
        'xyz',
        'intrinsic',
      ],
      [
        () => angles.fromMat3Into([0, 0, 0], I3, 'XYZ' as never, 'euler'),
        'angles.fromMat3Into',
        'XYZ',
        'euler',
      ],
      [
        () => angles.fromMat3Into([0, 0, 0], I3, 'toString' as never, 'euler'),
        'angles.fromMat3Into',
        'toString',
        'euler',
      ],
      [() => angles.gimbalLock(V, 'zyz', 'body' as never), 'angles.gimbalLock', 'zyz', 'body'],
    ]
    for (const [call, fn, order, kind] of cases) {
      expect(call).toThrow(
        new RangeError(
          `${fn}: unknown order '${order}' or kind '${kind}' (orders: ${ORDER_LIST}; kinds: fixed, euler)`,
        ),
      )
    }
  })
  it('mat3.row and mat3.column name the index that is not 0, 1 or 2', () => {
    for (const bad of [3, -1, 0.5, NaN]) {
      expect(() => mat3.row(I3, bad)).toThrow(new RangeError(`mat3.row: row index ${bad} is not 0, 1 or 2`))
      expect(() => mat3.column(I3, bad)).toThrow(
        new RangeError(`mat3.column: column index ${bad} is not 0, 1 or 2`),
      )
    }
  })
  it('orthonormalize names the option and the values it takes', () => {
    expect(() => orthonormalize(I3, { by: 'diagonal' as never })).toThrow(
      new RangeError(`orthonormalize: by must be 'rows' or 'columns', not 'diagonal'`),
    )
    expect(() => orthonormalize(I3, { method: 'qr' as never })).toThrow(
      new RangeError(`orthonormalize: method must be 'lecture', 'slide-literal' or 'gram-schmidt', not 'qr'`),
    )
    expect(() => orthonormalize(I3, { scale: 'max' as never })).toThrow(
      new RangeError(`orthonormalize: scale must be 'unit', 'first' or 'mean', not 'max'`),
    )
  })
  it('orthonormalize names the row or column that has no direction', () => {
    const zeroFirst = [0, 0, 0, 0, 1, 0, 0, 0, 1]
    expect(() => orthonormalize(zeroFirst)).toThrow(
      new RangeError('orthonormalize: row 1 is zero (or the rows are parallel); nothing to orthonormalize'),
    )
    expect(() => orthonormalize(zeroFirst, { by: 'columns' })).toThrow(
      new RangeError(
        'orthonormalize: column 1 is zero (or the columns are parallel); nothing to orthonormalize',
      ),
    )
    // Rows 1 and 2 parallel: the lecture's methods find row 1 × row 2 zero, Gram–Schmidt row 2's remainder.
    const parallel12 = [1, 0, 0, 2, 0, 0, 0, 0, 1]
    for (const method of ['lecture', 'slide-literal'] as const) {
      expect(() => orthonormalize(parallel12, { method })).toThrow(
        new RangeError(
          'orthonormalize: row 1 × row 2 is zero (or the rows are parallel); nothing to orthonormalize',
        ),
      )
    }
    expect(() => orthonormalize(parallel12, { method: 'gram-schmidt' })).toThrow(
      new RangeError(
        'orthonormalize: row 2 minus its part along row 1 is zero (or the rows are parallel); nothing to orthonormalize',
      ),
    )
    // Row 3 in the plane of rows 1 and 2: only Gram–Schmidt looks at row 3 (the lecture's methods rebuild it).
    const inPlane = [1, 0, 0, 0, 1, 0, 1, 1, 0]
    expect(() => orthonormalize(inPlane, { method: 'gram-schmidt' })).toThrow(
      new RangeError(
        'orthonormalize: row 3 minus its parts along rows 1 and 2 is zero (or the rows are parallel); nothing to orthonormalize',
      ),
    )
  })
  it('a zero or out-of-range quaternion is named by the function that needed its inverse or direction', () => {
    expect(() => quat.inverse([0, 0, 0, 0])).toThrow(
      new RangeError('quat.inverse: the zero quaternion [0, 0, 0, 0] has no inverse and no direction'),
    )
    expect(() => quat.inverse([1e-200, 0, 0, 0])).toThrow(
      new RangeError('quat.inverse: |q|² underflows float64 (components must be above ~1e-154)'),
    )
    expect(() => quat.inverse([0, 0, -1e200, 0])).toThrow(
      new RangeError('quat.inverse: |q|² overflows float64 (components must be below ~1e154)'),
    )
    // The …Into variants that divide by |q|² check it and name themselves; slerp's checks name slerp.
    const needsNorm: [string, (q: number[]) => unknown][] = [
      ['quat.normalizeInto', (q) => quat.normalizeInto([0, 0, 0, 0], q)],
      ['quat.rotateInto', (q) => quat.rotateInto([0, 0, 0], q, V)],
      ['quat.rotateInverseInto', (q) => quat.rotateInverseInto([0, 0, 0], q, V)],
      ['quat.toMat3Into', (q) => quat.toMat3Into(new Array(9), q)],
      ['quat.slerp', (q) => quat.slerpInto([0, 0, 0, 0], q, [1, 0, 0, 0], 0.5)],
      ['quat.slerp', (q) => quat.slerpInto([0, 0, 0, 0], [1, 0, 0, 0], q, 0.5)],
    ]
    for (const [fn, call] of needsNorm) {
      expect(() => call([0, 0, 0, 0])).toThrow(
        new RangeError(`${fn}: the zero quaternion [0, 0, 0, 0] has no inverse and no direction`),
      )
      expect(() => call([1, 0, NaN, 0])).toThrow(
        new RangeError(`${fn}: the quaternion contains NaN or Infinity`),
      )
      expect(() => call([1, 0, 0, -Infinity])).toThrow(
        new RangeError(`${fn}: the quaternion contains NaN or Infinity`),
      )
      expect(() => call([0, 1e-200, 0, 0])).toThrow(
        new RangeError(`${fn}: |q|² underflows float64 (components must be above ~1e-154)`),
      )
      expect(() => call([2e160, 0, 0, 0])).toThrow(
        new RangeError(`${fn}: |q|² overflows float64 (components must be below ~1e154)`),
      )
    }
    // The checked forms pass a finite zero quaternion on to the same check, under their own names.
    expect(() => quat.rotateInverse([0, 0, 0, 0], V)).toThrow(
      new RangeError('quat.rotateInverse: the zero quaternion [0, 0, 0, 0] has no inverse and no direction'),
    )
    expect(() => quat.slerp([1, 0, 0, 0], [0, 0, 0, 0], 0.5)).toThrow(
      new RangeError('quat.slerp: the zero quaternion [0, 0, 0, 0] has no inverse and no direction'),
    )
  })
  it('zero vectors and zero quaternions that have no direction', () => {
    const Z3 = [0, 0, 0]
    const Z4 = [0, 0, 0, 0]
    const cases: [() => unknown, string][] = [
      [() => vec3.normalize(Z3), 'vec3.normalize: the zero vector has no direction'],
      [() => quat.normalize(Z4), 'quat.normalize: the zero quaternion [0, 0, 0, 0] has no direction'],
      [() => quat.fromAxisAngle(Z3, 1), 'quat.fromAxisAngle: the zero vector is not a rotation axis'],
      [
        () => quat.fromAxisAngleInto([0, 0, 0, 0], Z3, 1),
        'quat.fromAxisAngleInto: the zero vector is not a rotation axis',
      ],
      [() => mat3.rotationAxis(Z3, 1), 'mat3.rotationAxis: the zero vector is not a rotation axis'],
      [
        () => axisAngle.fromQuat(Z4),
        'axisAngle.fromQuat: the zero quaternion [0, 0, 0, 0] is not a rotation',
      ],
      [() => axisAngle.toSpherical(Z3), 'axisAngle.toSpherical: the zero vector has no direction'],
      [
        () => axisAngle.interpolate(Z3, 1, V, 1, 0.5),
        'axisAngle.interpolate: the zero vector is not a rotation axis',
      ],
      [
        () => axisAngle.interpolate(V, 1, Z3, 1, 0.5),
        'axisAngle.interpolate: the zero vector is not a rotation axis',
      ],
      [
        () => quat.nlerp([1, 0, 0, 0], [-1, 0, 0, 0], 0.5, { shortest: false }),
        'quat.nlerp: the blend of opposite quaternions is zero here; use slerp',
      ],
      [() => quat.nlerp(Z4, Q, 0.5), 'quat.normalize: the zero quaternion [0, 0, 0, 0] has no direction'],
      [() => quat.angleBetween(Q, Z4), 'quat.normalize: the zero quaternion [0, 0, 0, 0] has no direction'],
    ]
    for (const [call, message] of cases) expect(call).toThrow(new RangeError(message))
  })
  it('precision names the bits it takes and the x it cannot space', () => {
    for (const [fn, call] of [
      ['precision.roundToBits', (bits: number) => precision.roundToBits(1, bits)],
      ['precision.makeRounder', (bits: number) => precision.makeRounder(bits)],
      ['precision.spacing', (bits: number) => precision.spacing(1, bits)],
    ] as const) {
      for (const bad of [3, 53, 10.5, NaN, -Infinity]) {
        expect(() => call(bad)).toThrow(
          new RangeError(`${fn}: bits must be an integer from 4 to 52, not ${String(bad)}`),
        )
      }
      // The ends of the range are accepted.
      expect(() => call(4)).not.toThrow()
      expect(() => call(52)).not.toThrow()
    }
    for (const bad of [NaN, Infinity, -Infinity]) {
      expect(() => precision.spacing(bad, 23)).toThrow(
        new RangeError(`precision.spacing: x is ${bad}; it must be a finite number`),
      )
    }
  })
})
