/** Edge cases by name, and bad input: each gets a documented result or a RangeError, never silent garbage. */
import { describe, expect, it } from 'vitest'
import { angles, axisAngle, mat3, orthonormalize, precision, quat, vec3 } from '../../src/math'
import { DEG, Rx, Ry, Rz, expectClose, expectSameRotation, maxAbsDiff } from './helpers'

const I3 = [1, 0, 0, 0, 1, 0, 0, 0, 1]

describe('identity', () => {
  it('quat.identity, mat3.identity and their conversions', () => {
    expect(quat.identity()).toEqual([1, 0, 0, 0])
    expect(mat3.identity()).toEqual(I3)
    expect(quat.toMat3(quat.identity())).toEqual(I3)
    expect(quat.fromMat3(I3)).toEqual([1, 0, 0, 0])
    expect(axisAngle.fromMat3(I3)).toEqual({ axis: [1, 0, 0], angle: 0 }) // documented axis for angle 0
    for (const order of angles.ORDERS) {
      for (const kind of ['fixed', 'euler'] as const) {
        expectClose(angles.fromMat3(I3, order, kind), [0, 0, 0], 0)
        expectClose(angles.toQuat([0, 0, 0], order, kind), [1, 0, 0, 0], 0)
      }
    }
    expect(quat.slerp([1, 0, 0, 0], [1, 0, 0, 0], 0.3)).toEqual([1, 0, 0, 0])
    expect(quat.angleBetween([1, 0, 0, 0], [-1, 0, 0, 0])).toBe(0)
  })
})

describe('180° turns', () => {
  const cases: [string, number[], number[]][] = [
    ['about x', [1, 0, 0], [1, 0, 0, 0, -1, 0, 0, 0, -1]],
    ['about y', [0, 1, 0], [-1, 0, 0, 0, 1, 0, 0, 0, -1]],
    ['about z', [0, 0, 1], [-1, 0, 0, 0, -1, 0, 0, 0, 1]],
    // 2 n nᵀ − I for n = (1, 2, 3)/√14, by hand: entries 2 nᵢnⱼ/1 − δᵢⱼ with nᵢnⱼ = ij/14
    [
      'about the oblique axis (1, 2, 3)',
      [1, 2, 3],
      [2 / 14 - 1, 4 / 14, 6 / 14, 4 / 14, 8 / 14 - 1, 12 / 14, 6 / 14, 12 / 14, 18 / 14 - 1],
    ],
  ]
  for (const [name, axis, M] of cases) {
    it(name, () => {
      const n = Math.hypot(...axis)
      const unit = axis.map((x) => x / n)
      expectClose(mat3.rotationAxis(axis, Math.PI), M, 1e-15)
      expectClose(quat.toMat3(quat.fromAxisAngle(axis, Math.PI)), M, 1e-15)
      const q = quat.fromMat3(M)
      expect(q[0]).toBeGreaterThanOrEqual(0)
      expectSameRotation(q, [0, ...unit], 1e-15)
      const aa = axisAngle.fromMat3(M)
      expect(aa.angle).toBeCloseTo(Math.PI, 15)
      expectSameRotation(aa.axis, unit, 1e-15)
      // slightly less than 180°: still accurate (s tiny, from the largest-diagonal branch)
      const q2 = quat.fromAxisAngle(axis, Math.PI - 1e-9)
      expectSameRotation(quat.fromMat3(quat.toMat3(q2)), q2, 1e-15)
      expect(Math.abs(axisAngle.fromQuat(q2).angle - (Math.PI - 1e-9))).toBeLessThan(1e-15)
    })
  }
  it('elementary rotations by 180° match Rx, Ry, Rz of the lecture', () => {
    expectClose(mat3.rotationX(Math.PI), Rx(Math.PI), 0)
    expectClose(mat3.rotationY(Math.PI), Ry(Math.PI), 0)
    expectClose(mat3.rotationZ(Math.PI), Rz(Math.PI), 0)
  })
})

