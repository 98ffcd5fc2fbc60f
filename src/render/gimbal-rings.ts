/**
 * A physical gimbal (zawieszenie Cardana): three nested rings that carry an object, for any of the
 * 12 axis orders, fixed or Euler angles. Each ring turns about its own axis, on two pins held by
 * its parent ring (the outer ring's pins sit in a fixed stand), and is coloured by that axis
 * (x red, y green, z blue: AXIS_COLORS).
 *
 * Which ring turns about which axis (the nesting). The math core writes every (order, kind) as one
 * product R = R_I(A)·R_J(B)·R_K(C) of rotations about the coordinate axes I, J, K (src/math/angles.ts):
 * - fixed angles, order 1-2-3 with angles (a, b, c): R = R3(c)·R2(b)·R1(a), so I = 3, J = 2, K = 1 and
 *   (A, B, C) = (c, b, a);
 * - Euler angles, order 1-2-3: R = R1(a)·R2(b)·R3(c), so I = 1, J = 2, K = 3 and (A, B, C) = (a, b, c).
 * A chain of nested frames multiplies from the outside in: the outer ring turns about I in the world
 * (R_I(A)); the middle ring turns about J in the outer ring's frame, which gives R_I(A)·R_J(B); the inner
 * ring turns about K in the middle ring's frame, which gives R_I(A)·R_J(B)·R_K(C), and the object sits in
 * the inner ring. So:
 * - fixed angles: the OUTER ring turns about the LAST applied global axis (3, by the third angle) and the
 *   inner ring about the first (1, by the first angle): the first rotation is applied innermost, and each
 *   later rotation about a global axis turns everything applied before it;
 * - Euler angles: the outer ring turns about the FIRST axis (by the first angle), the inner ring about the
 *   last: each local rotation happens inside the frame the previous ones turned.
 * The middle ring always carries the middle angle. E.g. fixed x-y-z: outer z (γ, yaw), middle y (β),
 * inner x (α, roll); Euler x-y-z: outer x (α), middle y (β), inner z (γ).
 *
 * Where each ring lies. A ring holds its own pins (along its axis) and its child's pins (along the child's
 * axis), so it lies in the plane of the two axes: the outer ring in span(e_I, e_J), the middle ring in
 * span(e_J, e_K) (proper orders, K = I: span(e_J, e_I)); the inner ring holds only its own pins, and it is
 * set perpendicular to the middle ring: its normal is e_K × (e_J × e_K) = e_J.
 *
 * Gimbal lock (blokada przegubu). The middle ring's plane, seen in the outer ring's frame, is
 * span(e_J, R_J(B)·e_K). At the lock, B = ±90° (Tait–Bryan) or B = 0°/180° (proper), R_J(B)·e_K = ±e_I, so
 * the middle ring lies in the outer ring's plane span(e_J, e_I): the two rings are coplanar, the inner axis
 * lines up with the outer axis, and the outer and inner angles turn the object about the same axis.
 */
import {
  BackSide,
  type BufferGeometry,
  CylinderGeometry,
  Group,
  Matrix4,
  Mesh,
  MeshBasicMaterial,
  MeshLambertMaterial,
  Quaternion,
  SphereGeometry,
  TorusGeometry,
  Vector3,
  type Object3D,
} from 'three'
import type { AngleKind, Order } from '../math'
import { disposeObject } from './dispose'
import { mergeIndexed } from './merge'
import { AXIS_COLORS, withVertexColor } from './stage'

const AXIS_NAMES = ['x', 'y', 'z'] as const
const AXIS_INDEX: Record<string, number> = { x: 0, y: 1, z: 2 }
const UNIT_AXES: readonly (readonly [number, number, number])[] = [
  [1, 0, 0],
  [0, 1, 0],
  [0, 0, 1],
]

/** Outer → inner: which axis each ring turns about, which angle drives it, and how it lies. */
export interface GimbalNesting {
  /** Axis index (0 = x, 1 = y, 2 = z) each ring turns about, in its parent's frame, outer → inner. */
  readonly axes: readonly [number, number, number]
  /** Which of the angles (a, b, c), as written for the order, drives each ring, outer → inner. */
  readonly angleIndex: readonly [number, number, number]
  /** Each ring's plane normal in its own frame (unit, outer → inner). */
  readonly normals: readonly (readonly [number, number, number])[]
}

function cross(a: readonly number[], b: readonly number[]): [number, number, number] {
  return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]
}

/** The nesting of the rings for an order and kind (see the module docs). Pure: no three.js objects. */
export function gimbalNesting(order: Order, kind: AngleKind): GimbalNesting {
  const letters = [...order].map((letter) => AXIS_INDEX[letter])
  if (
    letters.length !== 3 ||
    letters.some((i) => i === undefined) ||
    (kind !== 'fixed' && kind !== 'euler')
  ) {
    throw new RangeError(`gimbalNesting: unknown order '${String(order)}' or kind '${String(kind)}'`)
  }
  const fixed = kind === 'fixed'
  const axes = (fixed ? [letters[2], letters[1], letters[0]] : letters) as [number, number, number]
  const angleIndex: [number, number, number] = fixed ? [2, 1, 0] : [0, 1, 2]
  const [I, J, K] = axes.map((i) => UNIT_AXES[i])
  const outerNormal = cross(I, J)
  const middleNormal = cross(J, K) // proper orders: K = I
  const innerNormal: [number, number, number] = [...J] as [number, number, number]
  return { axes, angleIndex, normals: [outerNormal, middleNormal, innerNormal] }
}

