/**
 * A small flight-simulator world: an airport with centimetre detail, built in its own local frame (metres, y up,
 * the person marker at the local origin), and placed at a distance from the world origin in one of two ways:
 *
 * - world coordinates in the vertex buffers (the flight-sim database of the lecture): each Float32Array holds
 *   origin + local, rounded to the float32 grid at |origin|, and the mesh sits at the world origin;
 * - a local data set with its own origin (the remedy): the buffers hold the local coordinates and the mesh's
 *   position is the origin, which three.js folds into the model-view matrix in float64 on the CPU.
 *
 * Everything of one kind is merged into one geometry with vertex colours (four draw calls for the whole world). The
 * flat-faced parts (ground, markings, buildings, mat, ruler) have the stage's Lambert lighting baked into their vertex
 * colours (src/render/bake-lambert.ts: exact for flat faces, and the lights and the airport never turn), converted to
 * the canvas's sRGB once, and draw with PrelitMaterial (src/render/prelit.ts: no colour conversion a fragment, the
 * same picture: each of their faces is one colour); the curved ones (tower, parked aircraft, the person) keep
 * MeshLambertMaterial.
 */
import {
  BoxGeometry,
  BufferAttribute,
  BufferGeometry,
  CapsuleGeometry,
  Color,
  CylinderGeometry,
  Group,
  Matrix4,
  Mesh,
  MeshLambertMaterial,
  PlaneGeometry,
  SphereGeometry,
  type Vector3,
} from 'three'
import { mergeGeometries } from 'three/addons/utils/BufferGeometryUtils.js'
import { createAircraft } from '../../render/aircraft'
import { bakeLambert, type BakedLights } from '../../render/bake-lambert'
import { disposeObject } from '../../render/dispose'
import { PrelitMaterial, toOutputColors } from '../../render/prelit'
import { writeVertexBuffer } from './model'

const WORLD_COLORS = {
  grass: 0x7da95a,
  concrete: 0xc4c7cb,
  taxiway: 0xa9adb3,
  asphalt: 0x4b4f55,
  marking: 0xf7f7f2,
  taxiLine: 0xf2b705,
  hangar: 0x8d9bb0,
  hangarDoor: 0x5b6778,
  tower: 0xd9d4c7,
  towerCab: 0x2f4f6f,
  boardLight: 0xf4f4f0,
  boardDark: 0x202428,
  crate: 0xa8743f,
  ruler: 0xf2c94c,
  tick: 0x111111,
  person: 0xff6a00,
  stripe: 0xf5f5f5,
  head: 0xe9b98a,
  legs: 0x2c3e63,
} as const

/** Where things are, in the airport's local frame (metres). The camera looks at the person from a few metres. */
export const LAYOUT = {
  ground: 0.04, // the apron's top: the person stands on it
  camera: [0.55, 1.55, 3.1] as const,
  target: [0.1, 0.6, 0.5] as const,
  rulerCentre: [0.2, 0.6, 1.9] as const,
} as const

/** One merged mesh and its vertices relative to the airport's origin (exact float32 numbers, small). */
interface WorldPart {
  readonly mesh: Mesh
  readonly local: Float32Array
}

export interface Airport {
  readonly group: Group
  /** Ground, markings, hangar, mat: flat faces, lighting baked. */
  readonly terrain: WorldPart
  /** The tower and the parked aircraft: curved, lit per fragment. */
  readonly landmarks: WorldPart
  readonly ruler: WorldPart
  readonly marker: WorldPart
  /** Writes the vertex buffers for an airport at `origin`: world coordinates, or local ones with the mesh at origin. */
  place(origin: Vector3, localOrigin: boolean): void
  dispose(): void
}

/**
 * A geometry, moved into place, without uv and index, with one vertex colour; or, given `'own'`, with the
 * vertex colours it has (the shared aircraft carries its paint in them: one merged mesh, a white material).
 */
