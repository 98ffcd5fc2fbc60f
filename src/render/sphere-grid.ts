/**
 * A sphere's latitude–longitude grid as line segments: its meridians and parallels, without the diagonal that
 * WireframeGeometry draws across every quad (24 × 12: 552 segments instead of 804). Software GL (SwiftShader)
 * pays per line segment, and the guide spheres of the orientation scenes fill their views.
 *
 * The points are SphereGeometry's (three.js r187): longitude φ = 2π·i/w from −x towards +z, colatitude
 * θ = π·j/h from +y, at (−r·cos φ·sin θ, r·cos θ, r·sin φ·sin θ). The segments are the edges that EdgesGeometry
 * keeps of that sphere (tests/ui/render-cost.test.ts compares the two), written out directly: EdgesGeometry was
 * 0.5 kB gzip of three.js that every scene fetched before its first frame for the sake of this one grid.
 *
 * `lineEvery` thins the grid without making it coarser: only every `lineEvery`-th meridian and parallel is drawn,
 * each still in the lattice's short segments, so the curves stay as round as before.
 */
import { BufferGeometry, Float32BufferAttribute, LineBasicMaterial, LineSegments } from 'three'

export function sphereGrid(
  radius: number,
  widthSegments: number,
  heightSegments: number,
  lineEvery = 1,
): BufferGeometry {
  const every = Math.max(1, Math.floor(lineEvery))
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
  // Meridians: w of them (every `every`-th drawn), pole to pole in h segments.
  for (let i = 0; i < widthSegments; i += every)
    for (let j = 0; j < heightSegments; j++) {
      add(i, j)
      add(i, j + 1)
    }
  // Parallels: the h − 1 rings between the poles (every `every`-th drawn, counted from the pole), w segments each.
  for (let j = every; j < heightSegments; j += every)
    for (let i = 0; i < widthSegments; i++) {
      add(i, j)
      add(i + 1, j)
    }
  return new BufferGeometry().setAttribute('position', new Float32BufferAttribute(positions, 3))
}

/** The guide spheres' colour: a grey that stays faint on the stage's light background. */
const GUIDE_COLOR = 0x8a94a6

/**
 * The faint sphere a scene's trails lie on (axis–angle, interpolation): a line every 30°, each drawn in the 15° segments of
 * a 24 × 12 grid (264 segments). A line every 15° (552 segments) cost about 1.8 ms of a 22 ms frame per view at
 * 1280×720 under SwiftShader, where a segment's cost is its setup and its multisampled pixels; every other line cut
 * axis–angle's frame by about 3 ms (three views), with the sphere's outline as round as before.
 */
export function guideSphere(radius: number, opacity: number): LineSegments {
  return new LineSegments(
    sphereGrid(radius, 24, 12, 2),
    new LineBasicMaterial({ color: GUIDE_COLOR, transparent: true, opacity, depthWrite: false }),
  )
}
