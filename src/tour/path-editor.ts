/**
 * The overview's editor of an own path (issue 25, src/tour/path.ts): a checkbox for each step in the list by
 * section, and beside it the path in its order, one row a step, with its own note and where the note shows.
 *
 * Reordering works by drag (the row's handle) and by keyboard: Alt+↑ / Alt+↓ anywhere in a row, or the row's
 * "move up" / "move down" buttons; each move is announced in a polite live region. The path leaves as a link
 * (`#/tour/1?path=…`, checked against the address's length limit) or a JSON file, and comes back from a file;
 * a file that is not a path gets its message beside the control and the path stays as it was.
 */
import { translator, type Lang } from '../ui/i18n'
import { MAX_HASH_LENGTH } from '../app/route'
import { formatCount } from '../ui/format'
import { button, el } from '../ui/dom'
import { downloadBlob } from '../ui/download'
import {
  MAX_NOTE_LENGTH,
  MAX_PATH_FILE_BYTES,
  PATH_FILE_FORMAT,
  parsePathFile,
  pathToFile,
  stepIndex,
  type NotePlace,
  type OwnPath,
  type PathStop,
} from './path'
import { SECTIONS, SECTION_ORDER, STEPS } from './steps'
import { strings } from './strings'

export interface PathEditorOptions {
  readonly lang: Lang
  /** The path the editor starts from (the one playing, or the one last edited). */
  readonly initial: OwnPath
  /** The address (hash) of a path's first step. */
  hashFor(path: OwnPath): string
  /** Plays a path from its first step; null plays the built-in tour. */
  play(path: OwnPath | null): void
  /** Every change, so that the overview opened again shows the same draft. */
  changed(path: OwnPath): void
}

export interface PathEditor {
  /** The steps by section, each with its checkbox. */
  readonly picker: HTMLElement
  /** The path, its notes and its link and file. */
  readonly panel: HTMLElement
}

/** "3 kroki", "5 kroków", "1 step": Intl.PluralRules through formatCount. */
export function stepCount(count: number, lang: Lang): string {
  return lang === 'pl'
    ? formatCount(count, lang, { one: 'krok', few: 'kroki', many: 'kroków', other: 'kroku' })
    : formatCount(count, lang, { one: 'step', other: 'steps' })
}

/** "4002 znaki", "4213 znaków", "4,213 characters". */
function characterCount(count: number, lang: Lang): string {
  return lang === 'pl'
    ? formatCount(count, lang, { one: 'znak', few: 'znaki', many: 'znaków', other: 'znaku' })
    : formatCount(count, lang, { one: 'character', other: 'characters' })
}

function titleOf(id: string, lang: Lang): string {
  return STEPS[stepIndex(id) ?? 0].title[lang]
}

