import fc from 'fast-check'
import { Mesh, MeshLambertMaterial, Quaternion, Vector3 } from 'three'
import { describe, expect, it } from 'vitest'
import { createGimbalRings, gimbalNesting } from '../../src/render/gimbal-rings'
import { AXIS_COLORS } from '../../src/render/stage'
import {
  ALL_ORDERS,
  DEG,
  KINDS,
  TAIT_BRYAN,
  expectSameOrientation,
  sxyz,
  threeEulerOrientation,
  threeOrientation,
} from './oracle'

const angle = fc.double({ min: -180, max: 180, noNaN: true })
const triple = fc.tuple(angle, angle, angle)

const FRAMES = ['gimbal-outer', 'gimbal-middle', 'gimbal-inner']

/**
 * Measured (scripts/measure-bounds/scenes.ts rings, 10⁷ inputs, 805 s niced:
 * every order and kind, angles as in tests/bounds.ts
 * ORIENTATION_MEASURED; at the lock exactly with random outer angles, at rest, a random ring's own angle changed):
 * the closed forms are |n₀·n₁| = |axis₀·axis₂| = 1 at the lock, nᵢ·nⱼ = 0 at rest, and an unmoved axis. Margin 4.
 */
const MEASURED = {
  lockNormals: 1.776e-15, // 1 − |n₀·n₁|
  lockAxes: 6.661e-16, // 1 − |axis₀·axis₂|
  rest: 2.22e-16, // |nᵢ·nⱼ|
}

/** The ring meshes, outer → inner (each is a child of its ring's frame). */
function ringMeshes(rings: ReturnType<typeof createGimbalRings>): Mesh[] {
  const meshes: Mesh[] = []
  rings.object.traverse((node) => {
    if (node.name.startsWith('ring-')) meshes[FRAMES.indexOf(node.parent!.name)] = node as Mesh
  })
  return meshes
}

/** The world normal of ring `index` (0 outer, 1 middle, 2 inner); a torus lies in its local xy plane. */
function ringNormalWorld(rings: ReturnType<typeof createGimbalRings>, index: number): Vector3 {
  return new Vector3(0, 0, 1).applyQuaternion(ringMeshes(rings)[index].getWorldQuaternion(new Quaternion()))
}

describe('the gimbal nesting', () => {
  it('puts the last applied global axis outermost for fixed angles, the first for Euler angles', () => {
    expect(gimbalNesting('xyz', 'fixed')).toMatchObject({ axes: [2, 1, 0], angleIndex: [2, 1, 0] })
    expect(gimbalNesting('xyz', 'euler')).toMatchObject({ axes: [0, 1, 2], angleIndex: [0, 1, 2] })
    expect(gimbalNesting('zxz', 'euler')).toMatchObject({ axes: [2, 0, 2], angleIndex: [0, 1, 2] })
    expect(() => gimbalNesting('abc' as never, 'fixed')).toThrow(RangeError)
    expect(() => gimbalNesting('xyz', 'intrinsic' as never)).toThrow(RangeError)
  })

  it('carries the aircraft to the orientation of the angles, for all 12 orders and both kinds (three.js)', () => {
    const rings = createGimbalRings('xyz', 'fixed')
    for (const order of ALL_ORDERS)
      for (const kind of KINDS) {
        rings.setNesting(order, kind)
        fc.assert(
          fc.property(triple, (abc) => {
            rings.setAngles(abc.map((a) => a * DEG))
            const carried = sxyz(rings.mount.getWorldQuaternion(new Quaternion()))
            expectSameOrientation(carried, sxyz(threeOrientation(abc, order, kind)))
            if ((TAIT_BRYAN as readonly string[]).includes(order))
              expectSameOrientation(carried, sxyz(threeEulerOrientation(abc, order, kind)))
          }),
          { numRuns: 60 },
        )
      }
    rings.dispose()
  })

  it('colours each ring by the axis it turns about', () => {
    for (const order of ALL_ORDERS)
      for (const kind of KINDS) {
        const rings = createGimbalRings(order, kind)
        const meshes = ringMeshes(rings)
        const axes = meshes.map((mesh) => mesh.name.slice(5))
        const colours = meshes.map((mesh) => (mesh.material as MeshLambertMaterial).color.getHex())
        const expectedAxes = kind === 'fixed' ? [...order].reverse() : [...order]
        expect(axes).toEqual(expectedAxes)
        expect(colours).toEqual(expectedAxes.map((a) => AXIS_COLORS[a as 'x' | 'y' | 'z']))
        rings.dispose()
      }
  })
})

describe('gimbal lock in the rings', () => {
  it('makes the outer and middle rings coplanar and lines up the inner axis with the outer one, only at the lock', () => {
    for (const order of ALL_ORDERS)
      for (const kind of KINDS) {
        const rings = createGimbalRings(order, kind)
        const proper = order[0] === order[2]
        for (const lockValue of proper ? [0, 180] : [90, -90]) {
          rings.setAngles([25 * DEG, lockValue * DEG, -40 * DEG])
          const outerNormal = ringNormalWorld(rings, 0)
          const middleNormal = ringNormalWorld(rings, 1)
          expect(
            1 - Math.abs(outerNormal.dot(middleNormal)),
            `${order} ${kind} at ${lockValue}°`,
          ).toBeLessThanOrEqual(4 * MEASURED.lockNormals)
          expect(1 - Math.abs(rings.axisWorld(0).dot(rings.axisWorld(2)))).toBeLessThanOrEqual(
            4 * MEASURED.lockAxes,
          )
          rings.setAngles([25 * DEG, (lockValue + 35) * DEG, -40 * DEG])
          const free = Math.abs(ringNormalWorld(rings, 0).dot(ringNormalWorld(rings, 1)))
          expect(free, `${order} ${kind} 35° from the lock`).toBeLessThan(0.9)
          expect(Math.abs(rings.axisWorld(0).dot(rings.axisWorld(2)))).toBeLessThan(0.9)
        }
        rings.dispose()
      }
  })

  it('has mutually perpendicular rings at rest for the Tait–Bryan orders', () => {
    for (const order of TAIT_BRYAN)
      for (const kind of KINDS) {
        const rings = createGimbalRings(order, kind)
        rings.setAngles([0, 0, 0])
        const normals = [0, 1, 2].map((index) => ringNormalWorld(rings, index))
        expect(Math.abs(normals[0].dot(normals[1]))).toBeLessThanOrEqual(4 * MEASURED.rest)
        expect(Math.abs(normals[1].dot(normals[2]))).toBeLessThanOrEqual(4 * MEASURED.rest)
        expect(Math.abs(normals[0].dot(normals[2]))).toBeLessThanOrEqual(4 * MEASURED.rest)
        rings.dispose()
      }
  })

  it('turns each ring about its own axis: the axis stays put while its angle changes', () => {
    const rings = createGimbalRings('xyz', 'fixed')
    for (let ring = 0; ring < 3; ring++) {
      rings.setAngles([10 * DEG, 20 * DEG, 30 * DEG])
      const before = rings.axisWorld(ring).clone()
      const abc = [10 * DEG, 20 * DEG, 30 * DEG]
      abc[rings.nesting.angleIndex[ring]] += 50 * DEG
      rings.setAngles(abc)
      // Measured: never moved at all (the axis depends only on the frames outside its ring).
      expect(rings.axisWorld(ring).distanceTo(before)).toBe(0)
    }
    rings.dispose()
  })
})
