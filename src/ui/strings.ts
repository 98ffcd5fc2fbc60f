import { defineStrings } from './i18n'

/** Strings shared by the controls of every scene. */
export const controlStrings = defineStrings({
  pl: {
    notANumber: 'To nie jest liczba. Zostaje poprzednia wartość.',
    empty: 'Pole jest puste. Zostaje poprzednia wartość.',
    tooSmall: 'Najmniejsza dozwolona wartość to {min}. Zostaje poprzednia wartość.',
    tooLarge: 'Największa dozwolona wartość to {max}. Zostaje poprzednia wartość.',
    notInteger: 'Potrzebna jest liczba całkowita. Zostaje poprzednia wartość.',
    tooLargeAny: 'Ta liczba jest zbyt duża, by na niej liczyć. Zostaje poprzednia wartość.',
    play: 'Odtwarzaj',
    pause: 'Pauza',
    step: 'Krok',
    reset: 'Od nowa',
    presets: 'Przykłady',
  },
  en: {
    notANumber: 'Not a number. The previous value stays.',
    empty: 'The field is empty. The previous value stays.',
    tooSmall: 'The smallest allowed value is {min}. The previous value stays.',
    tooLarge: 'The largest allowed value is {max}. The previous value stays.',
    notInteger: 'A whole number is needed. The previous value stays.',
    tooLargeAny: 'This number is too large to compute with. The previous value stays.',
    play: 'Play',
    pause: 'Pause',
    step: 'Step',
    reset: 'Reset',
    presets: 'Presets',
  },
})

/** The keyframe rows' words (src/ui/keyframes.ts): the slides' "początek" and "koniec". */
export const keyframeStrings = defineStrings({
  pl: { start: 'Początek', end: 'Koniec', order: 'Kolejność osi' },
  en: { start: 'Start', end: 'End', order: 'Axis order' },
})
