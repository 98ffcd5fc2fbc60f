/**
 * A scene tells its panel what is not state (a demo's phase, a job's progress) through a signal: the scene emits,
 * the panel listens once it has loaded. Emitting with no listener does nothing, so the scene never asks whether
 * its panel is there.
 */
export interface Signal<Args extends unknown[]> {
  emit(...args: Args): void
  /** Listens; returns what stops listening (add it to the scene's DisposeBag). */
  listen(listener: (...args: Args) => void): () => void
}

export function createSignal<Args extends unknown[] = []>(): Signal<Args> {
  const listeners = new Set<(...args: Args) => void>()
  return {
    emit: (...args) => listeners.forEach((listener) => listener(...args)),
    listen(listener) {
      listeners.add(listener)
      return () => listeners.delete(listener)
    },
  }
}
