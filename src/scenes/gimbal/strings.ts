import { defineStrings } from '../../ui/i18n'

/** The three angles' symbols, in the order's sequence (the same in both languages). */
export const SYMBOLS = ['α', 'β', 'γ'] as const

export const strings = defineStrings({
  pl: {
    view: 'Samolot w zawieszeniu Cardana: przeciągnij samolot, aby go obrócić; przeciągnij tło, aby obrócić kamerę',
    viewCaption: 'Przegub Cardana',
    presets: 'Przykłady z wykładu',
    presetInitial: 'Położenie wyjściowe (0; 0; 0)',
    presetSlide: 'Położenie z wykładu (10; 45; 90)',
    presetLock: 'Blokada przegubu (30; 90; 60)',
    presetInterpStart: 'Interpolacja: początek (0; 90; 0)',
    presetInterpEnd: 'Interpolacja: koniec (90; 45; 90)',
    order: 'Kolejność osi',
    kind: 'Rodzaj kątów',
    kindFixed: 'ustalone osie (globalne)',
    kindEuler: 'kąty Eulera (osie lokalne)',
    orderTaitBryan: 'Taita–Bryana',
    orderProper: 'właściwe Eulera',
    angle: '{symbol} (oś {axis})',
    angleSelected: 'wybrany kąt (← → zmienia go o 1°)',
    ringsTitle: 'Pierścienie',
    ringsText:
      'Zewnętrzny pierścień obraca się wokół osi {outer} (kąt {outerAngle}), środkowy wokół {middle} ({middleAngle}), wewnętrzny wokół {inner} ({innerAngle}); samolot siedzi w wewnętrznym.',
    ringsWhyFixed:
      'Ustalone osie: ostatni obrót (wokół globalnej osi {outer}) obraca wszystko, co było przed nim, więc jest pierścieniem zewnętrznym.',
    ringsWhyEuler:
      'Kąty Eulera: pierwszy obrót jest zewnętrzny, a każdy następny odbywa się wokół osi lokalnej, obróconej przez poprzednie.',
    matrix: 'Macierz obrotu R',
    quaternion: 'Kwaternion [s; x; y; z]',
    quaternionNote: 'q i −q to to samo położenie kątowe; pokazujemy q z s ≥ 0.',
    formula: 'Wzór',
    lockTitle: 'Blokada przegubu',
    lockBanner: 'Odległość od blokady: {distance}°',
    pairShow: 'Pokaż dwa samoloty ze slajdu',
    pairHide: 'Ukryj samoloty ze slajdu',
    pairTitle: 'Jak na slajdzie: położenie początkowe i położenie {pose}',
    pairInitial: 'Położenie początkowe {pose}',
    pairPose: 'Ustalone osie x-y-z: {pose}',
    keyPair: 'dwa samoloty ze slajdu obok siebie',
    lockDistance: 'Odległość od blokady: {distance}° (kąt środkowy {middle}°, blokada przy {nearest}°)',
    lockMeter: 'Bliskość blokady przegubu',
    lockWarning:
      'Blokada przegubu! Pierścień zewnętrzny i środkowy są prawie w jednej płaszczyźnie: oś wewnętrzna pokrywa się z zewnętrzną i kąty {first} oraz {third} obracają samolot wokół tej samej osi. Utracono jeden stopień swobody.',
    lockExact: 'Dokładnie w blokadzie: liczy się tylko {combination}.',
    demo: 'Pokaż blokadę',
    demoStop: 'Zatrzymaj pokaz',
    demoToLock: 'Kąt środkowy idzie do blokady…',
    demoFirst: 'Zmieniamy tylko {first}: samolot obraca się wokół osi zaznaczonej na pomarańczowo…',
    demoThird: 'Teraz tylko {third}: samolot obraca się wokół tej samej osi!',
    demoBoth:
      'Obydwa naraz, jeden kompensuje drugi: pierścienie się obracają, a samolot stoi. Jedno położenie kątowe, wiele nazw.',
    demoDone: 'Koniec pokazu.',
    namesTitle: 'Jedno położenie kątowe, wiele nazw',
    otherName: 'To samo położenie kątowe ma też inną nazwę: {name}.',
    namesText:
      'Te same trzy liczby opisują położenie kątowe tylko razem z kolejnością osi i rodzajem kątów. Jedno położenie kątowe ma wiele nazw: np. w kolejnościach Taita–Bryana (α; β; γ) i (α + 180°; 180° − β; γ + 180°), a w blokadzie nieskończenie wiele. Przy β = 90° mamy Rz(γ)·Ry(90°)·Rx(α) = Rz(γ − α)·Ry(90°), więc (0; 90; 0) i (90; 90; 90) to to samo położenie kątowe.',
    dragHint:
      'Przeciągnij samolot (myszą lub palcem), aby go obrócić; kąty obliczamy z kwaternionu. Na ekranie dotykowym samolot chwyta się za kadłub; jeden palec na pierścieniu lub tle obraca kamerę, dwa palce przybliżają.',
    jumpNote:
      'Kąty skoczyły: blisko blokady przegubu mała zmiana położenia kątowego zmienia kąty zewnętrzne o dziesiątki stopni, a w samej blokadzie tylko ich suma lub różnica jest określona. Samolot obrócił się płynnie; zmieniła się tylko nazwa jego orientacji.',
    interpNote:
      'Położenie (0; 90; 0) to blokada przegubu. Położenie (90; 45; 90) powstaje z niego przez obrót o 45° wokół globalnej osi x. Interpolacja kątów daje w połowie (45; 67,5; 45), a prawdziwy środek drogi to (90; 67,5; 90) — nie (90; 22,5; 90), jak piszą slajdy (to położenie jest odległe o 67,5° od początku).',
    noteLabel: 'Uwaga:',
    keyAngleUp: 'poprzedni kąt',
    keyAngleDown: 'następny kąt',
    keyNudge: 'wybrany kąt −1° / +1° (z Shift: ±10°)',
    keyDemo: 'pokaz blokady',
    keyReset: 'położenie wyjściowe',
  },
  en: {
    view: 'An aircraft in a gimbal: drag the aircraft to turn it; drag the background to turn the camera',
    viewCaption: 'Gimbal',
    presets: "The lecture's examples",
    presetInitial: 'Initial pose (0, 0, 0)',
    presetSlide: "The slide's pose (10, 45, 90)",
    presetLock: 'Gimbal lock (30, 90, 60)',
    presetInterpStart: 'Interpolation: start (0, 90, 0)',
    presetInterpEnd: 'Interpolation: end (90, 45, 90)',
    order: 'Order of the axes',
    kind: 'Kind of angles',
    kindFixed: 'fixed angles (global axes)',
    kindEuler: 'Euler angles (local axes)',
    orderTaitBryan: 'Tait–Bryan',
    orderProper: 'proper Euler',
    angle: '{symbol} (axis {axis})',
    angleSelected: 'selected angle (← → change it by 1°)',
    ringsTitle: 'The rings',
    ringsText:
      'The outer ring turns about {outer} (angle {outerAngle}), the middle one about {middle} ({middleAngle}), the inner one about {inner} ({innerAngle}); the aircraft sits in the inner ring.',
    ringsWhyFixed:
      'Fixed angles: the last rotation (about the global {outer} axis) turns everything applied before it, so it is the outer ring.',
    ringsWhyEuler:
      'Euler angles: the first rotation is the outer ring, and each later one turns about a local axis, already turned by the earlier ones.',
    matrix: 'Rotation matrix R',
    quaternion: 'Quaternion [s, x, y, z]',
    quaternionNote: 'q and −q are the same orientation; shown with s ≥ 0.',
    formula: 'Formula',
    lockTitle: 'Gimbal lock',
    lockBanner: 'Distance from the lock: {distance}°',
    pairShow: 'Show the slide’s two aircraft',
    pairHide: 'Hide the slide’s aircraft',
    pairTitle: 'As on the slide: the initial pose and the pose {pose}',
    pairInitial: 'The initial pose {pose}',
    pairPose: 'Fixed axes x-y-z: {pose}',
    keyPair: 'the slide’s two aircraft side by side',
    lockDistance: 'Distance from the lock: {distance}° (middle angle {middle}°, lock at {nearest}°)',
    lockMeter: 'Closeness to gimbal lock',
    lockWarning:
      'Gimbal lock! The outer and middle rings are almost in one plane: the inner axis lines up with the outer one, and the angles {first} and {third} turn the aircraft about the same axis. One degree of freedom is lost.',
    lockExact: 'Exactly at the lock: only {combination} matters.',
    demo: 'Show the lock',
    demoStop: 'Stop the show',
    demoToLock: 'The middle angle goes to the lock…',
    demoFirst: 'Changing only {first}: the aircraft turns about the axis marked in amber…',
    demoThird: 'Now only {third}: the aircraft turns about the same axis!',
    demoBoth:
      'Both at once, one cancelling the other: the rings turn, the aircraft stays still. One orientation, many names.',
    demoDone: 'End of the demonstration.',
    namesTitle: 'One orientation, many names',
    otherName: 'The same orientation also has another name: {name}.',
    namesText:
      'Three numbers name an orientation only together with the order of the axes and the kind of angles. One orientation has many names: e.g. in the Tait–Bryan orders (α, β, γ) and (α + 180°, 180° − β, γ + 180°), and at the lock infinitely many. At β = 90°, Rz(γ)·Ry(90°)·Rx(α) = Rz(γ − α)·Ry(90°), so (0, 90, 0) and (90, 90, 90) are the same orientation.',
    dragHint:
      'Drag the aircraft (mouse or finger) to turn it; the angles are computed from its quaternion. On a touch screen, take the aircraft by its body; one finger on a ring or the background turns the camera, two fingers zoom.',
    jumpNote:
      'The angles jumped: near gimbal lock a small change of orientation changes the outer angles by tens of degrees, and at the lock only their sum or difference is determined. The aircraft turned smoothly; only the name of its orientation changed.',
    interpNote:
      'The pose (0, 90, 0) is in gimbal lock. The pose (90, 45, 90) is it turned by 45° about the global x axis. Interpolating the angles gives (45, 67.5, 45) at the midpoint; the true midpoint is (90, 67.5, 90) — not (90, 22.5, 90) as the slides say (that orientation is 67.5° from the start).',
    noteLabel: 'Note:',
    keyAngleUp: 'previous angle',
    keyAngleDown: 'next angle',
    keyNudge: 'selected angle −1° / +1° (with Shift: ±10°)',
    keyDemo: 'show the lock',
    keyReset: 'initial pose',
  },
})
