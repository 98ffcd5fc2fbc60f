/** What #/moon tells its panel and notes besides the state (MoonScene's `events`, src/scenes/moon/panel.ts). */
import { createSignal, type Signal } from '../../ui/signal'
import type { JobKind, JobProgress } from './runner'
import type { MoonState } from './state'

export interface MoonEvents {
  /** A frame of the simulation is on screen. */
  readonly shown: Signal<[]>
  readonly progress: Signal<[job: JobProgress | null, kind: JobKind | null]>
  readonly playing: Signal<[boolean]>
  readonly cancelled: Signal<[]>
  /** One frame stepped: the pseudocode's lines run. */
  readonly stepped: Signal<[]>
  /** A new simulation for these settings. */
  readonly rebuilt: Signal<[MoonState]>
  readonly presetApplied: Signal<[]>
  /** The key j: a jump by the field's frames. */
  readonly jumpAsked: Signal<[]>
}

export function createMoonEvents(): MoonEvents {
  return {
    shown: createSignal(),
    progress: createSignal<[job: JobProgress | null, kind: JobKind | null]>(),
    playing: createSignal<[boolean]>(),
    cancelled: createSignal(),
    stepped: createSignal(),
    rebuilt: createSignal<[MoonState]>(),
    presetApplied: createSignal(),
    jumpAsked: createSignal(),
  }
}
