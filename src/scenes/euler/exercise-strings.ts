import { defineStrings } from '../../ui/i18n'

export const eulerExerciseStrings = defineStrings({
  pl: {
    reverseTitle: 'Kąty Eulera jako ustalone osie',
    reversePrompt:
      'Obiekt obrócono kątami Eulera (osie lokalne) w kolejności {order}: ({abc})°. Te same obroty można opisać ustalonymi osiami (globalnymi) w kolejności {reversed}. Podaj kąty dla ustalonych osi w tej kolejności.',
    reverseHint1: 'Kąty Eulera x-y-z to ustalone osie z-y-x: R″z(γ) R′y(β) Rx(α) = Rx(α) Ry(β) Rz(γ).',
    reverseHint2: 'Kolejność osi się odwraca, a wraz z nią kolejność kątów.',
    reverseStep1:
      'Kąty Eulera {order}: R = R{a1}({v1})·R{a2}({v2})·R{a3}({v3}) (osie lokalne, mnożenie w kolejności obrotów).',
    reverseStep2:
      'Ten sam iloczyn czytany od prawej to obroty wokół osi globalnych: najpierw {a3} o {v3}°, potem {a2} o {v2}°, na końcu {a1} o {v1}°.',
    reverseStep3: 'Zatem kąty dla ustalonych osi {reversed} to ({answer})°.',
    noseTitle: 'Dziób po trzech obrotach lokalnych',
    nosePrompt:
      'Samolot (dziób wzdłuż x) obrócono kątami Eulera x-y-z (α; β; γ) = ({abc})°: najpierw wokół x, potem wokół nowej osi y′, potem wokół z″. Podaj kierunek dzioba z dokładnością 0,01.',
    noseHint1: 'Kąty Eulera x-y-z dają R = Rx(α)·Ry(β)·Rz(γ).',
    noseHint2: 'Kierunek dzioba to R·(1; 0; 0), czyli pierwsza kolumna R.',
    noseStep1: 'Rz(γ)·(1; 0; 0) = (cos γ; sin γ; 0) = {afterZ}.',
    noseStep2: 'Ry(β) daje {afterY}.',
    noseStep3: 'Rx(α) daje {result}.',
    first: 'kąt wokół {axis} (1.)',
    second: 'kąt wokół {axis} (2.)',
    third: 'kąt wokół {axis} (3.)',
    noseX: 'dziób x',
    noseY: 'dziób y',
    noseZ: 'dziób z',
  },
  en: {
    reverseTitle: 'Euler angles as fixed angles',
    reversePrompt:
      'An object is turned by the Euler angles (local axes) in the order {order}: ({abc})°. The same rotation can be named by fixed (global) angles in the order {reversed}. Give the fixed angles in that order.',
    reverseHint1: 'Euler x-y-z equals fixed z-y-x: R″z(γ) R′y(β) Rx(α) = Rx(α) Ry(β) Rz(γ).',
    reverseHint2: 'The order of the axes reverses, and the order of the angles with it.',
    reverseStep1:
      'Euler {order}: R = R{a1}({v1})·R{a2}({v2})·R{a3}({v3}) (local axes, multiplied in the order of the turns).',
    reverseStep2:
      'Read from the right, the same product turns about global axes: first {a3} by {v3}°, then {a2} by {v2}°, last {a1} by {v1}°.',
    reverseStep3: 'Fixed {reversed}: ({answer})°.',
    noseTitle: 'The nose after three local turns',
    nosePrompt:
      'The aircraft (nose along x) is turned by the Euler x-y-z angles (α, β, γ) = ({abc})°: first about x, then about the new y′, then about z″. Give the nose direction to 0.01.',
    noseHint1: 'Euler x-y-z gives R = Rx(α)·Ry(β)·Rz(γ).',
    noseHint2: 'The nose direction is R·(1, 0, 0), the first column of R.',
    noseStep1: 'Rz(γ)·(1, 0, 0) = (cos γ, sin γ, 0) = {afterZ}.',
    noseStep2: 'Ry(β) gives {afterY}.',
    noseStep3: 'Rx(α) gives {result}.',
    first: 'angle about {axis} (1st)',
    second: 'angle about {axis} (2nd)',
    third: 'angle about {axis} (3rd)',
    noseX: 'nose x',
    noseY: 'nose y',
    noseZ: 'nose z',
  },
})
