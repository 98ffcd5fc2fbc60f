import { defineStrings, type Lang, type Translate as TranslateOf } from '../../ui/i18n'
import { panelTranslator } from '../../app/panel-translator'
import { strings } from './strings'

/**
 * The panel's own text. It loads with the panel, after the first frame (src/app/panel-translator.ts); the text the
 * views show from the first frame stays in strings.ts.
 */
export const panelStrings = defineStrings({
  pl: {
    orientations: 'Dwa położenia kątowe (ustalone osie, kąty w stopniach)',
    k: 'k',
    loop: 'W pętli',
    presets: 'Przykłady',
    turnTitle: 'Jedna oś i jeden kąt',
    axis: 'oś obrotu',
    angle: 'kąt obrotu',
    threeNumbers: 'Trzy liczby: długość {lon}, szerokość {lat}, kąt {angle}.',
    check: 'sprawdzenie: obrót o θ przeprowadza początek w koniec, błąd {error}°',
    turnedBy: 'obrót o kθ = {angle}°',
    lectureTitle: 'Interpolacja osi i kąta (wykład)',
    pairA: '(A₁; θ₁) początku',
    pairB: '(A₂; θ₂) końca',
    // TeX, typeset by KaTeX in the readout labels (the same in both languages).
    texCrossB: 'B = A_1 \\times A_2',
    texPhi:
      '\\varphi = \\arccos\\bigl(A_1 \\cdot A_2 \\,/\\, (\\lVert A_1 \\rVert\\, \\lVert A_2 \\rVert)\\bigr)',
    texAxisK: 'A_k = R_B(k\\varphi)\\, A_1',
    texThetaK: '\\theta_k = (1 - k)\\,\\theta_1 + k\\,\\theta_2',
    maxDeviation: 'największa różnica po drodze',
    fromStart: 'od początku',
    toEnd: 'do końca',
    lectureMethod: 'wykład (Aₖ; θₖ)',
    slerpMethod: 'slerp',
    colMethod: 'metoda',
    parallelAxes: 'Osie równoległe (B = 0): oś zostaje na miejscu, zmienia się tylko kąt.',
    oppositeAxes: 'Osie przeciwne (B = 0, φ = 180°): wzór nie wyznacza B; oś obraca się o pół okręgu.',
    identityStart:
      'Początek to położenie wyjściowe (θ₁ = 0): każda oś je opisuje, więc przyjmujemy A₁ := A₂. Wtedy B = 0 i oś zostaje na miejscu, a metoda z wykładu pokrywa się z interpolacją slerp (obrót wokół A₂ o kθ₂).',
    identityEnd:
      'Koniec to położenie wyjściowe (θ₂ = 0): każda oś je opisuje, więc przyjmujemy A₂ := A₁. Wtedy B = 0 i oś zostaje na miejscu, a metoda z wykładu pokrywa się z interpolacją slerp (obrót wokół A₁ o (1 − k)θ₁).',
    composeTitle: 'Złożenie obrotów',
    composeExplain:
      'W tej reprezentacji ciągu obrotów nie da się łatwo złożyć. Kwaterniony składają się iloczynem: najpierw q₁, potem q₂ daje q₂q₁.',
    firstRotation: 'Obrót 1 (pierwszy)',
    secondRotation: 'Obrót 2 (drugi)',
    axisField: 'oś (x; y; z)',
    angleField: 'kąt (°)',
    product: 'q₂q₁',
    equivalent: 'jeden równoważny obrót',
    otherOrder: 'w odwrotnej kolejności (q₁q₂)',
    naive: 'dodanie wektorów θ₁A₁ + θ₂A₂ (błędne)',
    naiveError: 'odbiega od prawidłowego obrotu o {error}°',
    badAxis: 'Potrzebne są trzy liczby, np. 1, 0, 0 (lub 1; 0; 0). Zostaje poprzednia oś.',
    zeroAxis: 'Wektor zerowy nie wyznacza osi obrotu. Zostaje poprzednia oś.',
    noteTitle: 'Uwaga:',
    noteEuler:
      'slajd podaje „w połowie XVII w.”. Euler żył w latach 1707–1783, a twierdzenie opublikował w 1776 roku, czyli w XVIII wieku.',
    frameNote: 'Oś z w górę: szerokość mierzona od płaszczyzny xy, długość od osi x w stronę osi y.',
  },
  en: {
    orientations: 'Two orientations (fixed angles, in degrees)',
    k: 'k',
    loop: 'Loop',
    presets: 'Presets',
    turnTitle: 'One axis and one angle',
    axis: 'rotation axis',
    angle: 'rotation angle',
    threeNumbers: 'Three numbers: longitude {lon}, latitude {lat}, angle {angle}.',
    check: 'check: turning by θ takes the start to the end, error {error}°',
    turnedBy: 'turned by kθ = {angle}°',
    lectureTitle: "The lecture's axis–angle interpolation",
    pairA: '(A₁, θ₁) of the start',
    pairB: '(A₂, θ₂) of the end',
    // TeX, typeset by KaTeX in the readout labels (the same in both languages).
    texCrossB: 'B = A_1 \\times A_2',
    texPhi:
      '\\varphi = \\arccos\\bigl(A_1 \\cdot A_2 \\,/\\, (\\lVert A_1 \\rVert\\, \\lVert A_2 \\rVert)\\bigr)',
    texAxisK: 'A_k = R_B(k\\varphi)\\, A_1',
    texThetaK: '\\theta_k = (1 - k)\\,\\theta_1 + k\\,\\theta_2',
    maxDeviation: 'largest difference along the way',
    fromStart: 'from the start',
    toEnd: 'to the end',
    lectureMethod: 'lecture (Aₖ, θₖ)',
    slerpMethod: 'slerp',
    colMethod: 'method',
    parallelAxes: 'Parallel axes (B = 0): the axis stays put; only the angle changes.',
    oppositeAxes:
      'Opposite axes (B = 0, φ = 180°): the formula leaves B undetermined; the axis swings through a half circle.',
    identityStart:
      'The start is the initial pose (θ₁ = 0): every axis describes it, so A₁ := A₂ is taken. Then B = 0 and the axis stays put, and the lecture’s method coincides with slerp (a turn about A₂ by kθ₂).',
    identityEnd:
      'The end is the initial pose (θ₂ = 0): every axis describes it, so A₂ := A₁ is taken. Then B = 0 and the axis stays put, and the lecture’s method coincides with slerp (a turn about A₁ by (1 − k)θ₁).',
    composeTitle: 'Composing rotations',
    composeExplain:
      'Sequences of rotations do not compose easily in this form. Quaternions compose by a product: q₁ first, then q₂, is q₂q₁.',
    firstRotation: 'Rotation 1 (first)',
    secondRotation: 'Rotation 2 (second)',
    axisField: 'axis (x, y, z)',
    angleField: 'angle (°)',
    product: 'q₂q₁',
    equivalent: 'one equivalent rotation',
    otherOrder: 'in the other order (q₁q₂)',
    naive: 'adding the vectors θ₁A₁ + θ₂A₂ (wrong)',
    naiveError: 'misses the truth by {error}°',
    badAxis: 'Three numbers are needed, e.g. 1, 0, 0. The previous axis stays.',
    zeroAxis: 'The zero vector is not a rotation axis. The previous axis stays.',
    noteTitle: 'Note:',
    noteEuler:
      'the slide says "mid-17th century". Euler lived 1707–1783 and published the theorem in 1776, in the 18th century.',
    frameNote:
      'z is up: latitude is measured from the xy-plane, longitude from the x axis towards the y axis.',
  },
})

/** The panel's translator: its own keys and the scene's (strings.ts). */
export type PanelTranslate = TranslateOf<keyof typeof strings.en | keyof typeof panelStrings.en>
export const panelTranslate = (lang: Lang): PanelTranslate => panelTranslator(strings, panelStrings, lang)
