/**
 * The reference page for `npm run bench`: the smallest honest three.js page (one lit, spinning
 * cube, like the three.js manual's first example), built with the same vite in the same run.
 * It marks its first frame as the app does (performance.mark('first-frame')) and exposes the same hooks the
 * app's test build has, so both are measured the same way.
 */
import {
  BoxGeometry,
  DirectionalLight,
  Mesh,
  MeshPhongMaterial,
  PerspectiveCamera,
  Scene,
  WebGLRenderer,
} from 'three'

const renderer = new WebGLRenderer({ antialias: true })
renderer.setPixelRatio(Math.min(window.devicePixelRatio, 2))
renderer.setSize(window.innerWidth, window.innerHeight)
document.body.appendChild(renderer.domElement)
const camera = new PerspectiveCamera(75, window.innerWidth / window.innerHeight, 0.1, 10)
camera.position.z = 2
const scene = new Scene()
const light = new DirectionalLight(0xffffff, 3)
light.position.set(-1, 2, 4)
scene.add(light)
const cube = new Mesh(new BoxGeometry(1, 1, 1), new MeshPhongMaterial({ color: 0x44aa88 }))
scene.add(cube)

let frames = 0
let firstFrameAt = 0
function renderNow(): void {
  cube.rotation.x += 0.01
  cube.rotation.y += 0.01
  renderer.render(scene, camera)
  if (frames++ === 0) {
    firstFrameAt = performance.now()
    performance.mark('first-frame', { startTime: firstFrameAt }) // as the app marks its first frame
  }
}
renderNow()

Object.assign(window, {
  animationLab: {
    renderNow,
    framesRendered: () => frames,
    viewsDrawn: () => 1,
    firstFrameAt: () => firstFrameAt,
    gl: () => renderer.getContext(),
  },
})
