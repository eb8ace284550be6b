import { defineConfig } from 'vitest/config';
import { pyodideFiles } from './scripts/pyodide-plugin.ts';

// One config for the app build (vite build / preview) and the unit tests (vitest).
export default defineConfig({
  base: './',
  plugins: [pyodideFiles()],
  build: {
    outDir: process.env.ICG_OUT_DIR ?? 'dist',
    target: 'es2022',
    chunkSizeWarningLimit: 2000,
  },
  worker: { format: 'es' },
  server: { host: '127.0.0.1' },
  preview: { host: '127.0.0.1' },
  test: {
    include: ['tests/unit/**/*.test.ts'],
    environment: 'node',
    testTimeout: 30000,
  },
});
