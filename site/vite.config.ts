import { defineConfig, type Plugin } from 'vite';
import { svelte } from '@sveltejs/vite-plugin-svelte';
import { fileURLToPath } from 'node:url';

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

export default defineConfig({
  root: fileURLToPath(new URL('.', import.meta.url)),
  base: './',
  plugins: [svelte(), devWithoutCsp()],
  resolve: {
    // One source of truth: the page compiles the library's sources directly.
    alias: { rayhit: fileURLToPath(new URL('../packages/rayhit/src/index.ts', import.meta.url)) },
  },
  build: {
    outDir: 'dist',
    emptyOutDir: true,
    target: 'es2022',
    // Never inline assets as data: URLs (fonts, images): the CSP and the offline guarantee
    // are simpler to reason about with every asset a file served from 'self'.
    assetsInlineLimit: 0,
    chunkSizeWarningLimit: 1200,
  },
  // `?raw` imports read ../ports and ../vectors; allow the whole repository.
  server: { fs: { allow: [repoRoot] } },
});