describe('an angle of 1e-8', () => {
  it('keeps its digits in R_B, in the quaternion and back', () => {
    const M = mat3.rotationAxis([0, 0, 1], 1e-8)
    expect(M[3]).toBe(Math.sin(1e-8)) // sin θ exactly
    expect(M[0]).toBe(1) // cos θ = 1 − 5e-17 rounds to 1
    // The (1 − cos θ) b bᵀ term survives where it is not added to 1: about (1, 1, 0)/√2 the entry [0][1] is
    // (1 − cos θ)/2 = θ²/4 = 2.5e-17 (relative error O(θ²)); 1 − Math.cos(θ) would give 0.
    const oblique = mat3.rotationAxis([1, 1, 0], 1e-8)
    expect(Math.abs(oblique[1] - 2.5e-17) / 2.5e-17).toBeLessThan(1e-15)
    const aa = axisAngle.fromMat3(M)
    expect(Math.abs(aa.angle - 1e-8) / 1e-8).toBeLessThan(1e-15)
    expectClose(aa.axis, [0, 0, 1], 0)
    const q = quat.fromAxisAngle([1, 1, 0], 1e-8)
    expect(Math.abs(axisAngle.fromQuat(q).angle - 1e-8) / 1e-8).toBeLessThan(1e-15)
    expect(Math.abs(quat.angleBetween(quat.identity(), q) - 1e-8)).toBeLessThan(1e-22)
  })
})

describe('antipodal slerp', () => {
  const a = quat.fromAxisAngle([1, 2, 3], 0.8)
  const b = quat.negate(a) // the same orientation
  it('with the sign flip (default): b = −a is a, so every t gives a', () => {
    for (const t of [0, 0.3, 0.5, 1]) expectClose(quat.slerp(a, b, t), a, 7e-16)
  })
  it('without it: the documented great circle a·(cos πt + i sin πt), a full turn about the local x axis', () => {
    for (const t of [0, 0.25, 0.5, 0.75, 1]) {
      const q = quat.slerp(a, b, t, { shortest: false })
      expectClose(q, quat.multiply(a, [Math.cos(Math.PI * t), Math.sin(Math.PI * t), 0, 0]), 1e-15)
      expect(Math.abs(Math.hypot(...q) - 1)).toBeLessThan(7e-16)
    }
  })
  it('nearly opposite (1e-9 apart): the flip makes them nearly equal, and the result is accurate', () => {
    const c = quat.negate(quat.multiply(a, [Math.cos(5e-10), 0, Math.sin(5e-10), 0]))
    const mid = quat.slerp(a, c, 0.5)
    expectClose(mid, quat.multiply(a, [Math.cos(2.5e-10), 0, Math.sin(2.5e-10), 0]), 7e-16)
  })
  it('nearly opposite without the flip: the long way stays unit and orthogonal, even for |a|² = 1 + ulps', () => {
    // |a|² = 1 + 3.2e-16 (within UNIT_TOLERANCE, so not renormalized); b is 1e-13 from −a
    const a2 = [0.6, 0.8000000000000002, 0, 0]
    const b2 = [-0.6, -0.8000000000000002, 1e-13, 0]
    const mid = quat.slerp(a2, b2, 0.5, { shortest: false })
    expect(Math.abs(Math.hypot(...mid) - 1)).toBeLessThan(1e-15)
    // halfway along a great circle of length π − 1e-13: 90° − 5e-14 from a in 4-D, so a·mid = sin(5e-14)
    expect(Math.abs(quat.dot(a2, mid) - 5e-14)).toBeLessThan(1e-15)
    expectClose(quat.slerp(a2, b2, 1, { shortest: false }), b2, 1e-15)
  })
  it('nlerp of opposite quaternions without the flip is zero at t = ½: RangeError', () => {
    expect(() => quat.nlerp(a, b, 0.5, { shortest: false })).toThrow(RangeError)
  })
})

describe('middle angle of exactly ±90° and 1e-9 away', () => {
  for (const b of [90 * DEG, -90 * DEG]) {
    for (const off of [0, 1e-9]) {
      const middle = b > 0 ? b - off : b + off
      it(`b = ${b > 0 ? '' : '−'}90°${off ? ' ∓ 1e-9' : ''}: all Tait–Bryan orders, both kinds`, () => {
        for (const order of angles.TAIT_BRYAN_ORDERS) {
          for (const kind of ['fixed', 'euler'] as const) {
            const abc = [0.4, middle, -2.1]
            const M = angles.toMat3(abc, order, kind)
            const back = angles.fromMat3(M, order, kind)
            expect(maxAbsDiff(angles.toMat3(back, order, kind), M)).toBeLessThan(1e-15)
            expect(Math.abs(back[1] - middle)).toBeLessThan(1e-15)
            expect(angles.gimbalLock(abc, order, kind).locked).toBe(off === 0)
            if (off === 0)
              expect(back[2]).toBe(0) // the documented choice: c = 0
            else expectClose(back, abc, 1e-14)
          }
        }
      })
    }
  }
})

