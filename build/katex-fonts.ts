/**
 * Which of KaTeX's fonts, glyphs and metrics the single file keeps: shared by build/katex-trim.ts (metrics)
 * and build/katex-font-subset.ts (glyphs), and read by tests/app/formula-fonts.test.ts.
 *
 * The formulas the app writes use four of KaTeX's twenty fonts, and a few hundred characters of those:
 * - Main (upright text, digits, operators), Math (italic letters), Size1–4 (large delimiters: kept whole,
 *   their pieces are chosen at run time), Main-Bold (\mathbf) and AMS (blackboard letters, ℍ);
 * - the others (Caligraphic, Fraktur, SansSerif, Script, Typewriter, the italic and bold-italic Main and
 *   Math) are never asked for: the app writes no \mathcal, \mathfrak, \mathsf, \mathscr, \texttt,
 *   \textit or \boldsymbol (tests/app/formula-fonts.test.ts checks the source for them).
 */
export const KATEX_KEPT_CHARACTERS = [
  // Printable ASCII: letters, digits, punctuation, brackets.
  ...Array.from({ length: 95 }, (_, i) => String.fromCharCode(32 + i)),
  // Greek, and the variants KaTeX maps \vartheta, \varphi, \epsilon to.
  ...Array.from({ length: 0x3c9 - 0x391 + 1 }, (_, i) => String.fromCharCode(0x391 + i)),
  'ϑϕϵϱϖ',
  // Operators, relations and symbols of the lecture's formulas.
  '−±∓×÷·∘∙√∞∂∇∑∏∫≈≠≡≤≥≪≫∈∉⊂⊆∪∩∧∨¬→←↔⇒⇐⇔↦…⋯⋮⋱′″‴‖∥⟨⟩⌊⌋⌈⌉°ℍℝℕℤℚℂ∅∀∃',
  // What KaTeX writes for \cdot, \ast, \mid and ~ (not the look-alikes above).
  '⋅∗∣\u00a0',
  // Accents and the combining marks KaTeX uses for \hat, \bar, \vec, \dot.
  'ˆˇ˘˙˚˜¯\u0300\u0301\u0302\u0303\u0304\u0306\u0307\u0308\u030a\u030c\u20d7',
].join('')

/** A module id of KaTeX's stylesheet (what the KaTeX CSS plugins of the build transform). */
export const isKatexStylesheet = (id: string): boolean => id.includes('katex') && id.endsWith('.css')

/** Fonts that hold letters only: KaTeX takes nothing else from them. */
const LETTERS = 'ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz'

/** The kept fonts cut to fewer characters than Main-Regular, by KaTeX's name for the font. */
export const KATEX_CHARACTERS_OF: Readonly<Record<string, string>> = {
  // \mathbf{i}, \mathbf{v}: bold letters and digits.
  'KaTeX_Main-Bold': `${LETTERS}0123456789()[],.+−=`,
  // Italic letters of formulas: Latin and lowercase Greek (KaTeX sets capital Greek upright, in Main).
  'KaTeX_Math-Italic': `${LETTERS}${Array.from({ length: 0x3c9 - 0x3b1 + 1 }, (_, i) => String.fromCharCode(0x3b1 + i)).join('')}ϑϕϵϱϖ`,
  // Blackboard capitals (\mathbb{H}) and the AMS relations the lecture might use.
  'KaTeX_AMS-Regular': `${LETTERS.slice(0, 26)}≤≥≦≧∁∴∵`,
}

/** The fonts whose glyphs and metrics go, as their @font-face and file names spell them. */
export const KATEX_DROPPED_FONTS =
  /KaTeX_(Caligraphic|Fraktur|SansSerif|Script|Typewriter)|KaTeX_Main-(Italic|BoldItalic)|KaTeX_Math-BoldItalic/

/** The fonts dropped above, as KaTeX's metrics table names them. */
export const KATEX_DROPPED_METRICS = [
  'Caligraphic-Regular',
  'Fraktur-Regular',
  'Main-BoldItalic',
  'Main-Italic',
  'Math-BoldItalic',
  'SansSerif-Bold',
  'SansSerif-Italic',
  'SansSerif-Regular',
  'Script-Regular',
  'Typewriter-Regular',
]

/**
 * Stretchy SVG shapes KaTeX draws for commands the app never writes (tests/app/formula-fonts.test.ts checks
 * the source): arrows over and under (\overrightarrow, \xrightarrow, …), \vec, \widehat, \widecheck,
 * \widetilde, braces (\overbrace, \underbrace), groups, line segments and \oiint. \sqrt and tall
 * delimiters draw theirs from other code, which stays.
 */
export const KATEX_UNUSED_STRETCHY =
  /\\(vec|over[a-z]*arrow|under[a-z]*arrow|x[A-Za-z]*(arrow|harpoon[a-z]*|equal|mapsto|hook[a-z]*)|wide(hat|check|tilde)|utilde|overbrace|underbrace|overgroup|undergroup|overlinesegment|underlinesegment|oiint|oiiint)\b|\{CD\}/
