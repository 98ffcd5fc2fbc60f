/**
 * The imsmanifest.xml of a SCORM 1.2 package: one organization, one SCO (index.html), its files.
 *
 * No xsi:schemaLocation: it would name XSD files (imscp_rootv1p1p2.xsd, adlcp_rootv1p2.xsd …) that
 * the package does not ship, and a manifest names only what its zip holds. The namespaces alone are
 * what LMSs (Moodle, SCORM Cloud) read; the schema files are optional in SCORM 1.2 CAM.
 */

export interface ManifestOptions {
  /** Letters, digits and dashes: the package's identifier. */
  id: string
  title: string
  /** 0–100, written as adlcp:masteryscore. */
  mastery: number
  /** Every file in the package but the manifest, relative, forward slashes. */
  files: readonly string[]
}

export function escapeXml(text: string): string {
  return text
    .replace(/&/g, '&amp;')
    .replace(/</g, '&lt;')
    .replace(/>/g, '&gt;')
    .replace(/"/g, '&quot;')
    .replace(/'/g, '&apos;')
}

export function scormManifest(options: ManifestOptions): string {
  if (!/^[A-Za-z][A-Za-z0-9-]*$/.test(options.id)) throw new Error(`bad package id: ${options.id}`)
  const title = escapeXml(options.title)
  const files = options.files.map((file) => `      <file href="${escapeXml(file)}"/>`).join('\n')
  return `<?xml version="1.0" encoding="UTF-8"?>
<manifest identifier="animation-lab-${options.id}" version="1.0"
  xmlns="http://www.imsproject.org/xsd/imscp_rootv1p1p2"
  xmlns:adlcp="http://www.adlnet.org/xsd/adlcp_rootv1p2">
  <metadata>
    <schema>ADL SCORM</schema>
    <schemaversion>1.2</schemaversion>
  </metadata>
  <organizations default="animation-lab-org">
    <organization identifier="animation-lab-org">
      <title>${title}</title>
      <item identifier="item-${options.id}" identifierref="sco-${options.id}" isvisible="true">
        <title>${title}</title>
        <adlcp:masteryscore>${Math.round(Math.min(100, Math.max(0, options.mastery)))}</adlcp:masteryscore>
      </item>
    </organization>
  </organizations>
  <resources>
    <resource identifier="sco-${options.id}" type="webcontent" adlcp:scormtype="sco" href="index.html">
${files}
    </resource>
  </resources>
</manifest>
`
}

/** index.html with the package's meta tag (src/scorm/detect.ts) before </head>. */
export function withPackageMeta(html: string, assignment: string, mastery: number): string {
  const content = escapeXml(new URLSearchParams({ assignment, mastery: String(mastery) }).toString())
  const meta = `<meta name="animation-lab-package" content="${content}">`
  if (!html.includes('</head>')) throw new Error('index.html has no </head>')
  return html.replace('</head>', `    ${meta}\n  </head>`)
}
