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
  /** Shell parameters that were present but invalid; they were dropped (the shell shows a notice). */
  invalidShell: string[]
}

/** The largest exercise seed (src/app/exercise.ts MAX_SEED) and exercise number the address may name. */
const MAX_SEED_VALUE = 9999
const MAX_EXERCISE = 99
const positiveInteger = (max: number) => (value: string) =>
  /^[1-9][0-9]{0,5}$/.test(value) && Number(value) <= max

/**
 * What each shell parameter may be. A value that fails is dropped, so a hostile or broken value is
 * neither acted on nor copied back into the address. (exercise and seed are checked again against the
 * scene's exercises when they load.)
 */
const SHELL_PARAM_RULES: Record<(typeof SHELL_PARAMS)[number], (value: string) => boolean> = {
  lang: (value) => value === 'pl' || value === 'en',
  embed: (value) => value === '0' || value === '1',
  lecture: (value) => value === '0' || value === '1',
  exercise: positiveInteger(MAX_EXERCISE),
  seed: positiveInteger(MAX_SEED_VALUE),
  // Checked where they are used, with their own notices: parseOrigin below and
  // src/scorm/assignment.ts. Here only a length no real value reaches.
  origin: (value) => value.length <= 300,
  assignment: (value) => value.length <= 1000,
}

/** Longer than any real state; a longer hash is hostile or broken, and is ignored. */
export const MAX_HASH_LENGTH = 4000

/**
 * One rule for repeated parameters, in the shell and in the scenes alike: the first value in a query
 * wins (URLSearchParams.get, which the scenes' ParamReader uses). A shell parameter in the hash wins
 * over the same one in the page query (the hash is what the app writes).
 */
export function parseRoute(hash: string, search = ''): Route {
  const shellParams = new URLSearchParams()
  const pageQuery = safeParams(search.replace(/^\?/, ''))
  const invalid = new Set<string>()
  const tooLong = hash.length > MAX_HASH_LENGTH
  // A hash that long is hostile or broken: keep only a short path, drop its parameters.
  const text = tooLong ? hash.replace(/^#\/?/, '').split('?')[0].slice(0, 100) : hash.replace(/^#\/?/, '')
  const queryStart = text.indexOf('?')
  const path = safeDecode(queryStart < 0 ? text : text.slice(0, queryStart)).replace(/\/+$/, '')
  const query = safeParams(queryStart < 0 ? '' : text.slice(queryStart + 1))
  const sceneParams = new URLSearchParams()
  for (const [name, value] of query) {
    if (!(SHELL_PARAMS as readonly string[]).includes(name)) sceneParams.append(name, value)
  }
  for (const name of SHELL_PARAMS) {
    const value = query.get(name) ?? pageQuery.get(name)
    if (value === null) continue
    if (SHELL_PARAM_RULES[name](value)) shellParams.set(name, value)
    else invalid.add(name)
  }
  return { path, sceneParams, shellParams, tooLong, invalidShell: [...invalid] }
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

/**
 * The `origin=` parameter: an http(s) origin exactly as `URL.origin` spells it; anything else
 * is invalid (and then the app neither posts nor listens).
 */
export function parseOrigin(value: string | null): { origin: string | null; invalid: boolean } {
  if (value === null) return { origin: null, invalid: false }
  try {
    const url = new URL(value)
    const ok =
      (url.protocol === 'https:' || url.protocol === 'http:') && url.origin === value.replace(/\/$/, '')
    return ok ? { origin: url.origin, invalid: false } : { origin: null, invalid: true }
  } catch {
    return { origin: null, invalid: true }
  }
}
