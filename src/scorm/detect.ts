/**
 * Whether this page runs an assignment: a SCORM package says so in a meta tag its build adds to
 * index.html (scripts/build-scorm.ts), an address with `assignment=`. Tiny and synchronous, so
 * that the normal app loads nothing more.
 */
const PACKAGE_META = 'animation-lab-package'

export interface PackageConfig {
  /** `moon:1,gimbal:2` */
  assignment: string
  /** 0–100 */
  mastery: number
  /** Whether to look for an LMS (a SCORM package) or not (an address). */
  scorm: boolean
}

export function detectAssignment(doc: Document = document, loc: Location = location): PackageConfig | null {
  const meta = doc.querySelector<HTMLMetaElement>(`meta[name="${PACKAGE_META}"]`)
  if (meta) {
    const params = new URLSearchParams(meta.content)
    const mastery = Number(params.get('mastery') ?? '80')
    return {
      assignment: params.get('assignment') ?? '',
      mastery: Number.isFinite(mastery) ? Math.min(100, Math.max(0, mastery)) : 80,
      scorm: true,
    }
  }
  const query = loc.hash.split('?')[1] ?? ''
  const fromAddress =
    new URLSearchParams(query).get('assignment') ?? new URLSearchParams(loc.search).get('assignment')
  return fromAddress ? { assignment: fromAddress, mastery: 80, scorm: false } : null
}
