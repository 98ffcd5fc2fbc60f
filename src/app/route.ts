/**
 * Routes live in the URL hash (`#/interpolation?from=0,90,0&t=0.5`), so they work from
 * file:// and from any static folder. The shell's own parameters are split off before a
 * scene sees its parameters.
 */

/** Parameters that belong to the shell, not to any scene. */
export const SHELL_PARAMS = ['lang', 'embed', 'lecture', 'exercise', 'seed', 'origin', 'assignment'] as const

export interface Route {
  /** '' for the home page. */
  path: string
  /** The scene's own parameters. */
  sceneParams: URLSearchParams
  /** The shell's parameters (lang, embed, …), from the hash query or the page query. */
  shellParams: URLSearchParams
  /** The hash was longer than MAX_HASH_LENGTH: its parameters were dropped. */
  tooLong: boolean
}

/** Longer than any real state; a longer hash is hostile or broken, and is ignored. */
export const MAX_HASH_LENGTH = 4000

export function parseRoute(hash: string, search = ''): Route {
  const shellParams = new URLSearchParams()
  const pageQuery = safeParams(search.replace(/^\?/, ''))
  for (const name of SHELL_PARAMS) {
    const value = pageQuery.get(name)
    if (value !== null) shellParams.set(name, value)
  }
  const tooLong = hash.length > MAX_HASH_LENGTH
  // A hash that long is hostile or broken: keep only a short path, drop its parameters.
  const text = tooLong ? hash.replace(/^#\/?/, '').split('?')[0].slice(0, 100) : hash.replace(/^#\/?/, '')
  const queryStart = text.indexOf('?')
  const path = safeDecode(queryStart < 0 ? text : text.slice(0, queryStart)).replace(/\/+$/, '')
  const query = safeParams(queryStart < 0 ? '' : text.slice(queryStart + 1))
  const sceneParams = new URLSearchParams()
  for (const [name, value] of query) {
    if ((SHELL_PARAMS as readonly string[]).includes(name)) shellParams.set(name, value)
    else sceneParams.append(name, value)
  }
  return { path, sceneParams, shellParams, tooLong }
}

function safeDecode(text: string): string {
  try {
    return decodeURIComponent(text)
  } catch {
    return text
  }
}

function safeParams(text: string): URLSearchParams {
  try {
    return new URLSearchParams(text)
  } catch {
    return new URLSearchParams()
  }
}

/** Builds `#/path?scene&shell`, leaving out empty parts. */
export function formatRoute(
  path: string,
  sceneParams: URLSearchParams,
  shellParams: URLSearchParams,
): string {
  const query = new URLSearchParams(sceneParams)
  for (const [name, value] of shellParams) query.set(name, value)
  const text = query.toString().replace(/%2C/gi, ',')
  return `#/${path}${text ? `?${text}` : ''}`
}
