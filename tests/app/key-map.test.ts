/**
 * The app's one key map (src/app/key-map.ts): the shell's keys are the shell's in every scene, whatever the
 * scene's own onKey would do with them, and a scene that declares one is flagged. Every scene's real shortcuts
 * are checked in the browser (tests/browser/keys.spec.ts: `s` opens Share and the help lists each shell key
 * once, in every scene).
 */
import { afterEach, describe, expect, it, vi } from 'vitest'
import {
  handleKey,
  keysOfShortcut,
  reportKeyClashes,
  SCENE_SLOTS,
  SHELL_KEYS,
  shellKeyClashes,
  type KeyContext,
  type ShellActions,
} from '../../src/app/key-map'
import type { SceneInstance } from '../../src/app/scene'

/** The shell's keys as the README documents them ("Keyboard (lecture mode)"), with what each must do. */
const DOCUMENTED: [key: string, action: string][] = [
  ['f', 'fullscreen'],
  ['c', 'panel'],
  ['l', 'language'],
  ['s', 'share'],
  ['e', 'exportDialog'],
  ['[', 'neighbour -1'],
  [']', 'neighbour 1'],
  ['?', 'help'],
]

function press(key: string, options: { field?: boolean; ctrlKey?: boolean } = {}): KeyboardEvent {
  const target = {
    closest: (selector: string) => (options.field && selector.includes('input') ? target : null),
  }
  return {
    key,
    ctrlKey: options.ctrlKey ?? false,
    metaKey: false,
    altKey: false,
    target,
  } as unknown as KeyboardEvent
}

/** A context whose actions record what ran. */
function context(instance: SceneInstance | null, scene = instance !== null) {
  const ran: string[] = []
  const actions: ShellActions = {
    fullscreen: () => void ran.push('fullscreen'),
    panel: () => void ran.push('panel'),
    language: () => void ran.push('language'),
    share: () => void ran.push('share'),
    exportDialog: () => void ran.push('exportDialog'),
    help: () => void ran.push('help'),
    neighbour: (direction) => (ran.push(`neighbour ${direction}`), true),
  }
  const keys: KeyContext = {
    instance: () => instance,
    scene: () => scene,
    closeDialog: () => false,
    leaveField: () => void ran.push('leave field'),
    actions,
  }
  return { keys, ran }
}

/** A scene that would take every key: its onKey says yes to all, and it declares them all. */
function greedyScene() {
  const taken: string[] = []
  const instance: SceneInstance = {
    shortcuts: DOCUMENTED.map(([key]) => ({ key, label: `${key}: mine` })),
    onKey: (event) => (taken.push(event.key), true),
    togglePlay: () => void taken.push('play'),
    step: (direction) => void taken.push(`step ${direction}`),
    presets: ['a', 'b', 'c'],
    applyPreset: (index) => void taken.push(`preset ${index}`),
    inspect: () => null,
  }
  return { instance, taken }
}

afterEach(() => vi.restoreAllMocks())

describe('the shell’s keys', () => {
  it('are the documented ones, and no scene slot shares one', () => {
    expect(SHELL_KEYS.flatMap((binding) => binding.keys).sort()).toEqual(
      DOCUMENTED.map(([key]) => key).sort(),
    )
    const slotKeys = new Set(SCENE_SLOTS.flatMap((slot) => slot.keys))
    for (const [key] of DOCUMENTED) expect(slotKeys.has(key), key).toBe(false)
  })

  it.each(DOCUMENTED)('%s does its one thing in a scene whose onKey would take every key', (key, action) => {
    const { instance, taken } = greedyScene()
    const { keys, ran } = context(instance)
    expect(handleKey(press(key), keys)).toBe(true)
    expect(ran).toEqual([action])
    expect(taken).toEqual([])
  })

  it('c, s and e wait for a scene; the others work on the home page too', () => {
    for (const [key, action] of DOCUMENTED) {
      const { keys, ran } = context(null)
      const needsScene = key === 'c' || key === 's' || key === 'e'
      expect(handleKey(press(key), keys), key).toBe(!needsScene)
      expect(ran, key).toEqual(needsScene ? [] : [action])
    }
  })

  it('are the field’s while a field has focus, and nobody’s with a modifier', () => {
    for (const [key] of DOCUMENTED) {
      const { instance, taken } = greedyScene()
      const typing = context(instance)
      expect(handleKey(press(key, { field: true }), typing.keys)).toBe(false)
      const chord = context(instance)
      expect(handleKey(press(key, { ctrlKey: true }), chord.keys)).toBe(false)
      expect([...typing.ran, ...chord.ran, ...taken]).toEqual([])
    }
    const { keys, ran } = context(greedyScene().instance)
    expect(handleKey(press('Escape', { field: true }), keys)).toBe(true)
    expect(ran).toEqual(['leave field'])
  })
})

describe('the scene’s keys', () => {
  it('a key the shell has not goes to the scene’s onKey first, then to the slots', () => {
    const { instance, taken } = greedyScene()
    const { keys, ran } = context(instance)
    for (const key of ['o', 'h', 'ArrowLeft', ' ', '2']) expect(handleKey(press(key), keys), key).toBe(true)
    expect(taken).toEqual(['o', 'h', 'ArrowLeft', ' ', '2'])
    expect(ran).toEqual([])
  })

  it('the slots: space plays, ← → step, 1–9 choose a preset that exists', () => {
    const { instance, taken } = greedyScene()
    const declining = { ...instance, onKey: () => false }
    const { keys } = context(declining)
    for (const key of [' ', 'ArrowLeft', 'ArrowRight', '1', '3'])
      expect(handleKey(press(key), keys), key).toBe(true)
    expect(handleKey(press('4'), keys)).toBe(false) // three presets
    expect(handleKey(press('x'), keys)).toBe(false)
    expect(taken).toEqual(['play', 'step -1', 'step 1', 'preset 0', 'preset 2'])
  })
})

describe('a scene’s declared shortcuts', () => {
  it('are read as the keys they name', () => {
    expect(keysOfShortcut('← →')).toEqual(['ArrowLeft', 'ArrowRight'])
    expect(keysOfShortcut('Home / End')).toEqual(['Home', 'End'])
    expect(keysOfShortcut('spacja')).toEqual([' '])
    expect(keysOfShortcut('Esc')).toEqual(['Escape'])
  })

  it('are flagged where they name a shell key (the interpolation scene’s old `s`), and only there', () => {
    expect(shellKeyClashes([{ key: 's' }, { key: 'o' }, { key: 'Home / End' }])).toEqual(['s'])
    expect(shellKeyClashes(DOCUMENTED.map(([key]) => ({ key })))).toEqual(DOCUMENTED.map(([key]) => key))
    expect(shellKeyClashes([{ key: 'h' }, { key: '← →' }, { key: 'space' }, { key: '1–9' }])).toEqual([])
    expect(shellKeyClashes(undefined)).toEqual([])
  })

  it('a clash is a console error when the scene is shown', () => {
    const error = vi.spyOn(console, 'error').mockImplementation(() => {})
    reportKeyClashes('demo', greedyScene().instance)
    expect(error).toHaveBeenCalledTimes(1)
    expect(String(error.mock.calls[0][0])).toMatch(/demo.*f, c, l, s, e, \[, \], \?/)
    error.mockClear()
    reportKeyClashes('demo', { inspect: () => null, shortcuts: [{ key: 'h', label: '' }] })
    expect(error).not.toHaveBeenCalled()
  })
})
