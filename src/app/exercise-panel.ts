/**
 * The exercise panel under a scene: the list of the scene's exercises, the chosen variant
 * (from `exercise` and `seed` in the URL), answer fields, checking, hints one at a time, the
 * worked solution, and progress kept in localStorage (nothing leaves the browser; in an LMS,
 * src/scorm/ writes it through to the course as well).
 *
 * When the store cannot keep the work beyond this page (full or blocked storage), a `role="alert"`
 * notice says so and offers the answers as a JSON file. In graded mode (an assignment) the worked
 * solution and "Another variant" are not offered.
 */
import { checkAnswers, MAX_SEED, type Exercise, type ExerciseDefinition } from './exercise'
import { parseNumber, translator, type Lang } from '../ui/i18n'
import { exercisePanelStrings } from './exercise-panel-strings'
import { button, el, uniqueId } from '../ui/controls'
import { renderFormula } from '../ui/formula'
import {
  emitExerciseCheck,
  emptyWork,
  exerciseStore,
  exportWork,
  isGraded,
  keptInCourse,
  type ExerciseStore,
} from './exercise-storage'

const PROGRESS_KEY = 'animation-lab:exercises'

type Progress = Record<string, true>

function readProgress(): Progress {
  try {
    const parsed: unknown = JSON.parse(localStorage.getItem(PROGRESS_KEY) ?? '{}')
    return parsed && typeof parsed === 'object' && !Array.isArray(parsed) ? (parsed as Progress) : {}
  } catch {
    return {}
  }
}

function markSolved(key: string): void {
  try {
    const progress = readProgress()
    progress[key] = true
    localStorage.setItem(PROGRESS_KEY, JSON.stringify(progress))
  } catch {
    // Blocked storage: the exercise still works, it just is not remembered.
  }
}

export interface ExerciseSelection {
  /** 1-based; null when no exercise is open. */
  exercise: number | null
  seed: number
}

export interface ExercisePanelOptions {
  sceneId: string
  lang: Lang
  definitions: readonly ExerciseDefinition[]
  selection: ExerciseSelection
  /** Called when the open exercise or its seed changes (the shell writes them to the URL). */
  onSelect(selection: ExerciseSelection): void
}

/** The file offered when the work cannot be stored: every record the store holds, as JSON. */
function downloadLink(store: ExerciseStore, label: string): HTMLAnchorElement {
  const link = el('a', {
    className: 'exercise-download',
    text: label,
    attrs: { href: '#', download: 'animation-lab-answers.json' },
  })
  link.addEventListener('click', () => {
    const text = JSON.stringify({
      app: 'animation-lab',
      savedAt: new Date().toISOString(),
      work: exportWork(store),
    })
    link.href = `data:application/json;charset=utf-8,${encodeURIComponent(text)}`
  })
  return link
}

export interface ExercisePanel {
  readonly element: HTMLElement
  /** What the panel shows, for tests: the open exercise's expected answers and the last check. */
  inspect(): unknown
}

