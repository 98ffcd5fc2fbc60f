import { defineStrings, type Translate as TranslateOf } from '../../ui/i18n'

export const strings = defineStrings({
  pl: {
    viewTurn: 'Twierdzenie Eulera: jeden obrót od początku do końca',
    viewTurnLabel:
      'Widok 3D: samolot obraca się z położenia początkowego do końcowego wokół jednej osi. Przeciągnij, aby obrócić kamerę.',
    viewLecture: 'Interpolacja osi i kąta (wykład) a slerp',
    viewLectureLabel:
      'Widok 3D: interpolacja osi i kąta z wykładu obok interpolacji slerp. Przeciągnij, aby obrócić kamerę.',
    viewCompose: 'Złożenie dwóch obrotów',
    viewTurnShort: 'Jeden obrót',
    viewLectureShort: 'Wykład a slerp',
    viewComposeShort: 'Złożenie',
    viewComposeLabel:
      'Widok 3D: dwa obroty po kolei i jeden równoważny obrót. Przeciągnij, aby obrócić kamerę.',
    play: 'Odtwarzaj',
    pause: 'Pauza',
    'preset.slide': 'Slajd: (0; 90; 0) → (90; 45; 90)',
    'preset.aircraft': 'Położenie wyjściowe → (10; 45; 90)',
    'preset.oblique': '90° wokół x → 90° wokół y',
    'preset.opposite': 'Osie przeciwne: (170; 0; 0) → (−170; 0; 0)',
    'preset.halfTurn': 'Obrót o 180°',
    axisShort: 'oś',
    longitude: 'długość geograficzna',
    latitude: 'szerokość geograficzna',
    lectureVsSlerp: 'wykład a slerp przy k',
  },
  en: {
    viewTurn: "Euler's theorem: one rotation from the start to the end",
    viewTurnLabel:
      '3D view: the aircraft turns from the start orientation to the end one about one axis. Drag to turn the camera.',
    viewLecture: "The lecture's axis–angle interpolation vs slerp",
    viewLectureLabel:
      "3D view: the lecture's axis–angle interpolation beside slerp. Drag to turn the camera.",
    viewCompose: 'Composing two rotations',
    viewTurnShort: 'One turn',
    viewLectureShort: 'Lecture vs slerp',
    viewComposeShort: 'Composition',
    viewComposeLabel:
      '3D view: two rotations in a row and the one equivalent rotation. Drag to turn the camera.',
    play: 'Play',
    pause: 'Pause',
    'preset.slide': 'Slide: (0, 90, 0) → (90, 45, 90)',
    'preset.aircraft': 'Initial pose → (10, 45, 90)',
    'preset.oblique': '90° about x → 90° about y',
    'preset.opposite': 'Opposite axes: (170, 0, 0) → (−170, 0, 0)',
    'preset.halfTurn': 'A 180° turn',
    axisShort: 'axis',
    longitude: 'longitude',
    latitude: 'latitude',
    lectureVsSlerp: 'lecture vs slerp at k',
  },
})

/** The scene's translator. */
export type Translate = TranslateOf<keyof typeof strings.en>
