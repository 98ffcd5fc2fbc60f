import { defineStrings } from '../../ui/i18n'

export const axisAngleExerciseStrings = defineStrings({
  pl: {
    traceTitle: 'Kąt obrotu z macierzy',
    tracePrompt:
      'Macierz obrotu (w zaokrągleniu do 0,001) ma wiersze: {rows}. O jaki kąt obraca (w stopniach, od 0 do 180)?',
    traceHint1: 'Ślad macierzy obrotu o kąt θ wynosi 1 + 2 cos θ, niezależnie od osi.',
    traceStep1: 'Ślad = {trace}.',
    traceStep2: 'cos θ = (ślad − 1)/2 = {cos}, więc θ = {angle}°.',
    interpTitle: 'Interpolacja osi i kąta z wykładu',
    interpPrompt:
      'Interpolujemy od (A₁; θ₁) = ({a1}; {t1}°) do (A₂; θ₂) = ({a2}; {t2}°) dla k = {k}. Podaj φ (kąt między osiami) oraz θₖ, w stopniach.',
    interpHint1: 'φ = arccos(A₁·A₂ / (‖A₁‖‖A₂‖)).',
    interpHint2: 'θₖ = (1 − k)θ₁ + kθ₂; oś Aₖ to A₁ obrócona wokół B = A₁ × A₂ o kφ (wzory powyżej).',
    interpStep1: 'A₁·A₂ = {dot}, ‖A₁‖‖A₂‖ = {norms}, więc φ = {phi}°.',
    interpStep2: 'θₖ = (1 − {k})·{t1} + {k}·{t2} = {thetaK}°.',
    composeTitle: 'Dwa obroty jako jeden',
    composePrompt:
      'Najpierw obrót o {angle1}° wokół {axis1}, potem o {angle2}° wokół {axis2} (osie globalne). Złożenie to jeden obrót wokół pewnej osi. O jaki kąt (w stopniach, 0–180)?',
    composeHint1: 'Złóż kwaterniony: q = q₂q₁ (najpierw q₁).',
    composeHint2: 'Kąt obrotu kwaternionu jednostkowego q = [s; v] to 2·arccos(|s|).',
    composeStep1: 'q₁ = {q1}, q₂ = {q2}.',
    composeStep2: 'q₂q₁ = {q}.',
    composeStep3: 'θ = 2·arccos(|s|) = {angle}°, oś {axis}.',
    angle: 'θ',
    phi: 'φ',
    thetaK: 'θₖ',
  },
  en: {
    traceTitle: 'The rotation angle from a matrix',
    tracePrompt:
      'A rotation matrix (rounded to 0.001) has the rows {rows}. By what angle does it turn (in degrees, 0 to 180)?',
    traceHint1: 'The trace of a rotation by θ is 1 + 2 cos θ, whatever the axis.',
    traceStep1: 'The trace = {trace}.',
    traceStep2: 'cos θ = (trace − 1)/2 = {cos}, so θ = {angle}°.',
    interpTitle: 'The lecture’s axis–angle interpolation',
    interpPrompt:
      'Interpolate (A₁, θ₁) = ({a1}, {t1}°) to (A₂, θ₂) = ({a2}, {t2}°) at k = {k}. Give φ (the angle between the axes) and θₖ, in degrees.',
    interpHint1: 'φ = arccos(A₁·A₂ / (‖A₁‖‖A₂‖)).',
    interpHint2:
      'θₖ = (1 − k)θ₁ + kθ₂; the axis Aₖ is A₁ turned about B = A₁ × A₂ by kφ (the formulas above).',
    interpStep1: 'A₁·A₂ = {dot}, ‖A₁‖‖A₂‖ = {norms}, so φ = {phi}°.',
    interpStep2: 'θₖ = (1 − {k})·{t1} + {k}·{t2} = {thetaK}°.',
    composeTitle: 'Two rotations as one',
    composePrompt:
      'First turn by {angle1}° about {axis1}, then by {angle2}° about {axis2} (global axes). Together they are one rotation about some axis. By what angle (in degrees, 0–180)?',
    composeHint1: 'Compose the quaternions: q = q₂q₁ (q₁ first).',
    composeHint2: 'The rotation angle of a unit quaternion q = [s, v] is 2·arccos(|s|).',
    composeStep1: 'q₁ = {q1}, q₂ = {q2}.',
    composeStep2: 'q₂q₁ = {q}.',
    composeStep3: 'θ = 2·arccos(|s|) = {angle}°, axis {axis}.',
    angle: 'θ',
    phi: 'φ',
    thetaK: 'θₖ',
  },
})
