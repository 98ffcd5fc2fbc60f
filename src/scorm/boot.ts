/**
 * An assignment page and, inside an LMS, the SCORM 1.2 run-time.
 *
 * Before the shell starts: find the LMS's API (api.ts), LMSInitialize, read the student id and
 * the progress (`cmi.suspend_data`), put an exercise store over that progress in place
 * (exercise-storage.ts), and open the first exercise not yet done with the student's own seed.
 * After each check of one of the assignment's exercises: score, lesson status, suspend_data,
 * LMSCommit. LMSFinish when the page goes.
 *
 * Outside an LMS (no API, or one that throws or answers 'false') the same page works on its
 * own: progress in localStorage, and a quiet notice where an LMS failed.
 */
import {
  exerciseStore,
  jsonStore,
  localExerciseStore,
  onExerciseCheck,
  setExerciseStore,
  type ExerciseStore,
} from '../app/exercise-storage'
import { translator, type Lang } from '../app/i18n'
import { SCENES } from '../app/registry'
import { formatRoute, parseRoute } from '../app/route'
import { button, el } from '../ui/dom'
import { call, findApi, type Scorm12Api } from './api'
import {
  formatAssignment,
  parseAssignment,
  seedFor,
  summarize,
  workKey,
  type AssignmentItem,
  type Summary,
} from './assignment'
import type { PackageConfig } from './detect'
import { assignmentStrings } from './strings'
import './assignment.css'

/** SCORM 1.2 allows 4096 characters of suspend_data. */
export const SUSPEND_LIMIT = 4096

interface Lms {
  studentId: string
  /** The progress text as the LMS will get it. */
  suspend: { text: string }
  report(summary: Summary): boolean
  finish(): void
}

/** The progress as suspend_data: the answers go first when it would not fit. */
export function suspendText(text: string): string {
  if (text.length <= SUSPEND_LIMIT) return text
  try {
    const records = JSON.parse(text) as Record<string, { answers?: unknown }>
    for (const record of Object.values(records)) record.answers = {}
    const compact = JSON.stringify(records)
    return compact.length <= SUSPEND_LIMIT ? compact : '{}'
  } catch {
    return '{}'
  }
}

function connect(api: Scorm12Api): Lms | null {
  if (call(() => api.LMSInitialize('')) === null) return null
  const studentId = String(call(() => api.LMSGetValue('cmi.core.student_id')) ?? '').slice(0, 255)
  const suspend = { text: String(call(() => api.LMSGetValue('cmi.suspend_data')) ?? '') }
  const status = String(call(() => api.LMSGetValue('cmi.core.lesson_status')) ?? '')
  if (status === '' || status === 'not attempted')
    call(() => api.LMSSetValue('cmi.core.lesson_status', 'incomplete'))
  let finished = false
  const set = (element: string, value: string): boolean =>
    call(() => api.LMSSetValue(element, value)) !== null
  return {
    studentId,
    suspend,
    report(summary) {
      if (finished) return false
      const ok = [
        set('cmi.core.score.min', '0'),
        set('cmi.core.score.max', '100'),
        set('cmi.core.score.raw', String(summary.raw)),
        set('cmi.core.lesson_status', summary.status),
        set('cmi.suspend_data', suspendText(suspend.text)),
        // Suspend, not a new attempt: the next launch continues from suspend_data.
        set('cmi.core.exit', 'suspend'),
      ].every(Boolean)
      return call(() => api.LMSCommit('')) !== null && ok
    },
    finish() {
      if (finished) return
      set('cmi.suspend_data', suspendText(suspend.text))
      set('cmi.core.exit', 'suspend')
      call(() => api.LMSCommit(''))
      finished = true
      call(() => api.LMSFinish(''))
    },
  }
}

/** The assignment's exercises in suspend_data, the rest (other variants) in localStorage. */
function lmsStore(lms: Lms, keys: ReadonlySet<string>): ExerciseStore {
  const local = localExerciseStore()
  const progress = jsonStore(
    () => lms.suspend.text,
    (text) => (lms.suspend.text = text),
  )
  return {
    load: (key) => (keys.has(key) ? progress.load(key) : local.load(key)),
    save: (key, work) => (keys.has(key) ? progress.save(key, work) : local.save(key, work)),
    keys: () => [...progress.keys(), ...local.keys()],
  }
}

