import { defineStrings } from '../../ui/i18n'

/**
 * The quaternion lab, in the lecture's Polish terms (kwaternion, sprzężenie, norma, kwaternion odwrotny, czysty
 * kwaternion): the text shown from the first frame (the part switch, the view's band, the presets). The panels'
 * own text is in panel-strings.ts.
 */
export const strings = defineStrings({
  pl: {
    parts: 'Część',
    partAlgebra: 'Algebra kwaternionów',
    partRotation: 'Obrót q p q⁻¹',
    tabAlgebra: 'Algebra',
    tabRotation: 'Obrót',
    view: 'Widok 3D: oś obrotu v̂, punkt p oraz q p q⁻¹ i q⁻¹ p q jako łuki. Przeciągnij kulkę na końcu osi, aby zmienić oś.',
    dragHint: 'Przeciągnij fioletową kulkę, aby zmienić oś v̂; przeciągnij tło, aby obrócić widok.',
    knobHandle: 'Kulka osi v̂: strzałki obracają oś o 5°',
    legendRotated: 'q p q⁻¹ (obrót o θ)',
    legendInverse: 'q⁻¹ p q (obrót o −θ)',
    legendPoint: 'punkt p',
    legendAxis: 'oś v̂',
    legendComposed: 'q₂q₁: najpierw q₁, potem q₂',
    legendOtherOrder: 'q₁q₂: najpierw q₂, potem q₁',
    presetSlide: 'Przykład ze slajdu: q_aq_b ≠ q_bq_a',
    presetUnits: 'i · j = k, ale j · i = −k',
    presetCyclic: 'Obrót o 120° wokół (1; 1; 1): x → y → z',
    presetQuarter: 'Obrót o 90° wokół osi z',
    presetHalf: 'Obrót o 180° wokół osi x: q = [0; i], czysty kwaternion',
    presetCompose: 'Złożenie: 90° wokół x, potem 90° wokół y',
    presetFullTurn: 'θ = 360°: q = [−1; 0], ten sam obrót co q = 1',
    shortcutAlgebra: 'algebra kwaternionów',
    shortcutRotation: 'obrót q p q⁻¹',
    shortcutAngle: '← → kąt θ o 5°',
    shortcutKnob: 'kulka osi v̂ (Tab za widokiem): strzałki obracają oś o 5°',
    play: '▶ Obracaj',
    pause: '‖ Pauza',
  },
  en: {
    parts: 'Part',
    partAlgebra: 'Quaternion algebra',
    partRotation: 'Rotation q p q⁻¹',
    tabAlgebra: 'Algebra',
    tabRotation: 'Rotation',
    view: '3D view: the rotation axis v̂, the point p, and q p q⁻¹ and q⁻¹ p q as arcs. Drag the knob at the axis tip to change the axis.',
    dragHint: 'Drag the purple knob to change the axis v̂; drag the background to turn the view.',
    knobHandle: 'Axis knob v̂: the arrows turn the axis by 5°',
    legendRotated: 'q p q⁻¹ (turned by θ)',
    legendInverse: 'q⁻¹ p q (turned by −θ)',
    legendPoint: 'the point p',
    legendAxis: 'the axis v̂',
    legendComposed: 'q₂q₁: q₁ first, then q₂',
    legendOtherOrder: 'q₁q₂: q₂ first, then q₁',
    presetSlide: 'The slide’s example: q_aq_b ≠ q_bq_a',
    presetUnits: 'i · j = k, but j · i = −k',
    presetCyclic: '120° about (1, 1, 1): x → y → z',
    presetQuarter: '90° about the z axis',
    presetHalf: '180° about the x axis: q = [0, i], a pure quaternion',
    presetCompose: 'Composition: 90° about x, then 90° about y',
    presetFullTurn: 'θ = 360°: q = [−1, 0], the same rotation as q = 1',
    shortcutAlgebra: 'quaternion algebra',
    shortcutRotation: 'rotation q p q⁻¹',
    shortcutAngle: '← → the angle θ by 5°',
    shortcutKnob: 'the axis knob v̂ (Tab past the view): the arrows turn the axis by 5°',
    play: '▶ Turn',
    pause: '‖ Pause',
  },
})

/** The keys of the text shown from the first frame. */
export type SceneKey = keyof (typeof strings)['en']
