/**
 * The axis–angle panel's own pure logic, loaded with the panel (the first frame never parses an axis): no three.js,
 * no DOM, unit-tested in node (tests/axis-angle).
 */

/** Parses "x, y, z" (commas, semicolons or spaces; a decimal comma is allowed with semicolons) into a non-zero axis. */
export function parseAxis(
  text: string,
): { ok: true; value: number[] } | { ok: false; reason: 'format' | 'zero' } {
  const cleaned = text.trim().replace(/\u2212/g, '-')
  if (cleaned.length === 0 || cleaned.length > 120) return { ok: false, reason: 'format' }
  const parts = cleaned.includes(';')
    ? cleaned.split(';').map((p) => p.trim().replace(',', '.'))
    : cleaned.split(/[,\s]+/).filter((p) => p !== '')
  if (parts.length !== 3) return { ok: false, reason: 'format' }
  const values = parts.map((p) => (/^[-+]?(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?$/.test(p) ? Number(p) : NaN))
  if (!values.every((v) => Number.isFinite(v) && Math.abs(v) <= 1e6)) return { ok: false, reason: 'format' }
  if (Math.hypot(values[0], values[1], values[2]) === 0) return { ok: false, reason: 'zero' }
  return { ok: true, value: values }
}
