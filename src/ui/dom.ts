/**
 * The DOM helpers everything uses, the shell's first chunk included: an element with its class, text,
 * attributes and children, a button, and a box that scrolls. The fields (src/ui/controls.ts, which re-exports these) load with
 * the panels, after a scene's first frame; nothing here ever sets innerHTML.
 */
type Child = Node | string | null | undefined | false

/** Creates an element with a class, text or attributes, and children. */
export function el<K extends keyof HTMLElementTagNameMap>(
  tag: K,
  props: { className?: string; text?: string; attrs?: Record<string, string> } = {},
  children: Child[] = [],
): HTMLElementTagNameMap[K] {
  const element = document.createElement(tag)
  if (props.className) element.className = props.className
  if (props.text !== undefined) element.textContent = props.text
  if (props.attrs) for (const [name, value] of Object.entries(props.attrs)) element.setAttribute(name, value)
  for (const child of children) if (child) element.append(child)
  return element
}

export function button(
  label: string,
  onClick: () => void,
  attrs: Record<string, string> = {},
): HTMLButtonElement {
  const b = el('button', { text: label, attrs: { type: 'button', ...attrs } })
  b.addEventListener('click', onClick)
  return b
}

/**
 * A box that scrolls sideways where its content (a wide table or formula) does not fit: focusable, so that the
 * keyboard can scroll it too (WCAG 2.1.1), and named for a screen reader.
 */
export function scrollBox(className: string, name: string, content: readonly Node[]): HTMLElement {
  return el('div', { className, attrs: { tabindex: '0', role: 'group', 'aria-label': name } }, [...content])
}
