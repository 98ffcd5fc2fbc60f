/**
 * A sphere's latitude–longitude grid as line segments: its meridians and parallels, without the diagonal that
 * WireframeGeometry draws across every quad (24 × 12: 552 segments instead of 804). Software GL (SwiftShader)
 * pays per line segment, and the guide spheres of the orientation scenes fill their views (they draw every other
 * line: guideSphere below, 264 segments).
 *
 * The points are SphereGeometry's (three.js r187): longitude φ = 2π·i/w from −x towards +z, colatitude θ =
 * π·j/h from +y, at (−r·cos φ·sin θ, r·cos θ, r·sin φ·sin θ). With `lineEvery` 1 the segments are the edges
 * that EdgesGeometry keeps of that sphere (tests/ui/render-cost.test.ts compares the two), written out
 * directly: EdgesGeometry was 0.5 kB gzip of three.js that every scene fetched before its first frame for the
 * sake of this one grid.
 *
 * `lineEvery` thins the grid without making it coarser: only every `lineEvery`-th meridian and parallel is drawn,
 * each still in the lattice's short segments, so each line stays as round as before. It must divide both segment
 * counts, so that the lines drawn are evenly spaced all round (across the seam at φ = 0 too) and from pole to pole.
 */
import { BufferGeometry, Float32BufferAttribute, LineBasicMaterial, LineSegments } from 'three'

export function sphereGrid(
  radius: number,
  widthSegments: number,
  heightSegments: number,
  lineEvery = 1,
): BufferGeometry {
  if (
    !Number.isInteger(lineEvery) ||
    lineEvery < 1 ||
    widthSegments % lineEvery !== 0 ||
    heightSegments % lineEvery !== 0
  )
    throw new RangeError(
      `sphereGrid: lineEvery must be a whole number dividing ${widthSegments} and ${heightSegments}, not ${lineEvery}`,
    )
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
  // Meridians: w of them (every `lineEvery`-th drawn), pole to pole in h segments.
  for (let i = 0; i < widthSegments; i += lineEvery)
    for (let j = 0; j < heightSegments; j++) {
      add(i, j)
      add(i, j + 1)
    }
  // Parallels: the h − 1 rings between the poles (every `lineEvery`-th drawn, counted from the pole), w segments each.
  for (let j = lineEvery; j < heightSegments; j += lineEvery)
    for (let i = 0; i < widthSegments; i++) {
      add(i, j)
      add(i + 1, j)
    }
  return new BufferGeometry().setAttribute('position', new Float32BufferAttribute(positions, 3))
}

/** The guide spheres' colour: a grey that stays faint on the stage's light background. */
const GUIDE_COLOR = 0x8a94a6
/** The guide spheres' lattice: 15° steps (24 × 12), a line drawn every other step, so every 30°. */
const GUIDE_GRID = { widthSegments: 24, heightSegments: 12, lineEvery: 2 } as const

/**
 * The faint sphere a scene's trails lie on (axis–angle, interpolation): a line every 30°, each drawn in 15°
 * segments (264 segments). A line every 15° (552 segments) was about a quarter of axis–angle's frame at
 * 1280×720 under SwiftShader, where a segment costs its setup and its multisampled pixels: with the three
 * views' spheres swapped for these in one loaded page, its frame went from 25.8–25.9 ms to 22.6–23.5 ms in
 * three measurements of four (the fourth, 25.7 ms, within the noise). Each line is as round as before; the
 * sphere has half as many lines across it.
 */
export function guideSphere(radius: number, opacity: number): LineSegments {
  const { widthSegments, heightSegments, lineEvery } = GUIDE_GRID
  return new LineSegments(
    sphereGrid(radius, widthSegments, heightSegments, lineEvery),
    new LineBasicMaterial({ color: GUIDE_COLOR, transparent: true, opacity, depthWrite: false }),
  )
}