function piece(geometry: BufferGeometry, color: number | 'own', matrix?: Matrix4): BufferGeometry {
  const source = geometry.index ? geometry.toNonIndexed() : geometry
  if (source !== geometry) geometry.dispose()
  if (matrix) source.applyMatrix4(matrix)
  source.deleteAttribute('uv')
  if (color === 'own') return source
  const count = source.getAttribute('position').count
  const colors = new Float32Array(count * 3)
  const c = new Color(color)
  for (let i = 0; i < count; i++) colors.set([c.r, c.g, c.b], i * 3)
  source.setAttribute('color', new BufferAttribute(colors, 3))
  return source
}

const at = (x: number, y: number, z: number): Matrix4 => new Matrix4().makeTranslation(x, y, z)

/** A box with its centre at (x, y, z). */
function box(
  w: number,
  h: number,
  d: number,
  x: number,
  y: number,
  z: number,
  color: number,
): BufferGeometry {
  return piece(new BoxGeometry(w, h, d), color, at(x, y, z))
}

/**
 * The top face of a box(w, h, d, x, y, z) alone, at height `top` = y + h/2: for markings a few millimetres thick,
 * whose sides are under a pixel tall from where the person stands (at 3 m a pixel of the view spans about 6 mm) and
 * whose bottom lies inside what they rest on. Two triangles instead of twelve: software GL's frame cost here grows
 * with triangles (the 200 chequer squares as boxes took a quarter of the frame).
 */
function plate(w: number, d: number, x: number, top: number, z: number, color: number): BufferGeometry {
  return piece(
    new PlaneGeometry(w, d),
    color,
    at(x, top, z).multiply(new Matrix4().makeRotationX(-Math.PI / 2)),
  )
}

function merge(pieces: BufferGeometry[]): BufferGeometry {
  const merged = mergeGeometries(pieces, false)
  for (const p of pieces) p.dispose()
  if (!merged) throw new Error('scale: the world pieces have different attributes')
  return merged
}

/**
 * Where the grass has a hole (x0, x1, z0, z1, metres): under the apron and under the runway, GRASS_INSET inside
 * their edges, so the box drawn over it still covers the hole's rim. The grass there is never seen, but it is drawn
 * before what lies on it, so the depth test cannot skip it, and software GL pays for every pixel it covers: the
 * grass under the apron, which fills most of the view, took a quarter of the frame (frame CPU time 55 → 42 ms at
 * 1280×720, 150 → 110 ms in the lecture presentation at 1920×1080).
 */
const GRASS_HOLES: readonly (readonly [number, number, number, number])[] = [
  [-60, 60, -40, 20], // the apron: box(120, 0.04, 60, 0, 0.02, -10)
  [-1000, 1000, -97.5, -52.5], // the runway: box(2000, 0.06, 45, 0, 0.03, -75)
]
/**
 * How far inside a hole's box the hole's edge lies: more than half the float32 spacing at the largest distance
 * (1 m at MAX_DISTANCE = 10⁷ m), by which the world-coordinate buffers move every x, so the rim stays covered.
 */
const GRASS_INSET = 5

/**
 * The grass, 4 km square, in 100 m cells: as two 4 km triangles it lost to the apron 4 cm above it in the software
 * rasterizer (SwiftShader); smaller triangles keep the interpolated depth honest. A cell that a hole's edge crosses
 * is cut along it, and the parts inside a hole are left out.
 */
