/**
 * A modal dialog over the page, the one shape of the share and export dialogs: a titled `role="dialog"` box and a
 * backdrop, closed by Escape, by a click beside it and by its own close button; on closing, the focus goes back to
 * where it was when the dialog opened.
 */
import { el, uniqueId } from './controls'

export interface Modal {
  readonly element: HTMLElement
  /** Closes the dialog; a second call does nothing. */
  close(): void
  readonly closed: boolean
}

export interface ModalOptions {
  /** The class stem: the dialog is `.<name>-dialog`, its backdrop `.<name>-backdrop`, its title `#<name>-title-N`. */
  readonly name: string
  readonly title: string
  readonly children: readonly (Node | null)[]
  /** Runs first when the dialog closes (stop what it was doing). */
  readonly onClose?: () => void
}

export function openModal(options: ModalOptions): Modal {
  const returnFocus = document.activeElement as HTMLElement | null
  const titleId = uniqueId(`${options.name}-title`)
  const element = el(
    'div',
    {
      className: `${options.name}-dialog`,
      attrs: { role: 'dialog', 'aria-modal': 'true', 'aria-labelledby': titleId },
    },
    [el('h2', { text: options.title, attrs: { id: titleId } }), ...options.children],
  )
  const backdrop = el('div', { className: `${options.name}-backdrop` })
  let closed = false
  const close = (): void => {
    if (closed) return
    closed = true
    options.onClose?.()
    element.remove()
    backdrop.remove()
    returnFocus?.focus?.({ preventScroll: true })
  }
  element.addEventListener('keydown', (event) => {
    if (event.key !== 'Escape') return
    event.stopPropagation()
    close()
  })
  backdrop.addEventListener('click', () => close())
  document.body.append(backdrop, element)
  return {
    element,
    close,
    get closed() {
      return closed
    },
  }
}
