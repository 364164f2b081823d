// The browser tests: every site/e2e/**/*.e2e.ts, one file at a time (they share 2 cores with one
// Chromium each), against the built page. Run: npx vitest run --config site/e2e/vitest.config.ts
import { defineConfig } from 'vitest/config';
import { fileURLToPath } from 'node:url';

const repo = fileURLToPath(new URL('../..', import.meta.url));

export default defineConfig({
  root: repo,
  resolve: {
    alias: {
      rayhit: fileURLToPath(new URL('../../packages/rayhit/src/index.ts', import.meta.url)),
    },
  },
  test: {
    include: ['site/e2e/**/*.e2e.ts'],
    globalSetup: ['site/e2e/global-setup.ts'],
    fileParallelism: false,
    testTimeout: 600_000,
    hookTimeout: 180_000,
    teardownTimeout: 60_000,
    reporters: ['default'],
  },
});
