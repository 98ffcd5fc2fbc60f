import { defineStrings } from '../../ui/i18n'

export const strings = defineStrings({
  pl: {
    view: 'Widok 3D: lotnisko w odległości D od początku układu (przeciągnij, aby obrócić)',
    captionWorld: 'D = {distance} · współrzędne świata w buforach float32',
    captionLocal: 'D = {distance} · lokalny zbiór danych z własnym początkiem',
    distance: 'Odległość D od początku układu',
    distanceKm: 'D',
    distanceSlider: 'Odległość D (skala logarytmiczna, 1 m … 10 000 km)',
    remedyOff: 'Lokalny początek układu: wyłączony',
    remedyOn: 'Lokalny początek układu: włączony',
    remedyLabel: 'Lokalne zbiory danych (np. lotnisko) z własnym początkiem układu',
    drift: 'Ruch kamery',
    play: '▶ Ruch kamery',
    pause: '‖ Zatrzymaj kamerę',
    resetCamera: 'Kamera na miejsce',
    readDistance: 'D',
    readSpacing: 'odstęp liczb float32 przy D',
    readError: 'błąd wierzchołków postaci (GPU, float32)',
    readLargest: 'największa liczba w buforze wierzchołków',
    explainTitle: 'Dlaczego w wierzchołkach?',
    explain:
      'Baza danych symulatora lotu trzyma współrzędne świata w buforach float32 (ok. 7 cyfr znaczących). Przy D = 1000 km odstęp między sąsiednimi liczbami float32 wynosi 6,25 cm, przy 10 000 km — 1 m: wierzchołki przeskakują na tę siatkę, krawędzie robią się schodkowe, postać się deformuje, a obraz drga, gdy kamera się porusza. Sama odległość obiektu nie wystarczy, by to zobaczyć: three.js liczy macierze model-widok w float64 na CPU.',
    remedyExplain:
      'Rozwiązanie z wykładu: podzielić bazę na zbiory danych lokalnych (np. lotnisko) z własnym początkiem układu. Wierzchołki są wtedy małymi liczbami względem początku lotniska, a przesunięcie o D odejmuje się w float64 na CPU (dziś: pływający początek układu (ang. floating origin) i renderowanie względem oka).',
    errorHint:
      'Błąd: największa odległość wierzchołka postaci od jego właściwego miejsca w układzie kamery, przy arytmetyce float32 karty graficznej (emulowanej na CPU).',
    presetNear: 'D = 1 m: wszystko dokładne',
    preset1000: 'D = 1000 km: siatka 6,25 cm',
    preset10000: 'D = 10 000 km: siatka 1 m',
    presetRemedy: 'D = 10 000 km z lokalnym początkiem',
    presetsHeading: 'Przykłady',
    keyRemedy: 'przełącz lokalny początek układu',
    keyDistance: 'D razy/przez 10',
  },
  en: {
    view: '3D view: an airport at distance D from the world origin (drag to orbit)',
    captionWorld: 'D = {distance} · world coordinates in float32 buffers',
    captionLocal: 'D = {distance} · a local data set with its own origin',
    distance: 'Distance D from the origin',
    distanceKm: 'D',
    distanceSlider: 'Distance D (log scale, 1 m … 10 000 km)',
    remedyOff: 'Local origin: off',
    remedyOn: 'Local origin: on',
    remedyLabel: 'Local data sets (e.g. an airport) with their own origin',
    drift: 'Camera drift',
    play: '▶ Camera drift',
    pause: '‖ Stop the camera',
    resetCamera: 'Reset camera',
    readDistance: 'D',
    readSpacing: 'float32 spacing at D',
    readError: 'person’s vertex error (GPU, float32)',
    readLargest: 'largest number in the vertex buffer',
    explainTitle: 'Why in the vertices?',
    explain:
      'A flight-simulator database keeps world coordinates in float32 vertex buffers (about 7 significant digits). At D = 1000 km neighbouring float32 numbers are 6.25 cm apart, at 10 000 km 1 m: the vertices snap to that grid, edges go jagged, the person deforms, and the picture jitters as the camera moves. Placing an object far away is not enough to see this: three.js computes model-view matrices in float64 on the CPU.',
    remedyExplain:
      'The lecture’s remedy: split the database into local data sets (e.g. an airport) with their own origin. The vertices are then small numbers relative to the airport’s origin, and the offset D is subtracted in float64 on the CPU (today: floating origin, relative-to-eye rendering).',
    errorHint:
      'Error: the largest distance of a vertex of the person from its true place in camera space, with the graphics card’s float32 arithmetic (emulated on the CPU).',
    presetNear: 'D = 1 m: everything exact',
    preset1000: 'D = 1000 km: a 6.25 cm grid',
    preset10000: 'D = 10 000 km: a 1 m grid',
    presetRemedy: 'D = 10 000 km with a local origin',
    presetsHeading: 'Presets',
    keyRemedy: 'toggle the local origin',
    keyDistance: 'D times/divided by 10',
  },
})

export type ScaleKey = keyof typeof strings.pl
