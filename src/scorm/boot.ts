/**
 * An assignment page and, inside an LMS, the SCORM 1.2 run-time.
 *
 * Before the shell starts: find the LMS's API (api.ts) and open a checked session (lms.ts), read the
 * student id, the language and the progress, merge the LMS's records with this browser's copy
 * (mergeRecords: the newer wins field by field, nothing is dropped), put a store over the merged
 * records in place (exercise-storage.ts), and open the first exercise not yet done with the
 * student's own seed.
 *
 * Every answer, hint and check is written at once to localStorage (keyed by package, student and
 * variant) and, when the LMS takes it, to the LMS: at each check at once, answers and hints within
 * WRITE_DELAY_MS, and at pagehide with LMSFinish. Whatever is not being saved is said in a
 * `role="alert"` notice in the student's language, and the bar shows "saved to the course" or
 * "not saved: …" beside the score.
 */
import {
  exerciseStore,
  localExerciseStore,
  mergeRecords,
  mergeWork,
  onExerciseCheck,
  parseRecords,
  setExerciseStore,
  setGraded,
  type ExerciseStore,
  type WorkRecords,
} from '../app/exercise-storage'
import { chooseLang, translator, type Lang, type Translate } from '../ui/i18n'
import { SCENES } from '../app/registry'
import { formatRoute, parseRoute } from '../app/route'
import { button, el } from '../ui/dom'
import packageFile from '../../scorm.config.json'
import { findApi } from './api'
import { formatAssignment, parseAssignment, seedFor, summarize, workKey } from './assignment'
import type { PackageConfig } from './detect'
import { openLms, type LmsSession, type Problem } from './lms'
import { assignmentStrings } from './strings'
import './assignment.css'

export { SUSPEND_LIMIT, suspendText } from './lms'

/** Answers and hints reach the LMS this long after the last change (a check goes at once). */
const WRITE_DELAY_MS = 1500
const LOCAL_PREFIX = 'animation-lab:scorm'
const BROWSER_ID_KEY = 'animation-lab:browser-id'

type AssignmentKey = keyof (typeof assignmentStrings)['en']

/** `pl`, `pl-PL`, `Polish`, `polski` → pl; `en-GB`, `English` → en; anything else null. */
function langOf(value: string | null | undefined): Lang | null {
  if (!value) return null
  if (/^(pl\b|pol)/i.test(value.trim())) return 'pl'
  if (/^(en\b|eng)/i.test(value.trim())) return 'en'
  return null
}

/** The language the package was built with: its assignment's in scorm.config.json, or the file's. */
function packageLang(assignment: string): Lang | null {
  const file = packageFile as { lang?: string; assignments?: { items: string; lang?: string }[] }
  const own = file.assignments?.find((a) => a.items === assignment)?.lang
  return langOf(own) ?? langOf(file.lang)
}

function storage(): Storage | null {
  try {
    return window.localStorage
  } catch {
    return null
  }
}

/** This browser's own random id (for a student whose id cannot be read), kept in localStorage. */
function browserId(): string {
  const store = storage()
  try {
    const kept = store?.getItem(BROWSER_ID_KEY)
    if (kept && /^[0-9a-f]{16}$/.test(kept)) return kept
  } catch {
    // Blocked: an id for this visit.
  }
  const bytes = crypto.getRandomValues(new Uint8Array(8))
  const id = [...bytes].map((b) => b.toString(16).padStart(2, '0')).join('')
  try {
    store?.setItem(BROWSER_ID_KEY, id)
  } catch {
    // Not kept: the next visit draws another.
  }
  return id
}

function errorText(t: Translate<AssignmentKey>, code: string): string {
  if (code === 'threw') return t('errorThrew')
  if (code === 'false') return t('errorFalse')
  if (code === 'init') return t('reasonNoApi')
  return t('errorCode', { code: code.replace(/[^\w-]/g, '').slice(0, 10) })
}

