/**
 * One way for a scene to change its state.
 *
 * A scene's state is one typed object (its URL codec's State). Controls, keys, presets and the
 * animation all call `set(patch)`. The store compares the keys that really changed (numbers by
 * value, arrays item by item) and runs, in the order they are declared, every effect that listens
 * to one of them: recompute a simulation, rebuild geometry, redraw the view and the readouts.
 * Then it reports the new state to the shell, which writes the URL (throttled: src/app/url-writer.ts).
 *
 * ```ts
 * const store = createSceneState(initial, {
 *   effects: [
 *     { keys: ['precision', 'bits', 'step'], run: (s) => simulation.restart(s) }, // recompute
 *     { keys: ['by'], run: (s) => view.rebuild(s) },                              // rebuild
 *     { keys: 'any', run: (s) => view.update(s) },                                // redraw
 *   ],
 *   report: context.stateChanged,
 * })
 * store.set({ bits: 8 })
 * ```
 */

type StateKeys<State> = readonly (keyof State)[] | 'any'

interface StateEffect<State> {
  /** The keys this effect depends on; 'any' runs it on every change. */
  readonly keys: StateKeys<State>
  /** `changed` lists the keys that changed (all of them on `refresh()`). */
  run(state: Readonly<State>, changed: ReadonlySet<keyof State>): void
}

export interface SceneStateOptions<State> {
  readonly effects: readonly StateEffect<State>[]
  /** Called after every change that altered something (the shell's stateChanged). */
  report?(state: Readonly<State>): void
}

export interface SceneState<State> {
  /** The current state (do not mutate it: call set). */
  readonly value: Readonly<State>
  /** Applies a patch; runs the effects of the keys that changed and reports. Returns the changed keys. */
  set(patch: Partial<State>, options?: { report?: boolean }): ReadonlySet<keyof State>
  /** Runs every effect as if every key had changed (after mount, after a language switch of a sub-view). */
  refresh(): void
  /**
   * Adds an effect after the store was made (a panel that loads after the first frame), runs it once from the
   * state as it is now, and returns what removes it again.
   */
  watch(effect: StateEffect<State>): () => void
}

/** Equal as state values: the same number (NaN equals NaN), string or boolean, or arrays equal item by item. */
export function sameValue(a: unknown, b: unknown): boolean {
  if (Object.is(a, b)) return true
  if (Array.isArray(a) && Array.isArray(b)) {
    return a.length === b.length && a.every((item, index) => sameValue(item, b[index]))
  }
  if (a && b && typeof a === 'object' && typeof b === 'object' && !Array.isArray(a) && !Array.isArray(b)) {
    const keysA = Object.keys(a)
    const keysB = Object.keys(b)
    return (
      keysA.length === keysB.length &&
      keysA.every((key) =>
        sameValue((a as Record<string, unknown>)[key], (b as Record<string, unknown>)[key]),
      )
    )
  }
  return false
}

export function createSceneState<State extends object>(
  initial: State,
  options: SceneStateOptions<State>,
): SceneState<State> {
  let state: State = { ...initial }
  const effects = [...options.effects]
  const allKeys = (): Set<keyof State> => new Set(Object.keys(state) as (keyof State)[])
  const run = (changed: ReadonlySet<keyof State>): void => {
    for (const effect of effects) {
      if (effect.keys === 'any' || effect.keys.some((key) => changed.has(key))) effect.run(state, changed)
    }
  }
  return {
    get value() {
      return state
    },
    set(patch, setOptions) {
      const changed = new Set<keyof State>()
      for (const key of Object.keys(patch) as (keyof State)[]) {
        if (!sameValue(patch[key], state[key])) changed.add(key)
      }
      if (changed.size === 0) return changed
      state = { ...state, ...patch }
      run(changed)
      if (setOptions?.report !== false) options.report?.(state)
      return changed
    },
    refresh() {
      run(allKeys())
    },
    watch(effect) {
      effects.push(effect)
      effect.run(state, allKeys())
      return () => {
        const index = effects.indexOf(effect)
        if (index >= 0) effects.splice(index, 1)
      }
    },
  }
}
