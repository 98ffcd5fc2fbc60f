import { defineStrings } from '../../ui/i18n'

export const moonExerciseStrings = defineStrings({
  pl: {
    orbitTitle: 'Klatki i kąty metody (c)',
    orbitPrompt:
      'Księżyc obraca się o {step}° na klatkę. Ile klatek trwa jedno okrążenie? Jakiego kąta (0–359°) użyje metoda (c) w klatce {frame}?',
    orbitHint1: 'Okrążenie to 360°.',
    orbitHint2:
      'Metoda (c) liczy kąt od nowa: y = n·krok, najlepiej modulo 360 (liczba całkowita kroków nie gromadzi błędu).',
    orbitStep1: 'Klatki na okrążenie: 360 / {step} = {frames}.',
    orbitStep2: 'Kąt w klatce {frame}: {frame}·{step} mod 360 = {angle}°.',
    driftTitle: 'Kiedy metoda (b) zgubi 1%?',
    driftPrompt:
      'Metoda (b) (R = R·Rdy, {step}° na klatkę) liczy z mantysą {bits}-bitową, zaokrąglając po każdym działaniu. Po ilu klatkach odległość Księżyca od Ziemi |R·P| po raz pierwszy odbiega od r o co najmniej 1%? Wystarczy oszacowanie z dokładnością do czynnika 2; użyj sceny.',
    driftHint1: 'Ustaw w scenie precyzję {bits} bitów i krok {step}°, odtwarzaj i obserwuj |P| − r dla (b).',
    driftHint2: 'Błąd względny zaokrąglenia to ok. 2^−{bits}; narasta z każdą klatką, aż wzór się powtórzy.',
    driftStep1:
      'Symulacja R = R·Rdy z zaokrąglaniem do {bits} bitów daje pierwszy błąd promienia ≥ 1% w klatce {frames}.',
    driftStep2:
      'Przy 23 bitach (float32) ten próg nie zostaje osiągnięty: błąd zatrzymuje się na ok. 2·10⁻⁴ r.',
    framesPerOrbit: 'klatek na okrążenie',
    angle: 'kąt',
    frames: 'klatki',
  },
  en: {
    orbitTitle: 'Frames and angles of method (c)',
    orbitPrompt:
      'The moon turns {step}° per frame. How many frames make one orbit? Which angle (0–359°) does method (c) use in frame {frame}?',
    orbitHint1: 'An orbit is 360°.',
    orbitHint2:
      'Method (c) builds the angle afresh: y = n·step, best modulo 360 (a whole number of steps accumulates no error).',
    orbitStep1: 'Frames per orbit: 360 / {step} = {frames}.',
    orbitStep2: 'The angle in frame {frame}: {frame}·{step} mod 360 = {angle}°.',
    driftTitle: 'When does method (b) lose 1%?',
    driftPrompt:
      'Method (b) (R = R·Rdy, {step}° per frame) computes with a {bits}-bit mantissa, rounding after every operation. After how many frames does the moon’s radius |R·P| first differ from r by at least 1%? An estimate within a factor of 2 is enough; use the scene.',
    driftHint1:
      'Set the precision to {bits} bits and the step to {step}° in the scene, play, and watch |P| − r of (b).',
    driftHint2:
      'The relative rounding error is about 2^−{bits}; it builds up frame by frame until the pattern repeats.',
    driftStep1:
      'Simulating R = R·Rdy rounded to {bits} bits gives the first radius error ≥ 1% in frame {frames}.',
    driftStep2: 'At 23 bits (float32) the threshold is never reached: the error levels off near 2·10⁻⁴ r.',
    framesPerOrbit: 'frames per orbit',
    angle: 'angle',
    frames: 'frames',
  },
})