function noticeText(t: Translate<AssignmentKey>, problem: Problem): string {
  switch (problem.kind) {
    case 'read-failed':
      return t('noticeReadFailed', { error: errorText(t, problem.detail) })
    case 'write-refused':
      return t('noticeWriteRefused', { error: errorText(t, problem.detail) })
    case 'student-id':
      return t('noticeStudentId', {
        error:
          problem.detail === 'empty'
            ? '—'
            : problem.detail === 'init'
              ? t('reasonNoApi')
              : errorText(t, problem.detail),
      })
    case 'suspend-garbage':
      return t('noticeGarbage', { length: Number(problem.detail) })
  }
}

/** Starts the assignment, then the shell (`startShell`); falls back to the plain app on bad input. */
export function boot(config: PackageConfig, startShell: () => void): void {
  const items = parseAssignment(config.assignment)
  if (!items) {
    startShell()
    return
  }
  const api = config.scorm ? findApi(window) : null
  setGraded(true, api !== null)
  const noApi = config.scorm && api === null
  let aside: string | null = null
  let lmsRecords: WorkRecords | null = null
  let later: ((records: WorkRecords) => void) | null = null
  let render = (): void => {}
  let lms: LmsSession | null = null
  if (api)
    lms = openLms(api, {
      later: (ms, run) => window.setTimeout(run, ms),
      changed: () => render(),
      received: (records) => (later ? later(records) : (lmsRecords = records)),
      keepAside: (text) => (aside = text),
    })

  const student = config.scorm ? (lms?.studentId ?? `browser-${browserId()}`) : ''
  const seeds = items.map((item) => seedFor(student, item))
  const keys = items.map((item, i) => workKey(item, seeds[i]))
  const keySet = new Set(keys)

  if (config.scorm) {
    // This browser's copy, merged with the LMS's; both are written from here on.
    const localKey = `${LOCAL_PREFIX}:${config.assignment}:${student}`
    let memory: WorkRecords = {}
    try {
      memory = parseRecords(storage()?.getItem(localKey) ?? null) ?? {}
    } catch {
      memory = {}
    }
    if (lmsRecords) memory = mergeRecords(memory, lmsRecords)
    const persist = (): boolean => {
      try {
        const store = storage()
        if (!store) return false
        store.setItem(localKey, JSON.stringify(memory))
        return true
      } catch {
        return false
      }
    }
    if (aside !== null)
      try {
        storage()?.setItem(`${LOCAL_PREFIX}-aside:${config.assignment}:${student}`, aside)
      } catch {
        // Too big or blocked: it stays in the LMS, untouched.
      }
    persist()
    // What goes to suspend_data: the assignment's variants and every one the LMS held (none is dropped,
    // even when this visit's seeds differ: an unreadable student id).
    const lmsKeys = new Set(Object.keys(lmsRecords ?? {}))
    const assignmentRecords = (): WorkRecords =>
      Object.fromEntries(
        Object.keys(memory)
          .filter((key) => keySet.has(key) || lmsKeys.has(key))
          .map((key) => [key, memory[key]]),
      )
    const summary = () =>
      summarize(
        keys.map((key) => memory[key] ?? null),
        config.mastery,
      )
    let timer = 0
    const writeSoon = (): void => {
      if (!lms) return
      window.clearTimeout(timer)
      timer = window.setTimeout(() => lms?.write(summary(), assignmentRecords()), WRITE_DELAY_MS)
    }
    later = (records) => {
      for (const key of Object.keys(records)) lmsKeys.add(key)
      memory = mergeRecords(memory, records)
      persist()
      render()
    }
    const local = localExerciseStore()
    const store: ExerciseStore = {
      load: (key) => (keySet.has(key) ? (memory[key] ?? null) : local.load(key)),
      save(key, work) {
        if (!keySet.has(key)) return local.save(key, work)
        // Merged, not replaced: a record that came from the LMS after the panel read its own is kept.
        memory[key] = mergeWork(memory[key] ?? null, { ...work, answers: { ...work.answers } })!
        writeSoon()
        return persist()
      },
      keys: () => [...new Set([...Object.keys(memory), ...local.keys()])],
    }
    setExerciseStore(store)
    // This browser knew more than the LMS (a save the LMS refused last time): send it now.
    if (lms && lmsRecords && JSON.stringify(assignmentRecords()) !== JSON.stringify(lmsRecords))
      lms.write(summary(), assignmentRecords())
    onExerciseCheck((report) => {
      if (!keySet.has(`${report.scene}:${report.exercise}:${report.seed}`)) return // practice
      window.clearTimeout(timer)
      lms?.write(summary(), assignmentRecords())
      render()
    })
    window.addEventListener('pagehide', () => {
      window.clearTimeout(timer)
      lms?.finish(summary(), assignmentRecords())
    })
  } else {
    onExerciseCheck(() => render())
  }

  const store = exerciseStore()
  const works = () => keys.map((key) => store.load(key))
  const fromAddress = !config.scorm
  // The language: the LMS's preference, then the student's own choice, then the package's, then the browser's.
  const startLang: Lang | null = config.scorm
    ? (langOf(lms?.language) ??
      chooseLang(new URLSearchParams(), storage(), packageLang(config.assignment) ?? navigator.language))
    : null

  const hashOf = (index: number): string => {
    const current = parseRoute(location.hash, location.search)
    const shell = new URLSearchParams()
    const lang = current.shellParams.get('lang') ?? startLang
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
  const notices = el('div', { className: 'assignment-notices' })
  let shownNotices = ''
  const renderNotices = (t: Translate<AssignmentKey>, lang: Lang): void => {
    const texts = [
      ...(noApi ? [t('noticeNoApi')] : []),
      ...(lms?.problems() ?? []).map((p) => noticeText(t, p)),
    ]
    // Rebuilt only when they change, so that a screen reader hears each alert once.
    const signature = `${lang}|${texts.join('|')}`
    if (signature === shownNotices) return
    shownNotices = signature
    notices.replaceChildren(
      ...texts.map((text) => el('p', { className: 'assignment-notice', text, attrs: { role: 'alert' } })),
    )
  }
  const connectionText = (t: Translate<AssignmentKey>): string | null => {
    if (!config.scorm) return null
    if (!lms) return t('notSaved', { reason: t('reasonNoApi') })
    const state = lms.connection()
    if (state.saved) {
      if (lms.problems().some((p) => p.kind === 'suspend-garbage'))
        return t('notSaved', { reason: t('reasonNotOurs') })
      return t('saved')
    }
    const error = errorText(t, state.detail)
    return t('notSaved', {
      reason:
        state.reason === 'read-failed'
          ? t('reasonReadFailed', { error })
          : t('reasonWriteRefused', { error }),
    })
  }
  render = (): void => {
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
    const connection = connectionText(t)
    const saved = lms?.connection().saved === true && connection === t('saved')
    const parts: (Node | null)[] = [
      el('strong', { className: 'assignment-title', text: t('assignment') }),
      list,
      el('span', {
        className: 'assignment-score',
        text: `${t('score', { score: summary.raw, solved: summary.solved, count: items.length })} ${status}`.trim(),
      }),
      connection
        ? el('span', {
            className: `assignment-connection ${saved ? 'saved' : 'not-saved'}`,
            text: connection,
            attrs: { role: 'status' },
          })
        : null,
      here >= 0 && all[here]?.correct && next >= 0
        ? button(t('next'), () => {
            location.hash = hashOf(next)
          })
        : null,
    ]
    bar.replaceChildren(...parts.filter((part): part is Node => part !== null))
    renderNotices(t, lang)
  }
  document.querySelector('main')?.before(bar, notices)
  render()
  window.addEventListener('hashchange', render)
  new MutationObserver(render).observe(document.documentElement, { attributeFilter: ['lang'] })
}
