/**
 * A sphere's latitude–longitude grid as line segments: its meridians and parallels, without the diagonal that
 * WireframeGeometry draws across every quad (24 × 12: 552 segments instead of 804). Software GL (SwiftShader)
 * pays per line segment, and the guide spheres of the orientation scenes fill their views.
 *
 * The points are SphereGeometry's (three.js r187): longitude φ = 2π·i/w from −x towards +z, colatitude
 * θ = π·j/h from +y, at (−r·cos φ·sin θ, r·cos θ, r·sin φ·sin θ). The segments are the edges that EdgesGeometry
 * keeps of that sphere (tests/ui/render-cost.test.ts compares the two), written out directly: EdgesGeometry was
 * 0.5 kB gzip of three.js that every scene fetched before its first frame for the sake of this one grid.
 */
import { BufferGeometry, Float32BufferAttribute } from 'three'

export function sphereGrid(radius: number, widthSegments: number, heightSegments: number): BufferGeometry {
  const positions: number[] = []
  const add = (i: number, j: number): void => {
    const phi = (i / widthSegments) * 2 * Math.PI
    const theta = (j / heightSegments) * Math.PI
    positions.push(
      -radius * Math.cos(phi) * Math.sin(theta),
      radius * Math.cos(theta),
      radius * Math.sin(phi) * Math.sin(theta),
    )
  }
  // Meridians: w of them, pole to pole in h segments.
  for (let i = 0; i < widthSegments; i++)
    for (let j = 0; j < heightSegments; j++) {
      add(i, j)
      add(i, j + 1)
    }
  // Parallels: the h − 1 rings between the poles, w segments each.
  for (let j = 1; j < heightSegments; j++)
    for (let i = 0; i < widthSegments; i++) {
      add(i, j)
      add(i + 1, j)
    }
  return new BufferGeometry().setAttribute('position', new Float32BufferAttribute(positions, 3))
}
