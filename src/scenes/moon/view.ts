/**
 * One method's 3D view: the earth at the origin, the exact orbit, the exact moon as a grey wire sphere, and the
 * method's moon as a shaded mesh whose vertices are the simulation's points (optionally with the errors magnified).
 */
import {
  BufferAttribute,
  BufferGeometry,
  Color,
  LineBasicMaterial,
  LineLoop,
  LineSegments,
  Mesh,
  MeshLambertMaterial,
  SphereGeometry,
} from 'three'
import type { SharedRenderer } from '../../render/renderer'
import { createStage, type Stage } from '../../render/stage'
import { sphereGrid } from '../../render/sphere-grid'
import type { MoonMesh } from './mesh'
import { METHODS, type MethodId } from './settings'
import type { MoonSimulation } from './simulation'

const EARTH_RADIUS = 0.3
/** Beyond this distance from the origin (in r) a point is off the picture; the moon is hidden and the overlay says why. */
const MAX_DRAWN_DISTANCE = 50

interface MoonView {
  readonly stage: Stage
  /**
   * Shows `points` (the method's); with magnify > 1 their errors against exact = Ry(θ)·initial are drawn magnify
   * times larger (in distance from the axis, phase and height).
   * Returns false (and hides the moon) when a point is not finite or off the picture.
   */
  show(points: ArrayLike<number>, initial: ArrayLike<number>, theta: number, magnify: number): boolean
  dispose(): void
}

function createMoonView(
  renderer: SharedRenderer,
  element: HTMLElement,
  mesh: MoonMesh,
  color: string,
): MoonView {
  // From 50° above the orbit plane, at the distance where the whole orbit (radius r plus the moon) fits the view
  // for any aspect ratio, from frame 0: tall phone cells and wide lecture cells alike.
  const stage = createStage(renderer, element, {
    blendOpaque: true,
    cameraPosition: [0, 2.3, 1.93],
    target: [0, 0, 0],
    fov: 42,
    fitRadius: mesh.orbitRadius + mesh.moonRadius,
  })
  const { scene } = stage

  // 24 × 12: the earth is about 60 px across in a 1280 × 720 view and 90 px in the lecture's; a 24-gon outline of
  // that size strays from the circle by r(1 − cos 7.5°) < 0.4 px (32 × 16 drew 960 triangles for the same picture).
  const earth = new Mesh(
    new SphereGeometry(EARTH_RADIUS, 24, 12),
    new MeshLambertMaterial({ color: 0x4b5563 }),
  )
  scene.add(earth)

  const orbitPoints = new Float32Array(3 * 256)
  for (let i = 0; i < 256; i++) {
    const a = (2 * Math.PI * i) / 256
    orbitPoints[3 * i] = mesh.orbitRadius * Math.cos(a)
    orbitPoints[3 * i + 2] = -mesh.orbitRadius * Math.sin(a)
  }
  const orbitGeometry = new BufferGeometry()
  orbitGeometry.setAttribute('position', new BufferAttribute(orbitPoints, 3))
  scene.add(new LineLoop(orbitGeometry, new LineBasicMaterial({ color: 0x6b7280 })))

  const ghost = new LineSegments(
    sphereGrid(mesh.moonRadius, 18, 9),
    new LineBasicMaterial({ color: 0x6b7280, transparent: true, opacity: 0.55 }),
  )
  scene.add(ghost)

  const positions = new Float32Array(mesh.points.length)
  const geometry = new BufferGeometry()
  const positionAttribute = new BufferAttribute(positions, 3)
  geometry.setAttribute('position', positionAttribute)
  geometry.setIndex(new BufferAttribute(mesh.drawnTriangles, 1))
  const moon = new Mesh(geometry, new MeshLambertMaterial({ color: new Color(color) }))
  // Culling would need a bounding sphere of points that may be wild; the moon is always near the orbit or hidden.
  moon.frustumCulled = false
  scene.add(moon)

  return {
    stage,
    show(points, initial, theta, magnify) {
      const c = Math.cos(theta),
        s = Math.sin(theta)
      const r = mesh.orbitRadius
      ghost.position.set(c * r, 0, -s * r)
      let ok = true
      for (let i = 0; i < positions.length; i += 3) {
        let x = points[i],
          y = points[i + 1],
          z = points[i + 2]
        if (magnify !== 1) {
          // Magnify the error in cylindrical coordinates about the orbit's axis (y): distance from the axis, phase
          // and height each m times further from the exact point. A moon that lags stays on its orbit, m times
          // further behind; one that shrinks is drawn m times smaller (linear magnification would fling a lag
          // off along the tangent).
          const x0 = initial[i],
            y0 = initial[i + 1],
            z0 = initial[i + 2]
          const ex = c * x0 + s * z0,
            ez = -s * x0 + c * z0
          const exactRadius = Math.hypot(ex, ez),
            exactPhase = Math.atan2(ez, ex)
          let phase = Math.atan2(z, x) - exactPhase
          if (phase > Math.PI) phase -= 2 * Math.PI
          else if (phase < -Math.PI) phase += 2 * Math.PI
          const radius = exactRadius + magnify * (Math.hypot(x, z) - exactRadius)
          const drawnPhase = exactPhase + magnify * phase
          x = radius * Math.cos(drawnPhase)
          z = radius * Math.sin(drawnPhase)
          y = y0 + magnify * (y - y0)
        }
        if (!(Math.abs(x) + Math.abs(y) + Math.abs(z) < MAX_DRAWN_DISTANCE)) ok = false
        positions[i] = x
        positions[i + 1] = y
        positions[i + 2] = z
      }
      moon.visible = ok
      if (ok) {
        positionAttribute.needsUpdate = true
        geometry.computeVertexNormals()
      }
      stage.requestRender()
      return ok
    },
    dispose() {
      stage.dispose()
    },
  }
}

