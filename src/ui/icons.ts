/**
 * Small line icons drawn as SVG (every font has them, unlike symbols such as ⛶), built with the DOM so the
 * CSP needs nothing extra. They take the text colour and 1.1em; the button that holds one carries the label.
 */
const SVG = 'http://www.w3.org/2000/svg'

const PATHS = {
  /** Four corners: fullscreen. */
  fullscreen: 'M3 8V3h5M16 3h5v5M21 16v5h-5M8 21H3v-5',
} as const

export function icon(name: keyof typeof PATHS): SVGSVGElement {
  const svg = document.createElementNS(SVG, 'svg')
  svg.setAttribute('viewBox', '0 0 24 24')
  svg.setAttribute('width', '1.1em')
  svg.setAttribute('height', '1.1em')
  svg.setAttribute('aria-hidden', 'true')
  svg.setAttribute('focusable', 'false')
  svg.classList.add('icon')
  const path = document.createElementNS(SVG, 'path')
  path.setAttribute('d', PATHS[name])
  path.setAttribute('fill', 'none')
  path.setAttribute('stroke', 'currentColor')
  path.setAttribute('stroke-width', '2.2')
  path.setAttribute('stroke-linecap', 'round')
  path.setAttribute('stroke-linejoin', 'round')
  svg.append(path)
  return svg
}
