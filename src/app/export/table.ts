/**
 * What a scene declares for the export dialog (src/app/export/export-dialog.ts), in its own folder as
 * src/scenes/<id>/export.ts: the table behind its view (CSV), its motion for a clip (WebM), and how its state
 * reads in a file name. The frame formats, renders, encodes and downloads; the scene only supplies data.
 */
import type { Lang } from '../../ui/i18n'

/** One column: its name in the dialog's language and its unit ('' for a count or a pure number). */
export interface ExportColumn {
  readonly name: string
  readonly unit: string
}

/** A cell is a number (written as the language writes numbers for a spreadsheet), a text, or null (empty). */
export type ExportCell = number | string | null

export interface ExportTable {
  readonly columns: readonly ExportColumn[]
  readonly rows: readonly (readonly ExportCell[])[]
}

/** The longest clip: one loop of the scene's motion, at most this long. */
export const MAX_CLIP_SECONDS = 20

/**
 * The scene's own motion, for a clip rendered frame by frame (not in real time): `seconds` of one loop, and
 * `start(scene)`, which keeps what the clip will change (and stops the scene's own playing) and returns the clip:
 * `at(time)` puts the scene at that time of the loop (a promise where the scene needs frames for it, as the moon's
 * simulation does), and `restore()` puts the scene back as it was.
 */
interface SceneMotion<Scene> {
  seconds(scene: Scene): number
  start(scene: Scene): MotionClip
}

interface MotionClip {
  at(time: number): void | Promise<void>
  restore(): void
}

export interface SceneExport<Scene> {
  /** The numbers behind the view; `snapshot` is the scene's inspect(), so the table can use its very numbers. */
  table?(scene: Scene, snapshot: unknown, lang: Lang): ExportTable
  motion?: SceneMotion<Scene>
  /** The state in a file name, e.g. "10_90_90" for #/gimbal's angles; by default the address's values. */
  fileState?(scene: Scene): string
}

/** A scene's export.ts default-exports this. */
export function defineExport<Scene>(declared: SceneExport<Scene>): SceneExport<Scene> {
  return declared
}

/** The header of a table of readouts, one quantity a row. */
const READOUT_HEADER: Record<Lang, readonly [string, string, string]> = {
  pl: ['wielkość', 'wartość', 'jednostka'],
  en: ['quantity', 'value', 'unit'],
}

/** Readouts as a table, one quantity a row: its name, its value, its unit ('' for a pure number). */
export function readoutTable(
  rows: readonly (readonly [name: string, value: number, unit: string])[],
  lang: Lang,
): ExportTable {
  return {
    columns: READOUT_HEADER[lang].map((name) => ({ name, unit: '' })),
    rows: rows.map(([name, value, unit]) => [name, value, unit]),
  }
}