export function createExercisePanel(options: ExercisePanelOptions): ExercisePanel {
  const t = translator(exercisePanelStrings, options.lang)
  const element = el('section', { className: 'exercises', attrs: { 'aria-labelledby': 'exercises-title' } })
  const list = el('div', { className: 'exercise-list row' })
  const body = el('div', { className: 'exercise-body' })
  const storageNotice = el('div', { className: 'exercise-storage-notice', attrs: { role: 'alert' } })
  storageNotice.hidden = true
  element.append(
    el('h2', { text: t('exercises'), attrs: { id: 'exercises-title' } }),
    storageNotice,
    list,
    body,
  )
  /** Keeps the work; says so out loud, once, when it is kept in this page only. */
  const keep = (store: ExerciseStore, key: string, work: ReturnType<typeof emptyWork>): void => {
    work.at = Date.now()
    if (store.save(key, work) || !storageNotice.hidden) return
    storageNotice.replaceChildren(
      el('p', { text: t('exerciseNotStored') }),
      downloadLink(store, t('exerciseDownload')),
    )
    storageNotice.hidden = false
    storageNotice.classList.add('notice') // the shell's notice look (only once shown: it sets display)
  }
  let selection = { ...options.selection }
  let current: Exercise | null = null
  let lastCheck: Record<string, boolean> | null = null

  const key = (n: number, seed: number): string => `${options.sceneId}:${n}:${seed}`
  const solvedAny = (n: number): boolean =>
    Object.keys(readProgress()).some((k) => k.startsWith(`${options.sceneId}:${n}:`))

  const renderList = (): void => {
    list.replaceChildren(
      ...options.definitions.map((_, i) => {
        const n = i + 1
        const label = `${t('exerciseN', { n })}${solvedAny(n) ? ` ✓` : ''}`
        return button(label, () => select({ exercise: n, seed: selection.seed }), {
          'aria-pressed': String(selection.exercise === n),
          'aria-label': `${t('exerciseN', { n })}${solvedAny(n) ? ` (${t('exerciseSolved')})` : ''}`,
        })
      }),
    )
  }

  const select = (next: ExerciseSelection): void => {
    selection = next
    options.onSelect(selection)
    renderList()
    renderBody()
  }

  const renderBody = (): void => {
    lastCheck = null
    current = null
    body.replaceChildren()
    const n = selection.exercise
    if (n === null || n < 1 || n > options.definitions.length) return
    let exercise: Exercise
    try {
      exercise = options.definitions[n - 1].create(selection.seed, options.lang)
    } catch (error) {
      console.warn('exercise failed', error)
      return
    }
    current = exercise
    const heading = el('h3', { text: `${t('exerciseN', { n })}: ${exercise.title}` })
    const graded = isGraded()
    const variant = el('p', { className: 'exercise-variant' }, [
      el('span', { text: t('exerciseVariant', { seed: selection.seed }) }),
      ' ',
      graded
        ? null
        : button(t('exerciseNewVariant'), () =>
            select({ exercise: n, seed: 1 + ((selection.seed * 7919 + 17) % MAX_SEED) }),
          ),
      graded ? null : ' ',
      button(t('exerciseClose'), () => select({ exercise: null, seed: selection.seed })),
    ])
    const prompt = el(
      'div',
      { className: 'exercise-prompt' },
      exercise.prompt.map((line) => el('p', { text: line })),
    )
    if (exercise.tex) {
      const formula = el('div')
      prompt.append(formula)
      void renderFormula(formula, exercise.tex, true)
    }
    const inputs = new Map<string, { input: HTMLInputElement; status: HTMLElement }>()
    const form = el('form', { className: 'exercise-answers' })
    for (const field of exercise.answers) {
      const id = uniqueId('answer')
      const input = el('input', {
        attrs: { id, type: 'text', inputmode: 'decimal', autocomplete: 'off', size: '8' },
      })
      const status = el('span', { className: 'answer-status', attrs: { 'aria-live': 'polite' } })
      inputs.set(field.id, { input, status })
      form.append(
        el('div', { className: 'field' }, [
          el('label', { text: field.label, attrs: { for: id } }),
          input,
          field.unit ? el('span', { className: 'unit', text: field.unit }) : null,
          status,
        ]),
      )
    }
    const feedback = el('p', { className: 'exercise-feedback', attrs: { role: 'status' } })
    // The work on this variant (answers, hints, checks) is kept: localStorage, or the LMS (exercise-storage.ts).
    const store = exerciseStore()
    const workKey = key(n, selection.seed)
    const work = store.load(workKey) ?? emptyWork()
    for (const [id, { input }] of inputs) {
      input.value = work.answers[id] ?? ''
      input.addEventListener('input', () => {
        work.answers[id] = input.value.slice(0, 40)
        keep(store, workKey, work)
      })
    }
    /** Checks the answers; with `restored`, shows a check made before the reload instead. */
    const check = (restored?: Record<string, boolean>): void => {
      const values: Record<string, number> = {}
      for (const [id, { input }] of inputs) values[id] = parseNumber(input.value)
      lastCheck = restored ?? checkAnswers(exercise, values)
      let all = true
      for (const [id, { input, status }] of inputs) {
        const right = lastCheck[id] === true
        all &&= right
        // Something typed that is not a number ("abc") is said to be so, not marked wrong as if it were an answer.
        const text = input.value.trim()
        const notANumber = !right && text !== '' && Number.isNaN(parseNumber(text))
        status.textContent = right
          ? `✓ ${t('exerciseFieldRight')}`
          : notANumber
            ? `✗ ${t('exerciseNotANumber')}`
            : text === ''
              ? `✗ ${t('exerciseEmpty')}`
              : `✗ ${t('exerciseFieldWrong')}`
        status.className = `answer-status ${right ? 'right' : 'wrong'}`
        if (right) input.removeAttribute('aria-invalid')
        else input.setAttribute('aria-invalid', 'true')
      }
      feedback.textContent = all ? t('exerciseCorrect') : t('exerciseIncorrect')
      feedback.className = `exercise-feedback ${all ? 'right' : 'wrong'}`
      if (all) {
        markSolved(key(n, selection.seed))
        renderList()
      }
      if (restored) return
      const score = inputs.size === 0 ? 0 : Object.values(lastCheck).filter(Boolean).length / inputs.size
      work.attempts += 1
      work.fields = { ...lastCheck }
      work.best = Math.max(work.best, score)
      work.correct ||= all
      keep(store, workKey, work)
      emitExerciseCheck({
        scene: options.sceneId,
        exercise: n,
        seed: selection.seed,
        correct: all,
        attempts: work.attempts,
        score,
      })
    }
    form.addEventListener('submit', (event) => {
      event.preventDefault()
      check()
    })
    form.append(
      el('div', { className: 'row' }, [
        el('button', { text: t('exerciseCheck'), attrs: { type: 'submit' } }),
      ]),
    )

    const hints = el('ol', { className: 'exercise-hints' })
    let shown = 0
    const showHint = (): void => {
      if (shown < exercise.hints.length) hints.append(el('li', { text: exercise.hints[shown++] }))
      if (shown >= exercise.hints.length) {
        hintButton.disabled = true
        hintButton.title = t('exerciseNoMoreHints')
      }
    }
    const hintButton = button(t('exerciseHint'), () => {
      showHint()
      work.hints = shown
      keep(store, workKey, work)
    })
    while (shown < Math.min(work.hints, exercise.hints.length)) showHint()
    if (work.fields) check(work.fields)
    const solution = el('details', { className: 'exercise-solution' }, [
      el('summary', { text: t('exerciseSolution') }),
      el(
        'ol',
        {},
        exercise.solution.map((line) => el('li', { text: line })),
      ),
    ])
    const link = `#/${options.sceneId}?exercise=${n}&seed=${selection.seed}&lang=${options.lang}`
    body.append(
      heading,
      variant,
      prompt,
      form,
      feedback,
      el('div', { className: 'row' }, [hintButton]),
      hints,
      ...(graded ? [] : [solution]),
      el('p', { className: 'exercise-share', text: t('exerciseShare', { link }) }),
      el('p', {
        className: 'exercise-privacy',
        text: t(keptInCourse() ? 'exercisePrivacyCourse' : 'exercisePrivacy'),
      }),
    )
  }

  renderList()
  renderBody()
  return {
    element,
    inspect: () =>
      current && {
        exercise: selection.exercise,
        seed: selection.seed,
        title: current.title,
        expected: Object.fromEntries(current.answers.map((a) => [a.id, a.expected ?? null])),
        lastCheck,
      },
  }
}
