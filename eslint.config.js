// One linter for the tree (typescript-eslint's recommended rules); formatting is Prettier's
// (`.prettierrc.json`), so the style rules that would fight it are off (eslint-config-prettier).
import js from '@eslint/js';
import tseslint from 'typescript-eslint';
import prettier from 'eslint-config-prettier';
import globals from 'globals';

export default tseslint.config(
  { ignores: ['node_modules/', 'dist/', 'dist-*/', 'test-results/', 'playwright-report/'] },
  js.configs.recommended,
  ...tseslint.configs.recommended,
  prettier,
  {
    languageOptions: { globals: { ...globals.browser, ...globals.node } },
    rules: {
      '@typescript-eslint/no-unused-vars': ['error', { argsIgnorePattern: '^_', varsIgnorePattern: '^_', caughtErrors: 'none' }],
      // `any` is allowed where a value crosses an untyped boundary (parsed JSON, worker messages)
      '@typescript-eslint/no-explicit-any': 'off',
      // `let v = fallback; try { v = … } catch { v = fallback }` reads clearer than the rule's fix
      'no-useless-assignment': 'off',
    },
  },
  // A function in src/ reads at once: at most 80 lines and a cyclomatic complexity of 20 (a switch of
  // a parser or a procedure of the assignment step by step fits; past that it is split into named
  // parts). Tests are exempt: a describe block is long by nature.
  {
    files: ['src/**/*.ts'],
    rules: {
      'max-lines-per-function': ['error', { max: 80, skipBlankLines: true, skipComments: true }],
      complexity: ['error', 20],
    },
  },
  // The exceptions, each with its own bound and reason.
  {
    // rasterizeMesh (and createMeshRasterizer around it): the per-pixel loop keeps its edge and
    // attribute increments in locals and allocates nothing per pixel; split, it would pass them around
    files: ['src/raster/triangle.ts'],
    rules: { 'max-lines-per-function': ['error', { max: 145, skipBlankLines: true, skipComments: true }], complexity: ['error', 40] },
  },
  {
    // renderTile: the escape loop's fast kernel over a tile (a coarse pass, then the fine one), state in locals
    files: ['src/fractal/escape.ts'],
    rules: { 'max-lines-per-function': ['error', { max: 100, skipBlankLines: true, skipComments: true }], complexity: ['error', 32] },
  },
  {
    // drawLine: Bresenham's octants and clipping in one integer loop, nothing allocated per pixel
    files: ['src/raster/line.ts'],
    rules: { complexity: ['error', 32] },
  },
  {
    // iterateExtended: the deep zoom's perturbation loop in extended-range numbers, per pixel and per iteration
    files: ['src/fractal/deep/perturb.ts'],
    rules: { 'max-lines-per-function': ['error', { max: 85, skipBlankLines: true, skipComments: true }], complexity: ['error', 27] },
  },
  {
    // iterateJumping: the deep zoom's double loop that jumps by the BLA table, per pixel and per iteration
    files: ['src/fractal/deep/double-loop.ts'],
    rules: { complexity: ['error', 22] },
  },
);