export interface MoonViews {
  readonly views: Readonly<Record<MethodId, MoonView>>
  /**
   * Shows the simulation's four methods at its frame (θ = the frame's exact angle); returns, per method, whether
   * its moon could be drawn (false: a point is not finite or off the picture).
   */
  show(sim: MoonSimulation, theta: number, magnify: number): Record<MethodId, boolean>
  dispose(): void
}

/** The four methods' views, with linked cameras: turning one view turns them all. */
export function createMoonViews(
  renderer: SharedRenderer,
  elements: Readonly<Record<MethodId, HTMLElement>>,
  mesh: MoonMesh,
  colors: Readonly<Record<MethodId, string>>,
): MoonViews {
  const views = {} as Record<MethodId, MoonView>
  for (const method of METHODS)
    views[method] = createMoonView(renderer, elements[method], mesh, colors[method])
  let syncing = false
  const unlink: (() => void)[] = []
  for (const method of METHODS) {
    const source = views[method].stage
    const onChange = (): void => {
      if (syncing) return
      syncing = true
      for (const other of METHODS) {
        const stage = views[other].stage
        if (stage === source) continue
        stage.camera.position.copy(source.camera.position)
        stage.camera.quaternion.copy(source.camera.quaternion)
        stage.controls?.target.copy(source.controls!.target)
        stage.controls?.update()
      }
      syncing = false
    }
    source.controls?.addEventListener('change', onChange)
    unlink.push(() => source.controls?.removeEventListener('change', onChange))
  }
  return {
    views,
    show(sim, theta, magnify) {
      const n = sim.initial.length
      const points: Record<MethodId, ArrayLike<number>> = {
        a: sim.pointsA,
        b: sim.pointsB(new Float64Array(n)),
        c: sim.pointsC(new Float64Array(n)),
        d: sim.pointsD(new Float32Array(n)),
      }
      const drawn = {} as Record<MethodId, boolean>
      for (const method of METHODS) {
        const initial = method === 'd' ? sim.initialFloat32 : sim.initial
        drawn[method] = views[method].show(points[method], initial, theta, magnify)
      }
      return drawn
    },
    dispose() {
      for (const off of unlink) off()
      for (const method of METHODS) views[method].dispose()
    },
  }
}
