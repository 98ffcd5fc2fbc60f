/** The four methods' colours, for the views (from the first frame) and the plot (./plot.ts, later). */
import type { MethodId } from './settings'

export const METHOD_COLORS: Record<MethodId, string> = {
  // Okabe–Ito: told apart with the common colour-vision deficiencies, saturated enough for a projector.
  a: '#E69F00',
  b: '#0072B2',
  c: '#009E73',
  d: '#CC79A7',
}

/** Gives an element its method's colour as `--method` (its border, its title's colour: moon.css). */
export function paintMethod<E extends HTMLElement>(element: E, method: MethodId): E {
  element.style.setProperty('--method', METHOD_COLORS[method])
  return element
}
