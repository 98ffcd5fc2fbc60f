import { defineStrings } from '../ui/i18n'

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
    saved: 'zapisano w kursie',
    notSaved: 'nie zapisano: {reason}',
    reasonNoApi: 'brak połączenia z kursem',
    reasonReadFailed: 'nie udało się odczytać kursu ({error})',
    reasonWriteRefused: 'kurs odmówił zapisu ({error}), ponawiam',
    reasonNotOurs: 'zapis w kursie jest nieczytelny',
    errorThrew: 'wyjątek',
    errorFalse: 'odpowiedź „false”',
    errorCode: 'błąd {code}',
    noticeNoApi:
      'Brak połączenia z kursem (nie znaleziono API platformy LMS): ta strona nie zapisuje oceny. Praca zapisuje się tylko w tej przeglądarce.',
    noticeReadFailed:
      'Nie udało się odczytać pracy zapisanej w kursie ({error}). Nic w kursie nie zostanie nadpisane, dopóki odczyt się nie uda; bieżąca praca zapisuje się w tej przeglądarce i trafi do kursu po udanym odczycie.',
    noticeWriteRefused:
      'Kurs nie zapisał wyniku ({error}). Praca jest zachowana w tej przeglądarce; zapis zostanie ponowiony przy następnym sprawdzeniu i przy wyjściu.',
    noticeStudentId:
      'Nie udało się odczytać identyfikatora studenta ({error}): ćwiczenia mają warianty własne tej przeglądarki, a praca zapisuje się pod nimi w tej przeglądarce.',
    noticeGarbage:
      'Kurs przechowuje zapis, którego ta strona nie umie odczytać (znaków: {length}). Zostaje w kursie bez zmian, a bieżąca praca zapisuje się w tej przeglądarce; wynik nadal trafia do kursu.',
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
    saved: 'saved to the course',
    notSaved: 'not saved: {reason}',
    reasonNoApi: 'no connection to the course',
    reasonReadFailed: 'the course could not be read ({error})',
    reasonWriteRefused: 'the course refused the save ({error}), trying again',
    reasonNotOurs: 'the course’s record is unreadable',
    errorThrew: 'an exception',
    errorFalse: 'the answer “false”',
    errorCode: 'error {code}',
    noticeNoApi:
      'No connection to the course (no LMS API found): this page records no grade. Your work is saved in this browser only.',
    noticeReadFailed:
      'The work saved in the course could not be read ({error}). Nothing in the course is overwritten until it can be read; your work now is saved in this browser and goes to the course after a successful read.',
    noticeWriteRefused:
      'The course did not save your result ({error}). Your work is kept in this browser; saving is tried again at the next check and when you leave.',
    noticeStudentId:
      'Your student id could not be read ({error}): the exercises use this browser’s own variants, and your work is kept under them in this browser.',
    noticeGarbage:
      'The course holds a saved record this page cannot read ({length} characters). It is left as it is in the course, and your work now is saved in this browser; the score is still sent.',
  },
})
