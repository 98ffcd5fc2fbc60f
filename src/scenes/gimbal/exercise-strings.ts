import { defineStrings } from '../../ui/i18n'

export const gimbalExerciseStrings = defineStrings({
  pl: {
    lockTitle: 'Zablokuj przegub',
    lockPrompt:
      'Znajdź trzy kąty (w stopniach), przy których ustalone osie w kolejności {order} wpadają w blokadę przegubu.',
    lockHint1: 'Blokada zależy tylko od środkowego kąta.',
    lockHint2:
      'Dla kolejności Taita–Bryana (trzy różne osie) środkowy kąt ±90°; dla kolejności właściwych (np. z-x-z) 0° lub 180°.',
    lockStep1:
      'Środkowy obrót wokół osi {middle} ustawia pierwszą oś obrotu ({first}) równolegle do ostatniej ({last}).',
    lockStep2:
      'Dla {order} wystarczy środkowy kąt {angle}°; pierwszy i trzeci mogą być dowolne, np. ({example}).',
    noseTitle: 'Dokąd wskazuje dziób?',
    nosePrompt:
      'Samolot (dziób wzdłuż osi x) obrócono w reprezentacji z ustalonymi osiami x-y-z o kąty (α; β; γ) = ({abc})°, czyli R = Rz(γ)·Ry(β)·Rx(α). Podaj kierunek dzioba R·(1; 0; 0) z dokładnością 0,01.',
    noseHint1: 'R·(1; 0; 0) to pierwsza kolumna macierzy R.',
    noseHint2: 'Obrót wokół x nie zmienia wektora (1; 0; 0); zostają Ry(β), potem Rz(γ).',
    noseStep1: 'Rx(α)·(1; 0; 0) = (1; 0; 0).',
    noseStep2: 'Ry(β)·(1; 0; 0) = (cos β; 0; −sin β) = {afterY}.',
    noseStep3: 'Rz(γ) obraca to wokół z: {result}.',
    renameTitle: 'Jedno położenie kątowe, wiele nazw',
    renamePrompt:
      'W blokadzie (β = 90°) kąty ({a}; 90; {c}) dla ustalonych osi x-y-z opisują to samo położenie kątowe co (0; 90; γ′). Podaj γ′ w stopniach.',
    renameHint1: 'Przy β = 90°: Rz(γ)·Ry(90°)·Rx(α) = Rz(γ − α)·Ry(90°).',
    renameHint2: 'Kąty różniące się o 360° to ten sam obrót.',
    renameStep1:
      'Przy β = 90° obrót Rx(α), wykonany przed Ry(90°), działa tak samo jak obrót Rz(−α) wykonany po nim: Ry(90°)·Rx(α) = Rz(−α)·Ry(90°).',
    renameStep2: 'Zatem γ′ = γ − α = {c} − {a} = {result}° (z dokładnością do wielokrotności 360°).',
    alpha: 'α (pierwszy kąt)',
    beta: 'β (środkowy kąt)',
    gamma: 'γ (trzeci kąt)',
    gammaPrime: 'γ′',
    noseX: 'dziób x',
    noseY: 'dziób y',
    noseZ: 'dziób z',
  },
  en: {
    lockTitle: 'Lock the gimbal',
    lockPrompt: 'Find three angles (in degrees) that put fixed angles in the order {order} into gimbal lock.',
    lockHint1: 'The lock depends on the middle angle only.',
    lockHint2:
      'For Tait–Bryan orders (three different axes) the middle angle is ±90°; for proper orders (like z-x-z) 0° or 180°.',
    lockStep1:
      'The middle rotation, about {middle}, turns the first rotation axis ({first}) parallel to the last one ({last}).',
    lockStep2:
      'For {order} a middle angle of {angle}° does it; the first and third may be anything, e.g. ({example}).',
    noseTitle: 'Where does the nose point?',
    nosePrompt:
      'The aircraft (nose along x) is turned by the fixed x-y-z angles (α, β, γ) = ({abc})°, so R = Rz(γ)·Ry(β)·Rx(α). Give the nose direction R·(1, 0, 0) to 0.01.',
    noseHint1: 'R·(1, 0, 0) is the first column of R.',
    noseHint2: 'A rotation about x leaves (1, 0, 0) alone; Ry(β) and then Rz(γ) remain.',
    noseStep1: 'Rx(α)·(1, 0, 0) = (1, 0, 0).',
    noseStep2: 'Ry(β)·(1, 0, 0) = (cos β, 0, −sin β) = {afterY}.',
    noseStep3: 'Rz(γ) turns that about z: {result}.',
    renameTitle: 'One orientation, many names',
    renamePrompt:
      'In the lock (β = 90°) the fixed x-y-z angles ({a}, 90, {c}) name the same orientation as (0, 90, γ′). Give γ′ in degrees.',
    renameHint1: 'At β = 90°: Rz(γ)·Ry(90°)·Rx(α) = Rz(γ − α)·Ry(90°).',
    renameHint2: 'Angles 360° apart are the same rotation.',
    renameStep1: 'At β = 90°, Rx(α) before Ry(90°) acts like a rotation about z by −α.',
    renameStep2: 'So γ′ = γ − α = {c} − {a} = {result}° (up to a multiple of 360°).',
    alpha: 'α (first angle)',
    beta: 'β (middle angle)',
    gamma: 'γ (third angle)',
    gammaPrime: 'γ′',
    noseX: 'nose x',
    noseY: 'nose y',
    noseZ: 'nose z',
  },
})
