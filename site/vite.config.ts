import { defineConfig, type Plugin } from 'vite';
import { svelte } from '@sveltejs/vite-plugin-svelte';
import { fileURLToPath } from 'node:url';
import { readFileSync } from 'node:fs';
import { createRequire } from 'node:module';
import { dirname, join } from 'node:path';

const repoRoot = fileURLToPath(new URL('..', import.meta.url));
const require = createRequire(import.meta.url);

// KaTeX ships its TypeScript sources beside the prebuilt bundle. Built from them, with the page's
// code, the bundler drops what the page never calls and shares its helpers: 2.6 KB less gzip
// in the first chunk than the prebuilt katex.mjs (measured; same KaTeX version, same output:
// site/src/lazy/katexSource.test.ts).
const katexDir = dirname(require.resolve('katex/package.json'));
const katexSource = join(katexDir, 'katex.ts');
const katexFunctions = join(katexDir, 'src', 'functions.ts');

/**
 * KaTeX's commands that only ever render with `trust` (links, HTML classes and ids, images):
 * the page runs KaTeX with `trust: false` and builds its TeX from formatted numbers, so they can
 * never be used. Left out of the build (1.3 KB gzip); such a command would now be an unknown one,
 * an error either way.
 */
export const KATEX_TRUST_ONLY = ['href', 'html', 'includegraphics'] as const;

/**
 * Gives KaTeX's sources the one build-time constant its own build defines (its version), and
 * leaves the trust-only commands out. A KaTeX whose sources differ fails the build, not the page.
 */
function katexFromSource(): Plugin {
  const version = (
    JSON.parse(readFileSync(join(katexDir, 'package.json'), 'utf8')) as {
      version: string;
    }
  ).version;
  return {
    name: 'rayhit-katex-from-source',
    transform: {
      filter: { id: /katex[\\/](katex|src[\\/]functions)\.ts$/ },
      handler(code, id) {
        if (id === katexSource) {
          const use = 'const version = __VERSION__;';
          if (!code.includes(use)) this.error(`${id}: no \`${use}\` to define`);
          return code.replace(use, `const version = ${JSON.stringify(version)};`);
        }
        if (id === katexFunctions) {
          let out = code;
          for (const name of KATEX_TRUST_ONLY) {
            const line = `import "./functions/${name}";\n`;
            if (!out.includes(line)) this.error(`${id}: no \`${line.trim()}\` to leave out`);
            out = out.replace(line, '');
          }
          return out;
        }
        return null;
      },
    },
  };
}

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
  plugins: [svelte(), devWithoutCsp(), vectorStats(), katexFromSource()],
  resolve: {
    // One source of truth: the page compiles the library's sources directly.
    alias: [
      {
        find: 'rayhit',
        replacement: fileURLToPath(new URL('../packages/rayhit/src/index.ts', import.meta.url)),
      },
      // Only the bare specifier: `katex/dist/katex.min.css` stays the package's file.
      { find: /^katex$/, replacement: katexSource },
    ],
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
    rolldownOptions: {
      treeshake: {
        // Svelte's package declares no `sideEffects`, so every runtime module the barrel
        // `svelte/internal/client` imports counted as run by the first chunk, and a binding only
        // a later section uses (the code section's <select>) landed in it. Its modules only
        // declare (checked with a parse of svelte/src: no other top-level statement), except the
        // ones that act on import: the flags, the version stamp and init-operations (Svelte's
        // DOM setup, which the compiled components import for that alone).
        moduleSideEffects: [
          {
            test: /[\\/]svelte[\\/]src[\\/]internal[\\/](flags[\\/]|disclose-version|init-operations)/,
            sideEffects: true,
          },
          { test: /[\\/]svelte[\\/]src[\\/]/, sideEffects: false },
        ],
      },
    },
  },
  // `?raw` imports read ../ports and ../vectors; allow the whole repository.
  server: { fs: { allow: [repoRoot] } },
});