export function grass(color: number): BufferGeometry {
  const half = 2000
  const cell = 100
  const holes = GRASS_HOLES.map(([x0, x1, z0, z1]) => [
    x0 + GRASS_INSET,
    x1 - GRASS_INSET,
    z0 + GRASS_INSET,
    z1 - GRASS_INSET,
  ])
  /** The cell's edges a and b, and the edges of the holes that meet the cell between them. */
  const cuts = (a: number, b: number, edges: number[]): number[] => [
    a,
    ...edges.filter((e) => e > a && e < b).sort((p, q) => p - q),
    b,
  ]
  const inHole = (x: number, z: number): boolean =>
    holes.some(([x0, x1, z0, z1]) => x > x0 && x < x1 && z > z0 && z < z1)
  const positions: number[] = []
  for (let x = -half; x < half; x += cell) {
    for (let z = -half; z < half; z += cell) {
      const meeting = holes.filter(([x0, x1, z0, z1]) => x0 < x + cell && x1 > x && z0 < z + cell && z1 > z)
      const xs = cuts(
        x,
        x + cell,
        meeting.flatMap(([x0, x1]) => [x0, x1]),
      )
      const zs = cuts(
        z,
        z + cell,
        meeting.flatMap(([, , z0, z1]) => [z0, z1]),
      )
      for (let i = 0; i + 1 < xs.length; i++) {
        for (let j = 0; j + 1 < zs.length; j++) {
          const [xa, xb, za, zb] = [xs[i], xs[i + 1], zs[j], zs[j + 1]]
          if (inHole((xa + xb) / 2, (za + zb) / 2)) continue
          // Two triangles, counter-clockwise seen from above: they face up (+y).
          positions.push(xa, 0, za, xa, 0, zb, xb, 0, za, xa, 0, zb, xb, 0, zb, xb, 0, za)
        }
      }
    }
  }
  const geometry = new BufferGeometry()
  geometry.setAttribute('position', new BufferAttribute(new Float32Array(positions), 3))
  const normals = new Float32Array(positions.length)
  for (let i = 1; i < normals.length; i += 3) normals[i] = 1
  geometry.setAttribute('normal', new BufferAttribute(normals, 3))
  return piece(geometry, color)
}

function terrainPieces(): BufferGeometry[] {
  const c = WORLD_COLORS
  const pieces: BufferGeometry[] = []
  pieces.push(grass(c.grass))
  // Apron (the person stands on it), taxiway, runway 2 km × 45 m.
  pieces.push(box(120, 0.04, 60, 0, 0.02, -10, c.concrete))
  pieces.push(box(23, 0.04, 14, 40, 0.02, -46, c.taxiway))
  const runwayZ = -75
  pieces.push(box(2000, 0.06, 45, 0, 0.03, runwayZ, c.asphalt))
  const top = 0.065
  // Centreline dashes: 30 m long, 0.9 m wide, every 50 m; edge lines; threshold "piano keys" at both ends.
  for (let x = -925; x <= 925; x += 50) pieces.push(plate(30, 0.9, x, top + 0.005, runwayZ, c.marking))
  for (const side of [-1, 1]) pieces.push(plate(1990, 0.9, 0, top + 0.005, runwayZ + side * 21.5, c.marking))
  for (const end of [-1, 1]) {
    for (let k = 0; k < 12; k++) {
      const z = runwayZ - 19.8 + k * 3.6 + (k >= 6 ? 3.6 : 0) - 1.8
      pieces.push(plate(30, 1.8, end * 970, top + 0.005, z, c.marking))
    }
  }
  // Yellow taxi lines, 15 cm wide: along the taxiway and across the apron, passing in front of the person.
  pieces.push(box(0.15, 0.005, 50, 40, 0.0425, -28, c.taxiLine))
  pieces.push(box(90, 0.005, 0.15, -5, 0.0425, -3, c.taxiLine))
  // Hangar and tower.
  pieces.push(box(40, 12, 25, -50, 6, -34, c.hangar))
  pieces.push(box(30, 9, 0.3, -50, 4.5, -21.4, c.hangarDoor))
  // A 2 m × 2 m chequered mat of 10 cm squares in front of the person.
  pieces.push(box(2, 0.004, 2, 0, 0.042, 0.9, c.boardLight))
  for (let i = 0; i < 20; i++)
    for (let j = 0; j < 20; j++)
      if ((i + j) % 2 === 0)
        pieces.push(plate(0.1, 0.1, -0.95 + 0.1 * i, 0.0455, -0.05 + 0.1 * j, c.boardDark))
  return pieces
}

