// Browser harness for the preview's tests and benchmark: builds the page, serves it from
// 127.0.0.1, and drives Debian's Chromium (WebGL2 on SwiftShader) with playwright-core,
// collecting console errors and CSP violations.
import { createServer, type Server } from 'node:http';
import { existsSync, readFileSync, statSync } from 'node:fs';
import { extname, join, normalize, sep } from 'node:path';
import { fileURLToPath } from 'node:url';
import { chromium, type Browser, type Page } from 'playwright-core';

export const SITE = fileURLToPath(new URL('..', import.meta.url));
export const FIXTURE = join(SITE, 'e2e', 'preview-fixture');

export const CHROMIUM_ARGS = [
  '--headless=new',
  '--no-sandbox',
  '--disable-gpu',
  '--use-angle=swiftshader',
  '--enable-unsafe-swiftshader',
  '--host-resolver-rules=MAP * ~NOTFOUND, EXCLUDE 127.0.0.1',
  '--component-updater=url-source=http://127.0.0.1:9',
];

/**
 * The page of only the preview section and the precision pair (e2e/preview-fixture), built
 * here with the site's own Vite config and the same CSP, so the preview's tests run against
 * the current sources whatever state the full page is in.
 */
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

/** The built full page (site/dist), or null when `npm run build -w site` has not run. */
export function builtSite(): string | null {
  const dist = join(SITE, 'dist');
  return existsSync(join(dist, 'index.html')) ? dist : null;
}

const MIME: Record<string, string> = {
  '.html': 'text/html; charset=utf-8',
  '.js': 'text/javascript; charset=utf-8',
  '.css': 'text/css; charset=utf-8',
  '.json': 'application/json',
  '.svg': 'image/svg+xml',
  '.png': 'image/png',
  '.woff2': 'font/woff2',
  '.woff': 'font/woff',
  '.ttf': 'font/ttf',
};

/** A static server for `dir` on 127.0.0.1 (a free port). */
export async function serve(dir: string): Promise<{ url: string; close: () => Promise<void> }> {
  const root = normalize(dir + sep);
  const server: Server = createServer((req, res) => {
    const path = decodeURIComponent((req.url ?? '/').split(/[?#]/, 1)[0] ?? '/');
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
  return {
    url: `http://127.0.0.1:${port}/`,
    close: () => new Promise((resolve) => server.close(() => resolve())),
  };
}

export async function launch(extraArgs: string[] = []): Promise<Browser> {
  return chromium.launch({
    executablePath: '/usr/bin/chromium',
    args: [...CHROMIUM_ARGS, ...extraArgs],
  });
}

export interface Watched {
  page: Page;
  /** Console errors, page errors and CSP violations seen so far. */
  problems: string[];
}

/**
 * Opens `url` in a fresh context and records every console error, uncaught error and CSP
 * violation. With `webgl2: false`, canvas.getContext('webgl2') returns null, as in a browser
 * without WebGL2.
 */
export async function open(
  browser: Browser,
  url: string,
  opts: { width?: number; height?: number; dpr?: number; webgl2?: boolean } = {},
): Promise<Watched> {
  const context = await browser.newContext({
    viewport: { width: opts.width ?? 1280, height: opts.height ?? 900 },
    deviceScaleFactor: opts.dpr ?? 1,
  });
  const page = await context.newPage();
  const problems: string[] = [];
  page.on('console', (m) => {
    if (m.type() === 'error') problems.push(`console: ${m.text()}`);
  });
  page.on('pageerror', (e) => problems.push(`pageerror: ${e.message}`));
  await page.addInitScript(() => {
    document.addEventListener('securitypolicyviolation', (e) => {
      console.error(`CSP violation: ${e.violatedDirective} ${e.blockedURI}`);
    });
  });
  if (opts.webgl2 === false) {
    await page.addInitScript(() => {
      const original = HTMLCanvasElement.prototype.getContext;
      HTMLCanvasElement.prototype.getContext = function (
        this: HTMLCanvasElement,
        kind: string,
        ...rest: unknown[]
      ) {
        if (kind === 'webgl2') return null;
        return (original as (...a: unknown[]) => unknown).call(this, kind, ...rest);
      } as typeof original;
    });
  }
  await page.goto(url);
  return { page, problems };
}

/** Waits until the first preview on the page has drawn an image on the expected path. */
export async function waitForPreview(page: Page, path: 'gpu' | 'cpu', index = 0): Promise<void> {
  await page.waitForFunction(
    ({ path, index }) => {
      const el = document.querySelectorAll('[data-probe="preview"]')[index] as
        (HTMLElement & { rayhitProbe?: { path(): string; renders(): number } }) | undefined;
      return !!el?.rayhitProbe && el.rayhitProbe.path() === path && el.rayhitProbe.renders() > 0;
    },
    { path, index },
    { timeout: 30_000 },
  );
}
