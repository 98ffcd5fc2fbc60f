/**
 * The lecture as one guided path (issue 12): its steps, as data, in the lecture's order
 * (../shared/lecture/DIGEST.md, and the Polish slides beside it).
 *
 * A step names a scene and the scene's own URL parameters (the ones its codec reads: README,
 * "Addresses and parameters"), a title and one to three sentences for the screen, the lecturer's
 * notes, and the digest section it stands for. An erratum is its own step and carries the slide's
 * value beside the correct one. Polish uses the slides' terms, decimal commas, tuples with
 * semicolons and the true minus; parameters stay in URL syntax (dots, commas).
 *
 * tests/tour/steps.test.ts decodes every step's parameters through its scene's codec.
 */
import type { Lang } from '../ui/i18n'
import type { SceneId } from '../app/registry'

export type Bilingual<T = string> = Readonly<Record<Lang, T>>

/** A section of the digest: its heading there is "n. English (Polish)", and its title is the two names. */
function section(n: number, pl: string, en: string): { digest: string; title: Bilingual } {
  return { digest: `${n}. ${en} (${pl})`, title: { pl, en } }
}

/** The lecture's sections, in its order; `digest` is the DIGEST.md heading the section stands for. */
export const SECTIONS = {
  rounding: section(1, 'Akumulacja błędów zaokrągleń', 'Accumulation of rounding errors'),
  orthonormalization: section(2, 'Ortonormalizacja', 'Orthonormalization'),
  scale: section(3, 'Problemy skalowania', 'Scale problems'),
  fixed: section(4, 'Reprezentacja z ustalonymi osiami', 'Fixed angles'),
  euler: section(5, 'Kąty Eulera', 'Euler angles'),
  axisAngle: section(6, 'Kąt i oś obrotu', 'Axis and angle'),
  quaternions: section(7, 'Kwaterniony', 'Quaternions'),
  // The digest's closing paragraph (under its §7): where the slides stop, the design compares
  // fixed-angle interpolation with slerp (Shoemake 1985).
  slerp: {
    digest: '7. Quaternions (Kwaterniony)',
    title: {
      pl: 'Interpolacja: ustalone osie a kwaterniony',
      en: 'Interpolation: fixed angles vs quaternions',
    },
  },
} satisfies Record<string, { digest: string; title: Bilingual }>

export type SectionId = keyof typeof SECTIONS

/** The order of the overview's groups. */
export const SECTION_ORDER = Object.keys(SECTIONS) as SectionId[]

export interface TourStep {
  /**
   * The step's stable name, a short slug (`moon-float32`): an own path (src/tour/path.ts) and its links name steps by
   * it, so it never changes once given, even when the steps are reordered. docs/tour.md lists every id.
   */
  readonly id: string
  readonly scene: SceneId
  /** The scene's own URL parameters, e.g. 'angles=10,45,90&order=xyz&kind=fixed'. */
  readonly params: string
  readonly section: SectionId
  /** Further sections the step also stands for. */
  readonly also?: readonly SectionId[]
  readonly title: Bilingual
  /** One to three sentences shown on screen. */
  readonly text: Bilingual<readonly string[]>
  /** Speaker notes, shown in the presenter view. */
  readonly notes: Bilingual
  /** Where the slide is wrong: its value, and the correct one (shown side by side). */
  readonly erratum?: { readonly slide: Bilingual; readonly correct: Bilingual }
  /**
   * The part of the scene's panel whose numbers the text cites (a CSS selector inside the scene page): the tour
   * scrolls it into view once the panel is there, so that at 1024×768 the text and its numbers are on screen together.
   */
  readonly show?: string
}