/** The curved landmarks: the tower and a parked aircraft. */
function landmarkPieces(): BufferGeometry[] {
  const c = WORLD_COLORS
  const pieces: BufferGeometry[] = []
  pieces.push(piece(new CylinderGeometry(2.5, 3, 20, 16), c.tower, at(22, 10, -34)))
  pieces.push(piece(new CylinderGeometry(4, 3.5, 3, 16), c.towerCab, at(22, 21.5, -34)))
  // A parked aircraft (the shared model, z up, scaled to ~9.5 m), turned to the world's y up and baked in.
  const aircraft = createAircraft()
  const object = aircraft.object
  object.scale.setScalar(3.5)
  object.rotation.set(-Math.PI / 2, 0, 0.6)
  object.position.set(-7, LAYOUT.ground + 0.75, -15)
  object.updateMatrixWorld(true)
  object.traverse((node) => {
    const mesh = node as Mesh
    if (!mesh.isMesh) return
    pieces.push(piece(mesh.geometry.clone(), 'own', mesh.matrixWorld))
  })
  aircraft.dispose()
  return pieces
}

function rulerPieces(): BufferGeometry[] {
  const c = WORLD_COLORS
  const [rx, ry, rz] = LAYOUT.rulerCentre
  const pieces: BufferGeometry[] = []
  // A crate to rest on, then a 1 m ruler along x (the far-off coordinate) with ticks every centimetre.
  pieces.push(box(1.12, ry - LAYOUT.ground, 0.3, rx, LAYOUT.ground + (ry - LAYOUT.ground) / 2, rz, c.crate))
  pieces.push(box(1.04, 0.006, 0.06, rx, ry + 0.003, rz, c.ruler))
  for (let i = 0; i <= 100; i++) {
    const length = i % 10 === 0 ? 0.035 : i % 5 === 0 ? 0.022 : 0.012
    pieces.push(box(0.0015, 0.0012, length, rx - 0.5 + 0.01 * i, ry + 0.0066, rz - 0.03 + length / 2, c.tick))
  }
  return pieces
}

function markerPieces(): BufferGeometry[] {
  const c = WORLD_COLORS
  const g = LAYOUT.ground
  return [
    // Legs, a hi-vis body with a reflective stripe, a head: 1.78 m tall.
    box(0.13, 0.8, 0.16, -0.08, g + 0.4, 0, c.legs),
    box(0.13, 0.8, 0.16, 0.08, g + 0.4, 0, c.legs),
    piece(new CapsuleGeometry(0.2, 0.35, 6, 20), c.person, at(0, g + 1.12, 0)),
    piece(new CylinderGeometry(0.205, 0.205, 0.06, 20, 1, true), c.stripe, at(0, g + 1.1, 0)),
    piece(new SphereGeometry(0.12, 20, 14), c.head, at(0, g + 1.64, 0)),
  ]
}

/** The airport, lit by `lights` (the stage's): they light the baked parts' vertex colours once, here. */
export function createAirport(lights: BakedLights): Airport {
  const group = new Group()
  group.name = 'airport'
  const lit = new MeshLambertMaterial({ vertexColors: true })
  const baked = new PrelitMaterial()
  const part = (pieces: BufferGeometry[], bake = false): WorldPart => {
    const geometry = merge(pieces)
    if (bake) {
      toOutputColors(bakeLambert(geometry, lights))
      geometry.deleteAttribute('normal') // PrelitMaterial does not read it
    }
    const positions = geometry.getAttribute('position') as BufferAttribute
    const local = new Float32Array(positions.array as Float32Array)
    const mesh = new Mesh(geometry, bake ? baked : lit)
    mesh.matrixAutoUpdate = true
    group.add(mesh)
    return { mesh, local }
  }
  const terrain = part(terrainPieces(), true)
  const landmarks = part(landmarkPieces())
  const ruler = part(rulerPieces(), true)
  const marker = part(markerPieces())
  const parts = [terrain, landmarks, ruler, marker]
  return {
    group,
    terrain,
    landmarks,
    ruler,
    marker,
    place(origin, localOrigin) {
      const o = [origin.x, origin.y, origin.z]
      for (const { mesh, local } of parts) {
        const attribute = mesh.geometry.getAttribute('position') as BufferAttribute
        writeVertexBuffer(attribute.array as Float32Array, local, o, localOrigin)
        attribute.needsUpdate = true
        mesh.geometry.computeBoundingSphere()
        if (localOrigin) mesh.position.copy(origin)
        else mesh.position.set(0, 0, 0)
        mesh.updateMatrixWorld()
      }
    },
    dispose() {
      disposeObject(group)
    },
  }
}
