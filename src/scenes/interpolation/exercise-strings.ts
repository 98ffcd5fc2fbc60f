import { defineStrings } from '../../ui/i18n'

export const interpolationExerciseStrings = defineStrings({
  pl: {
    midpointTitle: 'Przewidź środek interpolacji kątów',
    midpointPrompt:
      'Kąty w reprezentacji z ustalonymi osiami x-y-z interpolujemy liniowo od ({from})° do ({to})°. Jakie kąty da t = {t}?',
    midpointHint1: 'Interpolacja kątów to osobna interpolacja liniowa każdego kąta: (1 − t)·a₁ + t·a₂.',
    midpointStep1: 'α = (1 − {t})·{a1} + {t}·{a2} = {a}.',
    midpointStep2: 'Podobnie β = {b}, γ = {c}.',
    midpointStep3:
      'Sprawdź w scenie, czy to położenie kątowe leży w ułamku t = {t} drogi (kąta obrotu od początku do końca): zwykle nie (w przykładzie z wykładu przy t = 0,5 jest odległe o 22,5° od początku, ale o 32,96° od końca).',
    detourTitle: 'Jak daleko od startu jest środek kątów?',
    detourPrompt:
      'Dla interpolacji od ({from})° do ({to})° (ustalone x-y-z) zmierz w scenie kąt obrotu między początkowym położeniem kątowym a położeniem z interpolacji kątów przy t = 0,5. Podaj go w stopniach (±0,5°).',
    detourHint1: 'Kąt między położeniami kątowymi q₁ i q₂ to 2·arccos(|⟨q₁, q₂⟩|).',
    detourHint2: 'Ustaw w scenie te położenia skrajne i t = 0,5; odczytaj „od początku” dla kątów.',
    detourStep1: 'Środek kątów: ({mid})°.',
    detourStep2: 'Kąt od początku: {fromStart}°; do końca: {toEnd}°; cała droga (slerp): {total}°.',
    totalTitle: 'Ile obraca slerp w połowie drogi?',
    totalPrompt:
      'Slerp od ({from})° do ({to})° (ustalone x-y-z) przy t = 0,5 leży w połowie łuku. O jaki kąt (w stopniach) jest obrócony względem startu?',
    totalHint1: 'Slerp porusza się ze stałą prędkością kątową po najkrótszym łuku.',
    totalHint2: 'Wyznacz kąt między początkiem i końcem: 2·arccos(|⟨q₁, q₂⟩|); połowa to odpowiedź.',
    totalStep1: 'Kąt między położeniami kątowymi: {total}°.',
    totalStep2: 'W połowie drogi: {half}°.',
    alpha: 'α',
    beta: 'β',
    gamma: 'γ',
    angle: 'kąt',
  },
  en: {
    midpointTitle: 'Predict the angle midpoint',
    midpointPrompt:
      'Fixed x-y-z angles are interpolated linearly from ({from})° to ({to})°. Which angles does t = {t} give?',
    midpointHint1:
      'Interpolating angles is a separate linear interpolation of each angle: (1 − t)·a₁ + t·a₂.',
    midpointStep1: 'α = (1 − {t})·{a1} + {t}·{a2} = {a}.',
    midpointStep2: 'Likewise β = {b}, γ = {c}.',
    midpointStep3:
      'Check in the scene whether this orientation lies the fraction t = {t} of the way (of the rotation angle from start to end): usually not (in the lecture’s example at t = 0.5 it is 22.5° from the start but 32.96° from the end).',
    detourTitle: 'How far from the start is the angle midpoint?',
    detourPrompt:
      'For the interpolation from ({from})° to ({to})° (fixed x-y-z), measure in the scene the rotation angle between the start and the angle-interpolated orientation at t = 0.5. Give it in degrees (±0.5°).',
    detourHint1: 'The angle between orientations q₁ and q₂ is 2·arccos(|⟨q₁, q₂⟩|).',
    detourHint2:
      'Set these start and end orientations and t = 0.5 in the scene; read “from start” for the angles.',
    detourStep1: 'Angle midpoint: ({mid})°.',
    detourStep2: 'From the start: {fromStart}°; to the end: {toEnd}°; the whole way (slerp): {total}°.',
    totalTitle: 'How far does slerp turn halfway?',
    totalPrompt:
      'Slerp from ({from})° to ({to})° (fixed x-y-z) at t = 0.5 is halfway along the arc. By what angle (in degrees) is it turned from the start?',
    totalHint1: 'Slerp moves at constant angular speed along the shortest arc.',
    totalHint2: 'Find the angle between start and end, 2·arccos(|⟨q₁, q₂⟩|); half of it is the answer.',
    totalStep1: 'The angle between the orientations: {total}°.',
    totalStep2: 'Halfway: {half}°.',
    alpha: 'α',
    beta: 'β',
    gamma: 'γ',
    angle: 'angle',
  },
})
