import tseslint from 'typescript-eslint'

/** The DOM globals that pure modules (the math core, a scene's model and state) must not touch. */
const DOM_GLOBALS = ['window', 'document', 'navigator', 'HTMLElement', 'requestAnimationFrame']
const noDom = (who) => [
  'error',
  ...DOM_GLOBALS.map((name) => ({ name, message: `${who} must not touch the DOM.` })),
]

export default tseslint.config(
  {
    ignores: [
      'dist/**',
      'dist-single/**',
      'dist-scorm/**',
      'dist-test/**',
      'dist-scorm-test/**',
      'node_modules/**',
      'test-results/**',
      'playwright-report/**',
    ],
  },
  ...tseslint.configs.recommended,
  {
    rules: {
      '@typescript-eslint/no-unused-vars': ['error', { argsIgnorePattern: '^_', varsIgnorePattern: '^_' }],
      // Nothing from a URL or a field may become HTML: text goes in as text.
      'no-restricted-properties': [
        'error',
        { property: 'innerHTML', message: 'Use textContent or el(); nothing may be injected as HTML.' },
        { property: 'outerHTML', message: 'Use textContent or el(); nothing may be injected as HTML.' },
      ],
      'no-restricted-syntax': [
        'error',
        {
          selector: "AssignmentExpression > MemberExpression.left[property.name='innerHTML']",
          message: 'Use textContent or el(); nothing may be injected as HTML.',
        },
        {
          // style-src 'self' blocks style attributes: use a class, or element.style (the CSSOM).
          selector: "Property[key.name='attrs'] > ObjectExpression > Property[key.name='style']",
          message: 'No inline style attributes (the CSP blocks them): use a class or element.style.',
        },
        {
          selector: "CallExpression[callee.property.name='setAttribute'][arguments.0.value='style']",
          message: 'No inline style attributes (the CSP blocks them): use a class or element.style.',
        },
      ],
    },
  },
  {
    // A scene's state (codec, presets, limits) and model (pure logic: model.ts and its parts, rotation-model.ts,
    // panel-model.ts) are testable in Node: no three.js, no DOM.
    files: ['src/scenes/*/*model.ts', 'src/scenes/*/state.ts'],
    rules: {
      'no-restricted-imports': [
        'error',
        {
          patterns: [
            {
              group: ['three', 'three/*'],
              message: "A scene's model.ts and state.ts must not import three.js.",
            },
            {
              // ui/i18n is the one ui module free of the DOM: languages, numbers (the models format with it).
              group: ['**/render/*', '**/ui/*', '!**/ui/i18n', './view', './panel', './index'],
              message: "A scene's model.ts and state.ts must not depend on the DOM or the view.",
            },
          ],
        },
      ],
      'no-restricted-globals': noDom("A scene's model.ts and state.ts"),
    },
  },
  {
    // The math core is pure TypeScript: no three.js, no gl-matrix, no DOM.
    files: ['src/math/**/*.ts'],
    languageOptions: { globals: {} },
    rules: {
      'no-restricted-imports': [
        'error',
        {
          patterns: [
            { group: ['three', 'three/*'], message: 'src/math must not import three.js.' },
            { group: ['gl-matrix', 'gl-matrix/*'], message: 'src/math must not import gl-matrix.' },
            {
              group: ['../app/*', '../ui/*', '../render/*', '../scenes/*'],
              message: 'src/math must not depend on the app.',
            },
          ],
        },
      ],
      'no-restricted-globals': noDom('src/math'),
    },
  },
  // Layers point one way: math ← render ← ui ← app ← scenes and tour (the tour registers through a route hook,
  // src/app/route-hook.ts, from src/main.ts).
  ...[
    ['src/render/**/*.ts', ['../ui/*', '../app/*', '../scenes/*', '../tour/*'], 'src/render'],
    ['src/ui/**/*.ts', ['../app/*', '../scenes/*', '../tour/*'], 'src/ui'],
    ['src/app/**/*.ts', ['../tour/*'], 'src/app'],
  ].map(([files, group, layer]) => ({
    files: [files],
    rules: {
      'no-restricted-imports': [
        'error',
        { patterns: [{ group, message: `${layer} must not import a layer above it.` }] },
      ],
    },
  })),
  {
    // Tests wait for a condition (the state, the first frame, a pixel, a message), never for a time (issue 23).
    // (A rule's options replace the earlier block's for these files: the innerHTML ones are repeated.)
    files: ['tests/**/*.ts'],
    rules: {
      'no-restricted-properties': [
        'error',
        { property: 'innerHTML', message: 'Use textContent or el(); nothing may be injected as HTML.' },
        { property: 'outerHTML', message: 'Use textContent or el(); nothing may be injected as HTML.' },
        {
          property: 'waitForTimeout',
          message: 'Wait for a condition (waitForFunction, expect.poll, nextFrames), not for a time.',
        },
      ],
    },
  },
)
