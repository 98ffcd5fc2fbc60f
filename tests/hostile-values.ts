/**
 * Values no parameter of any scene accepts: empty, words, non-finite, overflow, too long, markup, a stray comma, a
 * full-width digit. Shared by the codec tests (tests/hostile-url.ts) and the browser's end-to-end check
 * (tests/browser/reliability.spec.ts); no vitest import, so Playwright can load it.
 */
export const HOSTILE_VALUES = [
  '',
  'abc',
  'NaN',
  'Infinity',
  '-Infinity',
  '1e400',
  '9'.repeat(3000), // longer than any parameter, shorter than the longest address
  '<img src=x onerror=alert(1)>',
  '"><script>alert(1)</script>',
  '1,,2',
  '０x1F',
] as const
