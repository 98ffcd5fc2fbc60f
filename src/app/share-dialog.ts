/**
 * The share dialog (the toolbar's Share button, or `s`): a link to exactly the current state,
 * iframe code for it (a size preset or a custom size, the language, `embed=1`) with a live
 * preview, and a QR code of the link large enough to scan from the back of a lecture hall.
 *
 * Loaded on first use (the shell imports it dynamically), with the QR encoder (lean-qr), so
 * no scene's first frame waits for either.
 */
import { correction, generate } from 'lean-qr'
import type { Lang } from '../ui/i18n'
import { translator } from '../ui/i18n'
import { formatRoute, parseRoute } from './route'
import { shareStrings } from './share-strings'
import { button, el, uniqueId } from '../ui/controls'
import { openModal, type Modal } from '../ui/modal'
import './share.css'

const SIZE_PRESETS = [
  { width: 360, height: 300 },
  { width: 640, height: 400 },
  { width: 900, height: 600 },
] as const

/** Bounds on a custom size, in CSS pixels. */
const MIN_SIZE = { width: 360, height: 300 }
const MAX_SIZE = { width: 3840, height: 2160 }

/** Pixels per QR module, and the quiet zone in modules (the standard asks for 4). */
const QR_MODULE = 8
const QR_QUIET = 4

/**
 * The same address with the shell parameters set for an iframe: embed=1 and the language;
 * `origin` (a host's own setting) is dropped.
 */
export function embedAddress(link: string, lang: Lang): string {
  return withShellParams(link, (params) => {
    params.set('embed', '1')
    params.set('lang', lang)
  })
}

/** The link as students should get it: no embed=1, no origin=. */
export function shareLink(address: string): string {
  return withShellParams(address, (params) => {
    params.delete('embed')
    params.delete('origin')
  })
}

function withShellParams(address: string, change: (params: URLSearchParams) => void): string {
  const url = new URL(address)
  const route = parseRoute(url.hash, url.search)
  const search = new URLSearchParams(url.search)
  for (const name of ['embed', 'origin', 'lang']) search.delete(name)
  change(route.shellParams)
  const query = search.toString()
  return `${url.origin === 'null' ? `${url.protocol}//` : url.origin}${url.pathname}${query ? `?${query}` : ''}${formatRoute(route.path, route.sceneParams, route.shellParams)}`
}

