/**
 * blendOpaqueMaterials and withVertexColor (src/render/stage.ts): the alpha-1 materials are drawn blended but
 * before every translucent object, as the opaque pass drew them; a white vertex colour leaves a colour as it is.
 */
import { describe, expect, it } from 'vitest'
import {
  BoxGeometry,
  Mesh,
  MeshBasicMaterial,
  MeshStandardMaterial,
  Scene,
  Sprite,
  SpriteMaterial,
} from 'three'
import { blendOpaqueMaterials, withVertexColor } from '../../src/render/stage'

/** Three calls it with the renderer, scene and camera; blendOpaqueMaterials uses none of them. */
const beforeRender = (scene: Scene): void => (scene.onBeforeRender as unknown as () => void)()

describe('blendOpaqueMaterials', () => {
  it('draws alpha-1 materials blended, ahead of the translucent ones and the labels', () => {
    const scene = new Scene()
    const solid = new Mesh(new BoxGeometry(), new MeshStandardMaterial())
    const glass = new Mesh(new BoxGeometry(), new MeshBasicMaterial({ transparent: true, opacity: 0.3 }))
    const label = new Sprite(new SpriteMaterial({ transparent: true }))
    label.renderOrder = 10
    scene.add(solid, glass, label)
    blendOpaqueMaterials(scene)
    beforeRender(scene)
    expect(solid.material.transparent).toBe(true)
    expect(solid.renderOrder).toBeLessThan(glass.renderOrder)
    expect(glass.renderOrder).toBeLessThan(label.renderOrder)
    expect(label.renderOrder).toBe(10)
  })

  it('puts a faded alpha-1 material back among the translucent ones, and back again at opacity 1', () => {
    const scene = new Scene()
    const glass = new Mesh(new BoxGeometry(), new MeshBasicMaterial({ transparent: true, opacity: 0.3 }))
    const faded = new Mesh(new BoxGeometry(), new MeshBasicMaterial())
    scene.add(glass, faded)
    blendOpaqueMaterials(scene)
    beforeRender(scene)
    faded.material.opacity = 0.5
    beforeRender(scene)
    expect(faded.renderOrder).toBe(glass.renderOrder)
    faded.material.opacity = 1
    beforeRender(scene)
    expect(faded.renderOrder).toBeLessThan(glass.renderOrder)
  })

  it('gives objects added later the same treatment', () => {
    const scene = new Scene()
    blendOpaqueMaterials(scene)
    beforeRender(scene)
    const late = new Mesh(new BoxGeometry(), new MeshBasicMaterial())
    scene.add(late)
    beforeRender(scene)
    expect(late.material.transparent).toBe(true)
    expect(late.renderOrder).toBeLessThan(0)
  })
})

describe('withVertexColor', () => {
  it('paints every vertex white by default, so the material colour is unchanged', () => {
    const geometry = withVertexColor(new BoxGeometry())
    const color = geometry.getAttribute('color')
    expect(color.count).toBe(geometry.getAttribute('position').count)
    expect(Array.from(color.array).every((c) => c === 1)).toBe(true)
  })
})
