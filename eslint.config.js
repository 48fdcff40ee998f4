import js from '@eslint/js';
import tseslint from 'typescript-eslint';
import globals from 'globals';

// The layers (docs/architecture.md): src/math imports nothing of the app, three.js or the DOM;
// src/kit (the scene contract and the helpers every scene uses) imports no shell and no scene code;
// src/render imports no scene and no shell code; the scenes import the kit, never the shell (src/app);
// no scene imports another scene; a scene's view.ts touches no DOM panel, its panel.ts no three.js.
const THREE = ['three', 'three/*', 'three/**'];
/** Any other scene's folder, from inside a scene: `../other/x` (one level up, not `../../`) or `…/scenes/…`. */
const OTHER_SCENE = {
  regex: '^\\.\\./(?!\\.\\./)|(^|/)scenes/',
  message: 'No scene imports another scene: move what two scenes share to src/render or src/kit.',
};
const NO_SHELL = {
  group: ['**/app', '**/app/*'],
  message: 'A scene imports the kit (src/kit), never the shell (src/app).',
};
const SCENE_RULES = [OTHER_SCENE, NO_SHELL];
const restrict = (patterns) => ['error', { patterns }];

export default tseslint.config(
  {
    ignores: [
      'dist/**',
      'dist-*/**',
      'node_modules/**',
      'test-results/**',
      'playwright-report/**',
      'screenshots/**',
    ],
  },
  js.configs.recommended,
  ...tseslint.configs.recommended,
  {
    languageOptions: { globals: { ...globals.browser, ...globals.node } },
    rules: {
      '@typescript-eslint/no-unused-vars': ['error', { argsIgnorePattern: '^_', varsIgnorePattern: '^_' }],
    },
  },
  {
    // The math core is pure: no three.js, no DOM, nothing of the app, the views or the scenes.
    files: ['src/math/**/*.ts'],
    rules: {
      '@typescript-eslint/no-restricted-imports': restrict([
        {
          group: [
            ...THREE,
            'katex',
            'katex/*',
            '**/app',
            '**/app/*',
            '**/render',
            '**/render/*',
            '**/scenes/**',
          ],
          message: 'src/math is pure TypeScript: no three.js, KaTeX, app, render or scene code.',
        },
      ]),
      'no-restricted-globals': [
        'error',
        'window',
        'document',
        'navigator',
        'location',
        'history',
        'requestAnimationFrame',
        'HTMLElement',
      ],
    },
  },
  {
    // The three.js layer shared by the scenes: no scene code, no shell code.
    files: ['src/render/**/*.ts'],
    rules: {
      '@typescript-eslint/no-restricted-imports': restrict([
        { group: ['**/scenes/**'], message: 'src/render imports no scene code.' },
        { group: ['**/app', '**/app/*'], message: 'src/render imports no shell code (src/app).' },
      ]),
    },
  },
  {
    // The kit: the scene contract and the helpers every scene uses; the shell and scenes build on it.
    files: ['src/kit/**/*.ts'],
    rules: {
      '@typescript-eslint/no-restricted-imports': restrict([
        { group: ['**/scenes/**'], message: 'src/kit imports no scene code.' },
        { group: ['**/app', '**/app/*'], message: 'src/kit imports no shell code (src/app).' },
      ]),
    },
  },
  {
    files: ['src/scenes/**/*.ts'],
    rules: { '@typescript-eslint/no-restricted-imports': restrict(SCENE_RULES) },
  },
  {
    // A label's colour goes through the label layer, which gives its leader line the colour too (it
    // does not read the element's colour back each frame).
    files: ['src/**/*.ts'],
    ignores: ['src/render/labels.ts'],
    rules: {
      'no-restricted-syntax': [
        'error',
        {
          selector:
            "AssignmentExpression > MemberExpression.left[property.name='color'][object.property.name='style'][object.object.property.name='element']",
          message:
            "A label's colour: setLabelColor(label, css) from src/render/labels.ts (its leader follows).",
        },
      ],
    },
  },
  {
    // A scene's 3D view: three.js only, no DOM panel (a label's content may be built with kit/dom's h).
    files: ['src/scenes/*/view.ts'],
    rules: {
      '@typescript-eslint/no-restricted-imports': restrict([
        ...SCENE_RULES,
        {
          group: ['./panel', './panel.ts', 'katex', '**/app/controls', '**/app/derivation'],
          message: 'view.ts is three.js only: the DOM panel is panel.ts.',
        },
      ]),
      'no-restricted-globals': ['error', 'document'],
    },
  },
  {
    // A scene's DOM panel: no three.js (and nothing of the view).
    files: ['src/scenes/*/panel.ts'],
    rules: {
      '@typescript-eslint/no-restricted-imports': restrict([
        ...SCENE_RULES,
        {
          group: [...THREE, './view', './view.ts', '**/render/*', '!**/render/colors'],
          message: 'panel.ts is DOM only: no three.js (colours come from render/colors).',
        },
      ]),
    },
  },
);
