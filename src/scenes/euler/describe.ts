/**
 * #/euler's words for screen readers (src/app/view-descriptions.ts writes them): each of the two views, in the
 * frame's order (local, then global), says which of its three turns are done, about which axes and by how much,
 * and where the nose points now (./model.ts's sideQuaternions, at the state's step).
 */
import type { Lang } from '../../ui/i18n'
import type { SceneDescription } from '../../app/scene'
import { formatCount, formatDegrees, formatTuple } from '../../ui/format'
import { STEP_COUNT, type EulerState } from './state'
import { primedAxisNames, reversedOrder, sideQuaternions, stepAxes } from './model'

const GREEK = ['α', 'β', 'γ'] as const

const WORDS = {
  pl: {
    local: (order: string) => `Kąty Eulera ${order}, wokół osi lokalnych samolotu`,
    global: (order: string) => `Ustalone osie ${order}, wokół osi globalnych`,
    done: (count: string) => `wykonano ${count} z ${STEP_COUNT}`,
    turns: { one: 'obrót', few: 'obroty', many: 'obrotów', other: 'obrotu' },
    about: 'wokół',
    turning: (n: number) => `trwa obrót ${n}`,
    next: 'następny',
    nose: 'Dziób wskazuje kierunek',
    summary:
      'Dwa widoki tego samego obrotu samolotu: kąty Eulera wokół osi lokalnych i ustalone osie w odwrotnej kolejności wokół osi globalnych. Strzałki ← → wykonują obroty krok po kroku, spacja odtwarza wszystkie, pola zmieniają kąty i kolejność.',
  },
  en: {
    local: (order: string) => `Euler angles ${order}, about the aircraft's local axes`,
    global: (order: string) => `Fixed angles ${order}, about the global axes`,
    done: (count: string) => `${count} of ${STEP_COUNT} done`,
    turns: { one: 'turn', other: 'turns' },
    about: 'about',
    turning: (n: number) => `turn ${n} under way`,
    next: 'next',
    nose: 'The nose points along',
    summary:
      'Two views of the same turn of an aircraft: Euler angles about the local axes, and fixed angles in the reverse order about the global axes. The arrows ← → make the turns step by step, space plays them all, the fields change the angles and the order.',
  },
} as const

/** The nose, the body's x axis, turned by the unit quaternion [s, x, y, z]: the first column of its matrix. */
function noseOf([s, x, y, z]: readonly number[]): number[] {
  return [1 - 2 * (y * y + z * z), 2 * (x * y + s * z), 2 * (x * z - s * y)]
}

export function describe(state: EulerState, lang: Lang): SceneDescription {
  const w = WORDS[lang]
  const progress = Math.min(STEP_COUNT, Math.max(0, state.step))
  const done = Math.floor(progress + 1e-9)
  const quaternions = sideQuaternions(state.angles, state.order, progress)
  const letters = (order: string): string => order.split('').join('-')
  const side = (kind: 'local' | 'global'): string => {
    const turn = (step: number): string => {
      const { axis, angle } = stepAxes(state.order, step)[kind]
      const name = kind === 'local' ? primedAxisNames(step - 1)[axis.charCodeAt(0) - 120] : axis
      return `${GREEK[angle]} = ${formatDegrees(state.angles[angle], lang, { style: 'trim' })} ${w.about} ${name}`
    }
    const turns = Array.from({ length: done }, (_, i) => turn(i + 1))
    const head =
      kind === 'local' ? w.local(letters(state.order)) : w.global(letters(reversedOrder(state.order)))
    let text = `${head}: ${w.done(formatCount(done, lang, w.turns))}`
    if (turns.length > 0) text += ` (${turns.join(lang === 'pl' ? '; ' : ', ')})`
    if (done < STEP_COUNT)
      text += progress > done ? `; ${w.turning(done + 1)}` : `; ${w.next}: ${turn(done + 1)}`
    const nose = formatTuple(noseOf(quaternions[kind]), lang, { digits: 2, style: 'trim' })
    return `${text}. ${w.nose} ${nose}.`
  }
  const views = [side('local'), side('global')]
  return {
    views,
    summary: `${w.summary} ${w.done(formatCount(done, lang, w.turns))}.`,
    announce: views.join(' '),
    milestone: `${w.done(formatCount(done, lang, w.turns))}.`,
  }
}
