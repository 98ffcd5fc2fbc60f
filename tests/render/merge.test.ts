import { describe, expect, it } from 'vitest'
import {
  BoxGeometry,
  BufferGeometry,
  ConeGeometry,
  CylinderGeometry,
  Float32BufferAttribute,
  SphereGeometry,
} from 'three'
import { mergeGeometries } from 'three/addons/utils/BufferGeometryUtils.js'
import { mergeIndexed } from '../../src/render/merge'

/** The aircraft's kinds of parts (src/render/aircraft.ts), with a colour attribute as it gives them. */
function parts(): BufferGeometry[] {
  const list: BufferGeometry[] = [
    new CylinderGeometry(0.16, 0.11, 2.1, 20).rotateZ(-Math.PI / 2),
    new ConeGeometry(0.16, 0.3, 20).translate(1.25, 0, 0),
    new SphereGeometry(0.13, 12, 6, 0, Math.PI * 2, 0, Math.PI / 2).scale(2, 1, 0.9),
    new BoxGeometry(0.5, 2.4, 0.05),
    new SphereGeometry(0.07, 8, 6),
  ]
  list.forEach((g, k) => {
    const n = g.getAttribute('position').count
    g.setAttribute(
      'color',
      new Float32BufferAttribute(
        Array.from({ length: 3 * n }, (_, i) => (i + k) % 7),
        3,
      ),
    )
  })
  return list
}

describe('mergeIndexed', () => {
  it("gives the same index and attributes as three's mergeGeometries (an independent implementation)", () => {
    const ours = mergeIndexed(parts())
    const theirs = mergeGeometries(parts())
    expect(Array.from(ours.index!.array)).toEqual(Array.from(theirs.index!.array))
    expect(ours.index!.array.constructor).toBe(theirs.index!.array.constructor)
    expect(Object.keys(ours.attributes).sort()).toEqual(Object.keys(theirs.attributes).sort())
    for (const name of Object.keys(theirs.attributes)) {
      const a = ours.getAttribute(name)
      const b = theirs.getAttribute(name)
      expect([a.itemSize, a.normalized, a.array.constructor]).toEqual([
        b.itemSize,
        b.normalized,
        b.array.constructor,
      ])
      expect(Array.from(a.array)).toEqual(Array.from(b.array))
    }
  })

  it('refuses parts whose attributes differ', () => {
    const [a, b] = parts()
    b.deleteAttribute('uv')
    expect(() => mergeIndexed([a, b])).toThrow()
    expect(() => mergeIndexed([a, b.toNonIndexed()])).toThrow()
  })
})
