/**
 * The two DOM helpers everything uses, the shell's first chunk included: an element with its class, text,
 * attributes and children, and a button. The fields (src/ui/controls.ts, which re-exports these) load with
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
