import { defineStrings } from '../ui/i18n'

/** The help dialog's text (src/app/help-dialog.ts, with the labels of src/app/key-map.ts): it loads with the dialog, both languages, on first use. */
export const helpStrings = defineStrings({
  pl: {
    helpTitle: 'Skróty klawiszowe',
    keySpace: 'spacja',
    keyPlay: 'odtwarzanie / pauza',
    keyStep: 'krok wstecz / naprzód',
    keyPresets: 'przykłady sceny',
    keyFullscreen: 'pełny ekran',
    keyLanguage: 'język (polski / angielski)',
    keyHelp: 'ta pomoc',
    keyEscape: 'zamknij okno',
    presetsOfScene: 'Przykłady w tej scenie',
    keyPanel: 'pokaż / ukryj panel sterowania',
    keyShare: 'udostępnij ten widok: link, kod do osadzenia, kod QR',
    keyNeighbour: 'poprzednia / następna scena',
    cameraTitle: 'Kamera: widok 3D z fokusem (Tab)',
    keyOrbit: 'obróć kamerę (strzałki, których scena nie zajmuje; Shift + strzałka zawsze)',
    keyZoom: 'przybliż / oddal',
    keyCameraHome: 'kamera jak na początku',
    keyExport: 'eksport: obraz PNG, film WebM, liczby CSV',
  },
  en: {
    helpTitle: 'Keyboard shortcuts',
    keySpace: 'space',
    keyPlay: 'play / pause',
    keyStep: 'step back / forward',
    keyPresets: "the scene's presets",
    keyFullscreen: 'fullscreen',
    keyLanguage: 'language (Polish / English)',
    keyHelp: 'this help',
    keyEscape: 'close a dialog',
    presetsOfScene: 'Presets in this scene',
    keyPanel: 'show / hide the control panel',
    keyShare: 'share this view: link, embed code, QR code',
    keyNeighbour: 'previous / next scene',
    cameraTitle: 'Camera: a 3D view focused (Tab)',
    keyOrbit: 'orbit the camera (the arrows the scene does not take; Shift + arrow always)',
    keyZoom: 'zoom in / out',
    keyCameraHome: 'the camera as it started',
    keyExport: 'export: PNG image, WebM clip, CSV numbers',
  },
})

export type HelpKey = keyof typeof helpStrings.pl
