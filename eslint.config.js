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
);