/** Starts the assignment, then the shell (`startShell`); falls back to the plain app on bad input. */
export function boot(config: PackageConfig, startShell: () => void): void {
  const items = parseAssignment(config.assignment)
  if (!items) {
    startShell()
    return
  }
  let lms: Lms | null = null
  let lmsFailed = false
  if (config.scorm) {
    const api = findApi(window)
    if (api) {
      lms = connect(api)
      lmsFailed = lms === null
    }
  }
  const student = lms?.studentId ?? ''
  const seeds = items.map((item) => seedFor(student, item))
  const keys = new Set(items.map((item, i) => workKey(item, seeds[i])))
  if (lms) setExerciseStore(lmsStore(lms, keys))
  const store = exerciseStore()
  const works = (): ReturnType<ExerciseStore['load']>[] =>
    items.map((item, i) => store.load(workKey(item, seeds[i])))
  const fromAddress = !config.scorm

  const hashOf = (index: number): string => {
    const current = parseRoute(location.hash, location.search)
    const shell = new URLSearchParams()
    const lang = current.shellParams.get('lang')
    if (lang) shell.set('lang', lang)
    shell.set('exercise', String(items[index].exercise))
    shell.set('seed', String(seeds[index]))
    if (fromAddress) shell.set('assignment', formatAssignment(items))
    return formatRoute(items[index].scene, new URLSearchParams(), shell)
  }
  const currentIndex = (): number => {
    const route = parseRoute(location.hash, location.search)
    return items.findIndex(
      (item, i) =>
        item.scene === route.path &&
        route.shellParams.get('exercise') === String(item.exercise) &&
        route.shellParams.get('seed') === String(seeds[i]),
    )
  }
  // Open on the first exercise not yet done (all done: the first), unless the address names one of them.
  if (currentIndex() < 0) {
    const firstOpen = works().findIndex((work) => !work?.correct)
    history.replaceState(history.state, '', hashOf(Math.max(0, firstOpen)))
  }

  startShell()

  const bar = el('nav', { className: 'assignment-bar' })
  const render = (): void => {
    const lang: Lang = document.documentElement.lang === 'pl' ? 'pl' : 'en'
    const t = translator(assignmentStrings, lang)
    const all = works()
    const summary = summarize(all, config.mastery)
    const here = currentIndex()
    bar.setAttribute('aria-label', t('assignment'))
    const list = el(
      'ol',
      { className: 'assignment-items' },
      items.map((item, i) => {
        const scene = SCENES.find((s) => s.id === item.scene)?.meta.title[lang] ?? item.scene
        const work = all[i]
        const mark = work?.correct ? ' ✓' : work?.attempts ? ' ✗' : ''
        const link = el('a', {
          text: `${t('item', { n: i + 1, scene, exercise: item.exercise })}${mark}`,
          attrs: {
            href: hashOf(i),
            ...(i === here ? { 'aria-current': 'step' } : {}),
            ...(mark ? { title: work?.correct ? t('solved') : t('tried') } : {}),
          },
        })
        return el('li', {}, [link])
      }),
    )
    const next = items.findIndex((_, i) => i > here && !all[i]?.correct)
    const status =
      summary.status === 'passed'
        ? t('passed')
        : summary.status === 'failed'
          ? t('failed', { mastery: config.mastery })
          : ''
    const parts: (Node | null)[] = [
      el('strong', { className: 'assignment-title', text: t('assignment') }),
      list,
      el('span', {
        className: 'assignment-score',
        text: `${t('score', { score: summary.raw, solved: summary.solved, count: items.length })} ${status}`.trim(),
      }),
      here >= 0 && all[here]?.correct && next >= 0
        ? button(t('next'), () => {
            location.hash = hashOf(next)
          })
        : null,
      lmsFailed
        ? el('span', { className: 'assignment-notice', text: t('lmsFailed'), attrs: { role: 'status' } })
        : null,
    ]
    bar.replaceChildren(...parts.filter((part): part is Node => part !== null))
  }
  document.querySelector('main')?.before(bar)
  render()
  window.addEventListener('hashchange', render)
  new MutationObserver(render).observe(document.documentElement, { attributeFilter: ['lang'] })

  onExerciseCheck((report) => {
    const index = items.findIndex(
      (item, i) =>
        item.scene === report.scene && item.exercise === report.exercise && seeds[i] === report.seed,
    )
    if (index < 0) return // another variant: practice, not the assignment
    if (lms && !lms.report(summarize(works(), config.mastery))) lmsFailed = true
    render()
  })
  window.addEventListener('pagehide', () => lms?.finish())
}

export type { AssignmentItem }
