/**
 * Typeset formulas with KaTeX. KaTeX (and its CSS and fonts, bundled by vite) is loaded only
 * by the scenes that call this, on first use.
 */
import { afterFirstFrame } from '../render/after-first-frame'

type Katex = typeof import('katex').default

let katexPromise: Promise<Katex> | null = null

function loadKatex(): Promise<Katex> {
  // After the first frame: the view first, the typeset formulas a moment later (the TeX shows meanwhile).
  katexPromise ??= afterFirstFrame()
    .then(() => Promise.all([import('katex'), import('katex/dist/katex.min.css')]))
    .then(([module]) => module.default)
  return katexPromise
}

/**
 * Renders TeX into `element` (replacing its content). While KaTeX loads, and if the TeX is
 * invalid, the raw TeX is shown as text, so the formula is never just missing.
 */
export async function renderFormula(element: HTMLElement, tex: string, displayMode = false): Promise<void> {
  element.textContent = tex
  element.classList.add('formula')
  const katex = await loadKatex()
  try {
    katex.render(tex, element, { displayMode, throwOnError: true, output: 'htmlAndMathml' })
    // A formula wider than its box scrolls sideways: then the keyboard must reach it too (Tab, arrows).
    if (element.scrollWidth > element.clientWidth + 1) element.tabIndex = 0
    else element.removeAttribute('tabindex')
  } catch {
    element.textContent = tex
  }
}