describe('the zero quaternion', () => {
  const zero = [0, 0, 0, 0]
  const fns: [string, () => unknown][] = [
    ['inverse', () => quat.inverse(zero)],
    ['normalize', () => quat.normalize(zero)],
    ['normalizeInto', () => quat.normalizeInto([0, 0, 0, 0], zero)],
    ['rotate', () => quat.rotate(zero, [1, 2, 3])],
    ['rotateInto', () => quat.rotateInto([0, 0, 0], zero, [1, 2, 3])],
    ['rotateInverse', () => quat.rotateInverse(zero, [1, 2, 3])],
    ['toMat3', () => quat.toMat3(zero)],
    ['toMat3Into', () => quat.toMat3Into(new Array(9), zero)],
    ['slerp', () => quat.slerp(zero, [1, 0, 0, 0], 0.5)],
    ['slerpInto', () => quat.slerpInto([0, 0, 0, 0], [1, 0, 0, 0], zero, 0.5)],
    ['nlerp', () => quat.nlerp(zero, [1, 0, 0, 0], 0.5)],
    ['angleBetween', () => quat.angleBetween(zero, [1, 0, 0, 0])],
    ['angles.fromQuat', () => angles.fromQuat(zero, 'xyz', 'fixed')],
    ['axisAngle.fromQuat', () => axisAngle.fromQuat(zero)],
  ]
  for (const [name, f] of fns) {
    it(`${name} throws a RangeError naming the zero quaternion`, () => {
      expect(f).toThrow(RangeError)
      expect(f).toThrow(/zero quaternion/)
    })
  }
  it('the operations that need no inverse are fine: norm 0, conjugate, multiply, add', () => {
    expect(quat.norm(zero)).toBe(0)
    expectClose(quat.conjugate(zero), zero, 0)
    expectClose(quat.multiply(zero, [1, 2, 3, 4]), zero, 0)
    expect(quat.add(zero, [1, 2, 3, 4])).toEqual([1, 2, 3, 4])
  })
  it('tiny but non-zero quaternions: under/overflow of |q|² is a RangeError that says so', () => {
    expect(() => quat.inverse([1e-200, 0, 0, 0])).toThrow(/underflows/)
    expect(() => quat.inverse([1e200, 0, 0, 0])).toThrow(/overflows/)
    expect(quat.normalize([1e-200, 0, 0, 0])).toEqual([1, 0, 0, 0]) // hypot: no underflow here
  })
})