export function createPathEditor(options: PathEditorOptions): PathEditor {
  const { lang } = options
  const t = translator(strings, lang)
  let path: PathStop[] = [...options.initial]

  const boxes = new Map<string, HTMLInputElement>()
  const groups = SECTION_ORDER.map((section) => {
    const items = STEPS.flatMap((step, index) => {
      if (step.section !== section) return []
      const box = el('input', {
        className: 'tour-path-pick',
        attrs: {
          type: 'checkbox',
          'data-id': step.id,
          'aria-label': t('pathPick', { title: step.title[lang] }),
        },
      })
      box.checked = path.some((stop) => stop.id === step.id)
      box.addEventListener('change', () => toggle(step.id, box.checked))
      boxes.set(step.id, box)
      return [
        el('li', {}, [
          el('label', { className: 'tour-path-pick-label' }, [
            box,
            el('span', { text: `${index + 1}. ${step.title[lang]}` }),
          ]),
        ]),
      ]
    })
    return el('section', { className: 'tour-overview-section' }, [
      el('h3', { text: SECTIONS[section].title[lang] }),
      el('ol', {}, items),
    ])
  })
  const picker = el('div', { className: 'tour-overview-groups tour-path-picker' }, groups)

  const count = el('p', { className: 'tour-path-count' })
  const list = el('ol', { className: 'tour-path-list' })
  const live = el('p', {
    className: 'visually-hidden',
    attrs: { 'aria-live': 'polite', role: 'status' },
  })
  const link = el('input', {
    className: 'tour-path-link',
    attrs: { type: 'text', readonly: '', id: 'tour-path-link', spellcheck: 'false' },
  })
  const message = el('p', {
    className: 'tour-path-message',
    attrs: { role: 'status', 'aria-live': 'polite' },
  })
  const playButton = button(t('pathPlay'), () => options.play(path), { class: 'tour-path-play' })
  const copyButton = button(t('pathCopy'), () => void copyLink(), { class: 'tour-path-copy' })
  const saveButton = button(t('pathSave'), () => save(), { class: 'tour-path-save' })
  const fileInput = el('input', {
    className: 'tour-path-file',
    attrs: { type: 'file', accept: '.json,application/json' },
  })
  fileInput.addEventListener('change', () => void load())
  const panel = el(
    'section',
    { className: 'tour-path-editor', attrs: { 'aria-labelledby': 'tour-path-title' } },
    [
      el('h3', { text: t('pathTitle'), attrs: { id: 'tour-path-title' } }),
      el('p', { className: 'tour-path-hint', text: t('pathHint') }),
      count,
      list,
      live,
      el('div', { className: 'tour-path-actions' }, [
        playButton,
        button(t('pathBuiltIn'), () => options.play(null), { class: 'tour-path-builtin' }),
        button(t('pathClear'), () => setPath([]), { class: 'tour-path-clear' }),
      ]),
      el('div', { className: 'tour-path-share' }, [
        el('label', { text: t('pathLink'), attrs: { for: 'tour-path-link' } }),
        link,
        copyButton,
      ]),
      el('div', { className: 'tour-path-files' }, [
        saveButton,
        // The file control is its label, drawn as a button; the input inside keeps the focus and the keys.
        el('label', { className: 'tour-path-load' }, [fileInput, el('span', { text: t('pathLoad') })]),
      ]),
      message,
    ],
  )

  function setPath(next: PathStop[]): void {
    path = next
    for (const [id, box] of boxes) box.checked = path.some((stop) => stop.id === id)
    renderList()
    options.changed(path)
  }

  function toggle(id: string, on: boolean): void {
    const title = titleOf(id, lang)
    if (on && !path.some((stop) => stop.id === id)) {
      path = [...path, { id }]
      live.textContent = t('pathAdded', { title, n: path.length, total: path.length })
    } else if (!on) {
      path = path.filter((stop) => stop.id !== id)
      live.textContent = t('pathRemoved', { title })
    }
    renderList()
    options.changed(path)
  }

  /** Moves the stop at `from` to `to` and announces it; `focus` is the row's control to keep focused. */
  function move(from: number, to: number, focus?: string): void {
    if (to < 0 || to >= path.length || from === to) return
    const next = [...path]
    const [stop] = next.splice(from, 1)
    next.splice(to, 0, stop)
    path = next
    renderList()
    options.changed(path)
    live.textContent = t('pathMoved', { title: titleOf(stop.id, lang), n: to + 1, total: path.length })
    if (focus) list.querySelector<HTMLElement>(`li[data-id="${stop.id}"] ${focus}`)?.focus()
  }

  function setNote(index: number, text: string, place: NotePlace): void {
    const next = [...path]
    next[index] = text.trim() === '' ? { id: path[index].id } : { id: path[index].id, note: { text, place } }
    path = next
    updateLink()
    options.changed(path)
  }

  function row(stop: PathStop, index: number): HTMLElement {
    const title = titleOf(stop.id, lang)
    const note = el('textarea', {
      className: 'tour-path-note',
      attrs: {
        rows: '1',
        maxlength: String(MAX_NOTE_LENGTH),
        'aria-label': t('pathNote', { title }),
        placeholder: t('pathNotePlaceholder'),
      },
    })
    note.value = stop.note?.text ?? ''
    const place = el(
      'select',
      { className: 'tour-path-place', attrs: { 'aria-label': t('pathPlace', { title }) } },
      [
        el('option', { text: t('pathPlaceScreen'), attrs: { value: 'screen' } }),
        el('option', { text: t('pathPlacePresenter'), attrs: { value: 'presenter' } }),
      ],
    )
    place.value = stop.note?.place ?? 'screen'
    const update = (): void =>
      setNote(index, note.value, place.value === 'presenter' ? 'presenter' : 'screen')
    note.addEventListener('input', update)
    place.addEventListener('change', update)
    const up = button('↑', () => move(index, index - 1, '.tour-path-up'), {
      class: 'tour-path-up',
      'aria-label': t('pathUp', { title }),
      title: t('pathUp', { title }),
    })
    up.disabled = index === 0
    const down = button('↓', () => move(index, index + 1, '.tour-path-down'), {
      class: 'tour-path-down',
      'aria-label': t('pathDown', { title }),
      title: t('pathDown', { title }),
    })
    down.disabled = index === path.length - 1
    const remove = button(
      '×',
      () => {
        boxes.get(stop.id)!.checked = false
        toggle(stop.id, false)
      },
      {
        class: 'tour-path-remove',
        'aria-label': t('pathRemove', { title }),
        title: t('pathRemove', { title }),
      },
    )
    // Only the handle starts a drag, so that the mouse still selects text in the note.
    const handle = el('span', { className: 'tour-path-handle', text: '⠿', attrs: { 'aria-hidden': 'true' } })
    const item = el('li', { className: 'tour-path-stop', attrs: { 'data-id': stop.id } }, [
      el('div', { className: 'tour-path-stop-head' }, [
        handle,
        el('span', { className: 'tour-path-position', text: `${index + 1}.` }),
        el('span', { className: 'tour-path-step-title', text: title }),
        up,
        down,
        remove,
      ]),
      el('div', { className: 'tour-path-stop-note' }, [note, place]),
    ])
    item.addEventListener('keydown', (event) => {
      if (!event.altKey || (event.key !== 'ArrowUp' && event.key !== 'ArrowDown')) return
      event.preventDefault()
      const target = event.target as HTMLElement
      const focus = target.classList.contains('tour-path-note')
        ? '.tour-path-note'
        : target.classList.contains('tour-path-place')
          ? '.tour-path-place'
          : event.key === 'ArrowUp'
            ? '.tour-path-up'
            : '.tour-path-down'
      move(index, event.key === 'ArrowUp' ? index - 1 : index + 1, focus)
    })
    // Drag: the row carries its position; a drop over another row puts it there.
    item.addEventListener('dragstart', (event) => {
      event.dataTransfer?.setData('text/plain', String(index))
      if (event.dataTransfer) event.dataTransfer.effectAllowed = 'move'
      item.classList.add('tour-path-dragging')
    })
    handle.addEventListener('pointerdown', () => (item.draggable = true))
    item.addEventListener('pointerup', () => (item.draggable = false))
    item.addEventListener('dragend', () => {
      item.draggable = false
      item.classList.remove('tour-path-dragging')
    })
    item.addEventListener('dragover', (event) => {
      event.preventDefault()
      if (event.dataTransfer) event.dataTransfer.dropEffect = 'move'
    })
    item.addEventListener('drop', (event) => {
      event.preventDefault()
      const from = Number(event.dataTransfer?.getData('text/plain'))
      if (Number.isInteger(from) && from >= 0 && from < path.length) move(from, index)
    })
    return item
  }

  function renderList(): void {
    count.textContent = path.length === 0 ? t('pathEmpty') : stepCount(path.length, lang)
    list.replaceChildren(...path.map(row))
    playButton.disabled = path.length === 0
    saveButton.disabled = path.length === 0
    updateLink()
  }

  /** The link, or the reason there is none: the address would pass the length the app reads. */
  function updateLink(): void {
    const hash = options.hashFor(path)
    const tooLong = hash.length > MAX_HASH_LENGTH
    link.value = path.length === 0 || tooLong ? '' : `${location.href.split('#')[0]}${hash}`
    copyButton.disabled = link.value === ''
    playButton.disabled = path.length === 0 || tooLong
    link.setAttribute('aria-invalid', String(tooLong))
    if (tooLong) {
      say(
        t('pathTooLong', {
          length: characterCount(hash.length, lang),
          max: characterCount(MAX_HASH_LENGTH, lang),
        }),
        true,
      )
      message.dataset.kind = 'tooLong'
    } else if (message.dataset.kind === 'tooLong') say('', false)
  }

  function say(text: string, problem: boolean): void {
    message.textContent = text
    message.classList.toggle('tour-path-problem', problem)
    delete message.dataset.kind
  }

  async function copyLink(): Promise<void> {
    try {
      await navigator.clipboard.writeText(link.value)
      say(t('pathCopied'), false)
    } catch {
      link.select()
      say(t('pathCopyFailed'), true)
    }
  }

  function save(): void {
    const name = 'animation-lab-path.json'
    const blob = new Blob([`${JSON.stringify(pathToFile(path), null, 2)}\n`], { type: 'application/json' })
    downloadBlob(blob, name)
    say(t('pathSaved', { name }), false)
  }

  async function load(): Promise<void> {
    const file = fileInput.files?.[0]
    fileInput.value = ''
    if (!file) return
    if (file.size > MAX_PATH_FILE_BYTES) {
      say(t('pathTooBig', { max: MAX_PATH_FILE_BYTES / 1000 }), true)
      return
    }
    let text: string
    try {
      text = await file.text()
    } catch {
      say(t('pathReadFailed'), true)
      return
    }
    const parsed = parsePathFile(text)
    if (!parsed.ok) {
      const problems = {
        notJson: t('pathNotJson'),
        notPath: t('pathNotPath', { format: PATH_FILE_FORMAT }),
        newerVersion: t('pathNewerVersion'),
        noKnownStep: t('pathNoKnownStep'),
      }
      say(problems[parsed.problem], true)
      return
    }
    setPath([...parsed.path])
    const counted = stepCount(parsed.path.length, lang)
    say(
      parsed.skipped.length > 0
        ? t('pathLoadedSkipped', { count: counted, ids: parsed.skipped.slice(0, 5).join(', ') })
        : t('pathLoaded', { count: counted }),
      parsed.skipped.length > 0,
    )
  }

  renderList()
  return { picker, panel }
}
