/**
 * Small line icons drawn as SVG (every font has them, unlike symbols such as ⛶), built with the DOM so the
 * CSP needs nothing extra. They take the text colour and 1.1em; the button that holds one carries the label.
 */
const SVG = 'http://www.w3.org/2000/svg'

const PATHS = {
  /** Four corners: fullscreen. */
  fullscreen: 'M3 8V3h5M16 3h5v5M21 16v5h-5M8 21H3v-5',
  /** Three joined dots: share. */
  share:
    'M18 5.5a2.5 2.5 0 1 1-.01 0M6 12a2.5 2.5 0 1 1-.01 0M18 18.5a2.5 2.5 0 1 1-.01 0M8.3 10.8l7.4-4.1M8.3 13.2l7.4 4.1',
  /** A circling arrow: reset. */
  reset: 'M4 12a8 8 0 1 0 2.3-5.7M4 4v4h4',
  /** An arrow into a tray: export. */
  download: 'M12 3v12M7 10l5 5 5-5M4 20h16',
  /** Three sliders: the controls tab. */
  controls: 'M4 6h16M4 12h16M4 18h16M9 3.5v5M15 9.5v5M7 15.5v5',
  /** A page with lines: the notes tab. */
  notes: 'M6 3h8l4 4v14H6zM14 3v4h4M9 12h6M9 16h6',
  /** A pencil: the exercise tab. */
  exercise: 'M4 20h4L19 9l-4-4L4 16zM13 7l4 4',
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
