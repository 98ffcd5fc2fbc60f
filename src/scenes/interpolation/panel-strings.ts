import { defineStrings, type Lang, type Translate as TranslateOf } from '../../ui/i18n'
import { panelTranslator } from '../../app/panel-translator'
import { strings } from './strings'

/** Slerp (Shoemake 1985) as the lecture would write it; ⟨·, ·⟩ is the 4D dot product. */
export const SLERP_TEX =
  '\\operatorname{slerp}(q_1, q_2; t) = \\frac{\\sin((1 - t)\\,\\Omega)}{\\sin \\Omega}\\, q_1 + \\frac{\\sin(t\\,\\Omega)}{\\sin \\Omega}\\, q_2'
export const OMEGA_TEX = '\\cos \\Omega = \\langle q_1, q_2 \\rangle'
export const FLIP_TEX = '\\langle q_1, q_2 \\rangle < 0 \\;\\Rightarrow\\; q_2 \\to -q_2'

/**
 * The text of the panel and the plots. It loads with them, after the first frame (src/app/panel-translator.ts);
 * the text the views show from the first frame stays in strings.ts.
 */
export const panelStrings = defineStrings({
  pl: {
    keyframes: 'Położenia skrajne (ustalone osie, kąty w stopniach)',
    time: 'Czas',
    t: 't',
    speed: 'Szybkość',
    speedUnit: '{form} / 10 s',
    'pass.one': 'przejście',
    'pass.few': 'przejścia',
    'pass.many': 'przejść',
    'pass.other': 'przejścia',
    loop: 'W pętli',
    show: 'Pokaż',
    showAxisAngle: 'kąt i oś obrotu (wykład)',
    showNlerp: 'nlerp',
    shortest: 'krótszy łuk (q₂ → −q₂ gdy ⟨q₁, q₂⟩ < 0)',
    layout: 'Układ',
    layoutSide: 'obok siebie',
    layoutOverlay: 'nałożone',
    dragTurns: 'Przeciąganie w widoku obraca',
    dragCamera: 'kamerę',
    dragStart: 'położenie początkowe',
    dragEnd: 'położenie końcowe',
    dragHint:
      'Przeciągnięcie w poziomie obraca wokół pionu ekranu, w pionie wokół jego poziomu; kąty odczytuje się na nowo. Strzałki w widoku z fokusem robią to samo, po 5°.',
    trails: 'ślady dzioba i skrzydła na sferze',
    presets: 'Przykłady',
    readoutsTitle: 'Odczyty w chwili t = {t}',
    colMethod: 'metoda',
    colAngles: 'ustalone osie {order}',
    colQuat: 'kwaternion [s; x; y; z]',
    colFromStart: 'od początku',
    colToEnd: 'do końca',
    plotSpeed: 'Prędkość kątowa (° na jednostkę t)',
    plotToEnd: 'Kąt, który pozostał do końca (°)',
    plotLoading: 'Wczytywanie wykresu…',
    arcTitle: 'Krótszy łuk: q i −q',
    arcExplain:
      'q i −q to to samo położenie kątowe. Slerp idzie po krótszym łuku, jeśli ⟨q₁, q₂⟩ ≥ 0; w przeciwnym razie bierze −q₂.',
    arcDot: '⟨q₁, q₂⟩',
    arcOmega: 'Ω',
    arcFlip: 'slerp używa −q₂',
    arcNoFlip: 'bez zamiany znaku',
    arcTravel: 'obrót po drodze interpolacji slerp',
    yes: 'tak',
    no: 'nie',
    separation: 'Kąt między położeniami',
    travel: 'Obrót przebyty przez metodę',
    noteTitle: 'Uwaga:',
    noteSlide:
      'slajd podaje, że należałoby się spodziewać (90; 22,5; 90). To położenie leży 67,5° od początku, a nie 22,5°. Prawdziwy środek (obrót o 22,5° wokół osi x; to daje slerp) to (90; 67,5; 90); po prawdziwej drodze kąty wynoszą (90; 90 − 45t; 90). Naiwny środek (45; 67,5; 45) leży {fromStart}° od początku, ale {toEnd}° od końca i {off}° od prawdziwego środka.',
    noteWhy:
      'Dlaczego: początek (0; 90; 0) sam jest w blokadzie przegubu. Przy β = 90° Rz(γ)·Ry(90°)·Rx(α) = Rz(γ − α)·Ry(90°), więc (0; 90; 0) i (90; 90; 90) to to samo położenie. Interpolacja kątów zależy od nazwy, a nie od położenia: spróbuj przykładu 2.',
    noteJump:
      'Odczyt kątów interpolacji slerp skacze z (0; 90; 0) przy t = 0 do (90; 90 − 45t; 90) tuż potem, choć samolot obraca się płynnie. Początek jest w blokadzie przegubu, a tam jedno położenie kątowe ma wiele nazw: wszystkie (α; 90; α) to to samo położenie. Przy t = 0 odczyt wybiera nazwę z α = 0; tuż po starcie nazwa jest już jednoznaczna i dla t → 0 dąży do (90; 90; 90), czyli do tego samego położenia.',
    slerpTitle: 'Slerp: sferyczna interpolacja liniowa',
    slerpIntro:
      'Slerp (ang. spherical linear interpolation; Shoemake 1985) prowadzi kwaternion jednostkowy po łuku wielkiego koła od q₁ do q₂ ze stałą prędkością:',
    slerpOmega:
      'Ω to kąt między q₁ i q₂ w czterech wymiarach, połowa kąta obrotu między położeniami; ⟨q₁, q₂⟩ to iloczyn skalarny w 4D.',
    slerpFlip:
      'q i −q to to samo położenie kątowe, więc dla krótszego łuku, gdy ⟨q₁, q₂⟩ < 0, slerp bierze −q₂ zamiast q₂:',
    lockedStart: 'Początek jest w blokadzie przegubu: jego kąty nie są jednoznaczne.',
    lockedEnd: 'Koniec jest w blokadzie przegubu: jego kąty nie są jednoznaczne.',
    slerpArcNote:
      'Slerp obraca wokół jednej stałej osi ze stałą prędkością: każdy punkt samolotu zakreśla łuk okręgu (łuk wielkiego koła na sferze kwaternionów).',
    keyPlay: 'odtwarzaj / pauza',
  },
  en: {
    keyframes: 'Keyframes (fixed angles, in degrees)',
    time: 'Time',
    t: 't',
    speed: 'Speed',
    speedUnit: '{form} / 10 s',
    'pass.one': 'pass',
    'pass.few': 'passes',
    'pass.many': 'passes',
    'pass.other': 'passes',
    loop: 'Loop',
    show: 'Show',
    showAxisAngle: 'axis and angle (lecture)',
    showNlerp: 'nlerp',
    shortest: 'shorter arc (q₂ → −q₂ when ⟨q₁, q₂⟩ < 0)',
    layout: 'Layout',
    layoutSide: 'side by side',
    layoutOverlay: 'overlaid',
    dragTurns: 'Dragging in a view turns',
    dragCamera: 'the camera',
    dragStart: 'the start keyframe',
    dragEnd: 'the end keyframe',
    dragHint:
      'Dragging sideways turns about the screen’s vertical, up and down about its horizontal; the angles are read back. With a view focused, the arrows do the same, 5° a press.',
    trails: 'trails of the nose and a wing tip on a sphere',
    presets: 'Presets',
    readoutsTitle: 'Readouts at t = {t}',
    colMethod: 'method',
    colAngles: 'fixed angles ({order})',
    colQuat: 'quaternion [s, x, y, z]',
    colFromStart: 'from start',
    colToEnd: 'to end',
    plotSpeed: 'Angular speed (° per whole t)',
    plotToEnd: 'Angle left to the end (°)',
    plotLoading: 'Loading the plot…',
    arcTitle: 'The shorter arc: q and −q',
    arcExplain:
      'q and −q are the same orientation. Slerp takes the shorter arc if ⟨q₁, q₂⟩ ≥ 0; otherwise it uses −q₂.',
    arcDot: '⟨q₁, q₂⟩',
    arcOmega: 'Ω',
    arcFlip: 'slerp uses −q₂',
    arcNoFlip: 'no sign flip',
    arcTravel: 'rotation along slerp’s path',
    yes: 'yes',
    no: 'no',
    separation: 'Angle between the keyframes',
    travel: 'Rotation travelled by the method',
    noteTitle: 'Note:',
    noteSlide:
      'the slide says one would expect (90, 22.5, 90). That orientation is 67.5° from the start, not 22.5°. The true midpoint (22.5° about x from the start; what slerp gives) is (90, 67.5, 90); along the true path the angles are (90, 90 − 45t, 90). The naive midpoint (45, 67.5, 45) is {fromStart}° from the start but {toEnd}° from the end, and {off}° off the true midpoint.',
    noteWhy:
      'Why: the start (0, 90, 0) is itself in gimbal lock. At β = 90°, Rz(γ)·Ry(90°)·Rx(α) = Rz(γ − α)·Ry(90°), so (0, 90, 0) and (90, 90, 90) name the same orientation. Interpolating angles depends on the name, not the orientation: try preset 2.',
    noteJump:
      'The slerp readout’s angles jump from (0, 90, 0) at t = 0 to (90, 90 − 45t, 90) just after, though the aircraft turns smoothly. The start is in gimbal lock, where one orientation has many names: every (α, 90, α) is the same orientation. At t = 0 the readout picks the name with α = 0; just after the start the name is unique again and tends to (90, 90, 90) as t → 0, the same orientation.',
    slerpTitle: 'Slerp: spherical linear interpolation',
    slerpIntro:
      'Slerp (Shoemake 1985) moves the unit quaternion along a great arc from q₁ to q₂ at a constant speed:',
    slerpOmega:
      'Ω is the angle between q₁ and q₂ in four dimensions, half the rotation angle between the orientations; ⟨q₁, q₂⟩ is the 4D dot product.',
    slerpFlip:
      'q and −q are the same orientation, so for the shorter arc, when ⟨q₁, q₂⟩ < 0, slerp uses −q₂ instead of q₂:',
    lockedStart: 'The start is in gimbal lock: its angles are not unique.',
    lockedEnd: 'The end is in gimbal lock: its angles are not unique.',
    slerpArcNote:
      'Slerp turns about one fixed axis at a constant speed: every point of the aircraft moves on a circular arc (a great arc on the sphere of quaternions).',
    keyPlay: 'play / pause',
  },
})

/** The panel's and the plots' translator: their own keys and the scene's (strings.ts). */
export type PanelTranslate = TranslateOf<keyof typeof strings.en | keyof typeof panelStrings.en>
export const panelTranslate = (lang: Lang): PanelTranslate => panelTranslator(strings, panelStrings, lang)
