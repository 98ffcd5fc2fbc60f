/**
 * blendOpaqueMaterials, shareUnlitProgram and withVertexColor (src/render/stage.ts): the alpha-1 materials are drawn
 * blended but before every translucent object, as the opaque pass drew them; unlit meshes and lines get the same
 * program parameters; a white vertex colour leaves a colour as it is.
 */
import { describe, expect, it } from 'vitest'
import {
  BoxGeometry,
  BufferGeometry,
  DoubleSide,
  Float32BufferAttribute,
  Line,
  LineBasicMaterial,
  Mesh,
  MeshBasicMaterial,
  MeshLambertMaterial,
  MeshStandardMaterial,
  Scene,
  Sprite,
  SpriteMaterial,
} from 'three'
import { blendOpaqueMaterials, shareUnlitProgram, withVertexColor } from '../../src/render/stage'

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

describe('blendOpaqueMaterials and double-sided materials', () => {
  it('draws an alpha-1 double-sided material in one pass, as opaque, and leaves a translucent one in two', () => {
    const scene = new Scene()
    const solid = new Mesh(new BoxGeometry(), new MeshLambertMaterial({ side: DoubleSide }))
    const glass = new Mesh(
      new BoxGeometry(),
      new MeshLambertMaterial({ side: DoubleSide, transparent: true, opacity: 0.3 }),
    )
    scene.add(solid, glass)
    blendOpaqueMaterials(scene)
    beforeRender(scene)
    // three draws a blended double-sided material back faces first, then front faces, unless forceSinglePass.
    expect(solid.material.forceSinglePass).toBe(true)
    expect(glass.material.forceSinglePass).toBe(false)
  })
})

describe('shareUnlitProgram', () => {
  const line = (): Line => {
    const geometry = new BufferGeometry()
    geometry.setAttribute('position', new Float32BufferAttribute([0, 0, 0, 1, 0, 0], 3))
    return new Line(geometry, new LineBasicMaterial())
  }

  it("gives the lines the unlit meshes' combine, and drops the normals only unlit meshes would read", () => {
    const scene = new Scene()
    const unlit = new Mesh(new BoxGeometry(), new MeshBasicMaterial())
    const shared = new BoxGeometry()
    const unlitShared = new Mesh(shared, new MeshBasicMaterial())
    const litShared = new Mesh(shared, new MeshLambertMaterial())
    const lit = new Mesh(new BoxGeometry(), new MeshLambertMaterial())
    const edge = line()
    scene.add(unlit, unlitShared, litShared, lit, edge)
    shareUnlitProgram(scene)
    beforeRender(scene)
    // The two program parameters in which the 'basic' shader's meshes and lines differed (see stage.ts).
    expect((edge.material as LineBasicMaterial & { combine?: number }).combine).toBe(
      new MeshBasicMaterial().combine,
    )
    expect(unlit.geometry.getAttribute('normal')).toBeUndefined()
    expect(shared.getAttribute('normal')).toBeDefined()
    expect(lit.geometry.getAttribute('normal')).toBeDefined()
  })

  it('acts once, before the first render: objects added later are left as they are', () => {
    const scene = new Scene()
    shareUnlitProgram(scene)
    beforeRender(scene)
    const late = new Mesh(new BoxGeometry(), new MeshBasicMaterial())
    scene.add(late)
    beforeRender(scene)
    expect(late.geometry.getAttribute('normal')).toBeDefined()
  })

  it('keeps an onBeforeRender the scene already had', () => {
    const scene = new Scene()
    let calls = 0
    scene.onBeforeRender = () => calls++
    shareUnlitProgram(scene)
    beforeRender(scene)
    beforeRender(scene)
    expect(calls).toBe(2)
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