function escapeAttribute(text: string): string {
  return text.replace(/&/g, '&amp;').replace(/"/g, '&quot;').replace(/</g, '&lt;').replace(/>/g, '&gt;')
}

/** The iframe code, as text to paste into a course page. */
export function iframeCode(src: string, width: number, height: number, title: string): string {
  return `<iframe src="${escapeAttribute(src)}" width="${width}" height="${height}" title="${escapeAttribute(title)}" allow="fullscreen" style="border:0"></iframe>`
}

/** A custom size from two fields: whole pixels within the bounds, or null. */
export function parseSize(width: string, height: string): { width: number; height: number } | null {
  const w = Number(width)
  const h = Number(height)
  if (!Number.isInteger(w) || !Number.isInteger(h)) return null
  if (w < MIN_SIZE.width || w > MAX_SIZE.width || h < MIN_SIZE.height || h > MAX_SIZE.height) return null
  return { width: w, height: h }
}

/** Draws the QR code of `text` on a canvas, QR_MODULE pixels a module, with the quiet zone. */
function drawQr(canvas: HTMLCanvasElement, text: string): void {
  const code = generate(text, { minCorrectionLevel: correction.M })
  const modules = code.size + 2 * QR_QUIET
  canvas.width = canvas.height = modules * QR_MODULE
  const context = canvas.getContext('2d')
  if (!context) return
  context.fillStyle = '#ffffff'
  context.fillRect(0, 0, canvas.width, canvas.height)
  context.fillStyle = '#000000'
  for (let y = 0; y < code.size; y++)
    for (let x = 0; x < code.size; x++)
      if (code.get(x, y))
        context.fillRect((x + QR_QUIET) * QR_MODULE, (y + QR_QUIET) * QR_MODULE, QR_MODULE, QR_MODULE)
}

export interface ShareOptions {
  lang: Lang
  /** The current state's absolute address (the shell flushes its URL writer first). */
  address(): string
  /** The scene's title, for the iframe's title attribute. */
  title: string
}

let open: Modal | null = null

/** Opens the dialog, or closes it when it is open (the `s` key toggles). */
export function toggleShareDialog(options: ShareOptions): Modal | null {
  if (open) {
    open.close()
    return null
  }
  open = createShareDialog(options)
  return open
}

/** A button that copies a field's text and says for two seconds whether it could (`done` or `failed`). */
function copyButton(
  field: HTMLInputElement | HTMLTextAreaElement,
  { label, done, failed }: { label: string; done: string; failed: string },
): HTMLButtonElement {
  let timer: ReturnType<typeof setTimeout> | undefined
  const say = (message: string): void => {
    copy.textContent = message
    clearTimeout(timer)
    timer = setTimeout(() => (copy.textContent = label), 2000)
  }
  const copy = button(label, () => {
    const value = field.value
    const fallback = (): void => {
      field.focus()
      field.select()
      // execCommand is deprecated but is the only way where the Clipboard API is not allowed (http, some iframes).
      say(document.execCommand?.('copy') ? done : failed)
    }
    if (navigator.clipboard?.writeText) navigator.clipboard.writeText(value).then(() => say(done), fallback)
    else fallback()
  })
  copy.classList.add('share-copy')
  copy.setAttribute('aria-live', 'polite')
  return copy
}

function createShareDialog(options: ShareOptions): Modal {
  const t = translator(shareStrings, options.lang)
  const link = shareLink(options.address())

  const linkField = el('input', {
    className: 'share-link',
    attrs: { type: 'text', readonly: '', id: uniqueId('share-link'), 'aria-label': t('link'), value: link },
  })
  linkField.value = link

  // The iframe: size, language, code and preview.
  let sizeIndex = 1
  let lang: Lang = options.lang
  const sizeSelect = el('select', { className: 'share-size', attrs: { id: uniqueId('share-size') } }, [
    ...SIZE_PRESETS.map((size, i) =>
      el('option', { text: `${size.width}×${size.height}`, attrs: { value: String(i) } }),
    ),
    el('option', { text: t('custom'), attrs: { value: 'custom' } }),
  ])
  sizeSelect.value = String(sizeIndex)
  const widthField = el('input', {
    attrs: {
      type: 'number',
      min: String(MIN_SIZE.width),
      max: String(MAX_SIZE.width),
      step: '1',
      value: '800',
      'aria-label': t('width'),
    },
  })
  const heightField = el('input', {
    attrs: {
      type: 'number',
      min: String(MIN_SIZE.height),
      max: String(MAX_SIZE.height),
      step: '1',
      value: '500',
      'aria-label': t('height'),
    },
  })
  const custom = el('span', { className: 'share-custom', attrs: { hidden: '' } }, [
    widthField,
    ' × ',
    heightField,
  ])
  const langSelect = el('select', { className: 'share-lang', attrs: { id: uniqueId('share-lang') } }, [
    el('option', { text: t('polish'), attrs: { value: 'pl' } }),
    el('option', { text: t('english'), attrs: { value: 'en' } }),
  ])
  langSelect.value = lang
  const code = el('textarea', {
    className: 'share-code',
    attrs: { readonly: '', rows: '4', 'aria-label': t('embed') },
  })
  const previewBox = el('div', { className: 'share-preview-box' })
  const preview = el('iframe', {
    className: 'share-preview',
    attrs: { title: t('preview'), loading: 'lazy' },
  })
  previewBox.append(preview)

  const size = (): { width: number; height: number } => {
    if (sizeIndex >= 0) return SIZE_PRESETS[sizeIndex]
    return parseSize(widthField.value, heightField.value) ?? SIZE_PRESETS[1]
  }
  let previewTimer: ReturnType<typeof setTimeout> | undefined
  const update = (): void => {
    const { width, height } = size()
    const src = embedAddress(link, lang)
    code.value = iframeCode(src, width, height, `Animation Lab: ${options.title}`)
    const customBad = sizeIndex < 0 && parseSize(widthField.value, heightField.value) === null
    widthField.toggleAttribute('aria-invalid', customBad)
    heightField.toggleAttribute('aria-invalid', customBad)
    // The preview shows the frame at its size, scaled down to fit the dialog.
    const scale = Math.min(1, 460 / width)
    preview.width = String(width)
    preview.height = String(height)
    preview.style.transform = `scale(${scale})`
    previewBox.style.width = `${Math.round(width * scale)}px`
    previewBox.style.height = `${Math.round(height * scale)}px`
    clearTimeout(previewTimer)
    // A new address reloads the preview: wait until the typing stops.
    previewTimer = setTimeout(() => {
      if (preview.src !== src) preview.src = src
    }, 300)
  }
  sizeSelect.addEventListener('change', () => {
    sizeIndex = sizeSelect.value === 'custom' ? -1 : Number(sizeSelect.value)
    custom.hidden = sizeIndex >= 0
    update()
  })
  widthField.addEventListener('input', update)
  heightField.addEventListener('input', update)
  langSelect.addEventListener('change', () => {
    lang = langSelect.value === 'pl' ? 'pl' : 'en'
    update()
  })

  const qr = el('canvas', { className: 'share-qr', attrs: { role: 'img', 'aria-label': t('qrAlt') } })
  drawQr(qr, link)

  const closeButton = button(t('close'), () => modal.close(), { class: 'share-close' })
  const copyWords = { label: t('copy'), done: t('copied'), failed: t('copyFailed') }
  const modal = openModal({
    name: 'share',
    title: t('title'),
    children: [
      el('div', { className: 'share-columns' }, [
        el('div', { className: 'share-main' }, [
          el('label', { text: t('link'), attrs: { for: linkField.id } }),
          el('div', { className: 'share-row' }, [linkField, copyButton(linkField, copyWords)]),
          el('h3', { text: t('embed') }),
          el('div', { className: 'share-row' }, [
            el('label', { text: t('size'), attrs: { for: sizeSelect.id } }),
            sizeSelect,
            custom,
            el('label', { text: t('language'), attrs: { for: langSelect.id } }),
            langSelect,
          ]),
          el('div', { className: 'share-row' }, [code, copyButton(code, copyWords)]),
          el('h3', { text: t('preview') }),
          previewBox,
        ]),
        el('figure', { className: 'share-qr-figure' }, [qr, el('figcaption', { text: t('qr') })]),
      ]),
      closeButton,
    ],
    onClose: () => {
      clearTimeout(previewTimer)
      preview.src = 'about:blank'
      if (open === modal) open = null
    },
  })
  update()
  linkField.focus()
  linkField.select()

  return modal
}
