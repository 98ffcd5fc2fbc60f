import { translator, type Lang, type Strings, type Translate } from '../ui/i18n'

/**
 * A translator for a scene's panel, over two dictionaries with different keys: the scene's strings.ts (the text the
 * first frame shows: view captions, bands, presets) and its panel-strings.ts (the panel's own text). In the built
 * app each is split by language (build/split-strings-by-language.ts), and panel-strings.ts is imported by the
 * panel only, so its table loads after the first frame: the scene awaits `loadLanguage(lang)` after importing the
 * panel and before building it (a language switch meanwhile remounts the scene, which loads again).
 * tests/app/i18n.test.ts checks that the two dictionaries share no key.
 */
export function panelTranslator<K extends string, P extends string>(
  strings: Strings<K>,
  panelStrings: Strings<P>,
  lang: Lang,
): Translate<K | P> {
  const scene = translator(strings, lang)
  const panel = translator(panelStrings, lang)
  return (key, vars) =>
    (panelStrings[lang]?.[key as P] ?? panelStrings.en?.[key as P]) === undefined
      ? scene(key as K, vars)
      : panel(key as P, vars)
}
