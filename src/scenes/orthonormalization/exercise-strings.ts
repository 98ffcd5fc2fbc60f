import { defineStrings } from '../../ui/i18n'

export const orthonormalizationExerciseStrings = defineStrings({
  pl: {
    rowsTitle: 'Ortonormalizacja wierszy',
    rowsPrompt:
      'Macierz zepsuta zaokrągleniami ma wiersze {rows}. Zortonormalizuj ją przepisem z wykładu (wiersze) i podaj trzeci wiersz (dokładność 0,01).',
    rowsHint1: '1. pierwszy wiersz := norm(w₁); 2. trzeci wiersz := norm(w₁ × w₂).',
    rowsHint2: 'Trzeci wiersz zależy tylko od w₁ i w₂, więc wystarczy jeden iloczyn wektorowy.',
    rowsStep1: 'w₁ po normalizacji: {r1}.',
    rowsStep2: 'w₁ × w₂ = {cross}; po normalizacji: {r3}.',
    columnsTitle: 'Ortonormalizacja kolumn',
    columnsPrompt:
      'Ta sama metoda na kolumnach macierzy o wierszach {rows}. Podaj trzecią kolumnę wyniku (dokładność 0,01). Porównaj z wynikiem na wierszach: zwykle to inna macierz.',
    columnsHint1: 'Kolumny k₁, k₂, k₃: k₁ := norm(k₁); k₃ := norm(k₁ × k₂); k₂ := norm(k₃ × k₁).',
    columnsStep1: 'k₁ = {c1}, k₂ = {c2}.',
    columnsStep2: 'k₃ = norm(k₁ × k₂) = {c3}.',
    erratumTitle: 'Błąd na slajdzie',
    erratumPrompt:
      'Slajd podaje krok 3 jako „drugi wiersz := iloczyn wektorowy pierwszego i trzeciego”. Zastosuj to dosłownie do macierzy o wierszach {rows}. Jaki wyznacznik ma wynik?',
    erratumHint1: 'Dla ortonormalnej trójki prawoskrętnej w₁ × w₃ = −w₂.',
    erratumHint2: 'Zmiana znaku jednego wiersza zmienia znak wyznacznika.',
    erratumStep1: 'w₁ × w₃ = −w₂, więc drugi wiersz zmienia zwrot.',
    erratumStep2: 'Wyznacznik = {det}: to odbicie, nie obrót. Poprawnie: w₂ := norm(w₃ × w₁), wyznacznik +1.',
    x: 'x',
    y: 'y',
    z: 'z',
    det: 'wyznacznik',
  },
  en: {
    rowsTitle: 'Orthonormalizing by rows',
    rowsPrompt:
      'A matrix broken by rounding has the rows {rows}. Orthonormalize it with the lecture’s recipe (rows) and give the third row (to 0.01).',
    rowsHint1: '1. first row := normalize(r1); 2. third row := normalize(r1 × r2).',
    rowsHint2: 'The third row depends on r1 and r2 only, so one cross product does it.',
    rowsStep1: 'r1 normalized: {r1}.',
    rowsStep2: 'r1 × r2 = {cross}; normalized: {r3}.',
    columnsTitle: 'Orthonormalizing by columns',
    columnsPrompt:
      'The same recipe on the columns of the matrix with rows {rows}. Give the third column of the result (to 0.01). Compare with the rows result: usually it is a different matrix.',
    columnsHint1:
      'Columns c1, c2, c3: c1 := normalize(c1); c3 := normalize(c1 × c2); c2 := normalize(c3 × c1).',
    columnsStep1: 'c1 = {c1}, c2 = {c2}.',
    columnsStep2: 'c3 = normalize(c1 × c2) = {c3}.',
    erratumTitle: 'The slide’s mistake',
    erratumPrompt:
      'The slide gives step 3 as “second row := the cross product of the first and the third row”. Apply it literally to the matrix with rows {rows}. What is the determinant of the result?',
    erratumHint1: 'For a right-handed orthonormal triple, r1 × r3 = −r2.',
    erratumHint2: 'Flipping the sign of one row flips the sign of the determinant.',
    erratumStep1: 'r1 × r3 = −r2, so the second row points the other way.',
    erratumStep2:
      'The determinant = {det}: a reflection, not a rotation. Correct: r2 := normalize(r3 × r1), determinant +1.',
    x: 'x',
    y: 'y',
    z: 'z',
    det: 'determinant',
  },
})