describe('NaN and Infinity inputs', () => {
  const bad = [NaN, Infinity, -Infinity]
  for (const x of bad) {
    it(`${x} in any value-returning function: RangeError`, () => {
      const q = [1, x, 0, 0],
        v = [x, 0, 0],
        m = [1, 0, 0, 0, 1, 0, 0, 0, x]
      const calls: (() => unknown)[] = [
        () => quat.multiply(q, [1, 0, 0, 0]),
        () => quat.add(q, q),
        () => quat.sub(q, q),
        () => quat.scale([1, 0, 0, 0], x),
        () => quat.conjugate(q),
        () => quat.norm(q),
        () => quat.normalize(q),
        () => quat.inverse(q),
        () => quat.fromAxisAngle(v, 1),
        () => quat.fromAxisAngle([1, 0, 0], x),
        () => quat.rotate(q, [1, 0, 0]),
        () => quat.rotate([1, 0, 0, 0], v),
        () => quat.rotateInverse(q, [1, 0, 0]),
        () => quat.toMat3(q),
        () => quat.fromMat3(m),
        () => quat.slerp(q, [1, 0, 0, 0], 0.5),
        () => quat.slerp([1, 0, 0, 0], [1, 0, 0, 0], x),
        () => quat.nlerp(q, [1, 0, 0, 0], 0.5),
        () => quat.angleBetween(q, [1, 0, 0, 0]),
        () => quat.productMatrix(q),
        () => quat.dot(q, q),
        () => quat.negate(q),
        () => quat.compose(q, q),
        () => mat3.multiply(m, I3),
        () => mat3.transpose(m),
        () => mat3.determinant(m),
        () => mat3.apply(I3, v),
        () => mat3.orthonormalityError(m),
        () => mat3.rotationX(x),
        () => mat3.rotationY(x),
        () => mat3.rotationZ(x),
        () => mat3.rotationAxis(v, 1),
        () => mat3.fromRows(v, v, v),
        () => mat3.row(m, 0),
        () => mat3.multiplyScalar(I3, x),
        () => angles.toMat3(v, 'xyz', 'fixed'),
        () => angles.fromMat3(m, 'xyz', 'euler'),
        () => angles.toQuat(v, 'zxz', 'euler'),
        () => angles.fromQuat(q, 'zxz', 'fixed'),
        () => angles.lerp(v, [0, 0, 0], 0.5),
        () => angles.gimbalLock(v, 'xyz', 'fixed'),
        () => axisAngle.fromMat3(m),
        () => axisAngle.fromQuat(q),
        () => axisAngle.toMat3(v, 1),
        () => axisAngle.interpolate(v, 1, [0, 1, 0], 1, 0.5),
        () => axisAngle.toSpherical(v),
        () => axisAngle.fromSpherical(x, 0),
        () => orthonormalize(m),
        () => vec3.add(v, v),
        () => vec3.cross(v, v),
        () => vec3.normalize(v),
        () => vec3.length(v),
        () => precision.spacing(x, 23),
      ]
      for (const call of calls) expect(call).toThrow(RangeError)
    })
  }
  it('too-short arrays: RangeError', () => {
    expect(() => quat.multiply([1, 0, 0], [1, 0, 0, 0])).toThrow(RangeError)
    expect(() => mat3.apply([1, 0, 0], [1, 0, 0])).toThrow(RangeError)
  })
  it('the unchecked …Into variants propagate NaN into the output (documented)', () => {
    expect(quat.multiplyInto([0, 0, 0, 0], [1, NaN, 0, 0], [1, 0, 0, 0]).some(Number.isNaN)).toBe(true)
    expect(mat3.applyInto([0, 0, 0], [1, 0, 0, 0, 1, 0, 0, 0, NaN], [0, 0, 1]).some(Number.isNaN)).toBe(true)
    expect(mat3.multiplyInto(new Array(9), I3, [Infinity, 0, 0, 0, 1, 0, 0, 0, 1]).some(Number.isNaN)).toBe(
      true,
    )
    expect(angles.toQuatInto([0, 0, 0, 0], [NaN, 0, 0], 'xyz', 'euler').some(Number.isNaN)).toBe(true)
    expect(angles.toMat3Into(new Array(9), [0, Infinity, 0], 'xyz', 'euler').some(Number.isNaN)).toBe(true)
    expect(quat.fromMat3Into([0, 0, 0, 0], [NaN, 0, 0, 0, 1, 0, 0, 0, 1]).some(Number.isNaN)).toBe(true)
    expect(quat.slerpInto([0, 0, 0, 0], [1, 0, 0, 0], [0, 1, 0, 0], NaN).some(Number.isNaN)).toBe(true)
  })
  it('…Into variants that divide by |q|² check it, so a NaN/±Infinity quaternion is a RangeError there too', () => {
    expect(() => quat.toMat3Into(new Array(9), [NaN, 0, 0, 0])).toThrow(/NaN or Infinity/)
    expect(() => quat.rotateInto([0, 0, 0], [Infinity, 0, 0, 0], [1, 0, 0])).toThrow(/NaN or Infinity/)
    expect(() => quat.normalizeInto([0, 0, 0, 0], [1, NaN, 0, 0])).toThrow(/NaN or Infinity/)
    expect(() => quat.slerpInto([0, 0, 0, 0], [1, NaN, 0, 0], [1, 0, 0, 0], 0.5)).toThrow(/NaN or Infinity/)
    expect(() => angles.fromQuatInto([0, 0, 0], [NaN, 0, 0, 0], 'xyz', 'euler')).toThrow(/NaN or Infinity/)
  })
  it('precision: NaN and ±Infinity round to themselves (documented)', () => {
    for (const bits of [10, 23, 52]) {
      const r = precision.makeRounder(bits)
      expect(r(NaN)).toBeNaN()
      expect(r(Infinity)).toBe(Infinity)
      expect(precision.roundToBits(-Infinity, bits)).toBe(-Infinity)
    }
  })
  it('unknown orders, kinds and options: RangeError', () => {
    expect(() => angles.toMat3([0, 0, 0], 'xxy' as never, 'fixed')).toThrow(RangeError)
    expect(() => angles.toMat3([0, 0, 0], 'xyz', 'intrinsic' as never)).toThrow(RangeError)
    expect(() => angles.toQuatInto([0, 0, 0, 0], [0, 0, 0], 'XYZ' as never, 'euler')).toThrow(RangeError)
    for (const name of ['toString', '__proto__', 'constructor', 'hasOwnProperty']) {
      expect(() => angles.toMat3([0, 0, 0], name as never, 'fixed')).toThrow(RangeError)
      expect(() => angles.fromMat3(I3, 'xyz', name as never)).toThrow(RangeError)
    }
    expect(() => orthonormalize(I3, { by: 'diagonal' as never })).toThrow(RangeError)
    expect(() => precision.makeRounder(3)).toThrow(RangeError)
    expect(() => precision.roundToBits(1, 53)).toThrow(RangeError)
    expect(() => precision.roundToBits(1, 10.5)).toThrow(RangeError)
  })
  it('zero axes and degenerate matrices: RangeError', () => {
    expect(() => quat.fromAxisAngle([0, 0, 0], 1)).toThrow(RangeError)
    expect(() => quat.fromAxisAngleInto([0, 0, 0, 0], [0, 0, 0], 1)).toThrow(RangeError)
    expect(() => mat3.rotationAxis([0, 0, 0], 1)).toThrow(RangeError)
    expect(() => axisAngle.interpolate([0, 0, 0], 1, [1, 0, 0], 1, 0.5)).toThrow(RangeError)
    expect(() => axisAngle.toSpherical([0, 0, 0])).toThrow(RangeError)
    expect(() => vec3.normalize([0, 0, 0])).toThrow(RangeError)
    expect(() => orthonormalize([0, 0, 0, 0, 1, 0, 0, 0, 1])).toThrow(RangeError)
    expect(() => orthonormalize([1, 0, 0, 2, 0, 0, 0, 0, 1])).toThrow(RangeError) // parallel rows
  })
  it('rows parallel but for rounding noise: RangeError by every method, not a made-up frame', () => {
    // Issue 14's cases: row 2 = 3 × row 1 in decimal (0.3, 2.1, 0.9 are not exactly 3 × 0.1, 0.7, 0.3 in binary),
    // and three equal rows.
    const nearlyParallel = [0.1, 0.7, 0.3, 0.3, 2.1, 0.9, 0, 0, 1]
    const equalRows = [5, 5, 5, 5, 5, 5, 5, 5, 5]
    for (const method of ['lecture', 'slide-literal', 'gram-schmidt'] as const) {
      for (const by of ['rows', 'columns'] as const) {
        if (by === 'rows') expect(() => orthonormalize(nearlyParallel, { method, by })).toThrow(/parallel/)
        expect(() => orthonormalize(equalRows, { method, by })).toThrow(/parallel/)
      }
    }
    // The residue rounding leaves really is above an exact zero test: it was let through before.
    const [a, b] = [nearlyParallel.slice(0, 3), nearlyParallel.slice(3, 6)]
    const cross = Math.hypot(a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])
    expect(cross).toBeGreaterThan(0)
  })
  it('rows at a small but real angle are still repaired', () => {
    // sin of the angle between rows 1 and 2 is 10⁻⁶, 10⁸ times above the tolerance.
    const m = [1, 0, 0, 1, 1e-6, 0, 0, 0, 1]
    const r = orthonormalize(m)
    expect(r[4]).toBeCloseTo(1, 12)
    expect(mat3.determinant(r)).toBeCloseTo(1, 12)
  })
})

