/** The routes in the lecture's order: the registry's own list (src/app/scene-order.ts). */
export { SCENE_ORDER as SCENE_IDS } from '../../src/app/scene-order'
