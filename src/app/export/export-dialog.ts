/**
 * The export dialog (the toolbar's Export button, or `e`), written once for every scene: the figure as PNG, a
 * clip of the scene's motion as WebM, the numbers behind the view as CSV. A scene declares only its data in its
 * folder (src/scenes/<id>/export.ts, SceneExport in ./table.ts); the dialog draws (./figure.ts), encodes
 * (./clip.ts), formats (./csv.ts) and downloads.
 *
 * It loads on first use (the shell imports it dynamically), with webm-muxer, so no scene's first frame waits for it.
 * Whatever fails (a size the GPU cannot make, a lost context, a cancelled clip) is said in the dialog; the scene
 * stays as it was.
 */
import type { Lang } from '../../ui/i18n'
import { translator } from '../../ui/i18n'
import type { SharedRenderer } from '../../render/renderer'
import type { ShellView, ShownScene } from '../shell-context'
import { button, el, uniqueId } from '../../ui/controls'
import { downloadBlob } from '../../ui/download'
import { openModal, type Modal } from '../../ui/modal'
import { CLIP_FPS, ClipCancelled, canEncodeVideo, encodeClip } from './clip'
import { formatCsv } from './csv'
import { fileName } from './file-name'
import { exportStrings } from './export-strings'
import { FigureFailure, drawFigure, type FigureView } from './figure'
import { figureOptions, viewsOnScreen, type ExportSize } from './views-on-screen'
import { snapshotTable } from './snapshot-table'
import { MAX_CLIP_SECONDS, type SceneExport } from './table'
import './export.css'

/** Each scene's declaration, found in its folder: a chunk of its own, loaded when the dialog opens. */
const declarations = import.meta.glob<{ default: SceneExport<unknown> }>('../../scenes/*/export.ts')

interface ExportDialogOptions {
  readonly lang: Lang
  /** The scene shown when the dialog opened. */
  readonly scene: ShownScene
  readonly renderer: SharedRenderer | null | undefined
  /** The scene shown now (a clip stops when the scene is left). */
  shown(): ShownScene | null
}

const PNG_SIZES = [null, { width: 1920, height: 1080 }, { width: 3840, height: 2160 }] as const
const CLIP_SIZES = [null, { width: 1920, height: 1080 }] as const

let open: Modal | null = null

/** Opens the dialog for the scene the shell shows, or closes it where it is open. */
export async function toggleExportDialog(shell: ShellView): Promise<void> {
  if (open) return open.close()
  const scene = shell.mounted
  if (!scene) return
  const options: ExportDialogOptions = {
    lang: shell.lang,
    scene,
    renderer: shell.renderer,
    shown: () => shell.mounted,
  }
  const load = declarations[`../../scenes/${scene.entry.id}/export.ts`]
  const declared: SceneExport<unknown> = load ? (await load()).default : {}
  if (open || shell.mounted !== scene) return // opened twice, or the scene left while it loaded
  open = createExportDialog(options, declared)
}

/** An even size (VP8 wants even sides), at least 2×2. */
const even = (n: number): number => Math.max(2, Math.floor(n / 2) * 2)

