/**
 * The slide's figure, on request: two aircraft side by side, the initial pose and the pose (10, 45, 90) in fixed
 * x-y-z angles (lecture, "Reprezentacja z ustalonymi osiami"). Two small views in the notes, each with its own
 * stage; built when shown and freed when hidden, so the scene's main view and layout stay as they are.
 */
import { translator } from '../../ui/i18n'
import type { SharedRenderer } from '../../render/renderer'
import type { SceneContext } from '../../app/scene'
import { angles as anglesCore, toRadians } from '../../math'
import { createAircraft } from '../../render/aircraft'
import { toThreeQuaternion } from '../../render/convert'
import { createAxes, createStage, type Stage } from '../../render/stage'
import { button, el } from '../../ui/dom'
import { formatTuple } from '../../ui/format'
import { createViewCell } from '../../ui/scene-frame'
import { strings } from './strings'

/** The slide's second pose, fixed x-y-z angles in degrees. */
const SLIDE_POSE: readonly [number, number, number] = [10, 45, 90]

interface SlidePairTexts {
  show: string
  hide: string
  title: string
  initial: string
  pose: string
}

export interface SlidePair {
  readonly element: HTMLElement
  readonly shown: boolean
  toggle(show?: boolean): void
  dispose(): void
}

function createSlidePair(renderer: SharedRenderer, texts: SlidePairTexts): SlidePair {
  const cells = [texts.initial, texts.pose].map((label) => {
    const cell = createViewCell({ label, className: 'gimbal-pair-view' })
    cell.band.textContent = label
    return cell
  })
  const figure = el(
    'div',
    { className: 'gimbal-pair', attrs: { hidden: '' } },
    cells.map((c) => c.cell),
  )
  const toggleButton = button(texts.show, () => toggle(), {
    class: 'gimbal-pair-toggle',
    'aria-pressed': 'false',
  })
  const element = el('section', { className: 'gimbal-pair-section' }, [
    el('h3', { text: texts.title }),
    toggleButton,
    figure,
  ])
  let stages: Stage[] = []

  const build = (): void => {
    stages = cells.map(({ view }, i) => {
      const stage = createStage(renderer, view, {
        up: [0, 0, 1],
        cameraPosition: [5.2, 3.8, 2.6],
        fov: 40,
        fitRadius: 2.5,
      })
      const aircraft = createAircraft()
      if (i === 1) {
        const q = anglesCore.toQuat(SLIDE_POSE.map(toRadians), 'xyz', 'fixed')
        toThreeQuaternion(q, aircraft.object.quaternion)
        aircraft.object.add(createAxes(1.6, ['x′', 'y′', 'z′']))
      }
      stage.scene.add(aircraft.object, createAxes(1.9))
      return stage
    })
    renderer.requestRender()
  }
  const free = (): void => {
    for (const stage of stages) stage.dispose()
    stages = []
  }

  function toggle(show = figure.hidden): void {
    if (show === !figure.hidden) return
    figure.hidden = !show
    toggleButton.textContent = show ? texts.hide : texts.show
    toggleButton.setAttribute('aria-pressed', String(show))
    if (show) build()
    else free()
  }

  return {
    element,
    get shown() {
      return !figure.hidden
    },
    toggle,
    dispose: free,
  }
}

/** The pair in the scene's notes, first, with its texts in the scene's language; freed through the scene's bag. */
export function mountSlidePair(context: SceneContext<unknown>): SlidePair {
  const t = translator(strings, context.lang)
  const tuple = (values: readonly number[]): string =>
    formatTuple(values, context.lang, { digits: 0, unit: '°' })
  const pair = createSlidePair(context.renderer, {
    show: t('pairShow'),
    hide: t('pairHide'),
    title: t('pairTitle', { pose: tuple(SLIDE_POSE) }),
    initial: t('pairInitial', { pose: tuple([0, 0, 0]) }),
    pose: t('pairPose', { pose: tuple(SLIDE_POSE) }),
  })
  context.frame.notes.prepend(pair.element)
  context.bag.add(() => pair.dispose())
  return pair
}
