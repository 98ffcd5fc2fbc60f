/**
 * The matrix drawn in 3D: the unit cube [0, 1]³ it transforms (solid, with the input M as a grey frame), and its
 * columns and rows as arrows. Columns are the images of the axes (M e₁, M e₂, M e₃), so they run along the cube's
 * edges and take the axis colours; rows take a second colour family (violet, magenta, brown).
 *
 * The cube's vertices are transformed here, on the CPU, rather than through a Matrix4 on the object: three.js flips
 * the face winding for a negative determinant, which would hide what we want to show. Transformed by a mirror
 * (det < 0) the triangles turn their backs to the camera, so the cube is seen inside out.
 */
import {
  BufferAttribute,
  BufferGeometry,
  ConeGeometry,
  CylinderGeometry,
  FrontSide,
  Group,
  LineBasicMaterial,
  LineSegments,
  Mesh,
  MeshLambertMaterial,
  MeshBasicMaterial,
  Quaternion,
  Vector3,
  type Sprite,
} from 'three'
import { disposeObject } from '../../render/dispose'
import type { SharedRenderer } from '../../render/renderer'
import {
  AXIS_COLORS,
  createAxes,
  createLabel,
  createStage,
  withVertexColor,
  type Stage,
} from '../../render/stage'
import type { Derived } from './model'
import type { OrthonormalizationState } from './state'

const ROW_COLORS = [0x7b2fa8, 0xc2187a, 0x8a5a00] as const
const ROW_CSS = ['#6a1f96', '#a3135f', '#744b00'] as const
const COLUMN_COLORS = [AXIS_COLORS.x, AXIS_COLORS.y, AXIS_COLORS.z] as const
const COLUMN_CSS = ['#b01e1e', '#167a2c', '#1a4f9e'] as const

/** The cube's 6 faces as quads of corner indices, counter-clockwise seen from outside (right-handed). */
const FACES: readonly [number, number, number, number][] = [
  [1, 3, 7, 5], // x = 1
  [0, 4, 6, 2], // x = 0
  [2, 6, 7, 3], // y = 1
  [0, 1, 5, 4], // y = 0
  [4, 5, 7, 6], // z = 1
  [0, 2, 3, 1], // z = 0
]
/** Face tints: the +x, +y, +z faces carry the axis colours; the faces through the origin are pale. */
const FACE_COLORS: readonly [number, number, number][] = [
  [0.93, 0.55, 0.55],
  [0.93, 0.88, 0.86],
  [0.55, 0.85, 0.6],
  [0.86, 0.93, 0.87],
  [0.55, 0.68, 0.93],
  [0.86, 0.89, 0.95],
]
/** Corner i of [0, 1]³: bit 0 → x, bit 1 → y, bit 2 → z. */
const CORNERS: readonly number[] = Array.from({ length: 8 }, (_, i) => [
  i & 1,
  (i >> 1) & 1,
  (i >> 2) & 1,
]).flat()
const EDGES: readonly [number, number][] = [
  [0, 1], [2, 3], [4, 5], [6, 7],
  [0, 2], [1, 3], [4, 6], [5, 7],
  [0, 4], [1, 5], [2, 6], [3, 7],
] // prettier-ignore

const _corners = new Float64Array(24)
const _direction = new Vector3()
const _up = new Vector3(0, 1, 0)
const _turn = new Quaternion()

/** Shaft and head radii (scene units): thick enough to read from the back of a lecture hall (GL lines are 1 px). */
const SHAFT_RADIUS = 0.022
const HEAD_RADIUS = 0.06
const HEAD_LENGTH = 0.16

/** An arrow made of meshes, along +y with unit length until `placeArrow` turns and stretches it. */
interface ThickArrow {
  group: Group
  shaft: Mesh
  head: Mesh
}

function transformCorners(m: ArrayLike<number>): Float64Array {
  for (let i = 0; i < 8; i++) {
    const x = CORNERS[3 * i], y = CORNERS[3 * i + 1], z = CORNERS[3 * i + 2] // prettier-ignore
    _corners[3 * i] = m[0] * x + m[1] * y + m[2] * z
    _corners[3 * i + 1] = m[3] * x + m[4] * y + m[5] * z
    _corners[3 * i + 2] = m[6] * x + m[7] * y + m[8] * z
  }
  return _corners
}

