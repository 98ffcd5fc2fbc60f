import { defineStrings } from '../app/i18n'

/** The tour's own words: its band, the overview, the blank screen and the presenter view. */
export const strings = defineStrings({
  pl: {
    tour: 'Wykład krok po kroku',
    counter: 'Krok {n} z {total}',
    previous: 'Poprzedni krok (PageUp, p)',
    next: 'Następny krok (PageDown, n)',
    overview: 'Spis kroków (g)',
    overviewTitle: 'Wykład: wszystkie kroki',
    overviewKeys:
      'Strzałki: wybór kroku, Enter: przejdź · PageDown / n: dalej · PageUp / p: wstecz · Home / End: pierwszy / ostatni · g: spis · b: wygaszenie ekranu · s: widok prowadzącego · Esc: zamknij',
    close: 'Zamknij',
    presenter: 'Prowadzący. Widok prowadzącego (s)',
    presenterButton: 'Prowadzący',
    presenterTitle: 'Widok prowadzącego',
    erratumSlide: 'Slajd',
    erratumCorrect: 'Poprawnie',
    erratumLabel: 'Uwaga',
    notes: 'Notatki',
    nextStep: 'Następny krok',
    lastStep: 'To ostatni krok.',
    preview: 'Podgląd bieżącego kroku',
    clock: 'Godzina',
    elapsed: 'Czas od otwarcia',
    resetTimer: 'Od zera',
    blanked: 'Ekran wygaszony: dowolny klawisz go przywraca.',
    unknownStep: 'Nie ma kroku {n}; pokazuję krok {shown}.',
  },
  en: {
    tour: 'The lecture, step by step',
    counter: 'Step {n} of {total}',
    previous: 'Previous step (PageUp, p)',
    next: 'Next step (PageDown, n)',
    overview: 'All steps (g)',
    overviewTitle: 'The lecture: all steps',
    overviewKeys:
      'Arrows: choose a step, Enter: go · PageDown / n: next · PageUp / p: back · Home / End: first / last · g: this list · b: blank the screen · s: presenter view · Esc: close',
    close: 'Close',
    presenter: 'Presenter view (s)',
    presenterButton: 'Presenter',
    presenterTitle: 'Presenter view',
    erratumSlide: 'Slide',
    erratumCorrect: 'Correct',
    erratumLabel: 'Note',
    notes: 'Notes',
    nextStep: 'Next step',
    lastStep: 'This is the last step.',
    preview: 'Preview of the current step',
    clock: 'Time',
    elapsed: 'Elapsed',
    resetTimer: 'Reset',
    blanked: 'Screen blanked: any key brings it back.',
    unknownStep: 'There is no step {n}; showing step {shown}.',
  },
})

export type TourKey = keyof typeof strings.en
