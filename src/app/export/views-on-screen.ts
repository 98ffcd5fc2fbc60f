/**
 * What the export dialog reads off the screen for a figure: the shared renderer's views inside one scene's frame,
 * each with its caption, its place and the colours CSS paints behind it.
 */
import type { SharedRenderer } from '../../render/renderer'
import type { FigureOptions, FigureView } from './figure'

export interface ExportSize {
  readonly width: number
  readonly height: number
}

/** The renderer's views inside `frame`, in the renderer's order, as a figure draws them. */
export function viewsOnScreen(renderer: SharedRenderer | null | undefined, frame: HTMLElement): FigureView[] {
  if (!renderer) return []
  return renderer
    .viewList()
    .filter((view) => frame.contains(view.element))
    .map((view) => {
      const rect = view.element.getBoundingClientRect()
      const band = view.element.parentElement?.querySelector('.view-band')
      const caption = captionOf(band, view.element.getAttribute('aria-label') ?? '')
      const style = getComputedStyle(view.element)
      return {
        view,
        caption,
        rect: { left: rect.left, top: rect.top },
        background: opaque(style.backgroundColor) ?? pageBackground(),
        captionColor: getComputedStyle(band ?? view.element).color,
      }
    })
}

export function figureOptions(size: ExportSize, transparent: boolean, captions: boolean): FigureOptions {
  return { ...size, transparent, captions, pageBackground: pageBackground() }
}

/**
 * A view's caption in the figure: its band's text as the screen shows it (its visible parts apart, "α = 10,0° (x)
 * β = 45,0° (y)"), or where the band is empty the view's name up to its first colon or full stop (the rest of an
 * aria-label tells how to drag, which a figure does not need).
 */
function captionOf(band: Element | null | undefined, label: string): string {
  const clean = (text: string | null): string => (text ?? '').replace(/\s+/g, ' ').trim()
  const text = band ? visibleParts(band).map(clean).filter(Boolean).join('  ') : ''
  return text || clean(label.split(/[:.]\s/)[0])
}

/**
 * The texts of an element's innermost parts that the screen shows: a band may hold parts the presentation hides
 * (display: none has no boxes), and parts that CSS sets apart with no space between them in the text.
 */
function visibleParts(element: Element): string[] {
  if (element.getClientRects().length === 0) return []
  if (element.children.length === 0) return [element.textContent ?? '']
  return [...element.childNodes].flatMap((node) =>
    node instanceof Element ? visibleParts(node) : [node.textContent ?? ''],
  )
}

/** A CSS colour where it is not transparent. */
function opaque(color: string): string | null {
  return color === 'transparent' || /rgba\(.*,\s*0\)$/.test(color) ? null : color
}

function pageBackground(): string {
  return (
    opaque(getComputedStyle(document.body).backgroundColor) ??
    opaque(getComputedStyle(document.documentElement).backgroundColor) ??
    '#ffffff'
  )
}