export interface GimbalRingsOptions {
  /** Ring radii, outer → inner. The default fits the aircraft (about 2.7 long) inside the inner ring. */
  radii?: readonly [number, number, number]
  /** Tube radius of the rings. */
  tube?: number
}

export interface GimbalRings {
  /** Add this to the scene. */
  readonly object: Group
  /** The inner ring's frame: add the carried object (the aircraft) here. */
  readonly mount: Group
  readonly nesting: GimbalNesting
  /** Rebuilds the rings for another order or kind (keeps the mounted object). */
  setNesting(order: Order, kind: AngleKind): void
  /** Turns the rings to the angles (a, b, c) in radians, as written for the order. */
  setAngles(abc: ArrayLike<number>): void
  /**
   * 0…1: how strongly to mark the lock (amber halos on the outer and middle rings; the outer and inner axes,
   * which line up at the lock, thicken and glow).
   * 0 switches the marking off.
   */
  setLockHighlight(amount: number): void
  /** The world direction of ring `index`'s axis (0 outer, 1 middle, 2 inner). */
  axisWorld(index: number, target?: Vector3): Vector3
  dispose(): void
}

/** The lock highlight colour: amber reads on the light stage and differs from all three axis colours. */
const LOCK_GLOW = 0xffa000
const STAND_COLOR = 0x6b7280
/**
 * The tori's tessellation. A ring 2.25 in radius split into 64 chords is off the circle by at most
 * r·(1 − cos(π/64)) = 0.0027 units, under half a pixel even when the gimbal fills a 1080-pixel-high view; the tube
 * (0.055 in radius, a few pixels thick) is shaded smooth, so 8 sides read as round.
 */
const RING_SEGMENTS = 64
const RING_TUBE_SEGMENTS = 8

const scratchQuaternion = /*@__PURE__*/ new Quaternion()
const scratchVector = /*@__PURE__*/ new Vector3()
const Y_UP = /*@__PURE__*/ new Vector3(0, 1, 0)
const Z_UP = /*@__PURE__*/ new Vector3(0, 0, 1)

/** Orients a three.js primitive built along +y (cylinder) or with normal +z (torus) onto `direction`. */
function orient(object: Object3D, from: Vector3, direction: readonly number[]): void {
  object.quaternion.setFromUnitVectors(
    from,
    scratchVector.set(direction[0], direction[1], direction[2]).normalize(),
  )
}

const placeMatrix = /*@__PURE__*/ new Matrix4()
const placeQuaternion = /*@__PURE__*/ new Quaternion()
const ONE = /*@__PURE__*/ new Vector3(1, 1, 1)
/**
 * A geometry turned from `from` onto `direction` (as orient turns an object; none where `from` is null) and moved
 * `distance` along `direction`: the part as a mesh placed so would draw it, with the placement in its vertices.
 */
function placed<T extends BufferGeometry>(
  geometry: T,
  from: Vector3 | null,
  direction: readonly number[],
  distance: number,
): T {
  const unit = scratchVector.set(direction[0], direction[1], direction[2]).normalize()
  if (from) placeQuaternion.setFromUnitVectors(from, unit)
  else placeQuaternion.identity()
  placeMatrix.compose(unit.multiplyScalar(distance), placeQuaternion, ONE)
  return geometry.applyMatrix4(placeMatrix)
}