export const STEPS: readonly TourStep[] = [
  // ----- 1. Akumulacja błędów zaokrągleń -----
  {
    id: 'moon-three-methods',
    scene: 'moon',
    params: 'precision=float64&step=5&repair=0',
    section: 'rounding',
    title: { pl: 'Księżyc na orbicie: trzy metody', en: 'The moon in orbit: three methods' },
    text: {
      pl: [
        'Ziemia leży w początku układu, Księżyc startuje z (r; 0; 0)ᵀ i obiega oś y o 5° na klatkę.',
        'Obliczenia „przyrostowe” prowadzą do akumulacji błędów zaokrągleń; trzy metody ze slajdów liczą tę samą orbitę.',
      ],
      en: [
        'Earth is at the origin; the moon starts at (r, 0, 0)ᵀ and orbits the y axis, 5° a frame.',
        "Incremental computations accumulate rounding errors; the slides' three methods compute the same orbit.",
      ],
    },
    notes: {
      pl: 'Każdy punkt obiektu mnożymy przez macierz przekształcenia z układu obiektu do układu świata. Cztery widoki: (a), (b), (c) oraz (d) = (b) w gl-matrix na Float32Array. Przycisk „Odtwarzaj” (albo spacja, gdy widok ma fokus) uruchamia animację, pseudokod podświetla wykonywany wiersz.',
      en: 'Every point of the object is multiplied by the object-to-world matrix. Four views: (a), (b), (c) and (d) = (b) in gl-matrix on a Float32Array. The Play button (or space, with a view focused) plays; the pseudocode highlights the line being executed.',
    },
  },
  {
    id: 'moon-a-incremental-points',
    scene: 'moon',
    params: 'precision=bits&bits=8&step=5&repair=0&frame=360',
    section: 'rounding',
    title: { pl: '(a) Macierz przyrostowego obrotu', en: '(a) An incremental rotation matrix' },
    text: {
      pl: [
        '(a) obraca same punkty: P′ = Rdy·P′ w każdej klatce.',
        'Błąd każdego obrotu zostaje w punktach; przy emulowanej 8-bitowej mantysie widać to już po kilku okrążeniach.',
      ],
      en: [
        '(a) rotates the points themselves: P′ = Rdy·P′ every frame.',
        "Each rotation's error stays in the points; with an emulated 8-bit mantissa it shows after a few orbits.",
      ],
    },
    notes: {
      pl: 'Emulacja k bitów mantysy zaokrągla po każdym działaniu; 8 bitów tylko po to, żeby dryf był widoczny. W float64 efekt jest ten sam, ale rzędu 10⁻¹⁴ r.',
      en: 'The k-bit emulation rounds after every operation; 8 bits only so that the drift is visible. In float64 the effect is the same, of order 10⁻¹⁴ r.',
    },
  },
  {
    id: 'moon-b-incremental-matrix',
    scene: 'moon',
    params: 'precision=bits&bits=8&step=5&repair=0&frame=720',
    section: 'rounding',
    title: { pl: '(b) Przyrostowe uaktualnianie macierzy', en: '(b) Updating the matrix incrementally' },
    text: {
      pl: [
        '(b) mnoży macierz: R = R·Rdy, a punkty liczy jako P′ = R·P.',
        'Błąd kumuluje się w R: wiersze przestają być ortonormalne (‖RᵀR − I‖ rośnie), Księżyc się kurczy lub rośnie.',
      ],
      en: [
        '(b) multiplies the matrix: R = R·Rdy, and computes the points as P′ = R·P.',
        'The error accumulates in R: its rows stop being orthonormal (‖RᵀR − I‖ grows), the moon shrinks or grows.',
      ],
    },
    notes: {
      pl: 'Pokaż odczyty ‖RᵀR − I‖ i det R: R przestaje być obrotem. To jest wstęp do ortonormalizacji.',
      en: 'Point at the readouts ‖RᵀR − I‖ and det R: R stops being a rotation. This leads to orthonormalization.',
    },
  },
  {
    id: 'moon-c-fresh-matrix',
    scene: 'moon',
    params: 'precision=bits&bits=8&step=5&repair=0&frame=1440',
    section: 'rounding',
    title: {
      pl: '(c) Macierz tworzona osobno dla każdej klatki',
      en: '(c) A matrix built afresh for each frame',
    },
    text: {
      pl: [
        '(c) buduje R od nowa z kąta y w każdej klatce: błąd się nie kumuluje.',
        'Kąt trzymamy jako całkowitą liczbę kroków n (y = n·5°) albo modulo 360; slajdowe „y = y+5” w niskiej precyzji też by dryfowało.',
      ],
      en: [
        '(c) builds R afresh from the angle y every frame: the error does not accumulate.',
        "Keep the angle as an integer count of steps n (y = n·5°) or reduce it mod 360; the slide's “y = y+5” in low precision would drift too.",
      ],
    },
    notes: {
      pl: 'Te same 8 bitów co w (a) i (b), 20 okrążeń: (c) zostaje na orbicie. Błąd jest tylko błędem jednej macierzy, nie sumą.',
      en: 'The same 8 bits as (a) and (b), 20 orbits: (c) stays on its orbit. Its error is that of one matrix, not a sum.',
    },
  },
  {
    id: 'moon-float64',
    scene: 'moon',
    params: 'precision=float64&step=5&repair=0&frame=72000',
    show: '.moon-table-box',
    section: 'rounding',
    title: { pl: 'float64: dryf rzędu 10⁻¹⁴', en: 'float64: drift of order 10⁻¹⁴' },
    text: {
      pl: [
        'W podwójnej precyzji po 1000 okrążeniach (72 000 klatek) błąd promienia jest rzędu 10⁻¹⁴ r.',
        'Błąd istnieje, ale żaden ekran go nie pokaże.',
      ],
      en: [
        'In double precision, after 1000 orbits (72 000 frames), the radius error is of order 10⁻¹⁴ r.',
        'The error exists, but no screen will show it.',
      ],
    },
    notes: {
      pl: 'Odczyty pokazują liczby; rysunek jest w prawdziwej skali. Dlatego do pokazu używamy float32 albo emulacji mniejszej liczby bitów.',
      en: 'The readouts give the numbers; the drawing is true to scale. That is why the demonstration uses float32 or fewer emulated bits.',
    },
  },
  {
    id: 'moon-float32',
    scene: 'moon',
    params: 'precision=float32&step=5&repair=0&frame=72000&magnify=1000',
    show: '.moon-table-box',
    section: 'rounding',
    title: { pl: 'float32: to, co przechowuje GPU', en: 'float32: what a GPU stores' },
    text: {
      pl: [
        'W float32 po 1000 okrążeniach środek Księżyca jest przesunięty o ok. 2·10⁻⁴ r w (a) i w (b).',
        'Dla (b) ‖RᵀR − I‖ ≈ 6·10⁻⁴: mierzalne, ale widoczne dopiero w powiększeniu błędów ×1000.',
      ],
      en: [
        "In float32, after 1000 orbits, the moon's centre is off by about 2·10⁻⁴ r in (a) and in (b).",
        'For (b) ‖RᵀR − I‖ ≈ 6·10⁻⁴: measurable, but visible only with the errors drawn 1000 times larger.',
      ],
    },
    notes: {
      pl: 'float32 to typ GPU i Float32Array w gl-matrix. Powiększenie ×1000 jest podpisane na widokach: to nie jest prawdziwa skala.',
      en: "float32 is what a GPU and gl-matrix's Float32Array store. The ×1000 magnification is labelled on the views: it is not true scale.",
    },
  },
  {
    id: 'moon-float32-stops-growing',
    scene: 'moon',
    params: 'precision=float32&step=5&repair=0&frame=720000&magnify=1000&speed=100',
    show: '.moon-table-box',
    section: 'rounding',
    title: { pl: 'Co dokładnie przestaje rosnąć', en: 'What exactly stops growing' },
    text: {
      pl: [
        'Przy 5° na klatkę zaokrąglona macierz (b) staje się dokładnie okresowa (R powtarza się co 72 klatki), więc błąd (b) przestaje rosnąć.',
        'Punkty siatki (a) dryfują dalej (błąd kształtu ~10⁻² r po 10 000 okrążeniach), podobnie (b) w gl-matrix (det ≈ 1,03).',
      ],
      en: [
        'At 5° a frame the rounded matrix of (b) becomes exactly periodic (R repeats every 72 frames), so the error of (b) stops growing.',
        'The mesh points of (a) keep drifting (shape error ~10⁻² r after 10 000 orbits), and so does the gl-matrix (b) (det ≈ 1.03).',
      ],
    },
    notes: {
      pl: 'Mów dokładnie, która wielkość przestaje rosnąć: macierz R metody (b), nie wszystko. 720 000 klatek liczy się w kawałkach z paskiem postępu (Esc przerywa).',
      en: 'Say exactly which quantity stops growing: the matrix R of (b), not everything. The 720 000 frames are computed in slices with a progress bar (Esc cancels).',
    },
  },
  {
    id: 'moon-repair-every-10',
    scene: 'moon',
    params: 'precision=bits&bits=8&step=5&repair=10',
    section: 'rounding',
    also: ['orthonormalization'],
    title: { pl: 'Naprawa: ortonormalizacja co 10 klatek', en: 'The repair: orthonormalize every 10 frames' },
    text: {
      pl: [
        'Ten sam 8-bitowy Księżyc, ale co 10 klatek R jest ortonormalizowana, a punkty (a) rzutowane z powrotem na sferę.',
        'Dryf zostaje ograniczony: tak poprawiamy macierz, o której wiemy, że ma być sztywna.',
      ],
      en: [
        'The same 8-bit moon, but every 10 frames R is orthonormalized and the points of (a) are projected back onto the sphere.',
        'The drift is held in check: this is how we repair a matrix we know should be rigid.',
      ],
    },
    notes: {
      pl: 'Przycisk „Odtwarzaj” uruchamia animację. Przejście do następnej części: jak dokładnie wygląda ta naprawa.',
      en: 'The Play button plays. On to the next part: what the repair is, exactly.',
    },
  },

  // ----- 2. Ortonormalizacja -----
  {
    id: 'ortho-rounded-matrix',
    scene: 'orthonormalization',
    params: 'step=0',
    section: 'orthonormalization',
    title: { pl: 'Macierz obciążona błędami', en: 'A matrix carrying rounding error' },
    text: {
      pl: [
        'Wiersze podmacierzy 3×3 macierzy przekształcenia sztywnego są ortonormalne, podobnie jak kolumny.',
        'Tu M = A + szum: wiersze przestają być ortonormalne, a macierz przestaje reprezentować przekształcenie sztywne.',
      ],
      en: [
        'The rows of the 3×3 part of a rigid transform are orthonormal, and so are the columns.',
        'Here M = A + noise: the rows stop being orthonormal, and the matrix stops being a rigid transform.',
      ],
    },
    notes: {
      pl: 'A to obrót o kąty (10; 45; 90) ze slajdów o samolocie, szum 0,1. Strzałki: wiersze i kolumny M.',
      en: "A is the rotation by the aircraft slide's angles (10, 45, 90), noise 0.1. The arrows are M's rows and columns.",
    },
  },
  {
    id: 'ortho-steps-1-2',
    scene: 'orthonormalization',
    params: 'step=2',
    section: 'orthonormalization',
    title: {
      pl: 'Kroki 1 i 2: pierwszy wiersz, potem trzeci',
      en: 'Steps 1 and 2: the first row, then the third',
    },
    text: {
      pl: [
        '1. Bierzemy i normujemy pierwszy wiersz.',
        '2. Trzeci wiersz := normalizacja(wiersz1 × wiersz2).',
      ],
      en: ['1. Take the first row and normalize it.', '2. Third row := normalize(row1 × row2).'],
    },
    notes: {
      pl: 'Trzeci wiersz jest teraz prostopadły do pierwszego i drugiego; drugi jeszcze nie jest prostopadły do pierwszego.',
      en: 'The third row is now perpendicular to the first and the second; the second is not yet perpendicular to the first.',
    },
  },
  {
    id: 'ortho-step-3',
    scene: 'orthonormalization',
    params: 'step=3',
    section: 'orthonormalization',
    title: { pl: 'Krok 3: drugi wiersz', en: 'Step 3: the second row' },
    text: {
      pl: [
        '3. Drugi wiersz := normalizacja(wiersz3 × wiersz1).',
        'Wynik jest znowu obrotem: wiersze ortonormalne, det = 1.',
      ],
      en: [
        '3. Second row := normalize(row3 × row1).',
        'The result is a rotation again: orthonormal rows, det = 1.',
      ],
    },
    notes: {
      pl: 'To jest poprawna kolejność czynników; slajd podaje odwrotną (następny krok).',
      en: 'This is the correct order of the factors; the slide gives the reverse (next step).',
    },
  },
  {
    id: 'ortho-erratum-step-3',
    scene: 'orthonormalization',
    params: 'method=slide-literal',
    section: 'orthonormalization',
    title: { pl: 'Erratum: krok 3 na slajdzie', en: 'Erratum: step 3 on the slide' },
    text: {
      pl: [
        'Slajd: „iloczyn wektorowy pierwszego i trzeciego wiersza”. Wiersz1 × wiersz3 = −wiersz2, więc det = −1: to odbicie, nie obrót.',
      ],
      en: [
        'The slide: “the cross product of the first and third row”. Row1 × row3 = −row2, so det = −1: a reflection, not a rotation.',
      ],
    },
    notes: {
      pl: 'Scena liczy tu dosłownie według slajdu, żeby pokazać det = −1. Powiedz to wprost: aplikacja wszędzie indziej używa wiersz3 × wiersz1.',
      en: 'The scene follows the slide literally here to show det = −1. Say it plainly: everywhere else the app uses row3 × row1.',
    },
    erratum: {
      slide: { pl: 'wiersz1 × wiersz3 → det = −1', en: 'row1 × row3 → det = −1' },
      correct: { pl: 'wiersz3 × wiersz1 → det = 1', en: 'row3 × row1 → det = 1' },
    },
  },
  {
    id: 'ortho-rows-or-columns',
    scene: 'orthonormalization',
    params: 'noise=0.3&noiseseed=4',
    section: 'orthonormalization',
    title: { pl: 'Wiersze czy kolumny', en: 'Rows or columns' },
    text: {
      pl: [
        'Zamiast wierszy podobne operacje możemy przeprowadzić na kolumnach.',
        'Otrzymujemy na ogół inny wynik końcowy: obie poprawki są obrotami, ale różnymi.',
      ],
      en: [
        'The same operations can be done on the columns instead of the rows.',
        'In general the result differs: both repairs are rotations, but not the same one.',
      ],
    },
    notes: {
      pl: 'Większy szum (0,3), żeby różnica była widoczna. Odczyty podają kąt między obiema poprawkami.',
      en: 'More noise (0.3) so the difference shows. The readouts give the angle between the two repairs.',
    },
  },
  {
    id: 'ortho-uniform-scale',
    scene: 'orthonormalization',
    params: 'source=scaled&scale=2,2,2&noise=0.05&length=mean',
    section: 'orthonormalization',
    title: { pl: 'Równomierne skalowanie', en: 'Uniform scaling' },
    text: {
      pl: [
        'Jeśli przekształcenie może zawierać równomierne skalowanie, zamiast normalizować nadajemy wierszom długość jednego z nich lub średnią ich długości.',
        'Tu skala 2 zostaje zachowana.',
      ],
      en: [
        'If the transform may contain uniform scaling, give the rows the length of one of them, or their mean length, instead of normalizing.',
        'Here the scale 2 is kept.',
      ],
    },
    notes: {
      pl: 'Przełącz „Długość wektorów” na „1 (normowanie)”, żeby pokazać, że zwykła normalizacja gubi skalę.',
      en: 'Switch “Vector length” to “1 (normalize)” to show that plain normalizing loses the scale.',
    },
  },
  {
    id: 'ortho-gram-schmidt',
    scene: 'orthonormalization',
    params: 'source=scaled&order=RS&noise=0&by=columns&method=gram-schmidt',
    section: 'orthonormalization',
    title: { pl: 'Skalowanie nierównomierne: Gram–Schmidt', en: 'Non-uniform scaling: Gram–Schmidt' },
    text: {
      pl: [
        'Przy obrocie złożonym z nierównomiernym skalowaniem nie da się odróżnić zamierzonego ścinania od skutków błędów zaokrągleń bez dodatkowej informacji.',
        'Jeśli wiadomo, że skalowanie wykonano przed obrotem (M = R·S), ortogonalizacja Grama–Schmidta kolumn odzyskuje R.',
      ],
      en: [
        'With rotation and non-uniform scaling, intended shear cannot be told from rounding error without extra knowledge.',
        'If the scaling is known to come before the rotation (M = R·S), Gram–Schmidt orthogonalization of the columns recovers R.',
      ],
    },
    notes: {
      pl: 'Skala (2; 1; 0,5), bez szumu. Dla M = S·R (skalowanie po obrocie) to samo działa na wierszach.',
      en: 'Scale (2, 1, 0.5), no noise. For M = S·R (scaling after the rotation) the same works on the rows.',
    },
  },
  {
    id: 'ortho-moon-repaired',
    scene: 'orthonormalization',
    params: 'source=moon&frames=1000&bits=8&noise=0',
    section: 'orthonormalization',
    also: ['rounding'],
    title: { pl: 'Macierz (b) Księżyca, poprawiona', en: "The moon's matrix (b), repaired" },
    text: {
      pl: [
        'M to R po 1000 klatkach R = R·Rdy w 8-bitowej arytmetyce.',
        'Po ortonormalizacji jest znowu obrotem (det = 1), choć niekoniecznie dokładnie o 1000·5°.',
      ],
      en: [
        'M is R after 1000 frames of R = R·Rdy in 8-bit arithmetic.',
        'After orthonormalization it is a rotation again (det = 1), though not necessarily by exactly 1000·5°.',
      ],
    },
    notes: {
      pl: 'Łączy obie sceny: ta sama macierz, którą (b) psuje na Księżycu.',
      en: 'This links the two scenes: the very matrix that (b) spoils on the moon.',
    },
  },

  // ----- 3. Problemy skalowania -----
  {
    id: 'scale-near-origin',
    scene: 'scale',
    params: 'd=1&local=0',
    section: 'scale',
    title: { pl: 'Lotnisko blisko początku układu', en: 'An airport near the origin' },
    text: {
      pl: [
        'Duża baza danych (np. symulator lotu): szczegóły rzędu centymetra na obszarze tysięcy kilometrów.',
        'Blisko początku układu float32 (ok. 7 cyfr znaczących) odwzorowuje centymetry bez kłopotu.',
      ],
      en: [
        'A large database (a flight simulator): centimetre detail over thousands of kilometres.',
        'Near the origin float32 (about 7 significant digits) holds centimetres without trouble.',
      ],
    },
    notes: {
      pl: 'Kamera powoli dryfuje, żeby drgania były widoczne (bez ruchu przy prefers-reduced-motion).',
      en: 'The camera drifts slowly so that jitter shows (no motion with prefers-reduced-motion).',
    },
  },
  {
    id: 'scale-1000-km',
    scene: 'scale',
    params: 'd=1000000&local=0',
    section: 'scale',
    title: { pl: '1000 km od początku układu', en: '1000 km from the origin' },
    text: {
      pl: [
        'W odległości 1000 km odstęp między sąsiednimi liczbami float32 wynosi 6,25 cm.',
        'Szczegóły rzędu centymetra drgają i skaczą.',
      ],
      en: [
        'At 1000 km the spacing of neighbouring float32 numbers is 6.25 cm.',
        'Centimetre details jitter and jump.',
      ],
    },
    notes: {
      pl: '2²⁰ m ≈ 1049 km; między 2¹⁹ a 2²⁰ m odstęp to 2⁻⁴ m = 6,25 cm.',
      en: '2²⁰ m ≈ 1049 km; between 2¹⁹ and 2²⁰ m the spacing is 2⁻⁴ m = 6.25 cm.',
    },
  },
  {
    id: 'scale-10000-km',
    scene: 'scale',
    params: 'd=10000000&local=0',
    section: 'scale',
    title: { pl: '10 000 km: odstęp 1 m', en: '10 000 km: a spacing of 1 m' },
    text: {
      pl: ['Przy 10 000 km odstęp wynosi już 1 m: rozpiętość wymiarów przekracza precyzję.'],
      en: ['At 10 000 km the spacing is 1 m: the range of sizes exceeds the precision.'],
    },
    notes: {
      pl: 'Między 2²³ a 2²⁴ m (8389–16 777 km) odstęp float32 to dokładnie 1 m.',
      en: 'Between 2²³ and 2²⁴ m (8389–16 777 km) the float32 spacing is exactly 1 m.',
    },
  },
  {
    id: 'scale-local-data',
    scene: 'scale',
    params: 'd=10000000&local=1',
    section: 'scale',
    title: { pl: 'Zbiory danych lokalnych', en: 'Local data sets' },
    text: {
      pl: [
        'Lekarstwo ze slajdu: dzielimy bazę na zbiory danych lokalnych (np. lotnisko) z własnym początkiem układu i przełączamy się między nimi.',
        'Dziś to „floating origin” i renderowanie względem oka (relative-to-eye).',
      ],
      en: [
        "The slide's remedy: split the database into local data sets (e.g. one airport) with their own origin, and switch between them.",
        "Today's names: floating origin, relative-to-eye rendering.",
      ],
    },
    notes: {
      pl: 'Ta sama odległość 10 000 km, ale współrzędne względem lokalnego początku: drgania znikają.',
      en: 'The same 10 000 km, but coordinates relative to a local origin: the jitter is gone.',
    },
  },

  // ----- 4. Reprezentacja z ustalonymi osiami -----
  {
    id: 'fixed-initial-pose',
    scene: 'gimbal',
    params: 'angles=0,0,0&order=xyz&kind=fixed',
    section: 'fixed',
    title: { pl: 'Samolot w położeniu wyjściowym', en: 'The aircraft in its initial pose' },
    text: {
      pl: [
        'Reprezentacja z ustalonymi osiami: obroty wokół osi układu współrzędnych, w ustalonej kolejności, np. x-y-z.',
        'Położenie wyjściowe: (0; 0; 0).',
      ],
      en: [
        'Fixed angles: rotations about the axes of the coordinate system, in a fixed order, e.g. x-y-z.',
        'The initial pose: (0, 0, 0).',
      ],
    },
    notes: {
      pl: 'Samolot: x do przodu (dziób), y lewe skrzydło, z w górę; prawe skrzydło ma zielone światło.',
      en: 'The aircraft: x forward (the nose), y the left wing, z up; the right wing has the green light.',
    },
  },
  {
    id: 'fixed-10-45-90',
    scene: 'gimbal',
    params: 'angles=10,45,90&order=xyz&kind=fixed',
    section: 'fixed',
    title: { pl: 'Położenie dane kątami (10; 45; 90)', en: 'The pose given by the angles (10, 45, 90)' },
    text: {
      pl: [
        'Przykład ze slajdu: (α; β; γ) = (10; 45; 90).',
        'R = Rz(γ)·Ry(β)·Rx(α) działa na wektory kolumnowe: najpierw obrót wokół x, potem y, potem z.',
      ],
      en: [
        "The slide's example: (α, β, γ) = (10, 45, 90).",
        'R = Rz(γ)·Ry(β)·Rx(α) acts on column vectors: first about x, then y, then z.',
      ],
    },
    notes: {
      pl: 'Pierścienie przegubu pokazują trzy osie. ← → zmieniają wybrany kąt (↑ ↓ wybierają kąt).',
      en: 'The gimbal rings show the three axes. ← → change the selected angle (↑ ↓ select it).',
    },
  },
  {
    id: 'fixed-gimbal-lock',
    scene: 'gimbal',
    params: 'angles=30,90,60&order=xyz&kind=fixed',
    section: 'fixed',
    title: { pl: 'Blokada przegubu', en: 'Gimbal lock' },
    text: {
      pl: [
        'Dla x-y-z przy β = ±90° dwie osie obrotu się nakładają: tracimy jeden stopień swobody.',
        'Zmiana α i zmiana γ obracają teraz samolot wokół tej samej osi.',
      ],
      en: [
        'For x-y-z, at β = ±90° two rotation axes line up: one degree of freedom is lost.',
        'Changing α and changing γ now turn the aircraft about the same axis.',
      ],
    },
    notes: {
      pl: 'Blokada przegubu (ang. gimbal lock). Pokaż ← → na α, potem na γ: ten sam ruch.',
      en: 'Blokada przegubu in Polish. Show ← → on α, then on γ: the same motion.',
    },
  },
  {
    id: 'fixed-0-90-0',
    scene: 'gimbal',
    params: 'angles=0,90,0&order=xyz&kind=fixed',
    section: 'fixed',
    title: { pl: 'Przykład interpolacji: (0; 90; 0)', en: 'The interpolation example: (0, 90, 0)' },
    text: {
      pl: [
        'Dwa skrajne położenia kątowe: (0; 90; 0) i (90; 45; 90).',
        'Pierwsze samo jest w blokadzie przegubu (β = 90°).',
      ],
      en: [
        'Two extreme orientations: (0, 90, 0) and (90, 45, 90).',
        'The first is itself in gimbal lock (β = 90°).',
      ],
    },
    notes: {
      pl: 'To będzie przyczyna kłopotu za dwa kroki.',
      en: 'This is what goes wrong two steps from now.',
    },
  },
  {
    id: 'fixed-90-45-90',
    scene: 'gimbal',
    params: 'angles=90,45,90&order=xyz&kind=fixed',
    section: 'fixed',
    title: { pl: 'Drugie położenie: (90; 45; 90)', en: 'The second orientation: (90, 45, 90)' },
    text: {
      pl: [
        'Drugie otrzymujemy z pierwszego obrotem o 45° wokół osi x (globalnej): R_koniec = Rx(45°)·R_początek.',
        'Oba położenia dzieli 45°.',
      ],
      en: [
        'The second is the first rotated by 45° about the (global) x axis: R_end = Rx(45°)·R_start.',
        'The two are 45° apart.',
      ],
    },
    notes: {
      pl: 'Zapytaj salę: co da interpolacja kątów w połowie drogi?',
      en: 'Ask the room: what does interpolating the angles give at the midpoint?',
    },
  },
  {
    id: 'fixed-interpolating-angles',
    scene: 'interpolation',
    params: 'from=0,90,0&to=90,45,90&t=0.5',
    section: 'fixed',
    title: { pl: 'Interpolacja kątów: (45; 67,5; 45)', en: 'Interpolating the angles: (45, 67.5, 45)' },
    text: {
      pl: [
        'Interpolacja kątów w połowie drogi daje (45; 67,5; 45).',
        'To położenie jest odległe o 22,5° od początku, ale o 32,96° od końca i o 17,1° od prawdziwego środka.',
      ],
      en: [
        'Interpolating the angles gives (45, 67.5, 45) at the midpoint.',
        'That orientation is 22.5° from the start but 32.96° from the end, and 17.1° off the true midpoint.',
      ],
    },
    notes: {
      pl: 'Lewy widok: interpolacja kątów; prawy: slerp. Gdy widok ma fokus, ← → przesuwają t o 0,05, a spacja odtwarza.',
      en: 'Left: the angles interpolated; right: slerp. With a view focused, ← → move t by 0.05 and space plays.',
    },
  },
  {
    id: 'fixed-erratum-expected',
    scene: 'interpolation',
    params: 'from=0,90,0&to=90,45,90&t=0.5&trails=1',
    section: 'fixed',
    title: { pl: 'Erratum: czego byśmy się spodziewali', en: 'Erratum: what we would expect' },
    text: {
      pl: [
        'Slajd: „spodziewalibyśmy się (90; 22,5; 90)”. To położenie jest odległe o 67,5° od początku, nie o 22,5°.',
        'Poprawnie: prawdziwy środek (22,5° wokół x od początku; to daje slerp) to (90; 67,5; 90), a na prawdziwej drodze kąty wynoszą (90; 90 − 45t; 90).',
      ],
      en: [
        'The slide: “we would expect (90, 22.5, 90)”. That orientation is 67.5° from the start, not 22.5°.',
        'Correct: the true midpoint (22.5° about x from the start, what slerp gives) is (90, 67.5, 90); along the true path the angles are (90, 90 − 45t, 90).',
      ],
    },
    notes: {
      pl: 'Wniosek slajdu (interpolacja kątów zawodzi) jest słuszny, tylko oczekiwana wartość jest zła. Scena pokazuje poprawne liczby i notatkę.',
      en: "The slide's point (angle interpolation fails) stands; only the expected value is wrong. The scene shows the correct numbers and a note.",
    },
    erratum: {
      slide: { pl: '(90; 22,5; 90)', en: '(90, 22.5, 90)' },
      correct: { pl: '(90; 67,5; 90)', en: '(90, 67.5, 90)' },
    },
  },
  {
    id: 'fixed-many-names',
    scene: 'interpolation',
    params: 'from=90,90,90&to=90,45,90&t=0.5',
    section: 'fixed',
    title: { pl: 'Jedno położenie, wiele nazw', en: 'One orientation, many names' },
    text: {
      pl: [
        'Przy β = 90°: Rz(γ)·Ry(90°)·Rx(α) = Rz(γ − α)·Ry(90°), więc (0; 90; 0) i (90; 90; 90) to to samo położenie.',
        'Interpolacja z (90; 90; 90) idzie po prawdziwym łuku: interpolacja kątów zależy od nazwy, nie od położenia.',
      ],
      en: [
        'At β = 90°: Rz(γ)·Ry(90°)·Rx(α) = Rz(γ − α)·Ry(90°), so (0, 90, 0) and (90, 90, 90) name the same orientation.',
        'Interpolating from (90, 90, 90) follows the true arc: angle interpolation depends on the name, not the orientation.',
      ],
    },
    notes: {
      pl: 'Oba widoki pokrywają się: ta sama droga co slerp.',
      en: 'Both views agree: the same path as slerp.',
    },
  },

  // ----- 5. Kąty Eulera -----
  {
    id: 'euler-local-axes',
    scene: 'euler',
    params: 'angles=10,45,90&order=xyz&step=0',
    section: 'euler',
    title: { pl: 'Kąty Eulera: osie lokalne', en: 'Euler angles: local axes' },
    text: {
      pl: [
        'Osie obrotu są osiami lokalnego układu współrzędnych, które obracają się wraz z obiektem; kolejność ustalona, np. x-y-z.',
        'Kąty nazywa się często: kątem przechylenia (roll), pochylenia (pitch) i odchylenia (yaw).',
      ],
      en: [
        'The rotation axes are those of the local coordinate system, which turn with the object; the order is fixed, e.g. x-y-z.',
        'The angles are often called roll, pitch and yaw.',
      ],
    },
    notes: {
      pl: 'Dwa widoki: po lewej obroty wokół osi lokalnych (Euler), po prawej wokół globalnych w odwrotnej kolejności. → wykonuje następny obrót.',
      en: 'Two views: on the left rotations about local axes (Euler), on the right about global axes in the reversed order. → performs the next rotation.',
    },
  },
  {
    id: 'euler-rx-alpha',
    scene: 'euler',
    params: 'angles=10,45,90&order=xyz&step=1',
    section: 'euler',
    title: { pl: 'Pierwszy obrót: Rx(α)', en: 'The first rotation: Rx(α)' },
    text: {
      pl: ['Najpierw obrót wokół osi x o α = 10°; osie lokalne obracają się razem z samolotem.'],
      en: ['First a rotation about the x axis by α = 10°; the local axes turn with the aircraft.'],
    },
    notes: {
      pl: 'Po prawej (ustalone osie z-y-x) pierwszy jest obrót wokół z o γ: na razie obie strony się różnią.',
      en: 'On the right (fixed angles z-y-x) the first rotation is about z by γ: for now the two sides differ.',
    },
  },
  {
    id: 'euler-ry-beta',
    scene: 'euler',
    params: 'angles=10,45,90&order=xyz&step=2',
    section: 'euler',
    title: { pl: 'Drugi obrót: R′y(β)', en: 'The second rotation: R′y(β)' },
    text: {
      pl: ['Obrót wokół obróconej osi y: R′y(β) = Rx(α)·Ry(β)·Rx(−α).', 'Zatem R′y(β)·Rx(α) = Rx(α)·Ry(β).'],
      en: [
        'A rotation about the turned y axis: R′y(β) = Rx(α)·Ry(β)·Rx(−α).',
        'So R′y(β)·Rx(α) = Rx(α)·Ry(β).',
      ],
    },
    notes: {
      pl: 'Symbol ′ oznacza oś układu obróconego raz (wokół x).',
      en: 'The prime marks an axis of the frame turned once (about x).',
    },
  },
  {
    id: 'euler-rz-gamma',
    scene: 'euler',
    params: 'angles=10,45,90&order=xyz&step=3',
    section: 'euler',
    title: { pl: 'Trzeci obrót: R″z(γ)', en: 'The third rotation: R″z(γ)' },
    text: {
      pl: [
        'R″z(γ)·R′y(β)·Rx(α) = Rx(α)·Ry(β)·Rz(γ).',
        'Kąty Eulera x-y-z są równoważne reprezentacji z ustalonymi osiami w odwrotnej kolejności z-y-x: obie strony się zgadzają.',
      ],
      en: [
        'R″z(γ)·R′y(β)·Rx(α) = Rx(α)·Ry(β)·Rz(γ).',
        'Euler angles x-y-z equal fixed angles in the reversed order z-y-x: both sides agree.',
      ],
    },
    notes: {
      pl: 'Odczyty pokazują obie macierze równe. r zaczyna od nowa.',
      en: 'The readouts show the two matrices equal. r starts again.',
    },
  },
  {
    id: 'euler-gimbal-lock',
    scene: 'gimbal',
    params: 'angles=30,90,60&order=xyz&kind=euler',
    section: 'euler',
    title: { pl: 'Te same wady: blokada przegubu', en: 'The same flaws: gimbal lock' },
    text: {
      pl: [
        'Skoro kąty Eulera to ustalone osie w odwrotnej kolejności, mają te same wady i zalety.',
        'Przy β = 90° także tu dwie osie się nakładają.',
      ],
      en: [
        'Since Euler angles are fixed angles in the reversed order, they have the same merits and flaws.',
        'At β = 90° two axes line up here too.',
      ],
    },
    notes: {
      pl: 'Scena przegubu w trybie kątów Eulera (kind=euler), te same kąty co przy blokadzie dla ustalonych osi.',
      en: 'The gimbal scene with Euler angles (kind=euler), the same angles as the fixed-angle lock.',
    },
  },

  // ----- 6. Kąt i oś obrotu -----
  {
    id: 'axis-euler-theorem',
    scene: 'axis-angle',
    params: 'from=0,0,0&to=10,45,90&k=1&loop=0',
    section: 'axisAngle',
    title: { pl: 'Twierdzenie Eulera', en: "Euler's rotation theorem" },
    text: {
      pl: [
        'Do dowolnego położenia kątowego można przejść z innego za pomocą jednego obrotu wokół pewnej osi.',
        'Wystarczą trzy liczby: dwie na kierunek osi (długość i szerokość geograficzna), trzecia na kąt obrotu.',
      ],
      en: [
        'Any orientation can be reached from any other by one rotation about some axis.',
        'So three numbers suffice: two for the axis direction (longitude, latitude), one for the angle.',
      ],
    },
    notes: {
      pl: 'Od położenia wyjściowego do (10; 45; 90) ze slajdu o samolocie. Odczyty: oś jako długość i szerokość, kąt.',
      en: 'From the initial pose to (10, 45, 90) of the aircraft slide. Readouts: the axis as longitude and latitude, the angle.',
    },
  },
  {
    id: 'axis-erratum-euler-dates',
    scene: 'axis-angle',
    params: 'from=0,0,0&to=10,45,90&k=0.5&loop=0',
    section: 'axisAngle',
    title: { pl: 'Erratum: kiedy żył Euler', en: 'Erratum: when Euler lived' },
    text: {
      pl: [
        'Slajd: „W połowie XVII w. L. Euler udowodnił…”.',
        'Poprawnie: Leonhard Euler żył w latach 1707–1783, a twierdzenie opublikował w 1776 r., czyli w XVIII wieku.',
      ],
      en: [
        'The slide: “In the mid-17th century L. Euler proved…”.',
        'Correct: Leonhard Euler lived 1707–1783 and published the theorem in 1776, in the 18th century.',
      ],
    },
    notes: {
      pl: 'Drobna pomyłka o sto lat; warto ją sprostować, bo studenci ją zapamiętają.',
      en: 'A slip of a century; worth correcting, because students will remember it.',
    },
    erratum: {
      slide: { pl: 'połowa XVII w.', en: 'mid-17th century' },
      correct: { pl: '1776 r. (XVIII w.)', en: '1776 (18th century)' },
    },
  },
  {
    id: 'axis-interpolation',
    scene: 'axis-angle',
    params: 'from=0,90,0&to=90,45,90&k=0.5&loop=0',
    section: 'axisAngle',
    title: { pl: 'Interpolacja osi i kąta', en: 'Interpolating axis and angle' },
    text: {
      pl: [
        'Z (A₁; θ₁) do (A₂; θ₂): B = A₁ × A₂, φ = arccos(A₁·A₂ / (‖A₁‖‖A₂‖)), A_k = R_B(kφ)·A₁, θ_k = (1 − k)·θ₁ + k·θ₂.',
        'Gdy A₁ ∥ A₂, B = 0 i oś zostaje na miejscu.',
      ],
      en: [
        'From (A₁, θ₁) to (A₂, θ₂): B = A₁ × A₂, φ = arccos(A₁·A₂ / (‖A₁‖‖A₂‖)), A_k = R_B(kφ)·A₁, θ_k = (1 − k)·θ₁ + k·θ₂.',
        'When A₁ ∥ A₂, B = 0 and the axis stays put.',
      ],
    },
    notes: {
      pl: 'Ten sam przykład (0; 90; 0) → (90; 45; 90): interpolację osi i kąta można porównać z interpolacją slerp.',
      en: 'The same example (0, 90, 0) → (90, 45, 90): the axis–angle interpolation can be compared with slerp.',
    },
  },
  {
    id: 'axis-composing',
    scene: 'axis-angle',
    params: 'from=0,90,0&to=90,45,90&k=1&axis1=1,0,0&angle1=90&axis2=0,1,0&angle2=90&loop=0',
    section: 'axisAngle',
    title: { pl: 'Składanie obrotów', en: 'Composing rotations' },
    text: {
      pl: [
        'Reprezentacja za pomocą kąta i osi obrotu nie daje możliwości łatwego składania ciągu obrotów.',
        '90° wokół x, potem 90° wokół y: oś i kąt złożenia trzeba liczyć okrężną drogą, przez kwaterniony.',
      ],
      en: [
        'Axis and angle do not compose easily into a sequence of rotations.',
        '90° about x, then 90° about y: the axis and angle of the result take a detour, through quaternions.',
      ],
    },
    notes: {
      pl: 'Przejście do kwaternionów: tam złożenie to jedno mnożenie.',
      en: 'On to quaternions: there, composing is one multiplication.',
    },
  },

  // ----- 7. Kwaterniony -----
  {
    id: 'quat-hamilton-1843',
    scene: 'quaternions',
    params: 'part=algebra',
    section: 'quaternions',
    title: { pl: 'Kwaterniony: Hamilton, 1843', en: 'Quaternions: Hamilton, 1843' },
    text: {
      pl: [
        '16 października 1843 r., na spacerze z żoną, Hamilton wpadł na kwaterniony; upamiętnia to tablica na moście Broom w Dublinie.',
        'q = s + ia + jb + kc, i² = j² = k² = ijk = −1; ij = k, jk = i, ki = j. Zbiór kwaternionów oznaczamy ℍ.',
      ],
      en: [
        'On 16 October 1843, walking with his wife, Hamilton hit upon quaternions; a plaque on Broom Bridge, Dublin, marks it.',
        'q = s + ia + jb + kc, i² = j² = k² = ijk = −1; ij = k, jk = i, ki = j. The set is ℍ.',
      ],
    },
    notes: {
      pl: 'Tabliczka mnożenia 1, i, j, k jest klikalna. Zapis q = [s; v] albo [s; xi + yj + zk].',
      en: 'The multiplication table of 1, i, j, k is clickable. Notation q = [s, v] or [s, xi + yj + zk].',
    },
  },
  {
    id: 'quat-product-qa-qb',
    scene: 'quaternions',
    params: 'part=algebra&qa=2,-2,3,-4&qb=1,-2,5,-6',
    section: 'quaternions',
    title: { pl: 'Iloczyn qa·qb', en: 'The product qa·qb' },
    text: {
      pl: [
        '[sa; a][sb; b] = [sa·sb − a·b; sa·b + sb·a + a × b].',
        'qa = [2; −2i + 3j − 4k], qb = [1; −2i + 5j − 6k]: qa·qb = [−41; −4i + 9j − 20k].',
      ],
      en: [
        '[sa, a][sb, b] = [sa·sb − a·b, sa·b + sb·a + a × b].',
        'qa = [2, −2i + 3j − 4k], qb = [1, −2i + 5j − 6k]: qa·qb = [−41, −4i + 9j − 20k].',
      ],
    },
    notes: {
      pl: 'Kalkulator liczy krok po kroku jak slajd; jest też postać macierzowa (mnożenie z lewej przez qa).',
      en: 'The calculator works step by step as the slide does; the matrix form (left multiplication by qa) is there too.',
    },
  },
  {
    id: 'quat-product-qb-qa',
    scene: 'quaternions',
    params: 'part=algebra&qa=1,-2,5,-6&qb=2,-2,3,-4',
    section: 'quaternions',
    title: { pl: 'Iloczyn qb·qa', en: 'The product qb·qa' },
    text: {
      pl: [
        'Zamieniamy czynniki: qb·qa = [−41; −8i + 17j − 12k].',
        'Mnożenie kwaternionów nie jest przemienne: różnica to [0; 2·a × b].',
      ],
      en: [
        'Swap the factors: qb·qa = [−41, −8i + 17j − 12k].',
        'Quaternion multiplication is not commutative: the difference is [0, 2·a × b].',
      ],
    },
    notes: {
      pl: 'W kalkulatorze pierwszy czynnik to teraz qb ze slajdu. Część skalarna −41 ta sama, wektorowa inna.',
      en: "The calculator's first factor is now the slide's qb. The scalar part −41 is the same, the vector part differs.",
    },
  },
  {
    id: 'quat-conjugate-norm-inverse',
    scene: 'quaternions',
    params: 'part=algebra&lambda=2',
    show: '.quat-ops',
    section: 'quaternions',
    title: { pl: 'Sprzężenie, norma, kwaternion odwrotny', en: 'Conjugate, norm, inverse' },
    text: {
      pl: [
        'q* = [s; −v]; |q| = √(s² + ‖v‖²), qq* = |q|²; q⁻¹ = q*/|q|².',
        '(qa·qb)* = qb*·qa*, (qa·qb)⁻¹ = qb⁻¹·qa⁻¹; kwaternion zerowy nie ma odwrotności.',
      ],
      en: [
        'q* = [s, −v]; |q| = √(s² + ‖v‖²), qq* = |q|²; q⁻¹ = q*/|q|².',
        '(qa·qb)* = qb*·qa*, (qa·qb)⁻¹ = qb⁻¹·qa⁻¹; the zero quaternion has none.',
      ],
    },
    notes: {
      pl: 'Tabela „Inne działania”: suma, różnica, λ·q, sprzężenie, norma, normalizacja, odwrotność ze sprawdzeniem.',
      en: 'The “other operations” table: sum, difference, λ·q, conjugate, norm, normalized, inverse with a check.',
    },
  },
  {
    id: 'quat-unit-note',
    scene: 'quaternions',
    params: 'part=algebra&qa=0,0.6,0,0.8&qb=0.6,0.8,0,0',
    section: 'quaternions',
    title: { pl: 'Uwaga: „kwaternion jednostkowy”', en: 'Note: “unit quaternion”' },
    text: {
      pl: [
        'Slajd nazywa [0; v̂] z ‖v̂‖ = 1 kwaternionem jednostkowym.',
        'Ogólniej jednostkowy jest każdy q o |q| = 1, np. [cos θ/2; sin θ/2·v̂]; [0; v̂] to jednostkowy czysty kwaternion.',
      ],
      en: [
        'The slide calls [0, v̂] with ‖v̂‖ = 1 a unit quaternion.',
        'In general any q with |q| = 1 is a unit quaternion, e.g. [cos θ/2, sin θ/2·v̂]; [0, v̂] is a unit pure quaternion.',
      ],
    },
    notes: {
      pl: 'qa = [0; 0,6i + 0,8k] jest jednostkowy i czysty, qb = [0,6; 0,8i] jednostkowy, ale nie czysty: oba mają normę 1.',
      en: 'qa = [0, 0.6i + 0.8k] is unit and pure, qb = [0.6, 0.8i] is unit but not pure: both have norm 1.',
    },
    erratum: {
      slide: { pl: '[0; v̂]: „kwaternion jednostkowy”', en: '[0, v̂]: “unit quaternion”' },
      correct: {
        pl: 'jednostkowy: |q| = 1; [0; v̂] to jednostkowy czysty kwaternion',
        en: 'unit: |q| = 1; [0, v̂] is a unit pure quaternion',
      },
    },
  },
  {
    id: 'quat-rotation-qpq',
    scene: 'quaternions',
    params: 'part=rotation',
    section: 'quaternions',
    title: { pl: 'Obrót: q p q⁻¹', en: 'Rotation: q p q⁻¹' },
    text: {
      pl: [
        'q = [cos θ/2; sin θ/2·v̂], p = [0; p]: q p q⁻¹ to czysty kwaternion z wektorem p obróconym o θ wokół v̂.',
        'Tu θ = 120° wokół (1; 1; 1)/√3: x przechodzi w y. q⁻¹ p q obraca o −θ.',
      ],
      en: [
        'q = [cos θ/2, sin θ/2·v̂], p = [0, p]: q p q⁻¹ is the pure quaternion of p rotated by θ about v̂.',
        'Here θ = 120° about (1, 1, 1)/√3: x goes to y. q⁻¹ p q rotates by −θ.',
      ],
    },
    notes: {
      pl: 'Osie zamieniają się miejscami: x → y → z → x. Fioletową kulkę na końcu osi można przeciągać.',
      en: 'The axes trade places: x → y → z → x. The purple handle at the end of the axis can be dragged.',
    },
  },
  {
    id: 'quat-rotation-matrix',
    scene: 'quaternions',
    params: 'part=rotation&axis=0,0,1&thetaDeg=90',
    section: 'quaternions',
    title: { pl: 'Macierz obrotu z kwaternionu', en: 'The rotation matrix of a quaternion' },
    text: {
      pl: [
        'Dla |q| = 1, q = [s; x; y; z]: pierwszy wiersz macierzy to (1 − 2(y² + z²); 2(xy − sz); 2(xz + sy)), dalsze analogicznie.',
        'Tu 90° wokół z: q = [cos 45°; 0; 0; sin 45°].',
      ],
      en: [
        'For |q| = 1, q = [s, x, y, z]: the first row of the matrix is (1 − 2(y² + z²), 2(xy − sz), 2(xz + sy)), the others likewise.',
        'Here 90° about z: q = [cos 45°, 0, 0, sin 45°].',
      ],
    },
    notes: {
      pl: 'Na slajdzie ta macierz 3×3 stoi w macierzy 4×4 działającej na [0; xp; yp; zp].',
      en: 'On the slide this 3×3 matrix sits inside a 4×4 one acting on [0, xp, yp, zp].',
    },
  },
  {
    id: 'quat-composing',
    scene: 'quaternions',
    params: 'part=rotation&compose=1',
    section: 'quaternions',
    title: { pl: 'Złożenie obrotów: q₂q₁', en: 'Composing rotations: q₂q₁' },
    text: {
      pl: [
        'Najpierw q₁, potem q₂: q₂(q₁ p q₁⁻¹)q₂⁻¹ = (q₂q₁) p (q₂q₁)⁻¹.',
        'Składamy kwaterniony (16 mnożeń) i raz zamieniamy wynik na macierz, zamiast mnożyć macierze (27 mnożeń).',
      ],
      en: [
        'First q₁, then q₂: q₂(q₁ p q₁⁻¹)q₂⁻¹ = (q₂q₁) p (q₂q₁)⁻¹.',
        'Compose as quaternions (16 multiplications) and convert once, rather than multiplying matrices (27).',
      ],
    },
    notes: {
      pl: 'Widok rysuje oba porządki: q₂q₁ i q₁q₂ kończą w różnych miejscach.',
      en: 'The view draws both orders: q₂q₁ and q₁q₂ end in different places.',
    },
  },

  // ----- interpolacja: ustalone osie a kwaterniony (po slajdach) -----
  {
    id: 'slerp-vs-fixed',
    scene: 'interpolation',
    params: 'from=0,90,0&to=90,45,90&t=0.5',
    section: 'slerp',
    also: ['fixed'],
    title: { pl: 'Ustalone osie a slerp', en: 'Fixed angles vs slerp' },
    text: {
      pl: [
        'Slajdy kończą się na kwaternionach; obok siebie: interpolacja kątów i sferyczna interpolacja liniowa kwaternionów (slerp, Shoemake 1985).',
        'Slerp idzie po łuku ze stałą prędkością: w połowie drogi daje (90; 67,5; 90).',
      ],
      en: [
        'The slides stop at quaternions; side by side: interpolating the angles and spherical linear interpolation of quaternions (slerp, Shoemake 1985).',
        'Slerp follows the arc at constant speed: at the midpoint it gives (90, 67.5, 90).',
      ],
    },
    notes: {
      pl: 'Przycisk „Odtwarzaj” odtwarza w pętli; ślady pokazują drogę dzioba i skrzydła.',
      en: 'The Play button plays in a loop; the trails show the path of the nose and of a wing.',
    },
  },
  {
    id: 'slerp-four-ways',
    scene: 'interpolation',
    params: 'from=0,90,0&to=90,45,90&t=0.5&show=axisAngle,nlerp',
    section: 'slerp',
    also: ['axisAngle'],
    title: { pl: 'Cztery sposoby interpolacji', en: 'Four ways to interpolate' },
    text: {
      pl: [
        'Dodatkowo interpolacja osi i kąta z wykładu oraz nlerp (znormalizowana interpolacja liniowa kwaternionów).',
        'nlerp idzie tą samą drogą co slerp, ale ze zmienną prędkością.',
      ],
      en: [
        "Also the lecture's axis–angle interpolation, and nlerp (normalized linear interpolation of quaternions).",
        'nlerp follows the same path as slerp, at a varying speed.',
      ],
    },
    notes: {
      pl: 'Wykresy prędkości w notatkach sceny pokazują różnicę między metodami slerp i nlerp.',
      en: "The speed plots in the scene's notes show how slerp and nlerp differ.",
    },
  },
  {
    id: 'slerp-angle-wraps',
    scene: 'interpolation',
    params: 'from=170,0,0&to=-170,0,0&t=0.5',
    section: 'slerp',
    title: { pl: 'Zawinięcie kąta', en: 'An angle that wraps' },
    text: {
      pl: [
        '(170; 0; 0) i (−170; 0; 0) różnią się o 340 jako liczby, ale o 20° jako położenia.',
        'Interpolacja kątów obraca samolot o 340°, slerp o 20°.',
      ],
      en: [
        '(170, 0, 0) and (−170, 0, 0) differ by 340 as numbers, but by 20° as orientations.',
        'Interpolating the angles turns the aircraft by 340°, slerp by 20°.',
      ],
    },
    notes: {
      pl: 'Najprostszy przykład, że liczby kątów nie są położeniem.',
      en: 'The simplest case of angle numbers not being the orientation.',
    },
  },
  {
    id: 'slerp-shorter-arc',
    scene: 'interpolation',
    params: 'from=170,0,0&to=-170,0,0&t=0.5&shortest=0',
    section: 'slerp',
    title: { pl: 'q i −q: krótszy łuk', en: 'q and −q: the shorter arc' },
    text: {
      pl: [
        'q i −q to to samo położenie; slerp bierze krótszy łuk, zamieniając q₂ na −q₂, gdy q₁·q₂ < 0.',
        'Tu ta zamiana jest wyłączona: slerp też idzie dłuższą drogą, 340°.',
      ],
      en: [
        'q and −q are the same orientation; slerp takes the shorter arc by replacing q₂ with −q₂ when q₁·q₂ < 0.',
        'Here that flip is off: slerp too goes the long way, 340°.',
      ],
    },
    notes: {
      pl: 'Włącz z powrotem „krótszy łuk” w panelu, żeby pokazać różnicę na żywo.',
      en: 'Turn “shorter arc” back on in the panel to show the difference live.',
    },
  },
  {
    id: 'slerp-near-gimbal-lock',
    scene: 'interpolation',
    params: 'from=-90,80,90&to=90,80,-90&t=0.5',
    section: 'slerp',
    also: ['fixed'],
    title: { pl: 'Blisko blokady przegubu', en: 'Near gimbal lock' },
    text: {
      pl: [
        'Przy β = 80° te położenia dzieli 20°, a mimo to α i γ zmieniają się o 180°.',
        'Interpolacja kątów zatacza szeroki łuk; slerp idzie najkrótszą drogą.',
      ],
      en: [
        'At β = 80° these orientations are 20° apart, yet α and γ each sweep 180°.',
        'Interpolating the angles swings wide; slerp takes the shortest way.',
      ],
    },
    notes: {
      pl: 'Podsumowanie: do interpolacji położeń kątowych używamy kwaternionów i interpolacji slerp.',
      en: 'The summary: interpolate orientations with quaternions and slerp.',
    },
  },
]
