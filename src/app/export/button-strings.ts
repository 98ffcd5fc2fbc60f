import { defineStrings } from '../../ui/i18n'

/** The toolbar's Export button (src/app/shell-tools.ts), apart from the dialog's text so the toolbar stays small. */
export const exportButtonStrings = defineStrings({
  pl: { exportButton: 'Eksport', exportLabel: 'Eksport: obraz PNG, film WebM, liczby CSV (e)' },
  en: { exportButton: 'Export', exportLabel: 'Export: PNG image, WebM clip, CSV numbers (e)' },
})
