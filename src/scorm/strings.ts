import { defineStrings } from '../app/i18n'

export const assignmentStrings = defineStrings({
  pl: {
    assignment: 'Zadanie',
    item: '{n}. {scene}: ćwiczenie {exercise}',
    solved: 'rozwiązane',
    tried: 'sprawdzone, jeszcze nie dobrze',
    score: 'Wynik: {score}% · rozwiązane {solved} z {count}',
    next: 'Następne ćwiczenie →',
    passed: 'Zaliczone.',
    failed: 'Niezaliczone (próg {mastery}%).',
    lmsFailed: 'Platforma nie przyjęła wyników: postęp zapisuje się w tej przeglądarce.',
  },
  en: {
    assignment: 'Assignment',
    item: '{n}. {scene}: exercise {exercise}',
    solved: 'solved',
    tried: 'checked, not right yet',
    score: 'Score: {score}% · {solved} of {count} solved',
    next: 'Next exercise →',
    passed: 'Passed.',
    failed: 'Not passed (the mark is {mastery}%).',
    lmsFailed: 'The LMS did not take the results: progress is kept in this browser.',
  },
})
