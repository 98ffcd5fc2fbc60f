/**
 * The scale scene's 3D view: the airport (world.ts) at distance D from the world origin, the camera a few metres
 * from the person, its slow drift, and the measurement of the person's vertex error on the matrices three.js is
 * about to upload.
 *
 * THE FAULT: with world coordinates the Float32Array vertex buffers hold D + local, and the camera sits at world
 * position D + ε, so the float32 model-view matrix carries a large translation too. THE REMEDY (a local data set
 * with its own origin): the buffers hold airport-relative coordinates and the offset D is applied in float64 on the
 * CPU (three.js's model-view product).
 */
import { Matrix4, Vector3 } from 'three'
import type { SharedRenderer } from '../../render/renderer'
import { lightsOf } from '../../render/bake-lambert'
import { createStage } from '../../render/stage'
import { largestCoordinate, vertexError } from './model'
import type { ScaleState } from './state'
import { LAYOUT, createAirport } from './world'

const SKY = 0xbcd7ef
/** Drift: a slow sideways sway of the camera (metres, radians per second): ~20 cm/s, well below a walk. */
const DRIFT_AMPLITUDE = 0.4
const DRIFT_RATE = 0.5

const _modelView = new Matrix4()

export interface ScaleView {
  /** Rewrites the vertex buffers for the state's D and mode; the camera keeps its place relative to the airport. */
  update(state: Readonly<ScaleState>): void
  /** Moves the camera along its drift by `delta` seconds. */
  drift(delta: number): void
  /** The camera back where it starts. */
  resetCamera(): void
  /** The person's largest vertex error in camera space with float32 GPU arithmetic (metres). */
  measure(): number
  /** The largest number in the person's vertex buffer. */
  largestBufferCoordinate(): number
  cameraDistanceToMarker(): number
  /** Called before every draw (the readouts follow the picture). */
  onBeforeRender(callback: () => void): void
  requestRender(): void
  dispose(): void
}

export function createScaleView(renderer: SharedRenderer, element: HTMLElement): ScaleView {
  const stage = createStage(renderer, element, { background: SKY, fov: 50 })
  const camera = stage.camera
  camera.near = 0.1 // depth precision for 1 cm decals at 150 m
  camera.far = 6000
  camera.updateProjectionMatrix()
  const airport = createAirport(lightsOf(stage.scene.children))
  stage.scene.add(airport.group)

  const origin = new Vector3(Number.NaN, 0, 0)
  /** The same origin as numbers, for the measurement (no array per frame). */
  const originArray = new Float64Array(3)
  const offset = new Vector3()
  const nextOffset = new Vector3()
  let driftTime = 0

  const placeCamera = (): void => {
    camera.position.set(...LAYOUT.camera).add(origin)
    stage.controls?.target.set(...LAYOUT.target).add(origin)
    offset.set(0, 0, 0)
    stage.controls?.update()
  }

  const measure = (): number => {
    camera.updateMatrixWorld()
    const marker = airport.marker.mesh
    marker.updateMatrixWorld()
    _modelView.multiplyMatrices(camera.matrixWorldInverse, marker.matrixWorld)
    const buffer = marker.geometry.getAttribute('position').array as Float32Array
    return vertexError(
      buffer,
      airport.marker.local,
      originArray,
      _modelView.elements,
      camera.matrixWorldInverse.elements,
    )
  }

  return {
    update(state) {
      const previous = origin.clone()
      origin.set(state.distance, 0, 0)
      origin.toArray(originArray)
      if (Number.isNaN(previous.x)) placeCamera()
      else {
        camera.position.sub(previous).add(origin)
        stage.controls?.target.sub(previous).add(origin)
        stage.controls?.update()
      }
      airport.place(origin, state.localOrigin)
      stage.requestRender()
    },
    drift(delta) {
      driftTime += delta
      nextOffset.set(
        DRIFT_AMPLITUDE * Math.sin(DRIFT_RATE * driftTime),
        0.05 * Math.sin(0.8 * DRIFT_RATE * driftTime),
        0,
      )
      camera.position.sub(offset).add(nextOffset)
      stage.controls?.target.sub(offset).add(nextOffset)
      offset.copy(nextOffset)
    },
    resetCamera() {
      placeCamera()
      stage.requestRender()
    },
    measure,
    largestBufferCoordinate: () =>
      largestCoordinate(airport.marker.mesh.geometry.getAttribute('position').array),
    cameraDistanceToMarker: () => camera.position.distanceTo(origin),
    onBeforeRender(callback) {
      stage.view.beforeRender = callback
    },
    requestRender: () => stage.requestRender(),
    dispose() {
      stage.dispose()
      airport.dispose()
    },
  }
}
