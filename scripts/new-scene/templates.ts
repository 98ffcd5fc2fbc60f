/**
 * The files of a new scene (scripts/new-scene.ts): the smallest scene that has every part of the contract
 * (src/app/scene.ts, docs/scenes.md). A cube turns about the vertical axis by the angle in the URL (`angle`).
 */

/** "my-scene" → "MyScene". */
export function pascalCase(id: string): string {
  return id
    .split('-')
    .map((word) => word.charAt(0).toUpperCase() + word.slice(1))
    .join('')
}

/** "my-scene" → "myScene". */
export function camelCase(id: string): string {
  const pascal = pascalCase(id)
  return pascal.charAt(0).toLowerCase() + pascal.slice(1)
}

/** Every file of the scene and its unit test, by path from the project folder. */
export function sceneFiles(id: string, order: number): Record<string, string> {
  const Name = pascalCase(id)
  const name = camelCase(id)
  const dir = `src/scenes/${id}`
  return {
    [`${dir}/meta.ts`]: `/** The title of #/${id} (the navigation and the page title); its home card is ./card.ts. */
import type { SceneMeta } from '../../app/scene-meta'

export const meta: SceneMeta = {
  id: '${id}',
  /** Its place in the lecture (the home page, the navigation, the keys ] and [). */
  order: ${order},
  part: 'orientation',
  title: {
    pl: '${Name}',
    en: '${Name}',
  },
}
`,
    [`${dir}/card.ts`]: `/** The home card of #/${id}: one sentence and the picture (loaded with the home page only). */
import type { SceneCard } from '../../app/scene-meta'
import thumbnail from './thumbnail.svg'

export const card: SceneCard = {
  summary: {
    pl: 'Sześcian obrócony o kąt wokół osi pionowej.',
    en: 'A cube turned by an angle about the vertical axis.',
  },
  thumbnail,
}
`,
    [`${dir}/thumbnail.svg`]: `<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 160 100">
  <rect width="160" height="100" fill="#1d2330"/>
  <path d="M80 20 L115 38 L115 72 L80 90 L45 72 L45 38 Z" fill="#4f8fd8"/>
  <path d="M80 20 L115 38 L80 56 L45 38 Z" fill="#7fb2ec"/>
</svg>
`,
    [`${dir}/state.ts`]: `/**
 * The state of #/${id} and its URL codec (no DOM, no three.js: tested in node): one angle, in degrees as on
 * screen and in the address (\`#/${id}?angle=45\`).
 */
import { ParamReader, formatParamNumber } from '../../app/params'
import type { Decoded } from '../../app/scene'

export interface ${Name}State {
  /** The cube's turn about the vertical axis, degrees. */
  angleDegrees: number
}

/** The limits of the field, the slider and the URL (one table, so all agree). */
export const LIMITS = {
  angleDegrees: { min: -360, max: 360 },
} as const

export function defaults(): ${Name}State {
  return { angleDegrees: 30 }
}

export function decode(params: URLSearchParams): Decoded<${Name}State> {
  const read = new ParamReader(params)
  return read.result<${Name}State>({
    angleDegrees: read.number('angle', defaults().angleDegrees, LIMITS.angleDegrees),
  })
}

export function encode(state: ${Name}State): URLSearchParams {
  const params = new URLSearchParams()
  if (state.angleDegrees !== defaults().angleDegrees) params.set('angle', formatParamNumber(state.angleDegrees))
  return params
}

export const PRESETS: readonly { label: 'presetZero' | 'presetQuarter'; state: ${Name}State }[] = [
  { label: 'presetZero', state: { angleDegrees: 0 } },
  { label: 'presetQuarter', state: { angleDegrees: 90 } },
]
`,
    [`${dir}/strings.ts`]: `/** The text of #/${id}, in Polish and English (plain literals: the build splits it by language). */
import { defineStrings } from '../../ui/i18n'

export const strings = defineStrings({
  pl: {
    view: 'Sześcian',
    angle: 'Kąt obrotu',
    readAngle: 'Kąt',
    presetZero: 'Bez obrotu',
    presetQuarter: 'Ćwierć obrotu',
  },
  en: {
    view: 'The cube',
    angle: 'Turn angle',
    readAngle: 'Angle',
    presetZero: 'No turn',
    presetQuarter: 'A quarter turn',
  },
})

export type ${Name}Key = keyof (typeof strings)['en']
`,
    [`${dir}/view.ts`]: `/** The 3D view of #/${id}: a cube on the shared renderer, turned by the state's angle. */
import { BoxGeometry, Mesh, MeshStandardMaterial } from 'three'
import type { SharedRenderer } from '../../render/renderer'
import { createStage } from '../../render/stage'
import { DEG } from '../../math/units'
import type { ${Name}State } from './state'

export interface ${Name}View {
  update(state: Readonly<${Name}State>): void
  dispose(): void
}

export function create${Name}View(renderer: SharedRenderer, element: HTMLElement): ${Name}View {
  const stage = createStage(renderer, element, { fitRadius: 1.8 })
  const cube = new Mesh(new BoxGeometry(1.6, 1.6, 1.6), new MeshStandardMaterial({ color: 0x4f8fd8 }))
  stage.scene.add(cube)
  return {
    update(state) {
      cube.rotation.y = state.angleDegrees * DEG
      stage.requestRender()
    },
    // The stage disposes everything in its scene: the cube's geometry and material too.
    dispose: () => stage.dispose(),
  }
}
`,
    [`${dir}/panel.ts`]: `/** The panel of #/${id}: the angle's field and slider, and its readout (the frame loads it after the first frame). */
import type { Translate } from '../../ui/i18n'
import type { MountedScene, SceneContext } from '../../app/scene'
import { el, numberField, readout } from '../../ui/controls'
import { formatDegrees } from '../../ui/format'
import type { SceneState } from '../../ui/scene-state'
import { LIMITS, type ${Name}State } from './state'
import type { ${Name}Key } from './strings'

/** What the panel needs of the mounted scene (index.ts). */
export interface ${Name}Scene extends MountedScene<${Name}Panel> {
  readonly store: SceneState<${Name}State>
  readonly t: Translate<${Name}Key>
}

/** What the scene's inspect() reads of the panel. */
export interface ${Name}Panel {
  readonly readout: string
}

export function createPanel(context: SceneContext<${Name}State>, scene: ${Name}Scene): ${Name}Panel {
  const { frame, lang } = context
  const { store, t } = scene
  const angle = readout(t('readAngle'), '${id}-angle', { large: true })
  frame.readouts.append(angle.element)
  const field = numberField({
    label: t('angle'),
    value: store.value.angleDegrees,
    lang,
    unit: '°',
    digits: 1,
    ...LIMITS.angleDegrees,
    slider: { step: 1 },
    onChange: (angleDegrees) => store.set({ angleDegrees }),
  })
  frame.controls.append(el('div', { className: 'panel' }, [field.element]))
  context.bag.add(
    store.watch({
      keys: 'any',
      run: (state) => {
        field.set(state.angleDegrees)
        angle.set(formatDegrees(state.angleDegrees, lang, { digits: 1 }))
      },
    }),
  )
  return {
    get readout() {
      return angle.value.textContent ?? ''
    },
  }
}
`,
    [`${dir}/exercise-strings.ts`]: `import { defineStrings } from '../../ui/i18n'

export const ${name}ExerciseStrings = defineStrings({
  pl: {
    radiansTitle: 'Kąt w radianach',
    radiansPrompt: 'Sześcian obrócono o {degrees}°. Zapisz ten kąt w radianach.',
    radiansHint: 'Pełny obrót to 360° = 2π rad.',
    radiansStep: '{degrees}° · π / 180° = {radians} rad',
    radians: 'kąt',
  },
  en: {
    radiansTitle: 'The angle in radians',
    radiansPrompt: 'The cube is turned by {degrees}°. Write that angle in radians.',
    radiansHint: 'A full turn is 360° = 2π rad.',
    radiansStep: '{degrees}° · π / 180° = {radians} rad',
    radians: 'angle',
  },
})
`,
    [`${dir}/exercises.ts`]: `/** The exercise of #/${id}: the angle shown, in radians. */
import { pick, seededRandom, type ExerciseDefinition } from '../../app/exercise'
import { short } from '../../app/exercise-format'
import { translator } from '../../ui/i18n'
import { ${name}ExerciseStrings } from './exercise-strings'

/** An answer counts within this of the exact value (the prompt asks for about three decimals). */
const RADIANS_TOLERANCE = 0.005

const radians: ExerciseDefinition = {
  create(seed, lang) {
    const t = translator(${name}ExerciseStrings, lang)
    const degrees = seed === 1 ? 90 : pick(seededRandom(seed * 97 + 5), [30, 45, 60, 120, 135, 150, 270])
    const expected = (degrees * Math.PI) / 180
    return {
      title: t('radiansTitle'),
      prompt: [t('radiansPrompt', { degrees })],
      answers: [{ id: 'radians', label: t('radians'), unit: 'rad', expected, tolerance: RADIANS_TOLERANCE }],
      hints: [t('radiansHint')],
      solution: [t('radiansStep', { degrees, radians: short(expected, lang, 4) })],
    }
  },
}

export const exercises: readonly ExerciseDefinition[] = [radians]
`,
    [`${dir}/index.ts`]: `/**
 * #/${id}: a cube turned by an angle about the vertical axis (made by \`npm run new-scene\`; docs/scenes.md).
 *
 * Wiring only: the state (state.ts) through one store, the view (view.ts), and the panel (panel.ts), which the
 * frame loads after the first frame.
 */
import { defineScene } from '../../app/scene'
import { translator } from '../../ui/i18n'
import { createSceneState } from '../../ui/scene-state'
import { describe } from './describe'
import { meta } from './meta'
import type { ${Name}Panel, ${Name}Scene } from './panel'
import { PRESETS, decode, defaults, encode, type ${Name}State } from './state'
import { strings } from './strings'
import { create${Name}View } from './view'

/** The angle a press of ← or → turns the cube by, degrees. */
const STEP_DEGREES = 15

export default defineScene<${Name}State, ${Name}Scene, ${Name}Panel>(
  meta,
  { defaults, decode, encode, describe },
  (context, initial) => {
    const t = translator(strings, context.lang)
    const { view: element } = context.frame.addView({ label: t('view') })
    const view = create${Name}View(context.renderer, element)
    context.bag.add(() => view.dispose())
    const store = createSceneState<${Name}State>(initial, {
      effects: [{ keys: 'any', run: (state) => view.update(state) }],
      report: context.stateChanged,
    })
    store.refresh()
    return {
      store,
      t,
      presets: PRESETS.map((preset) => t(preset.label)),
      applyPreset: (index) => void store.set(PRESETS[index].state),
      step: (direction) => void store.set({ angleDegrees: store.value.angleDegrees + direction * STEP_DEGREES }),
      inspect: (panel) => ({ state: store.value, readout: panel?.readout ?? null }),
    }
  },
)
`,
    [`${dir}/describe.ts`]: `/** #/${id}'s words for screen readers (src/app/view-descriptions.ts writes them): what the view shows now. */
import type { Lang } from '../../ui/i18n'
import type { SceneDescription } from '../../app/scene'
import { formatDegrees } from '../../ui/format'
import type { ${Name}State } from './state'

const WORDS = {
  pl: {
    cube: 'Sześcian obrócony wokół osi pionowej o',
    summary: 'Sześcian obracany o kąt. Pole i suwak zmieniają kąt.',
  },
  en: {
    cube: 'A cube turned about the vertical axis by',
    summary: 'A cube turned by an angle. The field and the slider change it.',
  },
} as const

export function describe(state: ${Name}State, lang: Lang): SceneDescription {
  const view = \`\${WORDS[lang].cube} \${formatDegrees(state.angleDegrees, lang, { style: 'trim' })}.\`
  return { views: [view], summary: \`\${WORDS[lang].summary} \${view}\` }
}
`,
    [`tests/${id}/state.test.ts`]: `import { describe, expect, it } from 'vitest'
import { decode, defaults, encode } from '../../src/scenes/${id}/state'
import { exercises } from '../../src/scenes/${id}/exercises'

describe('#/${id}: the state in the URL', () => {
  it('reads the angle, and writes only what differs from the defaults', () => {
    expect(decode(new URLSearchParams('angle=45'))).toEqual({ state: { angleDegrees: 45 }, invalid: [] })
    expect(encode(defaults()).toString()).toBe('')
    expect(decode(encode({ angleDegrees: -12.5 })).state).toEqual({ angleDegrees: -12.5 })
  })

  it('keeps the default for a bad or out-of-range angle, and names the parameter', () => {
    expect(decode(new URLSearchParams('angle=abc'))).toEqual({ state: defaults(), invalid: ['angle'] })
    expect(decode(new URLSearchParams('angle=1000')).invalid).toEqual(['angle'])
  })
})

describe('#/${id}: the exercise', () => {
  it('variant 1 asks for 90°, which is π/2 rad', () => {
    expect(exercises[0].create(1, 'en').answers[0].expected).toBeCloseTo(Math.PI / 2, 12)
  })
})
`,
  }
}
