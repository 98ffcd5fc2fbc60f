/**
 * One geometry from several indexed ones with the same attributes: what three's mergeGeometries(parts) does
 * for them (BufferGeometryUtils, three.js r187: the indices offset by the vertices before, each attribute's
 * arrays concatenated into one of the same type, item size and normalization), without the rest of
 * BufferGeometryUtils (1.1 kB gzip in the first frame's JavaScript of every scene that shows the aircraft).
 * No groups, morph targets or interleaved attributes: nothing here has them.
 */
import { BufferAttribute, BufferGeometry, type TypedArray } from 'three'

export function mergeIndexed(parts: readonly BufferGeometry[]): BufferGeometry {
  const names = Object.keys(parts[0].attributes)
  const merged = new BufferGeometry()
  const index: number[] = []
  let offset = 0
  for (const part of parts) {
    const own = Object.keys(part.attributes)
    if (!part.index || own.length !== names.length || !names.every((name) => own.includes(name)))
      throw new Error('mergeIndexed: the parts must be indexed and have the same attributes')
    for (let i = 0; i < part.index.count; i++) index.push(part.index.getX(i) + offset)
    offset += part.getAttribute('position').count
  }
  merged.setIndex(index)
  for (const name of names) {
    const attributes = parts.map((part) => part.getAttribute(name) as BufferAttribute)
    const first = attributes[0]
    const array = new (first.array.constructor as new (length: number) => TypedArray)(
      attributes.reduce((sum, attribute) => sum + attribute.array.length, 0),
    )
    let at = 0
    for (const attribute of attributes) {
      array.set(attribute.array, at)
      at += attribute.array.length
    }
    merged.setAttribute(name, new BufferAttribute(array, first.itemSize, first.normalized))
  }
  return merged
}