describe('subnormal components (found by fast-check)', () => {
  // A vector part of two smallest subnormals: its norm keeps too few bits to normalize by directly.
  const q = [-1, 0, 5e-324, 5e-324]
  it('axisAngle.fromQuat still gives a unit axis, along −(0, 1, 1)/√2 once s ≥ 0', () => {
    const { axis, angle } = axisAngle.fromQuat(q)
    expect(Math.hypot(axis[0], axis[1], axis[2])).toBeCloseTo(1, 15)
    expect(axis[1]).toBeCloseTo(-Math.SQRT1_2, 15)
    expect(axis[2]).toBeCloseTo(-Math.SQRT1_2, 15)
    expect(angle).toBeLessThan(1e-300)
  })
  it('vec3.normalize, quat.normalize, quat.fromAxisAngle and mat3.rotationAxis give unit results', () => {
    const v = vec3.normalize([0, 5e-324, 5e-324])
    expect(Math.hypot(v[0], v[1], v[2])).toBeCloseTo(1, 15)
    const n = quat.normalize([0, 0, 5e-324, 5e-324])
    expect(Math.hypot(n[0], n[1], n[2], n[3])).toBeCloseTo(1, 15)
    const r = quat.fromAxisAngle([0, 5e-324, 5e-324], 1)
    expect(quat.norm(r)).toBeCloseTo(1, 15)
    expect(mat3.orthonormalityError(mat3.rotationAxis([5e-324, 0, 5e-324], 1))).toBeLessThan(1e-15)
  })
})