interface MatrixView {
  /** Draws `shown` as the solid cube with arrows, `input` as the grey frame. */
  update(
    shown: ArrayLike<number>,
    input: ArrayLike<number>,
    flags: { rows: boolean; columns: boolean; input: boolean },
  ): void
  dispose(): void
}

function createMatrixView(stage: Stage, rowNames: string[], columnNames: string[]): MatrixView {
  const root = new Group()
  stage.scene.add(root)
  const axes = createAxes(1.6)
  axes.traverse((node) => {
    const material = (node as Mesh).material as MeshBasicMaterial | undefined
    if (material && 'opacity' in material) {
      material.transparent = true
      material.opacity = 0.35
    }
  })
  root.add(axes)

  // Solid cube: 6 faces × 2 triangles, non-indexed so each face has its own flat normal and colour.
  const cubeGeometry = new BufferGeometry()
  const positions = new Float32Array(36 * 3)
  const normals = new Float32Array(36 * 3)
  const colors = new Float32Array(36 * 3)
  FACES.forEach((_, f) => {
    for (let k = 0; k < 6; k++) colors.set(FACE_COLORS[f], (6 * f + k) * 3)
  })
  cubeGeometry.setAttribute('position', new BufferAttribute(positions, 3))
  cubeGeometry.setAttribute('normal', new BufferAttribute(normals, 3))
  cubeGeometry.setAttribute('color', new BufferAttribute(colors, 3))
  const cube = new Mesh(cubeGeometry, new MeshLambertMaterial({ vertexColors: true, side: FrontSide }))
  root.add(cube)

  const edgePositions = () => new Float32Array(EDGES.length * 6)
  const outlineGeometry = new BufferGeometry()
  outlineGeometry.setAttribute('position', new BufferAttribute(edgePositions(), 3))
  const outline = new LineSegments(outlineGeometry, new LineBasicMaterial({ color: 0x1b1f24 }))
  root.add(outline)
  const ghostGeometry = new BufferGeometry()
  ghostGeometry.setAttribute('position', new BufferAttribute(edgePositions(), 3))
  const ghost = new LineSegments(
    ghostGeometry,
    new LineBasicMaterial({ color: 0x6b7280, transparent: true, opacity: 0.8 }),
  )
  root.add(ghost)

  // One shaft and one head geometry for all six arrows, with their base at the origin, along +y. White vertex
  // colours put them in the cube's lit program (vertexColors): one program fewer to compile before the first frame.
  const shaftGeometry = withVertexColor(new CylinderGeometry(1, 1, 1, 12).translate(0, 0.5, 0))
  const headGeometry = withVertexColor(new ConeGeometry(1, 1, 18).translate(0, 0.5, 0))
  const arrow = (color: number): ThickArrow => {
    const material = new MeshLambertMaterial({ color, vertexColors: true })
    const shaft = new Mesh(shaftGeometry, material)
    const head = new Mesh(headGeometry, material)
    const group = new Group()
    group.add(shaft, head)
    return { group, shaft, head }
  }
  const columnArrows = COLUMN_COLORS.map((c) => arrow(c))
  const rowArrows = ROW_COLORS.map((c) => arrow(c))
  const columnLabels: Sprite[] = columnNames.map((name, i) => createLabel(name, COLUMN_CSS[i], 0.26))
  const rowLabels: Sprite[] = rowNames.map((name, i) => createLabel(name, ROW_CSS[i], 0.26))
  root.add(
    ...columnArrows.map((a) => a.group),
    ...rowArrows.map((a) => a.group),
    ...columnLabels,
    ...rowLabels,
  )

  const writeEdges = (geometry: BufferGeometry, corners: Float64Array): void => {
    const attribute = geometry.getAttribute('position') as BufferAttribute
    const out = attribute.array as Float32Array
    EDGES.forEach(([a, b], e) => {
      for (let k = 0; k < 3; k++) {
        out[6 * e + k] = corners[3 * a + k]
        out[6 * e + 3 + k] = corners[3 * b + k]
      }
    })
    attribute.needsUpdate = true
    geometry.computeBoundingSphere()
  }

  const placeArrow = (
    arrow: ThickArrow,
    label: Sprite,
    x: number,
    y: number,
    z: number,
    visible: boolean,
  ): void => {
    const length = Math.hypot(x, y, z)
    arrow.group.visible = visible && length > 1e-9
    label.visible = arrow.group.visible
    if (!arrow.group.visible) return
    _direction.set(x / length, y / length, z / length)
    arrow.group.quaternion.copy(_turn.setFromUnitVectors(_up, _direction))
    const head = Math.min(HEAD_LENGTH, 0.45 * length)
    arrow.shaft.scale.set(SHAFT_RADIUS, length - head, SHAFT_RADIUS)
    arrow.head.position.set(0, length - head, 0)
    arrow.head.scale.set(HEAD_RADIUS, head, HEAD_RADIUS)
    label.position.copy(_direction).multiplyScalar(length + 0.15)
  }

  return {
    update(shown, input, flags) {
      const corners = transformCorners(shown)
      FACES.forEach((face, f) => {
        // Two triangles (a, b, c) and (a, c, d); the normal from the winding, so a mirror turns it inward too.
        const [a, b, c, d] = face
        const order = [a, b, c, a, c, d]
        const ux = corners[3 * b] - corners[3 * a], uy = corners[3 * b + 1] - corners[3 * a + 1], uz = corners[3 * b + 2] - corners[3 * a + 2] // prettier-ignore
        const vx = corners[3 * d] - corners[3 * a], vy = corners[3 * d + 1] - corners[3 * a + 1], vz = corners[3 * d + 2] - corners[3 * a + 2] // prettier-ignore
        let nx = uy * vz - uz * vy, ny = uz * vx - ux * vz, nz = ux * vy - uy * vx // prettier-ignore
        const n = Math.hypot(nx, ny, nz) || 1
        nx /= n
        ny /= n
        nz /= n
        for (let k = 0; k < 6; k++) {
          const o = (6 * f + k) * 3
          positions[o] = corners[3 * order[k]]
          positions[o + 1] = corners[3 * order[k] + 1]
          positions[o + 2] = corners[3 * order[k] + 2]
          normals[o] = nx
          normals[o + 1] = ny
          normals[o + 2] = nz
        }
      })
      cubeGeometry.getAttribute('position').needsUpdate = true
      cubeGeometry.getAttribute('normal').needsUpdate = true
      cubeGeometry.computeBoundingSphere()
      writeEdges(outlineGeometry, corners)
      for (let j = 0; j < 3; j++)
        placeArrow(columnArrows[j], columnLabels[j], shown[j], shown[3 + j], shown[6 + j], flags.columns)
      for (let i = 0; i < 3; i++)
        placeArrow(rowArrows[i], rowLabels[i], shown[3 * i], shown[3 * i + 1], shown[3 * i + 2], flags.rows)
      ghost.visible = flags.input
      writeEdges(ghostGeometry, transformCorners(input))
    },
    dispose() {
      disposeObject(root)
    },
  }
}

/**
 * The cube of any rotation lies in the sphere of radius √3 about the origin, and the axes reach 1.6: the camera frames
 * this sphere (about a target a little above the origin) for any aspect ratio.
 */
const FIT_RADIUS = 1.75

export interface OrthoView {
  /** Draws the matrix of the current step, and M as the grey frame. */
  update(state: OrthonormalizationState, derived: Derived): void
  dispose(): void
}

export function createOrthoView(
  renderer: SharedRenderer,
  element: HTMLElement,
  rowNames: string[],
  columnNames: string[],
): OrthoView {
  const stage = createStage(renderer, element, {
    blendOpaque: true,
    cameraPosition: [2.5, 2.2, 3.25],
    target: [0, 0.3, 0],
    fitRadius: FIT_RADIUS,
  })
  const matrixView = createMatrixView(stage, rowNames, columnNames)
  return {
    update(state, derived) {
      matrixView.update(derived.shown, derived.m, {
        rows: state.showRows,
        columns: state.showColumns,
        input: state.showInput,
      })
      stage.requestRender()
    },
    dispose() {
      matrixView.dispose()
      stage.dispose()
    },
  }
}
