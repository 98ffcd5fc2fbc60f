/** The state in a file name: what the scene declares, or the address's values ("10_90_90"); safe on any disk. */
export function fileName(id: string, state: string, extension: string): string {
  const safe = state
    .replace(/[^\p{L}\p{N}.-]+/gu, '_')
    .replace(/^[_.]+|[_.]+$/g, '') // no leading or trailing dot (Windows drops one, Unix hides the file)
    .slice(0, 80)
  return `${id}${safe ? `-${safe}` : ''}.${extension}`
}
