// The preview's additions to the shared browser harness (harness.ts): reading a preview's or
// the precision pair's probe (a read-only handle kept on its DOM element), and a page of only
// the preview section and the precision pair (e2e/preview-fixture), built with the site's own
// Vite config and CSP, for when the full page does not carry the pair.
import { createServer } from 'node:http';
import { existsSync, readFileSync, statSync } from 'node:fs';
import { extname, join, normalize, sep } from 'node:path';
import { fileURLToPath } from 'node:url';
import type { Page } from 'playwright-core';
import type { Server } from './harness';

export const SITE = fileURLToPath(new URL('..', import.meta.url));
export const FIXTURE = join(SITE, 'e2e', 'preview-fixture');

/** Builds the fixture page into e2e/preview-fixture/dist and returns that directory. */
export async function buildFixture(): Promise<string> {
  const { build } = await import('vite');
  const outDir = join(FIXTURE, 'dist');
  await build({
    configFile: join(SITE, 'vite.config.ts'),
    root: FIXTURE,
    logLevel: 'warn',
    build: { outDir, emptyOutDir: true },
  });
  return outDir;
}

const MIME: Record<string, string> = {
  '.html': 'text/html; charset=utf-8',
  '.js': 'text/javascript; charset=utf-8',
  '.css': 'text/css; charset=utf-8',
  '.woff2': 'font/woff2',
  '.woff': 'font/woff',
  '.ttf': 'font/ttf',
  '.svg': 'image/svg+xml',
};

/** Serves a directory on 127.0.0.1 (a free port), shaped like the harness's Server. */
export async function serveDir(dir: string): Promise<Server> {
  const root = normalize(dir + sep);
  const server = createServer((req, res) => {
    let path: string;
    try {
      path = decodeURIComponent((req.url ?? '/').split(/[?#]/, 1)[0] ?? '/');
    } catch {
      res.writeHead(400).end('Bad request');
      return;
    }
    const file = normalize(join(root, path.endsWith('/') ? path + 'index.html' : path));
    if (!file.startsWith(root) || !existsSync(file) || !statSync(file).isFile()) {
      res.writeHead(404).end('Not found');
      return;
    }
    res.writeHead(200, {
      'Content-Type': MIME[extname(file)] ?? 'application/octet-stream',
      'Cache-Control': 'no-cache',
    });
    res.end(readFileSync(file));
  });
  await new Promise<void>((resolve) => server.listen(0, '127.0.0.1', resolve));
  const addr = server.address();
  const port = typeof addr === 'object' && addr ? addr.port : 0;
  const origin = `http://127.0.0.1:${port}`;
  return {
    origin,
    url: `${origin}/`,
    close: () => new Promise<void>((resolve) => server.close(() => resolve())),
  };
}

/**
 * Waits until the n-th preview on the page has drawn an image on `path` ('gpu' | 'cpu'). The
 * page lays out a section only near the viewport (content-visibility) and the preview draws
 * only once it has a size, so the preview (or, before it exists, #pixels) is scrolled into
 * view first, as a reader would.
 */
export async function waitForPreview(
  page: Page,
  path: 'gpu' | 'cpu',
  index = 0,
  timeout = 60_000,
): Promise<void> {
  await page.evaluate((index) => {
    const el = document.querySelectorAll('[data-probe="preview"]')[index] ?? null;
    (el ?? document.querySelector('#pixels'))?.scrollIntoView({ block: 'center' });
  }, index);
  await page.waitForFunction(
    ({ path, index }) => {
      const el = document.querySelectorAll('[data-probe="preview"]')[index] as
        (HTMLElement & { rayhitProbe?: { path(): string; renders(): number } }) | undefined;
      return !!el?.rayhitProbe && el.rayhitProbe.path() === path && el.rayhitProbe.renders() > 0;
    },
    { path, index },
    { timeout, polling: 50 },
  );
}

/** Waits until the precision pair has measured its first pair of images. */
export async function waitForPair(page: Page, timeout = 60_000): Promise<void> {
  await page.waitForFunction(
    () => {
      const el = document.querySelector('[data-probe="precision-pair"]') as
        (HTMLElement & { rayhitProbe?: { counts(): unknown } }) | null;
      return !!el?.rayhitProbe?.counts();
    },
    undefined,
    { timeout, polling: 50 },
  );
}

// tsx/esbuild name helpers leak into functions passed to page.evaluate; define a no-op.
export const NAME_SHIM = 'globalThis.__name = globalThis.__name || ((f) => f);';
