/** The first-frame gate lives in the render layer (src/render/after-first-frame.ts). */
export { afterFirstFrame } from '../render/after-first-frame'
