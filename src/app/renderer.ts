/** The shared renderer lives in the render layer (src/render/renderer.ts); scenes may keep importing it from here. */
export * from '../render/renderer'
