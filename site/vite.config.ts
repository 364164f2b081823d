import { defineConfig, type Plugin } from 'vite';
import { svelte } from '@sveltejs/vite-plugin-svelte';
import { fileURLToPath } from 'node:url';
import { readFileSync } from 'node:fs';

const repoRoot = fileURLToPath(new URL('..', import.meta.url));

// The dev server injects inline styles and scripts for hot reload, which the page's strict CSP
// forbids; the CSP is enforced in the built page only (and checked there by the browser tests).
function devWithoutCsp(): Plugin {
  return {
    name: 'rayhit-dev-without-csp',
    apply: 'serve',
    transformIndexHtml: (html) =>
      html.replace(/<meta\s+http-equiv="Content-Security-Policy"[^>]*>/, ''),
  };
}

/** The last test run's vector counts per implementation; numbers only, anything else dropped. */
function lastRuns(file: string): Record<string, { passed: number; failed: number; at: string }> {
  const runs: Record<string, { passed: number; failed: number; at: string }> = {};
  try {
    const raw = JSON.parse(readFileSync(file, 'utf8')) as Record<string, unknown>;
    for (const key of ['typescript', 'glsl', 'c', 'rust', 'python']) {
      const r = raw[key] as { passed?: unknown; failed?: unknown; at?: unknown } | undefined;
      if (
        r &&
        Number.isInteger(r.passed) &&
        Number.isInteger(r.failed) &&
        typeof r.at === 'string'
      ) {
        runs[key] = {
          passed: r.passed as number,
          failed: r.failed as number,
          at: r.at.slice(0, 10),
        };
      }
    }
  } catch {
    // no test run before this build: the page says so
  }
  return runs;
}

// `virtual:vector-stats`: how many shared test vectors there are, counted at build time (the
// Code section says it without shipping the 280 KB file).
function vectorStats(): Plugin {
  const id = 'virtual:vector-stats';
  const file = fileURLToPath(new URL('../vectors/rayhit-vectors.json', import.meta.url));
  // Written by `npm test` (scripts/test.mjs): each implementation's last vector run.
  const results = fileURLToPath(new URL('../.test-results/vectors.json', import.meta.url));
  return {
    name: 'rayhit-vector-stats',
    resolveId: (source) => (source === id ? '\0' + id : null),
    load(resolved) {
      if (resolved !== '\0' + id) return null;
      this.addWatchFile(file);
      let stats: {
        cases: number;
        sphere: number;
        plane: number;
        runs: Record<string, { passed: number; failed: number; at: string }>;
      } | null;
      try {
        const cases = (JSON.parse(readFileSync(file, 'utf8')) as { cases: { primitive: string }[] })
          .cases;
        stats = {
          cases: cases.length,
          sphere: cases.filter((c) => c.primitive === 'sphere').length,
          plane: cases.filter((c) => c.primitive === 'plane').length,
          runs: lastRuns(results),
        };
      } catch {
        stats = null;
      }
      return `export default ${JSON.stringify(stats)};`;
    },
  };
}

export default defineConfig({
  root: fileURLToPath(new URL('.', import.meta.url)),
  base: './',
  plugins: [svelte(), devWithoutCsp(), vectorStats()],
  resolve: {
    // One source of truth: the page compiles the library's sources directly.
    alias: { rayhit: fileURLToPath(new URL('../packages/rayhit/src/index.ts', import.meta.url)) },
  },
  build: {
    // RAYHIT_DIST (relative to site/) lets parallel builds of one checkout not overwrite each other.
    outDir: process.env.RAYHIT_DIST ?? 'dist',
    emptyOutDir: true,
    target: 'es2022',
    // Never inline assets as data: URLs (fonts, images): the CSP and the offline guarantee
    // are simpler to reason about with every asset a file served from 'self'.
    assetsInlineLimit: 0,
    chunkSizeWarningLimit: 1200,
    // Every browser the page supports (ES2022) has <link rel=modulepreload>: no polyfill.
    modulePreload: { polyfill: false },
  },
  // `?raw` imports read ../ports and ../vectors; allow the whole repository.
  server: { fs: { allow: [repoRoot] } },
});