function createExportDialog(options: ExportDialogOptions, declared: SceneExport<unknown>): Modal {
  const { lang, scene } = options
  const t = translator(exportStrings, lang)
  const instance = scene.instance as unknown
  const windowSize = (): ExportSize => ({
    width: even(options.renderer?.canvas.clientWidth || window.innerWidth),
    height: even(options.renderer?.canvas.clientHeight || window.innerHeight),
  })
  const stateText = (): string => {
    if (declared.fileState) return declared.fileState(instance)
    try {
      return [...scene.definition.encode(scene.state).values()].join('_')
    } catch {
      return ''
    }
  }
  const message = el('p', { className: 'export-message', attrs: { role: 'status', 'aria-live': 'polite' } })
  const say = (text: string, failure = false): void => {
    message.textContent = text
    message.classList.toggle('export-failure', failure)
  }
  const sayFigureFailure = (error: unknown, size: ExportSize): void => {
    if (error instanceof FigureFailure)
      say(error.reason === 'lost' ? t('contextLost') : t('sizeTooLarge', sizeVars(size)), true)
    else say(t('failed', { reason: error instanceof Error ? error.message : String(error) }), true)
  }

  // ----- the views -----
  const views = viewsOnScreen(options.renderer, scene.frame.views)
  const viewSelect = el('select', { className: 'export-views', attrs: { id: uniqueId('export-views') } }, [
    el('option', { text: t('allViews'), attrs: { value: 'all' } }),
    ...views.map((part, index) =>
      el('option', {
        text: part.view.element.getAttribute('aria-label') ?? String(index + 1),
        attrs: { value: String(index) },
      }),
    ),
  ])
  const chosenViews = (): FigureView[] => {
    const all = viewsOnScreen(options.renderer, scene.frame.views)
    if (viewSelect.value === 'all') return all
    const one = all[Number(viewSelect.value)]
    return one ? [one] : all
  }
  const sizeOptions = (sizes: readonly (ExportSize | null)[]): HTMLOptionElement[] =>
    sizes.map((size, index) =>
      el('option', {
        text: size ? `${size.width}×${size.height}` : t('windowSize', sizeVars(windowSize())),
        attrs: { value: String(index) },
      }),
    )
  const chosenSize = (select: HTMLSelectElement, sizes: typeof PNG_SIZES | typeof CLIP_SIZES) =>
    sizes[Number(select.value)] ?? windowSize()

  // ----- PNG -----
  const pngSize = el(
    'select',
    { className: 'export-png-size', attrs: { id: uniqueId('export-size') } },
    sizeOptions(PNG_SIZES),
  )
  pngSize.value = '1'
  const transparent = el('input', { attrs: { type: 'checkbox', id: uniqueId('export-transparent') } })
  const pngButton = button(t('downloadPng'), () => savePng(), { class: 'export-png' })
  /** The scene was mounted again (a language switch, a restored context) or left: this dialog is of the old one. */
  const stale = (): boolean => {
    if (options.shown() === scene && scene.frame.views.isConnected) return false
    modal.close()
    return true
  }
  const savePng = (): void => {
    if (stale()) return
    if (recording) return say(t('busy'), true)
    const renderer = options.renderer
    const size = chosenSize(pngSize, PNG_SIZES)
    if (!renderer) return say(t('contextLost'), true)
    const canvas = document.createElement('canvas')
    try {
      drawFigure(renderer, chosenViews(), figureOptions(size, transparent.checked, true), canvas)
    } catch (error) {
      canvas.width = canvas.height = 0
      return sayFigureFailure(error, size)
    }
    const name = fileName(scene.entry.id, stateText(), 'png')
    canvas.toBlob((blob) => {
      canvas.width = canvas.height = 0
      if (!blob) return say(t('sizeTooLarge', sizeVars(size)), true)
      downloadBlob(blob, name)
      say(t('done', { file: name }))
    }, 'image/png')
  }

  // ----- WebM -----
  const motion = declared.motion
  const seconds = motion ? Math.min(MAX_CLIP_SECONDS, Math.max(1 / CLIP_FPS, motion.seconds(instance))) : 0
  const frames = Math.max(1, Math.round(seconds * CLIP_FPS))
  const clipSize = el(
    'select',
    { className: 'export-clip-size', attrs: { id: uniqueId('export-clip-size') } },
    sizeOptions(CLIP_SIZES),
  )
  const progress = el('progress', {
    className: 'export-progress',
    attrs: { max: String(frames), value: '0', 'aria-label': t('clipProgress') },
  })
  progress.hidden = true
  const clipButton = button(t('recordWebm'), () => void recordClip(), { class: 'export-webm' })
  const cancelButton = button(t('cancel'), () => controller?.abort(), { class: 'export-cancel' })
  cancelButton.hidden = true
  let recording = false
  let controller: AbortController | null = null
  const clipNote = !motion
    ? t('noMotion')
    : !canEncodeVideo()
      ? t('noEncoder')
      : t('clipAbout', {
          seconds: String(Math.round(seconds * 10) / 10).replace('.', lang === 'pl' ? ',' : '.'),
        })
  clipButton.disabled = !motion || !canEncodeVideo()
  const recordClip = async (): Promise<void> => {
    const renderer = options.renderer
    if (!motion || recording || !renderer || stale()) return
    const size = chosenSize(clipSize, CLIP_SIZES)
    recording = true
    controller = new AbortController()
    const signal = controller.signal
    clipButton.disabled = pngButton.disabled = true
    cancelButton.hidden = progress.hidden = false
    progress.value = 0
    const clip = motion.start(instance)
    const canvas = document.createElement('canvas')
    const scratch = {}
    const name = fileName(scene.entry.id, stateText(), 'webm')
    try {
      const blob = await encodeClip({
        ...size,
        frames,
        signal,
        draw: async (index) => {
          await clip.at(index / CLIP_FPS)
          if (options.shown() !== scene || modal.closed) controller?.abort()
          if (signal.aborted) throw new ClipCancelled()
          drawFigure(renderer, chosenViews(), figureOptions(size, false, true), canvas, scratch)
          return canvas
        },
        progress: (done) => {
          progress.value = done
          say(t('recording', { frame: String(done), frames: String(frames) }))
        },
      })
      downloadBlob(blob, name)
      say(t('done', { file: name }))
    } catch (error) {
      if (error instanceof ClipCancelled || signal.aborted) say(t('cancelled'))
      else sayFigureFailure(error, size)
    } finally {
      canvas.width = canvas.height = 0
      if (options.shown() === scene) clip.restore()
      recording = false
      controller = null
      clipButton.disabled = pngButton.disabled = false
      cancelButton.hidden = progress.hidden = true
    }
  }

  // ----- CSV -----
  const csvButton = button(t('downloadCsv'), () => saveCsv(), { class: 'export-csv' })
  const saveCsv = (): void => {
    if (stale()) return
    try {
      const snapshot = scene.instance?.inspect() ?? null
      const table = declared.table?.(instance, snapshot, lang) ?? snapshotTable(snapshot, lang)
      const name = fileName(scene.entry.id, stateText(), 'csv')
      // The byte order mark tells Excel the file is UTF-8 (°, ą, ‖ in the header).
      downloadBlob(new Blob(['\uFEFF', formatCsv(table, lang)], { type: 'text/csv;charset=utf-8' }), name)
      say(t('done', { file: name }))
    } catch (error) {
      say(t('failed', { reason: error instanceof Error ? error.message : String(error) }), true)
    }
  }

  // ----- the dialog -----
  const field = (label: string, control: HTMLElement): HTMLElement =>
    el('span', { className: 'export-field' }, [
      el('label', { text: label, attrs: { for: control.id } }),
      control,
    ])
  const modal = openModal({
    name: 'export',
    title: t('title'),
    children: [
      el('section', { className: 'export-section' }, [
        el('h3', { text: t('figure') }),
        el('div', { className: 'export-row' }, [
          views.length > 1 ? field(t('whichViews'), viewSelect) : null,
          field(t('size'), pngSize),
          el('span', { className: 'export-field' }, [
            transparent,
            el('label', { text: t('transparent'), attrs: { for: transparent.id } }),
          ]),
        ]),
        pngButton,
      ]),
      el('section', { className: 'export-section' }, [
        el('h3', { text: t('clip') }),
        el('p', {
          className: `export-note${motion && canEncodeVideo() ? '' : ' export-warning'}`,
          text: clipNote,
        }),
        el('div', { className: 'export-row' }, [field(t('size'), clipSize)]),
        el('div', { className: 'export-row' }, [clipButton, progress, cancelButton]),
      ]),
      el('section', { className: 'export-section' }, [
        el('h3', { text: t('table') }),
        el('p', { className: 'export-note', text: t('tableAbout') }),
        csvButton,
      ]),
      message,
      button(t('close'), () => modal.close(), { class: 'export-close' }),
    ],
    onClose: () => {
      controller?.abort()
      window.removeEventListener('hashchange', modal.close)
      if (open === modal) open = null
    },
  })
  window.addEventListener('hashchange', modal.close)
  pngButton.focus()
  return modal
}

const sizeVars = (size: ExportSize): Record<string, string> => ({
  width: String(size.width),
  height: String(size.height),
})
