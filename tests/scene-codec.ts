/**
 * A scene's state module (src/scenes/<id>/state.ts) seen the same way in every scene: its codec, defaults and
 * presets, and the parameter names it reads and writes. No vitest import: the browser tests load it too.
 */
/** A scene's state module as the frame uses it: its codec, its defaults and its presets. */
export interface SceneCodec<State> {
  decode(params: URLSearchParams): { state: State; invalid: string[] }
  encode(state: State): URLSearchParams
  defaults(): State
  /** As the scenes write them: `{ state }` or `{ patch }` with the changes, or the changed fields themselves. */
  presets: readonly object[]
}

/** A preset's whole state: the defaults with its changes. */
function presetState<State>(codec: SceneCodec<State>, preset: object): State {
  const base = codec.defaults()
  const changes: Record<string, unknown> =
    'state' in preset
      ? (preset.state as Record<string, unknown>)
      : 'patch' in preset
        ? (preset.patch as Record<string, unknown>)
        : Object.fromEntries(Object.entries(preset).filter(([key]) => key in (base as object)))
  return { ...base, ...changes }
}

/** URL parameters that remember which names were asked for. */
class RecordingParams extends URLSearchParams {
  readonly asked = new Set<string>()
  override get(name: string): string | null {
    this.asked.add(name)
    return super.get(name)
  }
  override getAll(name: string): string[] {
    this.asked.add(name)
    return super.getAll(name)
  }
  override has(name: string, value?: string): boolean {
    this.asked.add(name)
    return super.has(name, value)
  }
}

/** The defaults, then each preset's whole state. */
export const statesOf = <State>(codec: SceneCodec<State>): State[] => [
  codec.defaults(),
  ...codec.presets.map((preset) => presetState(codec, preset)),
]

/** The names `encode` writes for the defaults and for each preset. */
export function writtenNames<State>(codec: SceneCodec<State>): string[] {
  const names = new Set<string>()
  for (const state of statesOf(codec)) for (const name of codec.encode(state).keys()) names.add(name)
  return [...names].sort()
}

/** The names `decode` asks for, given no parameters and given each preset's. */
export function readNames<State>(codec: SceneCodec<State>): string[] {
  const names = new Set<string>()
  for (const params of [new URLSearchParams(), ...statesOf(codec).map((s) => codec.encode(s))]) {
    const recording = new RecordingParams(params)
    codec.decode(recording)
    for (const name of recording.asked) names.add(name)
  }
  return [...names].sort()
}

/** The state module of scene `id`, whatever its codec is called. */
export async function loadCodec(id: string): Promise<SceneCodec<unknown>> {
  const module = (await import(`../src/scenes/${id}/state.ts`)) as Record<string, unknown>
  const pick = <T>(...names: string[]): T => {
    const found = names.map((name) => module[name]).find((value) => value !== undefined)
    if (found === undefined) throw new Error(`src/scenes/${id}/state.ts has none of ${names.join(', ')}`)
    return found as T
  }
  return {
    decode: pick('decode', 'decodeState'),
    encode: pick('encode', 'encodeState'),
    defaults: pick('defaults'),
    presets: (module.PRESETS as readonly object[] | undefined) ?? [],
  }
}
