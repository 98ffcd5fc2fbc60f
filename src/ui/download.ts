import { el } from './controls'

/** Saves a blob as a file of that name, by the browser's own download. */
export function downloadBlob(blob: Blob, name: string): void {
  const url = URL.createObjectURL(blob)
  const link = el('a', { attrs: { href: url, download: name } })
  document.body.append(link)
  link.click()
  link.remove()
  // The download has its own copy once it started; the address is freed after this task.
  setTimeout(() => URL.revokeObjectURL(url), 0)
}
