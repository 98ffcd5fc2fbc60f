import { defineStrings } from '../../ui/i18n'

export const scaleExerciseStrings = defineStrings({
  pl: {
    spacingTitle: 'Odstęp liczb float32',
    spacingPrompt:
      'Wierzchołek lotniska leży {distance} km od początku układu i jest zapisany jako float32 (24 bity znaczące). Jaki jest odstęp między sąsiednimi liczbami float32 w tej odległości? Podaj go w centymetrach.',
    spacingHint1: 'Dla 2^e ≤ x < 2^(e+1) odstęp float32 wynosi 2^(e − 23).',
    spacingHint2: 'Dla porównania: przy 1000 km to 6,25 cm, przy 10 000 km 1 m.',
    spacingStep1: '{meters} m leży między 2^{e} a 2^{e1}.',
    spacingStep2: 'Odstęp = 2^({e} − 23) m = {cm} cm.',
    limitTitle: 'Jak daleko wystarczy float32?',
    limitPrompt:
      'Potrzebna jest dokładność położenia {needed} (odstęp float32 nie większy). Jak daleko od początku układu (w km) float32 jeszcze ją daje?',
    limitHint1: 'Odstęp 2^(e − 23) obowiązuje aż do 2^(e+1); powyżej podwaja się.',
    limitHint2: 'Znajdź największe e, dla którego 2^(e − 23) m ≤ wymagana dokładność.',
    limitStep1: 'Największy odstęp ≤ {needed} to 2^{p} m.',
    limitStep2: 'Obowiązuje do 2^{limitExp} m = {km} km; dalej potrzebne są lokalne układy współrzędnych.',
    cm: 'odstęp',
    km: 'odległość',
  },
  en: {
    spacingTitle: 'The spacing of float32 numbers',
    spacingPrompt:
      'An airport vertex lies {distance} km from the origin and is stored as float32 (24 significant bits). What is the gap between neighbouring float32 numbers at that distance? Give it in centimetres.',
    spacingHint1: 'For 2^e ≤ x < 2^(e+1) the float32 spacing is 2^(e − 23).',
    spacingHint2: 'From the lecture: at 1000 km it is 6.25 cm, at 10 000 km 1 m.',
    spacingStep1: '{meters} m lies between 2^{e} and 2^{e1}.',
    spacingStep2: 'The spacing = 2^({e} − 23) m = {cm} cm.',
    limitTitle: 'How far does float32 suffice?',
    limitPrompt:
      'Positions are needed to {needed} (a float32 spacing no larger). How far from the origin (in km) does float32 still give it?',
    limitHint1: 'The spacing 2^(e − 23) holds up to 2^(e+1); above that it doubles.',
    limitHint2: 'Find the largest e with 2^(e − 23) m ≤ the required precision.',
    limitStep1: 'The largest spacing ≤ {needed} is 2^{p} m.',
    limitStep2: 'It holds up to 2^{limitExp} m = {km} km; beyond that, local coordinate systems are needed.',
    cm: 'spacing',
    km: 'distance',
  },
})