export function createGimbalRings(
  order: Order,
  kind: AngleKind,
  options: GimbalRingsOptions = {},
): GimbalRings {
  const radii = options.radii ?? [2.25, 1.95, 1.65]
  const tube = options.tube ?? 0.055
  const object = new Group()
  object.name = 'gimbal'
  const frames = [new Group(), new Group(), new Group()]
  frames[0].name = 'gimbal-outer'
  frames[1].name = 'gimbal-middle'
  frames[2].name = 'gimbal-inner'
  object.add(frames[0])
  frames[0].add(frames[1])
  frames[1].add(frames[2])
  const mount = new Group()
  mount.name = 'gimbal-mount'
  frames[2].add(mount)

  /** Meshes that belong to the current nesting (rebuilt by setNesting). */
  let parts: Object3D[] = []
  /** The halos of the outer and middle rings, the two that become coplanar at the lock. */
  let halos: Mesh[] = []
  let axisLines: Mesh[] = []
  let nesting = gimbalNesting(order, kind)
  let angles = [0, 0, 0]

  const build = (): void => {
    for (const part of parts) disposeObject(part)
    parts = []
    halos = []
    axisLines = []
    nesting.axes.forEach((axisIndex, ring) => {
      const axis = UNIT_AXES[axisIndex]
      const color = AXIS_COLORS[AXIS_NAMES[axisIndex]]
      // vertexColors (white) on every lit part: one program with the aircraft's (see withVertexColor).
      const material = new MeshLambertMaterial({
        color,
        vertexColors: true,
      })
      const torus = new Mesh(
        withVertexColor(new TorusGeometry(radii[ring], tube, RING_TUBE_SEGMENTS, RING_SEGMENTS)),
        material,
      )
      torus.name = `ring-${AXIS_NAMES[axisIndex]}`
      orient(torus, Z_UP, nesting.normals[ring])
      if (ring < 2) {
        // An amber outline marks the lock: the back faces of a thicker torus show only around the ring's edges,
        // so the ring keeps its axis colour (the classic inverted-hull outline).
        const halo = new Mesh(
          new TorusGeometry(radii[ring], tube * 2.3, RING_TUBE_SEGMENTS, RING_SEGMENTS),
          new MeshBasicMaterial({
            color: LOCK_GLOW,
            transparent: true,
            opacity: 0,
            depthWrite: false,
            side: BackSide,
          }),
        )
        halo.name = 'lock-halo'
        halo.visible = false
        torus.add(halo)
        halos.push(halo)
      }
      // The pins along the ring's own axis, reaching out to the parent ring (or to the stand).
      const outerRadius = ring === 0 ? radii[0] + 0.4 : radii[ring - 1]
      const pinLength = outerRadius - radii[ring] + 2 * tube
      // Both pins in one mesh (one draw call instead of two), each placed in the ring's frame.
      const pinCentre = (radii[ring] + outerRadius) / 2
      const pins = [1, -1].map((sign) =>
        placed(
          withVertexColor(new CylinderGeometry(tube * 0.75, tube * 0.75, pinLength, 10)),
          Y_UP,
          axis,
          sign * pinCentre,
        ),
      )
      const pin = new Mesh(mergeIndexed(pins), new MeshLambertMaterial({ color, vertexColors: true }))
      for (const piece of pins) piece.dispose()
      torus.add(pin)
      // The axis as a thin line through the centre: at the lock the outer and the inner lines coincide.
      const lineLength = 2 * (radii[0] + 0.75)
      const line = new Mesh(
        withVertexColor(new CylinderGeometry(0.014, 0.014, lineLength, 6)),
        new MeshLambertMaterial({
          color,
          vertexColors: true,
          transparent: true,
          opacity: 0.55,
          emissive: LOCK_GLOW,
          emissiveIntensity: 0,
        }),
      )
      line.name = `axis-${AXIS_NAMES[axisIndex]}`
      orient(line, Y_UP, axis)
      axisLines.push(line)
      // Ring meshes live in their ring's frame; the frame turns about the axis (setAngles).
      frames[ring].add(torus, line)
      parts.push(torus, line)
    })
    // The fixed stand: two grey bearings holding the outer ring's pins.
    const outerAxis = UNIT_AXES[nesting.axes[0]]
    // Both in one mesh: one draw call.
    const bearings = [1, -1].map((sign) =>
      placed(
        withVertexColor(new SphereGeometry(tube * 2.4, 14, 10)),
        null,
        outerAxis,
        sign * (radii[0] + 0.4 + tube),
      ),
    )
    const stand = new Mesh(
      mergeIndexed(bearings),
      new MeshLambertMaterial({ color: STAND_COLOR, vertexColors: true }),
    )
    for (const piece of bearings) piece.dispose()
    stand.name = 'stand'
    object.add(stand)
    parts.push(stand)
  }

  const applyAngles = (): void => {
    nesting.axes.forEach((axisIndex, ring) => {
      const axis = UNIT_AXES[axisIndex]
      frames[ring].quaternion.setFromAxisAngle(
        scratchVector.set(axis[0], axis[1], axis[2]),
        angles[nesting.angleIndex[ring]],
      )
    })
    object.updateMatrixWorld(true)
  }

  build()
  applyAngles()

  return {
    object,
    mount,
    get nesting() {
      return nesting
    },
    setNesting(nextOrder, nextKind) {
      nesting = gimbalNesting(nextOrder, nextKind)
      build()
      applyAngles()
    },
    setAngles(abc) {
      angles = [abc[0], abc[1], abc[2]]
      applyAngles()
    },
    setLockHighlight(amount) {
      const glow = Math.min(1, Math.max(0, amount))
      for (const halo of halos) {
        halo.visible = glow > 0
        ;(halo.material as MeshBasicMaterial).opacity = 0.85 * glow
      }
      ;[axisLines[0], axisLines[2]].forEach((line) => {
        const material = line.material as MeshLambertMaterial
        material.emissiveIntensity = 0.8 * glow
        material.opacity = 0.55 + 0.45 * glow
        const thickness = 1 + 2.5 * glow
        line.scale.set(thickness, 1, thickness)
      })
    },
    axisWorld(index, target = new Vector3()) {
      const axis = UNIT_AXES[nesting.axes[index]]
      const parent = index === 0 ? object : frames[index - 1]
      parent.getWorldQuaternion(scratchQuaternion)
      return target.set(axis[0], axis[1], axis[2]).applyQuaternion(scratchQuaternion)
    },
    dispose() {
      disposeObject(object)
      parts = []
    },
  }
}
