/**
 * Removing a mesh frees nothing on the GPU (three.js manual, "Cleanup"): geometries,
 * materials and textures must be disposed. `disposeObject` walks a subtree and frees them;
 * `DisposeBag` collects everything else a scene sets up (listeners, observers, views,
 * animation loops) so that one call undoes it all.
 */
import type { Material, Object3D, Texture } from 'three'

function disposeMaterial(material: Material): void {
  for (const value of Object.values(material)) {
    if (value && typeof value === 'object' && (value as Texture).isTexture) (value as Texture).dispose()
  }
  material.dispose()
}

/** Disposes every geometry, material and material texture in the subtree, and detaches it. */
export function disposeObject(root: Object3D): void {
  root.traverse((object) => {
    const node = object as Object3D & { geometry?: { dispose(): void }; material?: Material | Material[] }
    node.geometry?.dispose()
    if (Array.isArray(node.material)) node.material.forEach(disposeMaterial)
    else if (node.material) disposeMaterial(node.material)
  })
  root.removeFromParent()
}

export class DisposeBag {
  private readonly undo: (() => void)[] = []
  private done = false

  /** True once dispose() has run: what arrives later (a module loaded after the scene was left) builds nothing. */
  get disposed(): boolean {
    return this.done
  }

  /** Registers a cleanup function; returns it, for convenience. */
  add<T extends () => void>(cleanup: T): T {
    this.undo.push(cleanup)
    return cleanup
  }

  /** Adds an event listener that is removed on dispose. */
  listen<K extends keyof HTMLElementEventMap>(
    target: HTMLElement,
    type: K,
    handler: (event: HTMLElementEventMap[K]) => void,
    options?: AddEventListenerOptions,
  ): void
  listen(
    target: EventTarget,
    type: string,
    handler: (event: Event) => void,
    options?: AddEventListenerOptions,
  ): void
  listen(target: EventTarget, type: string, handler: EventListener, options?: AddEventListenerOptions): void {
    target.addEventListener(type, handler, options)
    this.undo.push(() => target.removeEventListener(type, handler, options))
  }

  /** Disposes a three.js subtree on dispose. */
  object<T extends Object3D>(root: T): T {
    this.undo.push(() => disposeObject(root))
    return root
  }

  dispose(): void {
    this.done = true
    while (this.undo.length > 0) {
      try {
        this.undo.pop()!()
      } catch (error) {
        console.warn('cleanup failed', error)
      }
    }
  }
}
